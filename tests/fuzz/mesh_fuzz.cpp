// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: one mesh reader (seabem::read_mesh_with_info), chosen by the file extension
// SEABEM_FUZZ_EXTENSION this program is compiled with (".gdf", ".dat", ".pnl", ".vtk", ".vtp",
// ".stl", ".obj", ".ply", ".off"). The reader must return a valid mesh or throw an InputError that names the file.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "seabem/mesh/io.hpp"

#ifndef SEABEM_FUZZ_EXTENSION
#error "compile with -DSEABEM_FUZZ_EXTENSION=\".gdf\" (the reader's file extension)"
#endif

namespace {

void check_mesh(const seabem::Mesh& m) {
  if (m.panel_count() <= 0) seabem::fuzz::broken("a mesh without panels was returned");
  if (!m.vertices.allFinite()) seabem::fuzz::broken("a vertex coordinate is not finite");
  for (int i = 0; i < m.panel_count(); ++i)
    for (int k = 0; k < 4; ++k) {
      const int v = m.faces(i, k);
      if (v >= m.vertex_count() || (v < 0 && !(k == 3 && v == -1)))
        seabem::fuzz::broken("a panel refers to a vertex out of range");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = seabem::fuzz::write_input(data, size, std::string("input") + SEABEM_FUZZ_EXTENSION);
  seabem::fuzz::expect_result_or_input_error(path, [](const std::filesystem::path& p) {
    // Half meshes stay halves: the reader's own work, not the symmetry expansion, is under test
    // (and a flag in the input must not double the panels of a large mesh on every run).
    check_mesh(seabem::read_mesh_with_info(p, {.expand_symmetry = false}).mesh);
  });
  return 0;
}
