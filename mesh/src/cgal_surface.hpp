// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// CGAL surface meshes for the repair and remeshing code (private to seabem_mesh_geometry).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "seabem/mesh/mesh.hpp"

namespace seabem::detail {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = CgalKernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<CgalPoint>;

/// The surface's faces as panels (triangles and quads; Error on a larger polygon), every panel
/// Diffracting, geometry computed.
Mesh to_mesh(const SurfaceMesh& surface);

/// The bounding-box diagonal of the mesh's vertices (m).
double bounding_diagonal(const Mesh& mesh);

}  // namespace seabem::detail
