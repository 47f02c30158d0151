// SPDX-License-Identifier: GPL-3.0-or-later
// The free-surface Green functions at a point (as `seabem green eval`).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <limits>

#include "bindings.hpp"
#include "seabem/green/green.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace seabem::python {

void bind_green(py::module_& m) {
  m.def(
      "green",
      [](double omega, const Eigen::Vector3d& field, const Eigen::Vector3d& source, double depth, double g) {
        green::GreenSettings s;
        s.omega = omega, s.depth = depth, s.g = g;
        const green::PointGreen p = green::make_green_function(s)->point(field, source);
        return py::dict("total"_a = p.total, "rankine"_a = p.rankine, "image"_a = p.image, "wave"_a = p.wave,
                        "gradient"_a = Eigen::Vector3cd(p.grad_total));
      },
      "omega"_a, "field"_a, "source"_a, "depth"_a = std::numeric_limits<double>::infinity(), "g"_a = 9.81,
      "G(x, xi) and its gradient in x, 1/m and 1/m^2 (docs/green_deep.md: the parts and their convention)");
}

}  // namespace seabem::python
