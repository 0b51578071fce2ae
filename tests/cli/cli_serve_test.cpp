// apfstar serve, through the real binary and an HTTP client (cpp-httplib): the health answer,
// POST /api/plan giving the report that `apfstar plan` writes for the same scenario, bad input
// answered 400 with the command line's message, 413 past the body limit, 503 past the plans in
// flight, no file of the server named by a request, and a clean stop on SIGINT and SIGTERM.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli/cli_spawn.hpp"
#include "cli/cli_support.hpp"
#include "test_support.hpp"
// Last: httplib.h brings <resolv.h>, whose macro _res breaks Eigen's headers included after it.
#include <httplib.h>

namespace apfstar {
namespace {

using nlohmann::json;

const std::string kExperiment2 =
    R"({"start": {"position": [0.0, 0.346, 0.46]}, "goal": {"position": [0.09, -0.335, 0.297]},
        "obstacles": [{"center": [0.38, 0.2, 0.4], "radius": 0.10}, {"center": [0.4, -0.2, 0.4], "radius": 0.13}],
        "planner": {"clearance_margin_m": 0}})";

/// A port nothing listens on now (the kernel's choice for port 0).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof a;
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
  ::close(fd);
  return ok ? ntohs(a.sin_port) : 0;
}

/// The server in the background, stopped (SIGTERM) at the end of the test.
struct Server {
  explicit Server(std::vector<std::string> extra = {}) : port(free_port()) {
    std::vector<std::string> args = {"serve", "--quiet", "--port", std::to_string(port)};
    args.insert(args.end(), extra.begin(), extra.end());
    process = test::spawn_apfstar(args);
    // Ready when /api/health answers.
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(test::run_limit_s(20));
    while (std::chrono::steady_clock::now() < until) {
      if (auto r = client().Get("/api/health"); r && r->status == 200) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ADD_FAILURE() << "the server did not answer on port " << port;
  }
  ~Server() {
    if (process.pid > 0 && !stopped) {
      ::kill(process.pid, SIGTERM);
      (void)test::wait_for(process, test::run_limit_s(20));
    }
  }
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  [[nodiscard]] httplib::Client client() const {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(std::chrono::seconds(60));
    return c;
  }
  /// Signals the server and returns its wait status.
  int stop(int signal) {
    ::kill(process.pid, signal);
    stopped = true;
    return test::wait_for(process, test::run_limit_s(20));
  }
  int port;
  test::Spawned process;
  bool stopped = false;
};

json post_plan(const Server& s, const std::string& body, int expected_status) {
  auto r = s.client().Post("/api/plan", body, "application/json");
  EXPECT_TRUE(r);
  if (!r) return {};
  EXPECT_EQ(r->status, expected_status) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  return json::parse(r->body);
}

TEST(CliServe, AnswersHealthAndPlansExactlyAsThePlanCommand) {
  Server s;
  auto health = s.client().Get("/api/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(json::parse(health->body)["status"], "ok");

  const json served = post_plan(s, kExperiment2, 200);
  // The same scenario planned by `apfstar plan`: the same path, waypoint for waypoint.
  const std::string dir = test::temp_dir("serve_plan");
  std::ofstream(dir + "/exp2.json") << kExperiment2;
  const test::Run cli = test::run_apfstar("plan " + dir + "/exp2.json --json --no-view --out " + dir + "/out");
  ASSERT_EQ(cli.status, 0) << cli.err;
  const json planned = json::parse(cli.out);
  EXPECT_EQ(served["success"], true);
  EXPECT_EQ(served["path"], planned["path"]);
  EXPECT_EQ(served["planner"], planned["planner"]);
  EXPECT_EQ(served["path_length_m"], planned["path_length_m"]);
  EXPECT_EQ(served["min_clearance_m"], planned["min_clearance_m"]);
  EXPECT_EQ(s.stop(SIGTERM), 0) << "a clean stop, exit status 0";
}

TEST(CliServe, BadInputIsA400WithTheCommandLinesMessage) {
  Server s;
  const std::string bad =
      R"({"start": {"joints_deg": [0, 150, 0, 0, 0, 0]}, "goal": {"joints_deg": [0, 0, 0, 0, 0, 0]}})";
  const json answer = post_plan(s, bad, 400);
  const std::string dir = test::temp_dir("serve_bad");
  std::ofstream(dir + "/bad.json") << bad;
  const test::Run cli = test::run_apfstar("plan " + dir + "/bad.json --no-view --out " + dir + "/out");
  ASSERT_EQ(cli.status, 2);
  // The same message, the file's name where the server says "request".
  std::string expected = cli.err.substr(cli.err.find(dir + "/bad.json"));
  expected.replace(0, (dir + "/bad.json").size(), "request");
  while (!expected.empty() && expected.back() == '\n') expected.pop_back();
  EXPECT_EQ(answer["error"], expected);

  EXPECT_NE(post_plan(s, "this is not json", 400)["error"].get<std::string>().find("not JSON"), std::string::npos);
  // Nothing of the server's disk is read for a request.
  const json robot = post_plan(s, R"({"robot": "/etc/passwd", "start": {}, "goal": {}})", 400);
  EXPECT_NE(robot["error"].get<std::string>().find("cannot name files on the server"), std::string::npos);
  const json mesh = post_plan(s, R"({"start": {"joints": [0, 0, 0, 0, 0, 0]}, "goal": {"joints": [1, 0, 0, 0, 0, 0]},
            "obstacles": [{"mesh": {"file": "/etc/hostname"}}]})",
                              400);
  EXPECT_NE(mesh["error"].get<std::string>().find("obstacles[0].mesh.file"), std::string::npos);
  auto missing = s.client().Get("/api/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(s.stop(SIGINT), 0);
}

TEST(CliServe, ABodyPastTheLimitIs413) {
  Server s({"--max-body-bytes", "1000"});
  const json answer = post_plan(s, std::string(2000, ' ') + kExperiment2, 413);
  EXPECT_NE(answer["error"].get<std::string>().find("1000 bytes"), std::string::npos);
  // Within the limit the same server plans.
  EXPECT_EQ(post_plan(s, kExperiment2, 200)["success"], true);
}

TEST(CliServe, APlanPastTheLimitInFlightIs503) {
  Server s({"--max-in-flight", "1"});
  // A plan that runs 2 s: RRT* refining until its time limit.
  const std::string slow =
      R"({"start": {"joints_deg": [0, 0, 0, 0, 0, 0]}, "goal": {"joints_deg": [60, 10, 0, 0, 0, 0]},
          "obstacles": [{"center": [0.3, 0.3, 0.5], "radius": 0.05}],
          "planner": {"name": "rrt-star", "time_limit_s": 2, "ompl_first_solution": 0}})";
  std::thread first([&] { (void)post_plan(s, slow, 200); });
  // Wait until it runs, then a second one is refused at once.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  int in_flight = 0;
  while (std::chrono::steady_clock::now() < until && in_flight == 0) {
    if (auto h = s.client().Get("/api/health")) in_flight = json::parse(h->body)["in_flight"].get<int>();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(in_flight, 1);
  auto second = s.client().Post("/api/plan", kExperiment2, "application/json");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 503);
  EXPECT_EQ(second->get_header_value("Retry-After"), "1");
  first.join();
  // Free again: planned.
  EXPECT_EQ(post_plan(s, kExperiment2, 200)["success"], true);
}

}  // namespace
}  // namespace apfstar
