// CGAL as a peer and as an independent measurer, for bench/fidelity.py (issue #11). Benchmark-only: the
// library and the command line never use CGAL.
//
//   cgal_peer remesh INPUT OUTPUT FACES
//       CGAL::Polygon_mesh_processing::isotropic_remeshing of INPUT (edges sharper than 60 degrees
//       constrained, 5 iterations), the target edge length tuned until the output has FACES faces within
//       3% (at most 8 tries, the closest kept); writes OUTPUT and prints {"faces", "target_edge_length",
//       "tries", "seconds"} as JSON, seconds being the one remeshing run whose output is kept.
//   cgal_peer measure INPUT MESH
//       MESH's triangle quality and distance to INPUT, computed here without any mesh567 code, so one
//       program measures both remeshers' outputs; prints JSON (keys in measure() below).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

constexpr double kSharpAngleDeg = 60.0;
constexpr unsigned kIterations = 5;
constexpr double kFaceTolerance = 0.03;
constexpr int kMaxTries = 8;
constexpr double kPi = 3.14159265358979323846;

Mesh read(const std::string& path) {
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh) || mesh.is_empty()) {
    throw std::runtime_error(path + ": not a readable triangle mesh");
  }
  return mesh;
}

std::array<Point, 3> corners(const Mesh& mesh, Mesh::Face_index f) {
  std::array<Point, 3> p;
  std::size_t i = 0;
  for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p[i++] = mesh.point(v);
  return p;
}

Vector area_vector(const std::array<Point, 3>& p) { return CGAL::cross_product(p[1] - p[0], p[2] - p[0]); }

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Remeshed {
  Mesh mesh;
  double seconds = 0.0;
};

// Sharp-edge detection is part of what a user of CGAL runs, so it is inside the timed span.
Remeshed remesh_once(const Mesh& input, double edge_length) {
  const auto start = std::chrono::steady_clock::now();
  Remeshed out{input, 0.0};
  auto constrained = out.mesh.add_property_map<Mesh::Edge_index, bool>("e:constrained", false).first;
  PMP::detect_sharp_edges(out.mesh, kSharpAngleDeg, constrained);
  PMP::isotropic_remeshing(faces(out.mesh), edge_length, out.mesh,
                           CGAL::parameters::number_of_iterations(kIterations).edge_is_constrained_map(constrained));
  out.mesh.collect_garbage();
  out.seconds = seconds_since(start);
  return out;
}

int run_remesh(const std::string& input_path, const std::string& output_path, double target_faces) {
  const Mesh input = read(input_path);
  // An equilateral triangle of edge l has area sqrt(3)/4 l^2; faces scale as 1 / l^2 after that.
  double length = std::sqrt(4.0 * PMP::area(input) / (std::sqrt(3.0) * target_faces));
  Remeshed best;
  double best_length = 0.0;
  double best_error = INFINITY;
  int tries = 0;
  while (tries < kMaxTries) {
    ++tries;
    Remeshed attempt = remesh_once(input, length);
    const double faces = static_cast<double>(attempt.mesh.number_of_faces());
    const double error = std::abs(faces / target_faces - 1.0);
    if (error < best_error) {
      best_error = error;
      best_length = length;
      best = std::move(attempt);
    }
    if (best_error <= kFaceTolerance) break;
    length *= std::sqrt(faces / target_faces);
  }
  if (!CGAL::IO::write_polygon_mesh(output_path, best.mesh, CGAL::parameters::stream_precision(17))) {
    throw std::runtime_error(output_path + ": cannot write");
  }
  std::printf("{\"faces\": %zu, \"target_edge_length\": %.17g, \"tries\": %d, \"seconds\": %.6f}\n",
              static_cast<std::size_t>(best.mesh.number_of_faces()), best_length, tries, best.seconds);
  return 0;
}

double diagonal(const Mesh& mesh) {
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(), dz = box.zmax() - box.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Corner angles by atan2(|u x v|, u . v), so a zero-area face has a zero minimum angle.
std::array<double, 3> angles_deg(const std::array<Point, 3>& p) {
  std::array<double, 3> a{};
  for (std::size_t i = 0; i < 3; ++i) {
    const Vector u = p[(i + 1) % 3] - p[i], v = p[(i + 2) % 3] - p[i];
    a[i] = std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v) * 180.0 / kPi;
  }
  return a;
}

