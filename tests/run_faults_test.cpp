// SPDX-License-Identifier: GPL-3.0-or-later
// Run-level fault tolerance (apps/run.cpp, apps/interrupt.hpp, apps/memory.hpp, seabem/io/folder_lock.hpp,
// seabem/io/run_status.hpp, seabem/io/frequency_cache.hpp): one run per folder, the outputs of an
// earlier run removed, the run.complete marker, interrupts inside the process (raised from a Green
// function factory at a chosen frequency), a failed frequency leaving no empty or NaN data, the
// cache's checksum and its relocation, the memory refusal before any output. Every expected value
// here is a property of the files (present, absent, equal to the uninterrupted run's), not a number
// copied from an earlier run.
#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <set>

#include "database.hpp"
#include "memory.hpp"
#include "run_test_support.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/folder_lock.hpp"
#include "seabem/io/frequency_cache.hpp"
#include "seabem/io/run_folder.hpp"
#include "seabem/io/run_status.hpp"

namespace seabem::test {
namespace {

namespace fs = std::filesystem;

/// A 4 m x 1 m x 0.5 m box barge (coarse), solved at 1, 2, 3 rad/s in head and beam seas.
app::RunConfig box_config(const fs::path& dir) {
  HullSpec s;
  s.kind = HullKind::Box;
  s.length = 4.0;
  s.breadth = 1.0;
  s.draft = 0.5;
  s.resolution = 2;
  const auto mesh = write_hull(s, dir, "box");
  return make_config(dir, mesh, Eigen::Vector3d(0, 0, -0.25), Eigen::Vector3d(0.35, 1.0, 1.0), {1.0, 2.0, 3.0},
                     {180.0, 90.0});
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

/// No empty file, no temporary left anywhere under dir.
void expect_no_empty_or_temporary_files(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    EXPECT_GT(fs::file_size(e.path()), 0u) << e.path();
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

/// A Green function factory that calls `at(omega)` before making the usual Green function of each
/// wave frequency (the limits are left alone).
app::GreenFactory hook(std::function<void(double)> at) {
  return [at](const green::GreenSettings& gs) {
    if (gs.kind == green::Kind::Wave) at(gs.omega);
    return green::make_green_function(gs);
  };
}

TEST(RunFaults, FolderLockRefusesASecondHolderAndTakesOverAStaleLock) {
  const auto dir = fresh_dir("lock") / "outd";
  {
    io::FolderLock first(dir, "seabem run first.deck");
    EXPECT_TRUE(fs::exists(dir / io::kLockFileName));
    EXPECT_TRUE(first.warnings().empty());
    try {
      io::FolderLock second(dir, "seabem run second.deck");
      ADD_FAILURE() << "a second lock of the same folder was granted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("pid " + std::to_string(::getpid())), std::string::npos) << m;
      EXPECT_NE(m.find("first.deck"), std::string::npos) << m;
      EXPECT_NE(m.find(io::kLockFileName), std::string::npos) << m;
    }
  }
  EXPECT_FALSE(fs::exists(dir)) << "the lock's own empty folder was left behind";
  // A lock file nobody holds (its process died): taken over, with a warning naming the dead pid.
  fs::create_directories(dir);
  io::atomic_write(dir / io::kLockFileName, "pid 4194999\nhost elsewhere\nstarted then\ncommand seabem run x\n");
  {
    io::FolderLock lock(dir, "seabem run y");
    ASSERT_EQ(lock.warnings().size(), 1u);
    EXPECT_NE(lock.warnings()[0].find("pid 4194999"), std::string::npos) << lock.warnings()[0];
    EXPECT_NE(io::read_file(dir / io::kLockFileName).find("pid " + std::to_string(::getpid())), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / io::kLockFileName));
  EXPECT_TRUE(fs::exists(dir)) << "a folder the lock did not create was removed";
  fs::remove_all(dir.parent_path());
}

TEST(RunFaults, ARunRefusesAFolderAnotherHolds) {
  const auto dir = fresh_dir("held");
  const auto cfg = box_config(dir);
  io::FolderLock other(cfg.output_dir, "seabem run other.deck");
  try {
    app::run_config(cfg, quiet_options());
    ADD_FAILURE() << "the run wrote into a locked folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())), std::string::npos) << e.what();
  }
  EXPECT_EQ(names_in(cfg.output_dir), std::set<std::string>{io::kLockFileName}) << "the refused run wrote files";
  other.release();
  fs::remove_all(dir);
}

TEST(RunFaults, TheEarlierRunsOutputsGoAndOtherFilesStay) {
  const auto dir = fresh_dir("stale");
  auto a = box_config(dir);
  a.job = "first";
  a.cuts.push_back({app::CutSpec::Kind::Fraction, 0.5, 0});
  a.pressure_vtk_omegas = {2.0};
  ASSERT_EQ(app::run_config(a, quiet_options()), 0);
  const auto out = a.output_dir;
  for (const char* f : {"loads.csv", "first.nc", "first.1", "pressure_omega2.0000_heading180.vtk", "run.complete"})
    ASSERT_TRUE(fs::exists(out / f)) << f;
  io::atomic_write(out / "notes.txt", "the user's own file\n");
  io::atomic_write(out / "first.csv", "a user's table that only looks like a job file\n");

  auto b = box_config(dir);
  b.job = "second";
  auto options = quiet_options();
  options.quiet = false;
  testing::internal::CaptureStdout();
  const int code = app::run_config(b, options);
  const std::string log = testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0);
  for (const char* gone : {"loads.csv", "first.nc", "first.1", "first.4", "pressure_omega2.0000_heading180.vtk"}) {
    EXPECT_FALSE(fs::exists(out / gone)) << gone << " of the earlier run survived";
    EXPECT_NE(log.find(gone), std::string::npos) << "the log does not name " << gone << ":\n" << log;
  }
  for (const char* kept : {"notes.txt", "first.csv"}) EXPECT_TRUE(fs::exists(out / kept)) << kept;
  EXPECT_TRUE(fs::exists(out / "frequencies")) << "the --resume cache was removed";
  // The marker lists exactly the seabem files now in the folder: this run's.
  const auto marker = io::read_run_complete(out);
  ASSERT_TRUE(marker.is_object());
  std::set<std::string> listed;
  for (const auto& f : marker["files"]) listed.insert(f.get<std::string>());
  std::set<std::string> expected = names_in(out);
  for (const char* other : {"notes.txt", "first.csv", "frequencies", "run.complete"}) expected.erase(other);
  EXPECT_EQ(listed, expected);
  EXPECT_TRUE(listed.count("second.nc") && listed.count("second.1") && listed.count("rao.csv"));
  EXPECT_EQ(marker["job"], "second");
  EXPECT_EQ(test::read_json(out / "summary.json")["complete"], true);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RunFaults, AFirstInterruptKeepsTheFinishedFrequenciesAndMarksTheFolderIncomplete) {
  const auto dir = fresh_dir("interrupt");
  auto cfg = box_config(dir);
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);  // the uninterrupted reference
  const auto out = cfg.output_dir;
  const std::string reference = data_rows(out / "rao.csv");
  fs::remove_all(out);

  auto options = quiet_options();
  options.green_factory = hook([](double omega) {
    if (omega == 2.0) std::raise(SIGINT);  // during frequency 2: it finishes, 3 is not started
  });
  EXPECT_EQ(app::run_config(cfg, options), app::kExitInterrupted);
  EXPECT_EQ(std::distance(fs::directory_iterator(out / "frequencies"), fs::directory_iterator()), 2);
  EXPECT_FALSE(fs::exists(out / io::kRunCompleteName));
  EXPECT_FALSE(fs::exists(out / io::kLockFileName));
  EXPECT_FALSE(fs::exists(out / "rao.csv"));
  const auto summary = test::read_json(out / "summary.json");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["state"], "interrupted");
  EXPECT_EQ(summary["frequencies"]["solved"], 2);
  EXPECT_FALSE(io::read_run_folder(out).complete());
  expect_no_empty_or_temporary_files(out);

