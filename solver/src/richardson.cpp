// SPDX-License-Identifier: GPL-3.0-or-later
// Richardson extrapolation in the panel size (seabem/solver/richardson.hpp).
#include "seabem/solver/richardson.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "seabem/error.hpp"

namespace seabem::solver {

Extrapolated richardson(std::span<const double> h, std::span<const double> f, double safety) {
  const std::size_t n = h.size();
  if (n < 2 || f.size() != n) throw Error("richardson: needs at least two levels, one value per panel size");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return h[a] > h[b]; });
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (!(h[order[k]] > h[order[k + 1]]) || !(h[order[k + 1]] > 0))
      throw Error("richardson: the panel sizes must be positive and distinct");
  const double h_fine = h[order[n - 1]], h_next = h[order[n - 2]];
  const double f_fine = f[order[n - 1]], f_next = f[order[n - 2]];
  Extrapolated e;
  e.finest = f_fine;
  const double first_order = f_fine + (f_fine - f_next) * h_fine / (h_next - h_fine);
  double other = f_fine;  // two levels: the gap to the finest value
  e.value = first_order;
  if (n >= 3) {
    Eigen::MatrixXd M(static_cast<Eigen::Index>(n), 3);
    Eigen::VectorXd y(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      const double s = h[k] / h_fine;  // scaled: the columns of order one
      M.row(static_cast<Eigen::Index>(k)) << 1.0, s, s * s;
      y(static_cast<Eigen::Index>(k)) = f[k];
    }
    e.value = M.colPivHouseholderQr().solve(y)(0);
    other = first_order;
  }
  e.error = std::abs(f_fine - e.value);
  e.uncertainty = safety * std::abs(e.value - other);
  return e;
}

}  // namespace seabem::solver
