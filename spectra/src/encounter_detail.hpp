// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Internal: the encounter frequency as the spectra module uses it.

namespace seabem::spectra::detail {

/// Signed omega_e = omega - k U cos(beta) (seabem::encounter_frequency) for wave number k (1/m),
/// with beam seas snapped as encounter_tau does: |cos(beta)| < 1e-12 gives omega_e = omega.
double encounter_frequency(double omega, double k, double speed, double heading);

}  // namespace seabem::spectra::detail
