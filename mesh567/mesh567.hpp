#pragma once
//! mesh567's public interface: read a closed triangle mesh of any genus, turn it into a 5-6-7 mesh (every
//! vertex of valence 5, 6 or 7), measure it, write it. Link `mesh567::mesh567` (find_package(mesh567)).
//!
//!   mesh567::LoadedInput input = mesh567::load_input("bunny.off", {});  // read and check: InputError
//!   mesh567::RemeshResult result = mesh567::remesh(input, {});          // the optimized implementation
//!   mesh567::write_mesh("bunny-567.ply", result.mesh);                // atomic; throws mesh567::OutputError
//!   std::cout << mesh567::to_text(mesh567::compute_stats(result.mesh));

#include "core/input/load_input.hpp"
#include "core/input_error.hpp"
#include "core/io/output_error.hpp"
#include "core/io/read_mesh.hpp"
#include "core/io/write_mesh.hpp"
#include "core/mesh_stats.hpp"
#include "core/remesh_options.hpp"
#include "core/triangle_soup.hpp"
#include "core/validate.hpp"
#include "optimized/remesh.hpp"

namespace mesh567 {

//! The pipeline of reference/ALGORITHM.md on the flat-array implementation (optimized::remesh, bit for bit
//! the reference's output). `soup` must be what the pipelines accept (load_input checks it; after
//! read_mesh, drop_unreferenced_vertices and validate_input); std::invalid_argument otherwise.
//! RemeshOptions' defaults are the paper's.
inline RemeshResult remesh(const TriangleSoup& soup, const RemeshOptions& options = {}) {
  return optimized::remesh(soup, options);
}

//! The same on what load_input returned, without validating it again (std::invalid_argument when that
//! validation found a problem).
inline RemeshResult remesh(const LoadedInput& input, const RemeshOptions& options = {}) {
  return optimized::remesh(input, options);
}

}  // namespace mesh567
