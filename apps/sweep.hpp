// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// `seabem sweep DECK` (docs/sweep.md): a parametric study of the catamaran generator's hull at
/// constant displacement. One parameter is varied over given values (the demihull spacing, the
/// demihull beam-draft ratio b/T at constant L and b T, or the length-beam ratio L/b at constant T
/// and L b); for each, the hull is generated with its waterline exponents solved for the deck's
/// displacement (MASS / rho) and a centre of buoyancy at midship, and the deck is run on it by strip
/// theory or the panel method. The deck gives everything else (frequencies, headings, speed, depth,
/// mass and inertia, sea states); its body's mesh cards are replaced, its CoG put at midship
/// (x_G = y_G = 0, the deck's z_G kept). OUTD/sweep/ gets one run folder per value and, per
/// response, the peak RAOs and significant amplitudes against the parameter: sweep.csv (every
/// response) and one SVG figure per DOF.
#include <string>
#include <vector>

#include "deck.hpp"
#include "run.hpp"
#include "seabem/mesh/geometry.hpp"

namespace seabem::app {

struct SweepSpec {
  enum class Parameter { Spacing, BeamDraft, LengthBeam };
  Parameter parameter = Parameter::Spacing;
  std::vector<double> values;
  bool strip = true;  ///< strip theory (seabem strip), else the panel method (seabem run)
  /// The base catamaran (kind Catamaran): dimensions of the demihulls, spacing, resolution.
  HullSpec base;
};

/// "spacing", "beam-draft", "length-beam" (what the CLI takes); throws InputError otherwise.
SweepSpec::Parameter sweep_parameter(const std::string& name);
std::string sweep_parameter_name(SweepSpec::Parameter p);

/// The base hull with the parameter set to value, at the base's displacement-defining product
/// (spacing: the demihulls unchanged; b/T: L and b T kept; L/b: T and L b kept) and the target
/// volume and LCB (midship) set; throws InputError for a non-positive value.
HullSpec swept_hull(const HullSpec& base, SweepSpec::Parameter p, double value, double volume);

/// Runs the sweep; returns the exit code (the worst of the runs').
int run_sweep(const RunConfig& config, const SweepSpec& spec, const RunOptions& options);

}  // namespace seabem::app
