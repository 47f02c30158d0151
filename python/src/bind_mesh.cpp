// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes from Python: numpy arrays in (copied into the mesh), read-only views out (no copy), the
// readers and writers, the hull generators, the waterline preparation every command shares
// (apps/mesh_pipeline.hpp) and hydrostatics.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <map>
#include <memory>

#include "bindings.hpp"
#include "mesh_pipeline.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/io.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace seabem::python {
namespace {

using MeshPtr = std::shared_ptr<Mesh>;

/// Faces from an (N, 3) or (N, 4) integer array (0-based; -1 in the last column of (N, 4) for a
/// triangle).
Faces faces_of(const py::array_t<long long, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2 || (a.shape(1) != 3 && a.shape(1) != 4))
    throw InputError("faces", "expected an (N, 3) or (N, 4) array of vertex indices");
  Faces f = Faces::Constant(a.shape(0), 4, -1);
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t k = 0; k < a.shape(1); ++k) f(i, k) = static_cast<int>(r(i, k));
  return f;
}

/// A read-only numpy view of a member of the mesh, alive as long as the Python mesh object.
template <typename Matrix>
py::array view(const Matrix& m, py::handle owner) {
  py::array a = py::cast(Eigen::Ref<const Matrix>(m), py::return_value_policy::reference_internal, owner);
  return a;
}

HullSpec hull_spec(const std::string& kind, const py::kwargs& kw) {
  static const std::map<std::string, HullKind> kinds{{"hemisphere", HullKind::Hemisphere},
                                                     {"cylinder", HullKind::Cylinder},
                                                     {"box", HullKind::Box},
                                                     {"wigley", HullKind::Wigley},
                                                     {"catamaran", HullKind::Catamaran}};
  const auto k = kinds.find(kind);
  if (k == kinds.end())
    throw InputError("generate",
                     "expected a hull kind (hemisphere, cylinder, box, wigley, catamaran) but found '" + kind + "'");
  HullSpec s;
  s.kind = k->second;
  const std::map<std::string, double*> numbers{{"radius", &s.radius},
                                               {"length", &s.length},
                                               {"breadth", &s.breadth},
                                               {"draft", &s.draft},
                                               {"separation", &s.separation},
                                               {"bow_exponent", &s.bow_exponent},
                                               {"stern_exponent", &s.stern_exponent},
                                               {"transom", &s.transom},
                                               {"target_volume", &s.target_volume},
                                               {"target_lcb", &s.target_lcb},
                                               {"freeboard", &s.freeboard}};
  for (const auto& [key, value] : kw) {
    const std::string name = py::cast<std::string>(key);
    if (const auto n = numbers.find(name); n != numbers.end())
      *n->second = py::cast<double>(value);
    else if (name == "resolution")
      s.resolution = py::cast<int>(value);
    else if (name == "closed")
      s.closed = py::cast<bool>(value);
    else
      throw InputError("generate", "unknown hull parameter '" + name + "'");
  }
  return s;
}

/// The waterline preparation of a deck's MESH card (split at z = 0, orientation, hull labels).
app::PreparedMesh prepared(const Mesh& mesh) {
  app::PrepareOptions po;
  po.panels = &mesh;
  return app::prepare_mesh(mesh.name.empty() ? "mesh" : mesh.name, po);
}

py::dict hydrostatics_dict(const Hydrostatics& h) {
  return py::dict("volume"_a = h.volume, "centre_of_buoyancy"_a = h.centre_of_buoyancy, "wetted_area"_a = h.wetted_area,
                  "waterplane_area"_a = h.waterplane_area, "centre_of_flotation"_a = h.centre_of_flotation,
                  "waterline_length"_a = h.waterline_length, "waterline_breadth"_a = h.waterline_breadth,
                  "draft"_a = h.draft, "bm_transverse"_a = h.bm_transverse, "bm_longitudinal"_a = h.bm_longitudinal,
                  "gm_transverse"_a = h.gm_transverse, "gm_longitudinal"_a = h.gm_longitudinal, "mass"_a = h.mass,
                  "hydrostatic_stiffness"_a = Eigen::MatrixXd(h.stiffness), "warnings"_a = h.warnings);
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<Mesh, MeshPtr>(m, "Mesh", "Panels: vertices (V, 3) m, faces (N, 4) with -1 for a triangle's 4th")
      .def(py::init([](const Points& vertices,
                       const py::array_t<long long, py::array::c_style | py::array::forcecast>& faces) {
             return std::make_shared<Mesh>(make_mesh(vertices, faces_of(faces)));
           }),
           "vertices"_a, "faces"_a)
      .def_property_readonly("vertices", [](py::object self) { return view(self.cast<const Mesh&>().vertices, self); })
      .def_property_readonly("faces", [](py::object self) { return view(self.cast<const Mesh&>().faces, self); })
      .def_property_readonly("centroids",
                             [](py::object self) { return view(self.cast<const Mesh&>().centroids, self); })
      .def_property_readonly("normals", [](py::object self) { return view(self.cast<const Mesh&>().normals, self); })
      .def_property_readonly("areas", [](py::object self) { return view(self.cast<const Mesh&>().areas, self); })
      .def_property_readonly("zones",
                             [](const Mesh& me) {
                               std::vector<int> z;
                               for (Zone k : me.zones) z.push_back(static_cast<int>(k));
                               return z;
                             })
      .def_property_readonly("panel_count", &Mesh::panel_count)
      .def_readwrite("name", &Mesh::name)
      .def(
          "wetted", [](const Mesh& me) { return std::make_shared<Mesh>(prepared(me).wetted); },
          "The diffracting part below z = 0 (as a deck's MESH card prepares it)")
      .def(
          "hydrostatics",
          [](const Mesh& me, const Vec3& cog, double mass, double rho, double g, std::optional<Vec3> ref) {
            HydroInput hi;
            hi.rho = rho, hi.g = g, hi.mass = mass, hi.cog = cog, hi.reference_point = ref.value_or(cog);
            return hydrostatics_dict(compute_hydrostatics(prepared(me).wetted, hi));
          },
          "cog"_a = Vec3::Zero(), "mass"_a = 0.0, "rho"_a = 1025.0, "g"_a = 9.81, "reference_point"_a = py::none(),
          "As `seabem mesh info`: of the part below z = 0, the 6x6 stiffness about reference_point (default the CoG)")
      .def("__repr__", [](const Mesh& me) {
        return "<seabem.Mesh '" + me.name + "': " + std::to_string(me.panel_count()) + " panels, " +
               std::to_string(me.vertex_count()) + " vertices>";
      });
  m.def(
      "read_mesh",
      [](const std::filesystem::path& path, double scale, const std::string& format) {
        ReadOptions ro;
        ro.length_scale = scale;
        ro.format = format_from_name(format);
        return std::make_shared<Mesh>(read_mesh(path, ro));
      },
      "path"_a, "scale"_a = 1.0, "format"_a = "auto", "Reads .gdf .dat .pnl .stl .obj .ply .off .vtk .vtp");
  m.def(
      "write_mesh", [](const Mesh& me, const std::filesystem::path& path) { write_mesh(me, path); }, "mesh"_a, "path"_a,
      "Writes by the extension");
  m.def(
      "generate",
      [](const std::string& kind, const py::kwargs& kw) {
        return std::make_shared<Mesh>(generate_hull(hull_spec(kind, kw)));
      },
      "kind"_a, "Hull generators (as `seabem mesh generate`): hemisphere, cylinder, box, wigley, catamaran");
}

}  // namespace seabem::python
