// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The pseudo-nonlinear strip theory of `seabem strip` (PNLA, docs/strip.md): heave and pitch of
/// the deck's body in its head and following seas at each wave amplitude of PNLA, the sections on
/// the instantaneous waterline (seabem/strip/nonlinear.hpp), as the table pseudo_nonlinear.csv.
#include <functional>
#include <string>
#include <vector>

#include "bodies.hpp"
#include "deck.hpp"
#include "motion_system.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/strip/hull.hpp"

namespace seabem::app {

/// The table: per (frequency, heading 0 or 180 deg, amplitude) and DOF (heave, pitch about the
/// CoG) the first harmonic per metre of amplitude, the linear strip RAO, the waves' mean heave and
/// pitch, whether the iteration converged. M, C + C_ext and B_ext from the motion system. Headings
/// other than 0 and 180 deg, and amplitudes that put the deck under water, are left out with a
/// warning (into `warnings`). progress(done, total, omega) after each case; stop() before each:
/// true ends the table there (interrupted, a header line says so).
struct PseudoNonlinearTable {
  io::CsvTable table;
  int solved = 0, total = 0;
  bool interrupted = false;
};
PseudoNonlinearTable pseudo_nonlinear_table(const RunConfig& config, const PreparedBodies& bodies,
                                            const strip::StripModel& model, const MotionSystem& system,
                                            const std::vector<double>& omegas, std::vector<std::string>& warnings,
                                            const std::function<void(int, int, double)>& progress,
                                            const std::function<bool()>& stop);

}  // namespace seabem::app
