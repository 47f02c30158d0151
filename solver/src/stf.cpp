// SPDX-License-Identifier: GPL-3.0-or-later
// Forward-speed corrections: Salvesen, N., Tuck, E. O. & Faltinsen, O. (1970), "Ship motions and
// sea loads", Trans. SNAME 78, 250-287, Table 1 (without the transom/end terms), applied to 3-D
// zero-speed coefficients as zero-speed panel codes do; derivation and sign conversion in
// docs/motions.md.
#include "seabem/solver/stf.hpp"

#include <cmath>

namespace seabem::solver {

void stf_correct_coefficients(Eigen::MatrixXd& A, Eigen::MatrixXd& B, double U, double we, int o) {
  if (U == 0.0) return;  // exact: no change at zero speed
  const double s = U / (we * we), s2 = U * U / (we * we);
  // 0-based indices: 1 sway, 2 heave, 3 roll, 4 pitch, 5 yaw. Zero-speed values first.
  const double a22 = A(o + 1, o + 1), b22 = B(o + 1, o + 1), a33 = A(o + 2, o + 2), b33 = B(o + 2, o + 2);
  // A24/B24: the sway-roll coupling (STF use A24 = A42 at zero speed); we take the mean of the two
  // panel values, equal up to the discretisation's asymmetry.
  const double a24 = 0.5 * (A(o + 1, o + 3) + A(o + 3, o + 1)), b24 = 0.5 * (B(o + 1, o + 3) + B(o + 3, o + 1));
  // heave-pitch
  A(o + 2, o + 4) -= s * b33;
  B(o + 2, o + 4) += U * a33;
  A(o + 4, o + 2) += s * b33;
  B(o + 4, o + 2) -= U * a33;
  A(o + 4, o + 4) += s2 * a33;
  B(o + 4, o + 4) += s2 * b33;
  // sway-yaw
  A(o + 1, o + 5) += s * b22;
  B(o + 1, o + 5) -= U * a22;
  A(o + 5, o + 1) -= s * b22;
  B(o + 5, o + 1) += U * a22;
  // roll-yaw
  A(o + 3, o + 5) += s * b24;
  B(o + 3, o + 5) -= U * a24;
  A(o + 5, o + 3) -= s * b24;
  B(o + 5, o + 3) += U * a24;
  // yaw
  A(o + 5, o + 5) += s2 * a22;
  B(o + 5, o + 5) += s2 * b22;
}

void stf_correct_diffraction(Eigen::MatrixXcd& F, double U, double we, int o) {
  if (U == 0.0) return;
  const std::complex<double> c = U / (std::complex<double>(0.0, 1.0) * we);  // U/(i we)
  for (Eigen::Index r = 0; r < F.rows(); ++r) {
    const std::complex<double> f2 = F(r, o + 1), f3 = F(r, o + 2);
    F(r, o + 4) += c * f3;
    F(r, o + 5) -= c * f2;
  }
}

}  // namespace seabem::solver
