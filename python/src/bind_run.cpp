// SPDX-License-Identifier: GPL-3.0-or-later
// Deck runs from Python: the same run as `seabem run` (apps/run.hpp), the records of its files
// returned in memory (the NetCDF database's bytes, the CSV tables, summary.json,
// hydrostatics.json), the GIL released while it runs and the progress told to a Python callable.
#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>

#include "bindings.hpp"
#include "deck.hpp"
#include "run.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/mesh.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace seabem::python {
namespace {

struct CallOptions {
  bool resume = false;
  int threads = 0;
  bool quiet = true;
  bool report = false;
  double memory_limit_gib = -1;
  py::object progress;  ///< None or f(done, total, omega, stage)
};

app::RunOptions run_options(const CallOptions& c, app::RunRecords& records) {
  app::RunOptions o;
  o.resume = c.resume, o.threads = c.threads, o.quiet = c.quiet, o.no_report = !c.report;
  o.memory_limit_gib = c.memory_limit_gib;
  o.records = &records;
  if (!c.progress.is_none()) {
    // The run copies its options without the GIL: the callable is held where copies touch no
    // Python reference count, and let go with the GIL.
    std::shared_ptr<py::object> f(new py::object(c.progress), [](py::object* p) {
      py::gil_scoped_acquire gil;
      delete p;
    });
    o.progress = [f](int done, int total, double omega, const std::string& stage) {
      py::gil_scoped_acquire gil;
      (*f)(done, total, omega, stage);
    };
  }
  return o;
}

py::dict table_dict(const io::Table& t) {
  return py::dict("header"_a = t.header, "columns"_a = t.columns, "rows"_a = t.rows);
}

/// The run's records; its exit code (exit_codes.hpp) says whether some frequencies failed or it was
/// interrupted.
template <typename Run>
py::dict run_with(const CallOptions& call, Run&& run) {
  app::RunRecords records;
  const app::RunOptions opt = run_options(call, records);
  int code = 0;
  {
    py::gil_scoped_release release;
    code = run(opt);
  }
  py::dict tables;
  for (const auto& [name, t] : records.report.tables) tables[py::str(name)] = table_dict(t);
  return py::dict("exit_code"_a = code, "netcdf"_a = py::bytes(records.netcdf), "tables"_a = tables,
                  "summary"_a = records.report.summary.dump(), "hydrostatics"_a = records.report.hydrostatics.dump(),
                  "output_dir"_a = records.report.outd);
}

/// Gives the deck's MESH cards, in their order, the panels given in memory (None: read the file).
void attach_panels(app::RunConfig& cfg, const std::vector<std::shared_ptr<Mesh>>& panels) {
  std::size_t k = 0;
  for (auto& body : cfg.bodies)
    for (auto& ms : body.meshes) {
      if (k < panels.size() && panels[k]) ms.panels = panels[k];
      ++k;
    }
  if (panels.size() > k)
    throw InputError(cfg.deck.string(), fmt::format("{} meshes given for {} MESH cards", panels.size(), k));
}

void define_call_options(py::module_& m) {
  py::class_<CallOptions>(m, "RunOptions")
      .def(py::init<>())
      .def_readwrite("resume", &CallOptions::resume)
      .def_readwrite("threads", &CallOptions::threads)
      .def_readwrite("quiet", &CallOptions::quiet)
      .def_readwrite("report", &CallOptions::report)
      .def_readwrite("memory_limit_gib", &CallOptions::memory_limit_gib)
      .def_readwrite("progress", &CallOptions::progress);
}

}  // namespace

void bind_run(py::module_& m) {
  define_call_options(m);
  m.def(
      "run_deck",
      [](const std::filesystem::path& deck, const CallOptions& call) {
        return run_with(call, [&](const app::RunOptions& o) { return app::run_deck_file(deck, o); });
      },
      "deck"_a, "options"_a, "`seabem run DECK`: a seabem deck, an AQWA .dat deck or a WAMIT .pot");
  m.def(
      "run_text",
      [](const std::string& text, const std::filesystem::path& deck, const std::vector<std::shared_ptr<Mesh>>& panels,
         const CallOptions& call) {
        app::RunConfig cfg = app::parse_deck_text(text, deck);
        attach_panels(cfg, panels);
        return run_with(call, [&](const app::RunOptions& o) { return app::run_config(cfg, o); });
      },
      "text"_a, "deck"_a, "panels"_a, "options"_a,
      "A deck given as text (deck names it and is where relative paths start), its MESH cards' panels in memory");
}

}  // namespace seabem::python
