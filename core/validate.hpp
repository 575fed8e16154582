#pragma once
//! What the pipelines require of their input, checked once at the API entry: a closed, consistently
//! oriented, simplicial 2-manifold, possibly of several components (each closed).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! The defect classes, in the order they are reported: the order in which they have to be fixed, so that
//! whoever follows the first report's advice gets a working run. Faces that cannot be read as triangles
//! come first, then what makes the soup no closed oriented manifold (welding may fix it), then faces
//! that are flat or too thin (repair fixes those, on a closed manifold only).
enum class ProblemKind {
  empty,
  index_out_of_range,
  non_finite,
  repeated_vertex,
  duplicate_face,
  opposite_faces,
  boundary_edge,
  crowded_edge,
  inconsistent_orientation,
  non_manifold_vertex,
  zero_area,
  too_thin,
};

//! Whether repair_degenerate_faces() is what removes problems of this kind (zero_area and too_thin).
bool repairable(ProblemKind kind);

struct Problem {
  ProblemKind kind = ProblemKind::empty;
  //! Names the first offending element (face index with its vertex indices, edge as a vertex pair, or
  //! vertex index), then how many more there are; says nothing of command-line options.
  std::string message;
  std::size_t count = 0;  //!< occurrences, the first included
  //! boundary_edge: two referenced vertices at exactly the same position, when there are any (the soup
  //! may just be unwelded).
  std::optional<std::array<VertexIndex, 2>> coincident;
};

struct ValidationReport {
  bool valid = false;
  //! One per defect class found, in ProblemKind's order.
  std::vector<Problem> details;
  //! The details' messages, in the same order.
  std::vector<std::string> problems;
  //! Findings that do not make the mesh invalid (unreferenced vertices).
  std::vector<std::string> notes;
};

//! Says whether `soup` is a closed, consistently oriented, simplicial 2-manifold. Detects: empty mesh,
//! vertex index out of range, NaN or infinite coordinate, a vertex repeated in a face, zero-area face
//! (exactly zero cross product), duplicate face, two faces on the same three vertices with opposite
//! orientations, boundary edge (noting exactly coincident positions when there are some), edge with
//! more than two faces, edge used twice in the same direction, non-manifold (bow-tie) vertex. Faces with
//! an out-of-range or repeated index are left out of the later, topological checks.
//! O(V log V + F log F) time, O(V + F) memory.
ValidationReport validate(const TriangleSoup& soup);

//! What the pipelines accept: validate(), and also no face whose smallest height is at most 1e-10 of the
//! mesh's coordinate range (the larger of its bounding-box diagonal and its largest absolute coordinate;
//! InputGate, core/input/input_gate.hpp).
//! Rounding would make pieces of such a face exactly flat, so no output could be valid; a face that thin
//! is an error of the input (coincident vertices a rounding apart), not a shape. Outputs are checked with
//! validate(): the refinements may make faces thinner than this without making them flat.
ValidationReport validate_input(const TriangleSoup& soup);

//! Drops vertices no face references (and their colours), renumbering the rest in their order; returns
//! how many were dropped. Throws std::out_of_range (leaving the soup unchanged) when a face index is out of
//! range. O(V + F).
std::size_t drop_unreferenced_vertices(TriangleSoup& soup);

}  // namespace mesh567