int run_measure(const std::string& input_path, const std::string& mesh_path) {
  const Mesh input = read(input_path);
  const Mesh mesh = read(mesh_path);
  const auto start = std::chrono::steady_clock::now();

  Tree tree(faces(input).first, faces(input).second, input);
  tree.accelerate_distance_queries();
  std::size_t face_count = 0, below_10 = 0, below_20 = 0, above_170 = 0, inverted = 0;
  double min_sum = 0.0, min_angle = 180.0, max_angle = 0.0;
  for (const auto f : mesh.faces()) {
    const std::array<Point, 3> p = corners(mesh, f);
    const std::array<double, 3> a = angles_deg(p);
    const double lo = std::min({a[0], a[1], a[2]}), hi = std::max({a[0], a[1], a[2]});
    ++face_count;
    min_sum += lo;
    min_angle = std::min(min_angle, lo);
    max_angle = std::max(max_angle, hi);
    below_10 += lo < 10.0;
    below_20 += lo < 20.0;
    above_170 += hi > 170.0;
    const Point centroid = CGAL::centroid(p[0], p[1], p[2]);
    const auto nearest = tree.closest_point_and_primitive(centroid);
    const Vector reference = area_vector(corners(input, nearest.second));
    inverted += area_vector(p) * reference < 0.0;
  }

  std::size_t in_567 = 0, regular = 0, vertex_count = 0;
  for (const auto v : mesh.vertices()) {
    const auto valence = mesh.degree(v);
    ++vertex_count;
    in_567 += valence >= 5 && valence <= 7;
    regular += valence == 6;
  }
  // How evenly sized the triangles are: an isotropic remesher aims at one edge length everywhere, and a
  // large spread forces graded, badly shaped triangles between dense and sparse regions.
  double length_sum = 0.0, length_square_sum = 0.0;
  for (const auto e : mesh.edges()) {
    const double length = std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
    length_sum += length;
    length_square_sum += length * length;
  }
  const double edge_count = static_cast<double>(mesh.number_of_edges());
  const double mean_length = length_sum / edge_count;
  const double length_cv =
      std::sqrt(std::max(0.0, length_square_sum / edge_count - mean_length * mean_length)) / mean_length;
  const double diag = diagonal(input);
  // CGAL's bounded-error Hausdorff distance: within 1e-4 of the diagonal of the true symmetric distance.
  const double hausdorff =
      PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(input, mesh, 1e-4 * diag);
  const long euler = static_cast<long>(mesh.number_of_vertices()) - static_cast<long>(mesh.number_of_edges()) +
                     static_cast<long>(mesh.number_of_faces());
  const double n = static_cast<double>(face_count);
  std::printf(
      "{\"faces\": %zu, \"vertices\": %zu, \"euler_characteristic\": %ld, \"share_567\": %.9g, "
      "\"mean_min_angle_deg\": %.9g, \"min_angle_deg\": %.9g, \"max_angle_deg\": %.9g, "
      "\"share_below_10deg\": %.9g, \"share_below_20deg\": %.9g, \"faces_above_170deg\": %zu, "
      "\"inverted_faces\": %zu, \"hausdorff\": %.9g, \"hausdorff_relative\": %.9g, \"diagonal\": %.9g, "
      "\"share_valence_6\": %.9g, \"edge_length_cv\": %.9g, \"seconds\": %.3f}\n",
      face_count, vertex_count, euler, static_cast<double>(in_567) / static_cast<double>(vertex_count),
      min_sum / n, min_angle, max_angle, static_cast<double>(below_10) / n, static_cast<double>(below_20) / n,
      above_170, inverted, hausdorff, hausdorff / diag, diag,
      static_cast<double>(regular) / static_cast<double>(vertex_count), length_cv, seconds_since(start));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "remesh" && argc == 5) return run_remesh(argv[2], argv[3], std::atof(argv[4]));
    if (mode == "measure" && argc == 4) return run_measure(argv[2], argv[3]);
    std::cerr << "usage: cgal_peer remesh INPUT OUTPUT FACES | cgal_peer measure INPUT MESH\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cgal_peer: " << e.what() << '\n';
    return 1;
  }
}
