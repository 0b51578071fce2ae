// Regression tests of issue #14 (apfstar tried as a hostile user would), the command line's
// share: each test is named after the defect it shows, runs the real binary, and failed before
// the fix.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "cli/cli_support.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

namespace fs = std::filesystem;
using test::run_apfstar;

const std::string kScenario =
    "start: {joints_deg: [0, 0, 0, 0, 0, 0]}\ngoal: {joints_deg: [30, 10, 0, 0, 0, 0]}\n"
    "obstacles:\n  - {center: [0.5, 0.3, 0.5], radius: 0.05}\n";

struct Folder {
  std::string dir;
  explicit Folder(const std::string& name) : dir(test::temp_dir("hostile_" + name)) {
    std::ofstream(dir + "/s.yaml") << kScenario;
  }
  ~Folder() { fs::remove_all(dir); }
};

/// One line "apfstar: error: ..." matching `pattern`, exit 2, nothing on stdout.
void expect_refused(const test::Run& r, const std::string& pattern, const std::string& args) {
  SCOPED_TRACE("apfstar " + args + "\nstderr: " + r.err + "\nstdout: " + r.out.substr(0, 500));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("apfstar: error: ", 0), 0u);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message, one line";
  EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern))) << "stderr does not match: " << pattern;
  EXPECT_TRUE(r.out.empty());
}

// #14.4: `--out ""` (an unset variable in a script) wrote report.json, path.csv and view.html
// into the filesystem root; an empty path is refused for every file and folder argument.
TEST(Hostile, EmptyPathWroteIntoTheFilesystemRoot) {
  const Folder f("empty_path");
  const std::string s = f.dir + "/s.yaml";
  std::ofstream(f.dir + "/p.csv") << "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n";
  const std::vector<std::string> root_files = {"/report.json",   "/path.csv",      "/view.html", "/workspace.csv",
                                               "/workspace.svg", "/open-000.yaml", "/bench.md",  "/paper.md"};
  std::vector<std::string> absent_before;
  for (const std::string& file : root_files) {
    if (!fs::exists(file)) absent_before.push_back(file);
  }
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"plan " + s + " --out ''", "--out"},
      {"plan '' --out " + f.dir + "/o", "scenario"},
      {"paper --out ''", "--out"},
      {"bench --count 1 --out ''", "--out"},
      {"bench '' --out " + f.dir + "/o", "scenario_dir"},
      {"scenes --count 1 --out ''", "--out"},
      {"workspace --samples 10 --out ''", "--out"},
      {"workspace --samples 10 --out " + f.dir + "/o --view ''", "--view"},
      {"workspace --samples 10 --robot '' --out " + f.dir + "/o", "--robot"},
      {"view " + s + " --out ''", "--out"},
      {"view " + s + " --out " + f.dir + "/o/v.html --figures ''", "--figures"},
      {"view " + s + " --scenario '' --out " + f.dir + "/o/v.html", "--scenario"},
      {"view '' --out " + f.dir + "/o/v.html", "inputs"},
      {"export " + f.dir + "/r.json --format rapid --out ''", "--out"},
      {"export '' --format rapid --out " + f.dir + "/o/p.mod", "report"},
      {"export " + f.dir + "/r.json --format rapid --scenario '' --out " + f.dir + "/o/p.mod", "--scenario"},
      {"check '' --joints-deg 0,0,0,0,0,0", "scenario"},
      {"check " + s + " --path ''", "--path"},
      {"fk --robot '' --joints-deg 0,0,0,0,0,0", "--robot"},
      {"ik --robot '' --position 0.3,0,0.5", "--robot"},
  };
  for (const auto& [args, option] : runs) {
    expect_refused(
        run_apfstar(args),
        "^apfstar: error: " + option + ": the path is empty \\(an unset variable\\?\\); give a file or folder name",
        args);
  }
  EXPECT_FALSE(fs::exists(f.dir + "/o")) << "a refused run wrote its outputs";
  for (const std::string& file : absent_before) EXPECT_FALSE(fs::exists(file)) << file << " was written";
}

