// SPDX-License-Identifier: GPL-3.0-or-later
#include "motions.hpp"

#include <cmath>

namespace seabem::app {

Eigen::RowVectorXcd pair_rao(const WavePair& p, const MotionSystem& s) {
  return motion_response(s, p.equation_omega, p.added_mass, p.damping, p.excitation);
}

Motions solve_motions(const WavePairs& pairs, const MotionSystem& s, std::size_t results, std::size_t headings) {
  const auto n = static_cast<Eigen::Index>(s.mass.rows());
  Motions m;
  m.frequency_rao.assign(results, Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(headings), n));
  m.peaks.resize(static_cast<std::size_t>(n));
  for (const WavePair& p : pairs.pairs) {
    m.pair_rao.push_back(p.left_out ? Eigen::RowVectorXcd::Zero(n) : pair_rao(p, s));
    const Eigen::RowVectorXcd& x = m.pair_rao.back();
    m.frequency_rao[p.frequency].row(static_cast<Eigen::Index>(p.heading)) = x;
    for (Eigen::Index i = 0; i < n; ++i) {
      auto& peak = m.peaks[static_cast<std::size_t>(i)];
      if (std::abs(x(i)) > peak.amplitude) peak = {std::abs(x(i)), p.omega, p.heading_deg};
    }
  }
  return m;
}

}  // namespace seabem::app
