// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// `seabem strip DECK` (docs/strip.md): the deck's body by strip theory (seabem::strip) instead of
/// the 3-D panel method. The stages after the hydrodynamics are the panel run's own: the motion
/// system (motion_system.hpp), the RAOs of each (frequency, heading) pair (motions.hpp), the RAO
/// tables, the sectional loads at the deck's transverse cuts (from the strips and the loads' mass
/// distribution) and the sea-state statistics, written into OUTD/strip/ (rao.csv,
/// rao_nondimensional.csv, loads.csv, statistics.csv, spectra.csv) in the panel run's formats, so
/// the two can be laid side by side. Deep water or finite depth (DPTH).
#include "deck.hpp"
#include "run.hpp"

namespace seabem::app {

/// Runs the deck by strip theory; returns the exit code. With options.records, its tables are kept
/// there too (report.tables: rao, rao_nondimensional, loads, statistics, spectra). Throws
/// InputError for what strip theory does not cover: several bodies, a hull reaching the sea bed.
int run_strip(const RunConfig& config, const RunOptions& options);

}  // namespace seabem::app
