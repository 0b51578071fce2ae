// Nothing lost (docs/errors.md, "Nothing lost"): a long run killed midway leaves no half-written
// output. SIGINT and SIGTERM remove the temporary files before the process dies, so the folder
// holds no trace; after SIGKILL only a "NAME.tmp.PID" temporary may remain, never a NAME.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "cli/cli_spawn.hpp"
#include "cli/cli_support.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

/// Waits until a temporary file shows up in `dir` (the run is writing), up to `seconds`.
bool wait_for_temp(const std::string& dir, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    for (const std::string& n : files_in(dir)) {
      if (n.find(".tmp.") != std::string::npos) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// A workspace run long enough to be interrupted while it writes workspace.csv.
test::Spawned start_long_workspace(const std::string& dir) {
  return test::spawn_apfstar({"workspace", "--samples", "50000000", "--quiet", "--out", dir});
}

class Interrupted : public testing::TestWithParam<int> {};

TEST_P(Interrupted, WorkspaceLeavesNoHalfWrittenFile) {
  const int sig = GetParam();
  const std::string dir = test::temp_dir("interrupt_" + std::to_string(sig));
  const test::Spawned s = start_long_workspace(dir);
  ASSERT_GT(s.pid, 0);
  ASSERT_TRUE(wait_for_temp(dir, test::run_limit_s(30))) << "the run never started writing";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // midway through the CSV
  ASSERT_EQ(::kill(s.pid, sig), 0);
  const int status = test::wait_for(s, test::run_limit_s(30));
  ASSERT_NE(status, -1);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before the signal: make it longer";
  EXPECT_EQ(WTERMSIG(status), sig);
  const std::regex temp("^workspace\\.(csv|svg)\\.tmp\\.[0-9]+$");
  for (const std::string& n : files_in(dir)) {
    EXPECT_NE(n, "workspace.csv") << "a half-written output";
    EXPECT_NE(n, "workspace.svg");
    if (sig == SIGKILL) {
      EXPECT_TRUE(std::regex_match(n, temp)) << "unexpected file " << n;
    } else {
      ADD_FAILURE() << "left behind after signal " << sig << ": " << n;
    }
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupted, testing::Values(SIGINT, SIGTERM, SIGKILL), [](const auto& param_info) {
  const int p = param_info.param;
  return std::string(p == SIGINT ? "SIGINT" : p == SIGTERM ? "SIGTERM" : "SIGKILL");
});

TEST(Interrupted, ABenchKilledMidwayWritesNoResults) {
  const std::string dir = test::temp_dir("interrupt_bench");
  const std::string out = dir + "/bench";
  const test::Spawned s =
      test::spawn_apfstar({"bench", "--count", "50", "--planners", "apf-astar,astar", "--quiet", "--out", out});
  ASSERT_GT(s.pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(s.pid, SIGINT), 0);
  const int status = test::wait_for(s, test::run_limit_s(30));
  ASSERT_NE(status, -1);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the bench finished before the signal: make it longer";
  EXPECT_TRUE(files_in(out).empty()) << files_in(out).front();
  fs::remove_all(dir);
}

/// Completed runs leave no temporary beside their outputs.
TEST(Interrupted, ACompletedRunLeavesOnlyItsOutputs) {
  const std::string dir = test::temp_dir("interrupt_done");
  const test::Spawned s = test::spawn_apfstar({"workspace", "--samples", "2000", "--quiet", "--out", dir});
  ASSERT_GT(s.pid, 0);
  const int status = test::wait_for(s, test::run_limit_s(60));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  auto names = files_in(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"workspace.csv", "workspace.svg"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace apfstar
