// SPDX-License-Identifier: GPL-3.0-or-later
// --resume (apps/run.cpp): an interrupted run (simulated by deleting one frequency's cache file)
// recomputes only the missing frequency and gives identical result tables.
#include <gtest/gtest.h>

#include "run_test_support.hpp"

namespace seabem::test {
namespace {

TEST(RunResume, RecomputesOnlyTheMissingFrequencyAndGivesIdenticalTables) {
  const auto dir = fresh_dir("resume");
  HullSpec s;
  s.kind = HullKind::Box;
  s.length = 4.0;
  s.breadth = 1.0;
  s.draft = 0.5;
  s.resolution = 2;
  const auto mesh = write_hull(s, dir, "box");
  auto cfg = make_config(dir, mesh, Eigen::Vector3d(0, 0, -0.25), Eigen::Vector3d(0.35, 1.0, 1.0), {1.0, 2.0, 3.0},
                         {180.0, 90.0});
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const auto out = cfg.output_dir;
  const std::vector<std::string> tables = {"coefficients.csv", "excitation.csv", "rao.csv", "rao_nondimensional.csv",
                                           "summary.json"};
  std::map<std::string, std::string> before;
  for (const auto& t : tables) before[t] = data_rows(out / t);

  std::vector<std::filesystem::path> caches;
  for (const auto& e : std::filesystem::directory_iterator(out / "frequencies")) caches.push_back(e.path());
  std::sort(caches.begin(), caches.end());
  ASSERT_EQ(caches.size(), 3u);
  const auto kept_time0 = std::filesystem::last_write_time(caches[0]);
  const auto kept_time2 = std::filesystem::last_write_time(caches[2]);
  const std::string kept_text0 = data_rows(caches[0]);
  std::filesystem::remove(caches[1]);
  for (const auto& t : tables) std::filesystem::remove(out / t);

  ASSERT_EQ(app::run_config(cfg, quiet_options(/*resume=*/true)), 0);
  EXPECT_TRUE(std::filesystem::exists(caches[1])) << "the missing frequency was not recomputed";
  // The kept cache files were read, not rewritten.
  EXPECT_EQ(std::filesystem::last_write_time(caches[0]), kept_time0);
  EXPECT_EQ(std::filesystem::last_write_time(caches[2]), kept_time2);
  EXPECT_EQ(data_rows(caches[0]), kept_text0);
  for (const auto& t : tables) EXPECT_EQ(data_rows(out / t), before[t]) << t;
  if (!HasFailure()) std::filesystem::remove_all(dir);  // keep the outputs of a failed test for inspection
}

}  // namespace
}  // namespace seabem::test