// #14.7: `--seed -1` printed 1.84467e+19 and `workspace --seed -5` wrapped silently; a seed is a
// whole number in [0, 2^64 - 1] on every command that takes one.
TEST(Hostile, NegativeOrFractionalSeedWrappedSilently) {
  const Folder f("seed");
  const std::string s = f.dir + "/s.yaml";
  const std::string message =
      "^apfstar: error: --seed: must be a whole number between 0 and 18446744073709551615, got '";
  for (const char* seed : {"-1", "2.5", "1e3", "18446744073709551616", "-0"}) {
    for (const std::string& command :
         {"plan " + s + " --no-view --out " + f.dir + "/o", "workspace --samples 10 --out " + f.dir + "/o",
          "scenes --count 1 --out " + f.dir + "/o", "bench --count 1 --out " + f.dir + "/o"}) {
      const std::string args = command + " --seed " + std::string(seed);
      expect_refused(run_apfstar(args), message, args);
    }
  }
  EXPECT_FALSE(fs::exists(f.dir + "/o"));
  // The largest seed is a seed.
  const auto r = run_apfstar("workspace --samples 10 --json --seed 18446744073709551615 --out " + f.dir + "/o");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"seed\": 18446744073709551615"), std::string::npos) << r.out;
}

// #14.8: `paper --max-iterations 0` and `-5` ran and printed "Budget -5 iterations".
TEST(Hostile, PaperRanWithZeroOrNegativeIterationBudget) {
  const Folder f("paper_budget");
  for (const char* n : {"0", "-5", "2000000000"}) {
    const std::string args = "paper --quiet --repeats 1 --max-iterations " + std::string(n) + " --out " + f.dir + "/o";
    expect_refused(run_apfstar(args), "^apfstar: error: --max-iterations: must be between 1 and 1e\\+07, got ", args);
  }
  EXPECT_FALSE(fs::exists(f.dir + "/o"));
}

// #14.8: `--planner ""` and `--export ""` fell back silently to the default.
TEST(Hostile, EmptyPlannerOrExportFellBackSilently) {
  const Folder f("empty_names");
  const std::string plan = "plan " + f.dir + "/s.yaml --no-view --out " + f.dir + "/o";
  expect_refused(run_apfstar(plan + " --planner ''"),
                 "^apfstar: error: --planner: unknown planner '' \\(known: apf-astar, apf,", "--planner ''");
  expect_refused(run_apfstar(plan + " --export ''"),
                 "^apfstar: error: --export: no format in '' \\(formats: rapid, trajectory-csv, trajectory-json\\)",
                 "--export ''");
  EXPECT_FALSE(fs::exists(f.dir + "/o"));
}

// #14.8: `bench --planners apf,apf` ran apf twice.
TEST(Hostile, BenchRanADuplicatePlannerTwice) {
  const Folder f("bench_twice");
  const std::string bench = "bench --count 1 --out " + f.dir + "/o --planners ";
  expect_refused(run_apfstar(bench + "apf,apf"),
                 "^apfstar: error: --planners: 'apf' is given twice in 'apf,apf'; name each planner once", "apf,apf");
  expect_refused(run_apfstar(bench + "apf,,astar"),
                 "^apfstar: error: --planners: an empty planner name in 'apf,,astar' \\(known: ", "apf,,astar");
  expect_refused(run_apfstar(bench + "''"), "^apfstar: error: --planners: an empty planner name", "''");
  EXPECT_FALSE(fs::exists(f.dir + "/o"));
}

// #14.8: `workspace --view` into a bad folder exited 2 after writing workspace.csv and
// workspace.svg; `view --figures` wrote the figures before finding that --out could not be written.
TEST(Hostile, BadSecondOutputFoundAfterTheFirstWereWritten) {
  const Folder f("second_output");
  std::ofstream(f.dir + "/file") << "x";
  const std::string ws = "workspace --samples 100 --out " + f.dir + "/o --view " + f.dir + "/file/v.html";
  expect_refused(run_apfstar(ws),
                 "^apfstar: error: .*file: cannot create the output folder \\(a file of that name exists\\)", ws);
  EXPECT_FALSE(fs::exists(f.dir + "/o")) << "workspace wrote its CSV and SVG before refusing --view";
  const std::string view = "view " + f.dir + "/s.yaml --figures " + f.dir + "/figs --out " + f.dir + "/file/v.html";
  expect_refused(run_apfstar(view), "^apfstar: error: .*file: cannot create the output folder", view);
  EXPECT_FALSE(fs::exists(f.dir + "/figs")) << "view wrote its figures before refusing --out";
  const std::string plan = "plan " + f.dir + "/s.yaml --out " + f.dir + "/file";
  expect_refused(run_apfstar(plan),
                 "^apfstar: error: .*file: cannot create the output folder \\(a file of that name exists\\)", plan);
}