  ASSERT_EQ(app::run_config(cfg, quiet_options(/*resume=*/true)), 0);
  EXPECT_TRUE(io::read_run_folder(out).complete());
  EXPECT_EQ(data_rows(out / "rao.csv"), reference) << "the resumed run differs from the uninterrupted one";
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RunFaults, ASecondInterruptAbandonsTheFrequencyInProgress) {
  const auto dir = fresh_dir("abandon");
  auto cfg = box_config(dir);
  auto options = quiet_options();
  options.green_factory = hook([](double omega) {
    if (omega != 2.0) return;
    std::raise(SIGINT);
    std::raise(SIGINT);  // frequency 2 is abandoned before its assembly
  });
  EXPECT_EQ(app::run_config(cfg, options), app::kExitInterrupted);
  const auto out = cfg.output_dir;
  EXPECT_TRUE(fs::exists(io::frequency_cache_file(out, 1.0)));
  EXPECT_FALSE(fs::exists(io::frequency_cache_file(out, 2.0))) << "the abandoned frequency was cached";
  EXPECT_FALSE(fs::exists(io::frequency_cache_file(out, 3.0)));
  EXPECT_EQ(test::read_json(out / "summary.json")["frequencies"]["solved"], 1);
  EXPECT_FALSE(fs::exists(out / io::kLockFileName));
  ASSERT_EQ(app::run_config(cfg, quiet_options(/*resume=*/true)), 0);
  EXPECT_TRUE(fs::exists(out / io::kRunCompleteName));
  if (!HasFailure()) fs::remove_all(dir);
}

/// The omega column of a NetCDF file.
std::vector<double> netcdf_omegas(const fs::path& p) {
  int id = 0, var = 0, dim = 0;
  std::size_t n = 0;
  EXPECT_EQ(nc_open(p.c_str(), NC_NOWRITE, &id), NC_NOERR);
  EXPECT_EQ(nc_inq_dimid(id, "omega", &dim), NC_NOERR);
  EXPECT_EQ(nc_inq_dimlen(id, dim, &n), NC_NOERR);
  std::vector<double> w(n);
  EXPECT_EQ(nc_inq_varid(id, "omega", &var), NC_NOERR);
  if (n) {
    EXPECT_EQ(nc_get_var_double(id, var, w.data()), NC_NOERR);
  }
  nc_close(id);
  return w;
}

/// The added_mass of a NetCDF file, every value.
std::vector<double> netcdf_added_mass(const fs::path& p) {
  int id = 0, var = 0, ndims = 0;
  EXPECT_EQ(nc_open(p.c_str(), NC_NOWRITE, &id), NC_NOERR);
  EXPECT_EQ(nc_inq_varid(id, "added_mass", &var), NC_NOERR);
  EXPECT_EQ(nc_inq_varndims(id, var, &ndims), NC_NOERR);
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  nc_inq_vardimid(id, var, dims.data());
  std::size_t total = 1;
  for (int d : dims) {
    std::size_t n = 0;
    nc_inq_dimlen(id, d, &n);
    total *= n;
  }
  std::vector<double> v(total);
  EXPECT_EQ(nc_get_var_double(id, var, v.data()), NC_NOERR);
  nc_close(id);
  return v;
}

TEST(RunFaults, AFailedFrequencyLeavesNoEmptyOrNaNData) {
  const auto dir = fresh_dir("failed");
  auto cfg = box_config(dir);
  auto options = quiet_options();
  options.green_factory = hook([](double omega) {
    if (omega == 2.0) throw std::bad_alloc();  // as under a memory limit
  });
  EXPECT_EQ(app::run_config(cfg, options), app::kExitFailedFrequencies);
  const auto out = cfg.output_dir;
  expect_no_empty_or_temporary_files(out);
  const double inf = std::numeric_limits<double>::infinity();  // the added-mass limits are the ends
  EXPECT_EQ(netcdf_omegas(out / "test.nc"), (std::vector<double>{0.0, 1.0, 3.0, inf}));
  for (double v : netcdf_added_mass(out / "test.nc")) EXPECT_TRUE(std::isfinite(v));
  // WAMIT .1: periods 2 pi / 1 and 2 pi / 3 only (the limits are -1 and 0).
  std::ifstream in(out / "test.1");
  std::set<double> periods;
  for (double per, i, j, a; in >> per >> i >> j >> a;) {
    if (per > 0) in >> a;  // damaging column of the regular frequencies
    periods.insert(std::round(per * 1e4) / 1e4);
  }
  EXPECT_EQ(periods,
            (std::set<double>{-1.0, 0.0, std::round(2 * M_PI / 3 * 1e4) / 1e4, std::round(2 * M_PI * 1e4) / 1e4}));
  EXPECT_TRUE(fs::exists(out / io::kRunCompleteName)) << "a run with some failed frequencies is complete (exit 3)";
  EXPECT_EQ(io::read_run_complete(out)["failed_frequencies"], 1);

  // Every frequency fails: no database, motion or summary of results, and the folder is incomplete.
  fs::remove_all(out);
  options.green_factory = hook([](double) { throw std::bad_alloc(); });
  EXPECT_EQ(app::run_config(cfg, options), app::kExitFailedFrequencies);
  for (const char* f : {"test.1", "test.3", "test.4", "test.nc", "rao.csv", io::kRunCompleteName})
    EXPECT_FALSE(fs::exists(out / f)) << f;
  EXPECT_EQ(test::read_json(out / "summary.json")["state"], "failed");
  expect_no_empty_or_temporary_files(out);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RunFaults, AnEditedCacheEntryIsSolvedAgainWithAWarning) {
  const auto dir = fresh_dir("checksum");
  auto cfg = box_config(dir);
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const auto out = cfg.output_dir;
  const std::string reference = data_rows(out / "coefficients.csv");
  // Frequency 2: another valid JSON document (one added-mass entry changed, the checksum kept).
  const auto edited = io::frequency_cache_file(out, 2.0);
  auto j = test::read_json(edited);
  j["added_mass"][0][0] = j["added_mass"][0][0].template get<double>() * 2;
  io::atomic_write(edited, j.dump());
  // Frequency 3: its checksum removed.
  const auto bare = io::frequency_cache_file(out, 3.0);
  auto k = test::read_json(bare);
  k.erase("checksum");
  io::atomic_write(bare, k.dump());
  const auto kept_time = fs::last_write_time(io::frequency_cache_file(out, 1.0));

  testing::internal::CaptureStderr();
  const int code = app::run_config(cfg, quiet_options(/*resume=*/true));
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_EQ(code, 0);
  EXPECT_NE(err.find(edited.filename().string() + ": the content does not match its checksum"), std::string::npos)
      << err;
  EXPECT_NE(err.find(bare.filename().string() + ": no checksum"), std::string::npos) << err;
  EXPECT_EQ(data_rows(out / "coefficients.csv"), reference) << "the edited entry was used";
  EXPECT_EQ(fs::last_write_time(io::frequency_cache_file(out, 1.0)), kept_time) << "a sound entry was solved again";
  EXPECT_NE(test::read_json(edited)["added_mass"][0][0], j["added_mass"][0][0]) << "the edited entry was kept";
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RunFaults, AFinishedFolderCopiedElsewhereResumesWithoutSolving) {
  const auto dir = fresh_dir("relocate");
  const auto a = dir / "a", b = dir / "b";
  fs::create_directories(a);
  auto cfg = box_config(a);
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const std::string reference = data_rows(cfg.output_dir / "rao.csv");
  fs::copy(a, b, fs::copy_options::recursive);
  auto moved = cfg;
  moved.deck = b / cfg.deck.filename();
  moved.bodies[0].meshes[0].file = b / cfg.bodies[0].meshes[0].file.filename();
  moved.output_dir = b / "out";
  EXPECT_EQ(app::fingerprint(moved), app::fingerprint(cfg));
  fs::remove_all(a);  // nothing may still be read from the old place
  auto options = quiet_options(/*resume=*/true);
  options.quiet = false;
  options.green_factory = hook([](double omega) { ADD_FAILURE() << "omega " << omega << " solved again"; });
  testing::internal::CaptureStdout();
  const int code = app::run_config(moved, options);
  const std::string log = testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0);
  EXPECT_NE(log.find("3 frequencies reused"), std::string::npos) << log;
  EXPECT_EQ(data_rows(moved.output_dir / "rao.csv"), reference);
  // The fingerprint follows the mesh's content: the same mesh edited is solved again.
  const std::string before = app::fingerprint(moved);
  std::ofstream(moved.bodies[0].meshes[0].file, std::ios::app) << "\n";
  EXPECT_NE(app::fingerprint(moved), before);
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RunFaults, TooLittleMemoryIsRefusedBeforeAnyOutput) {
  const auto dir = fresh_dir("memory");
  auto cfg = box_config(dir);
  auto options = quiet_options();
  options.memory_limit_gib = 1e-6;  // 1 KiB
  try {
    app::run_config(cfg, options);
    ADD_FAILURE() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--memory-limit allows"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(cfg.output_dir)) << "the refused run left its output folder";
  // An earlier complete run in the folder stays as it was.
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const auto before = names_in(cfg.output_dir);
  EXPECT_THROW(app::run_config(cfg, options), InputError);
  EXPECT_EQ(names_in(cfg.output_dir), before);
  EXPECT_TRUE(io::read_run_folder(cfg.output_dir).complete());
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(RunFaults, AvailableMemoryIsPositiveAndBelowTheMachinesTotal) {
  const app::AvailableMemory a = app::available_memory();
  std::ifstream in("/proc/meminfo");
  std::string key;
  double total_kib = 0;
  in >> key >> total_kib;  // MemTotal: first line
  ASSERT_EQ(key, "MemTotal:");
  EXPECT_GT(a.bytes, 0);
  EXPECT_LE(a.bytes, total_kib * 1024) << a.source;
  EXPECT_GT(app::resident_bytes(), 0);
  EXPECT_GE(app::peak_resident_bytes(), app::resident_bytes());
}

}  // namespace
}  // namespace seabem::test
