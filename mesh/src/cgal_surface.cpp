// SPDX-License-Identifier: GPL-3.0-or-later
#include "cgal_surface.hpp"

#include <unordered_map>

#include "seabem/error.hpp"

namespace seabem::detail {

double bounding_diagonal(const Mesh& m) {
  return (m.vertices.colwise().maxCoeff() - m.vertices.colwise().minCoeff()).norm();
}

Mesh to_mesh(const SurfaceMesh& sm) {
  std::unordered_map<std::size_t, int> index;
  Points vertices(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  int k = 0;
  for (auto v : sm.vertices()) {
    const CgalPoint& p = sm.point(v);
    vertices.row(k) << p.x(), p.y(), p.z();
    index[static_cast<std::size_t>(v)] = k++;
  }
  std::vector<std::array<int, 4>> faces;
  for (auto f : sm.faces()) {
    std::array<int, 4> q{-1, -1, -1, -1};
    std::size_t i = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (i == 4) throw Error("a surface polygon of more than four vertices (split it first)");
      q[i++] = index.at(static_cast<std::size_t>(v));
    }
    faces.push_back(q);
  }
  Faces F(static_cast<Eigen::Index>(faces.size()), 4);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int j = 0; j < 4; ++j) F(static_cast<Eigen::Index>(i), j) = faces[i][static_cast<std::size_t>(j)];
  return make_mesh(std::move(vertices), std::move(F));
}

}  // namespace seabem::detail