// #14.8, the same defect in the commands that write many files: a folder in the place of a later
// output was found after the long work and the first files were written.
TEST(Hostile, BlockedLaterOutputFoundAfterTheWork) {
  const Folder f("later_output");
  fs::create_directories(f.dir + "/b/bench.json");
  const std::string bench = "bench --count 1 --kind open --planners apf --quiet --out " + f.dir + "/b";
  expect_refused(run_apfstar(bench), "^apfstar: error: .*b/bench.json: is a folder, not a file", bench);
  EXPECT_FALSE(fs::exists(f.dir + "/b/bench.md")) << "bench wrote bench.md before refusing bench.json";
  fs::create_directories(f.dir + "/p/paper.json");
  const std::string paper = "paper --quiet --repeats 1 --out " + f.dir + "/p";
  expect_refused(run_apfstar(paper), "^apfstar: error: .*p/paper.json: is a folder, not a file", paper);
  EXPECT_FALSE(fs::exists(f.dir + "/p/experiment-1-apf")) << "paper wrote its runs before refusing paper.json";
  fs::create_directories(f.dir + "/s/open-001.yaml");
  const std::string scenes = "scenes --count 2 --kind open --out " + f.dir + "/s";
  expect_refused(run_apfstar(scenes), "^apfstar: error: .*s/open-001.yaml: is a folder, not a file", scenes);
  EXPECT_FALSE(fs::exists(f.dir + "/s/open-000.yaml")) << "scenes wrote its first file before refusing the second";
}

// #14.7: a dangling symbolic link as --out gave "File exists".
TEST(Hostile, DanglingSymlinkOutSaidFileExists) {
  const Folder f("dangling");
  fs::create_symlink(f.dir + "/nowhere", f.dir + "/link");
  const std::string link = f.dir + "/link";
  const std::string why = ": is a symbolic link to '" + f.dir + "/nowhere', which does not exist \\(a dangling link\\)";
  for (const std::string& args : {"plan " + f.dir + "/s.yaml --no-view --out " + link, "scenes --count 1 --out " + link,
                                  "workspace --samples 10 --out " + link}) {
    expect_refused(run_apfstar(args), "^apfstar: error: .*link" + why + "; remove it or give another output folder",
                   args);
  }
  const std::string view = "view " + f.dir + "/s.yaml --out " + link;
  expect_refused(run_apfstar(view), "^apfstar: error: .*link" + why + "; remove it or give another output file", view);
  EXPECT_FALSE(fs::exists(f.dir + "/nowhere"));
}

// #14.7: a pose goal whose position is reachable but whose orientation is not was reported as
// "position ... reachable within the joint limits", the reverse of the truth.
TEST(Hostile, UnreachableOrientationWasReportedAsReachable) {
  const Folder f("orientation");
  std::ofstream(f.dir + "/g.yaml") << "start: {joints_deg: [0, 0, 0, 0, 0, 0]}\n"
                                   << "goal: {position: [0.3, 0, 0.2], orientation: [1, 0, 0, 0]}\n";
  const std::string args = "plan " + f.dir + "/g.yaml --no-view --out " + f.dir + "/o";
  const auto r = run_apfstar(args);
  expect_refused(r,
                 "^apfstar: error: .*g.yaml: goal \\(line 2\\): the orientation cannot be reached at position "
                 "\\(0.300, 0.000, 0.200\\): the position is reachable within the joint limits, but not with this "
                 "flange orientation; the nearest orientation reachable there is [0-9.]+ deg away\n$",
                 args);
  EXPECT_EQ(r.err.find("position (0.300, 0.000, 0.200) is"), std::string::npos) << r.err;
  // The degrees are the distance to an orientation ik reaches there.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, std::regex("is ([0-9.]+) deg away")));
  EXPECT_GT(std::stod(m[1]), 1.0);
  EXPECT_LT(std::stod(m[1]), 180.0);
  const auto ik = run_apfstar("ik --position 0.3,0,0.2 --quaternion 1,0,0,0");
  expect_refused(
      ik, "^apfstar: error: --quaternion: the orientation cannot be reached at position \\(0.300, 0.000, 0.200\\)",
      "ik --quaternion");
  EXPECT_NE(ik.err.find("is " + std::string(m[1]) + " deg away"), std::string::npos) << ik.err;
}

// #14.7: messages were built in a 512-byte buffer: a huge coordinate cut off the reason.
TEST(Hostile, LongMessageWasCutAt512Bytes) {
  const auto r = run_apfstar("ik --position 1e300,-1e300,1e300");
  expect_refused(
      r,
      "^apfstar: error: --position: position \\(1000000[0-9]{294}\\.000, -1000000[0-9]{294}\\.000, "
      "1000000[0-9]{294}\\.000\\) is [0-9]+\\.[0-9]{3} m from the shoulder, beyond the arm's reach of [0-9.]+ m\n$",
      "ik --position 1e300,-1e300,1e300");
  EXPECT_GT(r.err.size(), 512u);
}

