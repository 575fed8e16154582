// The Python module `mesh567`: NumPy arrays in and out, the library's messages raised as ValueError (bad
// data) or OSError (files), the GIL released while remeshing.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "mesh567/mesh567.hpp"

namespace py = pybind11;

namespace mesh567::python {
namespace {

using Vertices = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Faces = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

TriangleSoup to_soup(const py::array& vertices, const py::array& faces) {
  if (faces.dtype().kind() != 'i' && faces.dtype().kind() != 'u') {
    throw py::value_error("F must hold integers (an (m, 3) array of vertex indices), got dtype " +
                          py::str(faces.dtype()).cast<std::string>());
  }
  const Vertices v = Vertices::ensure(vertices);
  const Faces f = Faces::ensure(faces);
  if (!v || v.ndim() != 2 || v.shape(1) != 3) throw py::value_error("V must be an (n, 3) array of float64");
  if (!f || f.ndim() != 2 || f.shape(1) != 3) throw py::value_error("F must be an (m, 3) array of integers");
  TriangleSoup soup;
  const auto vv = v.unchecked<2>();
  soup.positions.reserve(static_cast<std::size_t>(v.shape(0)));
  for (py::ssize_t i = 0; i < v.shape(0); ++i) soup.positions.push_back({vv(i, 0), vv(i, 1), vv(i, 2)});
  const auto ff = f.unchecked<2>();
  soup.triangles.reserve(static_cast<std::size_t>(f.shape(0)));
  for (py::ssize_t i = 0; i < f.shape(0); ++i) {
    Triangle t{};
    for (py::ssize_t c = 0; c < 3; ++c) {
      const std::int64_t index = ff(i, c);
      if (index < 0 || static_cast<std::uint64_t>(index) >= soup.positions.size()) {
        // The readers' wording, with the face's row in place of the file's line.
        throw py::value_error("F[" + std::to_string(i) + "]: face refers to vertex " + std::to_string(index) +
                              " but V has " + std::to_string(soup.positions.size()) + " vertices");
      }
      t[static_cast<std::size_t>(c)] = static_cast<VertexIndex>(index);
    }
    soup.triangles.push_back(t);
  }
  return soup;
}

py::tuple to_arrays(const TriangleSoup& soup) {
  py::array_t<double> vertices({static_cast<py::ssize_t>(soup.positions.size()), py::ssize_t{3}});
  auto v = vertices.mutable_unchecked<2>();
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    v(r, 0) = soup.positions[i].x;
    v(r, 1) = soup.positions[i].y;
    v(r, 2) = soup.positions[i].z;
  }
  py::array_t<std::int64_t> faces({static_cast<py::ssize_t>(soup.triangles.size()), py::ssize_t{3}});
  auto f = faces.mutable_unchecked<2>();
  for (std::size_t i = 0; i < soup.triangles.size(); ++i) {
    for (std::size_t c = 0; c < 3; ++c)
      f(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(c)) = soup.triangles[i][c];
  }
  return py::make_tuple(vertices, faces);
}

py::object to_python(const nlohmann::json& json) { return py::module_::import("json").attr("loads")(json.dump()); }

Stage stage_named(const std::string& name) {
  for (const Stage stage : {Stage::low_valence, Stage::subdivide, Stage::high_valence, Stage::decimate}) {
    if (name == stage_name(stage)) return stage;
  }
  throw py::value_error("stop_after: expected one of low, subdivide, high or decimate, got '" + name + "'");
}

RemeshOptions remesh_options(std::optional<std::size_t> target_faces, const py::kwargs& options) {
  RemeshOptions result;
  result.target_faces = target_faces;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    if (name == "decimate") {
      result.decimate = value.cast<bool>();
    } else if (name == "enhance") {
      result.enhance = value.cast<bool>();
    } else if (name == "stop_after") {
      result.stop_after = value.is_none() ? std::nullopt : std::optional<Stage>(stage_named(value.cast<std::string>()));
    } else if (name == "alpha") {
      result.alpha = value.cast<double>();
    } else if (name == "flip_flatness") {
      result.flip_flatness = value.cast<double>();
    } else if (name == "enhance_flip_flatness") {
      result.enhance_flip_flatness = value.cast<double>();
    } else if (name == "feature_slide") {
      result.feature_slide = value.cast<double>();
    } else if (name == "rigidity") {
      result.rigidity = value.cast<double>();
    } else if (name == "smooth_speed") {
      result.smooth_speed = value.cast<double>();
    } else if (name == "equalise_lengths") {
      result.equalise_lengths = value.cast<bool>();
    } else if (name == "iterations") {
      result.iterations = value.cast<int>();
    } else if (name == "threads") {
      result.threads = value.cast<unsigned>();
    } else {
      throw py::type_error("remesh() got an unexpected keyword argument '" + name + "'");
    }
  }
  // flip_flatness bounded the flips of both phases before enhancement had a bound of its own; a caller
  // that sets it keeps that meaning.
  if (options.contains("flip_flatness") && !options.contains("enhance_flip_flatness")) {
    result.enhance_flip_flatness = result.flip_flatness;
  }
  return result;
}

