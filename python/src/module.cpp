// SPDX-License-Identifier: GPL-3.0-or-later
// The extension module _seabem: the seabem libraries from Python (docs/python.md). seabem's
// errors arrive as seabem.InputError (bad input: .file, .line, .column, .message) and seabem.Error.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "seabem/error.hpp"
#include "seabem/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_seabem, m) {
  m.doc() = "seabem: 3D panel-method wave diffraction-radiation (the compiled part; use the seabem package)";
  m.attr("__version__") = seabem::kVersion;
  m.def(
      "build_id", [] { return seabem::build_id(); }, "seabem <version> (git <revision>)");
  static py::exception<seabem::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<seabem::InputError> input_error(m, "InputError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const seabem::InputError& e) {
      py::object value = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      value.attr("file") = e.file();
      value.attr("line") = e.line();
      value.attr("column") = e.column();
      value.attr("message") = e.message();
      PyErr_SetObject(input_error.ptr(), value.ptr());
    } catch (const seabem::Error& e) {
      error(e.what());
    }
  });
  seabem::python::bind_mesh(m);
  seabem::python::bind_green(m);
  seabem::python::bind_spectra(m);
  seabem::python::bind_run(m);
}