/// Why the out-of-memory tests cannot run the binary under an address-space limit here (empty
/// when they can): another wrapper (valgrind) already, or no prlimit. Unused under ASan, which
/// skips them before.
[[maybe_unused]] std::string why_no_memory_limit() {
  if (std::getenv("APFSTAR_WRAPPER") != nullptr) return "runs under a wrapper already";
  if (std::system("prlimit --version >/dev/null 2>&1") != 0) return "no prlimit";
  return "";
}

// #14.7: out of memory (and any internal error) shared exit 2 with bad input; it is exit 3.
// An allowed input (a point-cloud obstacle of 100,000 points: about 200 MB at its peak while
// yaml-cpp holds the document) under an address space too small for it (150 MB, enough for the
// program and its libraries) runs out of memory in a controlled way.
TEST(Hostile, OutOfMemorySharedExitTwoWithBadInput) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit";
#else
  if (const std::string why = why_no_memory_limit(); !why.empty()) GTEST_SKIP() << why;
  const Folder f("oom");
  {
    std::ofstream big(f.dir + "/big.yaml");
    big << "start: {joints_deg: [0, 0, 0, 0, 0, 0]}\ngoal: {joints_deg: [30, 10, 0, 0, 0, 0]}\n"
        << "obstacles:\n  - points: [";
    for (int i = 0; i < 100'000; ++i) big << (i ? ", " : "") << "[" << 5 + i * 1e-5 << ", 5, 5]";
    big << "]\n";
  }
  const std::string args = f.dir + "/big.yaml --no-view --out " + f.dir + "/o";
  ::setenv("APFSTAR_WRAPPER", "prlimit --as=150000000", 1);
  const auto starts = run_apfstar("--version");
  const auto r = run_apfstar("plan " + args);
  ::unsetenv("APFSTAR_WRAPPER");
  if (starts.status != 0) GTEST_SKIP() << "the program does not start within 150 MB here: " << starts.err;
  SCOPED_TRACE("stderr: " + r.err);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.err,
            "apfstar: error: out of memory (exit 3: not a mistake in the input; docs/errors.md, \"Internal "
            "errors\")\n");
  EXPECT_FALSE(fs::exists(f.dir + "/o"));
  // The same input is allowed: with the memory it needs it plans.
  const auto ok = run_apfstar("plan " + args);
  EXPECT_EQ(ok.status, 0) << ok.err;
#endif
}

// #14.7, the same in the URDF reader: urdfdom's std::bad_alloc was caught with its other
// exceptions and reported as "not a valid URDF: std::bad_alloc", exit 2. A URDF of a million
// links (23 MB, under the 64 MiB limit) under address-space limits from "too small to parse" to
// "enough": each run is out of memory (exit 3) or the file's real fault (exit 2), never both.
TEST(Hostile, OutOfMemoryInTheUrdfParserWasReportedAsAnInvalidUrdf) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit";
#else
  if (const std::string why = why_no_memory_limit(); !why.empty()) GTEST_SKIP() << why;
  const Folder f("oom_urdf");
  {
    std::ofstream big(f.dir + "/big.urdf");
    big << "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n";
    for (int i = 0; i < 1'000'000; ++i) big << "<link name=\"l" << i << "\"/>\n";
    big << "</robot>\n";
  }
  int out_of_memory = 0;
  for (const char* limit : {"450000000", "525000000", "600000000", "675000000", "750000000", "1200000000"}) {
    ::setenv("APFSTAR_WRAPPER", (std::string("prlimit --as=") + limit).c_str(), 1);
    const auto r = run_apfstar("fk --robot " + f.dir + "/big.urdf --joints-deg 0,0,0,0,0,0");
    ::unsetenv("APFSTAR_WRAPPER");
    SCOPED_TRACE(std::string("--as=") + limit + ": " + r.err);
    EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos);
    if (r.status == 3) {
      EXPECT_EQ(r.err.rfind("apfstar: error: out of memory", 0), 0u);
      ++out_of_memory;
    } else {
      EXPECT_EQ(r.status, 2);
      EXPECT_NE(r.err.find("big.urdf: not a valid URDF: "), std::string::npos);
    }
  }
  EXPECT_GE(out_of_memory, 1) << "no limit was too small: the test shows nothing";
#endif
}

}  // namespace
}  // namespace apfstar
