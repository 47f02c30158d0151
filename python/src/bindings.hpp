// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The parts of the extension module _seabem (python/seabem/__init__.py is its public face).
#include <pybind11/pybind11.h>

namespace seabem::python {

/// Mesh, read/write, generators, the waterline preparation and hydrostatics (numpy arrays).
void bind_mesh(pybind11::module_& m);
/// Point evaluation of the Green functions.
void bind_green(pybind11::module_& m);
/// Wave spectra and response statistics.
void bind_spectra(pybind11::module_& m);
/// Deck runs (from a file or from text with meshes in memory), their records in memory.
void bind_run(pybind11::module_& m);

}  // namespace seabem::python