py::tuple remesh(const py::array& vertices, const py::array& faces, std::optional<std::size_t> target_faces,
                 const py::kwargs& kwargs) {
  TriangleSoup soup = to_soup(vertices, faces);
  const RemeshOptions options = remesh_options(target_faces, kwargs);
  // The command line's order: unreferenced vertices dropped, then the pipeline's input checks.
  drop_unreferenced_vertices(soup);
  const ValidationReport validation = validate_input(soup);
  if (!validation.valid) throw py::value_error(validation.problems.front());
  RemeshResult result;
  MeshStats input_stats;
  MeshStats output_stats;
  {
    py::gil_scoped_release unlocked;
    result = mesh567::remesh(soup, options);
    input_stats = compute_stats(soup);
    output_stats = compute_stats(result.mesh);
  }
  py::list stages;
  for (const StageReport& s : result.stages) {
    stages.append(py::dict(py::arg("name") = s.name, py::arg("seconds") = s.seconds, py::arg("vertices") = s.vertices,
                           py::arg("faces") = s.faces));
  }
  py::dict report(py::arg("input") = to_python(to_json(input_stats)),
                  py::arg("output") = to_python(to_json(output_stats)), py::arg("stages") = stages,
                  py::arg("stop_reason") = result.stop_reason, py::arg("subdivided") = result.subdivided);
  py::tuple arrays = to_arrays(result.mesh);
  return py::make_tuple(arrays[0], arrays[1], report);
}

//! pybind11 2.10 has no os_error type to throw; this raises Python's OSError with the message.
[[noreturn]] void raise_os_error(const std::string& message) {
  PyErr_SetString(PyExc_OSError, message.c_str());
  throw py::error_already_set();
}

py::tuple read_file(const std::string& path) {
  try {
    return to_arrays(read_mesh(path).soup);
  } catch (const InputError& e) {
    // A file that cannot be opened is the operating system's answer; a file that can, the data's.
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) raise_os_error(e.what());
    throw py::value_error(e.what());
  }
}

void write_file(const std::string& path, const py::array& vertices, const py::array& faces) {
  const TriangleSoup soup = to_soup(vertices, faces);
  try {
    write_mesh(path, soup);
  } catch (const OutputError& e) {
    raise_os_error(e.what());
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace
}  // namespace mesh567::python

PYBIND11_MODULE(mesh567, m) {
  using namespace mesh567::python;
  m.doc() = "mesh567: turn closed triangle meshes of any genus into 5-6-7 meshes (every valence 5, 6 or 7)";
  m.def("remesh", &remesh, py::arg("V"), py::arg("F"), py::arg("target_faces") = py::none(),
        "remesh(V, F, target_faces=None, **options) -> (V, F, report)\n\n"
        "V: float64 (n, 3) positions; F: integer (m, 3) counter-clockwise triangles of a closed mesh.\n"
        "options: decimate, enhance, equalise_lengths (bool), stop_after ('low', 'subdivide', 'high', 'decimate'), alpha,\n"
        "flip_flatness, enhance_flip_flatness, feature_slide, rigidity, smooth_speed (float), iterations,\n"
        "threads (int).\n"
        "report: input and output statistics (the keys of `mesh567 stats --json`), stages, stop_reason,\n"
        "subdivided. The output is the command line's, bit for bit. Raises ValueError for a mesh the\n"
        "command line rejects, with its message. The GIL is released while remeshing.");
  m.def(
      "stats",
      [](const py::array& v, const py::array& f) {
        return to_python(mesh567::to_json(mesh567::compute_stats(to_soup(v, f))));
      },
      py::arg("V"), py::arg("F"), "stats(V, F) -> dict with the keys of `mesh567 stats --json`");
  m.def("read", &read_file, py::arg("path"),
        "read(path) -> (V, F) from .obj .off .ply .stl; OSError when the file cannot be opened, ValueError when "
        "it is not a mesh (the message names the file and line)");
  m.def("write", &write_file, py::arg("path"), py::arg("V"), py::arg("F"),
        "write(path, V, F) as .obj .off or .ply (binary), atomically; OSError when it cannot be written");
  m.attr("__version__") = MESH567_VERSION;
}
