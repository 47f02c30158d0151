// SPDX-License-Identifier: GPL-3.0-or-later
// Wave spectra and short-term response statistics from Python (the functions statistics.csv is
// computed with, docs/spectra.md).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/spectra/response.hpp"
#include "seabem/spectra/spectra.hpp"
#include "statistics.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace seabem::python {
namespace {

/// A SEAS card's spectrum from its words: kind ITTC (hs, period = T1), BRET / JONS (hs, period = Tp,
/// JONS gamma), PM (hs), SS (number), OCHI (components (Hs, Tp, lambda)).
spectra::WaveSpectrum sea_spectrum(const std::string& kind, double hs, double period, double gamma, int number,
                                   const std::vector<std::array<double, 3>>& components, double g) {
  app::SeaStateSpec s;
  s.kind = kind, s.hs = hs, s.period = period, s.gamma = gamma, s.number = number, s.ochi = components;
  return app::spectrum_of(s, g);
}

spectra::ResponseKind response_kind(const std::string& kind) {
  if (kind == "displacement") return spectra::ResponseKind::displacement;
  if (kind == "velocity") return spectra::ResponseKind::velocity;
  if (kind == "acceleration") return spectra::ResponseKind::acceleration;
  throw InputError("response_statistics",
                   "expected kind displacement, velocity or acceleration but found '" + kind + "'");
}

py::dict statistics_dict(const spectra::ResponseStatistics& s) {
  return py::dict("m0"_a = s.m0, "m2"_a = s.m2, "m4"_a = s.m4, "rms"_a = s.rms,
                  "significant_amplitude"_a = s.significant_amplitude,
                  "significant_double_amplitude"_a = s.significant_double_amplitude,
                  "zero_upcrossing_period"_a = s.zero_upcrossing_period, "mean_crest_period"_a = s.mean_crest_period,
                  "bandwidth"_a = s.bandwidth, "number_of_cycles"_a = s.number_of_cycles,
                  "most_probable_maximum"_a = s.most_probable_maximum, "wave_m0"_a = s.wave_m0,
                  "wave_m0_missed_fraction"_a = s.wave_m0_missed_fraction, "warnings"_a = s.warnings);
}

}  // namespace

void bind_spectra(py::module_& m) {
  py::class_<spectra::WaveSpectrum>(m, "WaveSpectrum", "A one-sided wave spectrum S(omega), m^2 s/rad")
      .def("density",
           py::overload_cast<const spectra::WaveSpectrum&, const Eigen::VectorXd&>(&spectra::spectral_density),
           "omega"_a, "S at the frequencies (rad/s)")
      .def_property_readonly("m0", [](const spectra::WaveSpectrum& s) { return spectra::spectral_m0(s); })
      .def_property_readonly("peak_frequency",
                             [](const spectra::WaveSpectrum& s) { return spectra::peak_frequency(s); })
      .def_readonly("hs", &spectra::WaveSpectrum::hs)
      .def_readonly("description", &spectra::WaveSpectrum::description)
      .def("__repr__", [](const spectra::WaveSpectrum& s) { return "<seabem.WaveSpectrum " + s.description + ">"; });
  m.def("wave_spectrum", &sea_spectrum, "kind"_a, "hs"_a = 0.0, "period"_a = 0.0, "gamma"_a = 3.3, "number"_a = 0,
        "components"_a = std::vector<std::array<double, 3>>{}, "g"_a = 9.81,
        "The spectrum of a deck's SEAS card: ITTC (hs, period = T1), BRET, JONS (hs, period = Tp, gamma), PM (hs), "
        "SS (number), OCHI (components [(Hs, Tp, lambda), ...])");
  m.def(
      "response_statistics",
      [](const Eigen::VectorXd& omega, const Eigen::VectorXcd& rao, const spectra::WaveSpectrum& spectrum, double speed,
         double heading_deg, const std::string& kind, double duration_s, double depth, double g) {
        spectra::ResponseOptions o;
        o.speed = speed, o.heading = heading_deg * M_PI / 180, o.kind = response_kind(kind), o.g = g;
        o.duration = duration_s;
        if (std::isfinite(depth)) o.wavenumber = [g, depth](double w) { return wave_number(w, g, depth); };
        return statistics_dict(spectra::response_statistics_complex(omega, rao, spectrum, o));
      },
      "omega"_a, "rao"_a, "spectrum"_a, "speed"_a = 0.0, "heading_deg"_a = 180.0, "kind"_a = "displacement",
      "duration_s"_a = 3 * 3600.0, "depth"_a = std::numeric_limits<double>::infinity(), "g"_a = 9.81,
      "Long-crested short-term statistics of a transfer function on the wave frequencies omega (rad/s), "
      "moments in the encounter frequency (docs/spectra.md)");
}

}  // namespace seabem::python
