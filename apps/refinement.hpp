// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Resonance refinement of `seabem run` (deck card REFN, docs/motions.md): after the solve, wave
/// frequencies are added where a transfer function has a peak narrower than the frequency spacing
/// or an interval too coarse for its spectral moments (kIntervalShare)
/// (a local maximum whose neighbouring intervals exceed kResolvedSpacing half-widths: midpoints of
/// both intervals are added), and at every sign change of
/// C_ii - omega^2 (M_ii + A_ii) between solved frequencies (a natural frequency between samples),
/// then the later stages are repeated, until the measures (significant amplitudes of the
/// statistics, peaks of every transfer function) change by less than the tolerance between rounds,
/// nothing more is found, or the bound on added frequencies is reached. The driver is generic (a
/// callback evaluates a grid) so that it is tested on analytic transfer functions.
#include <Eigen/Core>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "deck.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/io/transfer_table.hpp"

namespace seabem::app {

struct WavePairs;
struct MotionSystem;

/// A frequency to add and how much it matters (larger first when the bound leaves no room for all).
struct Candidate {
  double omega = 0;
  double weight = 0;
};

/// Weights: a natural frequency between samples, then unresolved peaks (by their |H| over the
/// series' largest), then coarse intervals (by their share of the integral of |H|^2).
constexpr double kCrossingWeight = 3.0, kPeakWeight = 1.0;

/// A peak is resolved when both intervals next to its sample are at most this many half-widths
/// gamma (half power, from the parabola through 1/|H|^2 at the sample and its neighbours, exact
/// for a resonance): at 0.75 gamma the trapezoidal moment of a resonance's |H|^2 is within about
/// 1e-3 of the integral.
constexpr double kResolvedSpacing = 0.75;

/// Peaks below this fraction of the largest |H| of their series (over every heading) are left
/// alone: they carry little of the spectral moments, and a component zero by symmetry is noise.
constexpr double kRelevantPeak = 0.05;

/// Midpoints of both intervals next to every interior local maximum of |H| at least `floor` that
/// the spacing does not resolve (kResolvedSpacing; omega sorted ascending).
std::vector<Candidate> narrow_peak_frequencies(std::span<const double> omega, const Eigen::VectorXd& amplitude,
                                               double floor = 0.0);

/// An interval is too coarse for the moments when the two ways of interpolating |H|^2 between its
/// samples, linearly and as the reciprocal of a linear 1/|H|^2 (a resonance's form), differ in
/// integral by more than this share of the tolerance times the integral of |H|^2 over the grid.
constexpr double kIntervalShare = 0.25;

/// Midpoints of the intervals too coarse for the moments (kIntervalShare).
std::vector<Candidate> coarse_interval_frequencies(std::span<const double> omega, const Eigen::VectorXd& amplitude,
                                                   double tolerance);

/// For every sign change of f between neighbouring samples, the root of f interpolated linearly
/// between them (f: C_ii - omega_eq^2 (M_ii + A_ii) along the wave frequencies of one heading).
std::vector<Candidate> sign_change_frequencies(std::span<const double> omega, std::span<const double> f);

/// The sign changes of C_ii + C_ext_ii - omega_eq^2 (M_ii + A_ii) (sign_change_frequencies) of every
/// free DOF with a positive restoring term, along the wave frequencies of every heading, with
/// omega_eq the pair's equation frequency and A at it (the pairs' records).
std::vector<Candidate> resonance_crossing_frequencies(const WavePairs& pairs, const MotionSystem& system);

/// The narrow-peak and coarse-interval frequencies of every series of a transfer table at every
/// heading where its largest |H| reaches kRelevantPeak x the series' largest over the headings
/// (peaks below that floor are left alone too).
std::vector<Candidate> table_peak_frequencies(const io::TransferTable& table, double tolerance);

/// One scalar whose convergence ends the refinement: a name (the same quantity in every round),
/// a group (quantities compared on one scale, e.g. a unit) and its value.
struct Measure {
  std::string name, group;
  double value = 0;
};

/// Peak |H| of every series at every heading (group: the series' unit).
std::vector<Measure> peak_measures(const io::TransferTable& table, const std::string& prefix);

/// The significant amplitude of every row of statistics.csv (group: the row's unit).
std::vector<Measure> statistics_measures(const io::Table& statistics);

/// What one evaluated grid gives the driver.
struct RefinementRound {
  std::vector<Candidate> candidates;  ///< frequencies to add (any order; near-duplicates are dropped)
  std::vector<Measure> measures;
};

/// Largest relative change of the measures present in both lists: |a - b| / max(|b|, 1e-3 x the
/// largest |b| of its group); `where` names it.
double largest_change(const std::vector<Measure>& before, const std::vector<Measure>& after, std::string& where);

/// What the refinement did, for the logs and the files' headers.
struct RefinementLog {
  std::vector<double> added;  ///< rad/s, in the order added
  int rounds = 0;             ///< grids evaluated after the first
  double change = 0;          ///< largest relative change of the last round (0 without rounds)
  std::string where;          ///< the measure of that change
  bool converged = false;     ///< change below the tolerance, or nothing left to refine
  bool bounded = false;       ///< stopped by max_added
  bool enabled = true;        ///< REFN not OFF
  std::string text() const;   ///< one line
};

/// Evaluates the grid `omegas` (sorted), then repeatedly adds the candidates of the last round
/// (the heaviest first; none closer than 1e-3 relative to a frequency of the grid or to each other;
/// per round at most a third of the room left, at least 4; at most max_added in all) and evaluates
/// again, until converged or bounded. Returns the log;
/// omegas holds the final grid. evaluate returns false to stop (e.g. interrupted).
RefinementLog refine_frequencies(std::vector<double>& omegas, const RefinementSpec& spec,
                                 const std::function<bool(const std::vector<double>&, RefinementRound&)>& evaluate);

}  // namespace seabem::app
