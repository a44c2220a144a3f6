// The dashboard's options as a user meets them (issue 21): a malformed --web or --web-token exits 1
// at once, before the run is even prepared; a second dashboard on a taken port exits 1 naming the
// cause instead of sharing the port.

#include "cli_process.hpp"
#include "test/physics/asset_test_support.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hemuro::test {
namespace {

namespace fs = std::filesystem;
using physics::test::ScratchDir;
using ::testing::HasSubstr;

// Exited by itself with 1 within the guard, without having started the run (no outputs).
void expect_refused(const std::vector<std::string>& args, const std::string& message, const fs::path& out) {
  CliOptions o;
  o.deadline_s = 10;  // a hang guard: a refusal comes before anything is loaded
  const CliRun run = run_hemuro(args, o);
  EXPECT_FALSE(run.timed_out) << "it hung:\n" << run.out << run.err;
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_THAT(run.err, HasSubstr(message));
  EXPECT_THAT(run.out, ::testing::Not(HasSubstr("Dashboard:")));
  EXPECT_FALSE(fs::exists(out)) << "the run started";
}

TEST(DashboardCli, MalformedWebOptionsExitOneAtOnce) {
  ScratchDir dir;
  const auto out = dir.path() / "out";
  const std::vector<std::string> run = {"run", "scenarios/hospital.yaml", "--quiet", "--out", out.string()};
  auto with = [&](std::vector<std::string> extra) {
    auto args = run;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expect_refused(with({"--web", "nonsense"}), "--web 'nonsense': the port must be a number from 0 to 65535", out);
  expect_refused(with({"--web", "127.0.0.1:99999"}), "--web '127.0.0.1:99999': the port must be a number", out);
  expect_refused(with({"--web", ":8080"}), "the host before ':' is empty", out);
  expect_refused(with({"--web", "127.0.0.1:0", "--web-token", "abc"}), "--web-token must be at least 16 characters (got 3)", out);
  expect_refused({"serve", dir.path().string(), "--web", "nonsense"}, "--web 'nonsense'", out);
}

// The port held as the old dashboard held it (SO_REUSEPORT, which let a second one share it): hemuro
// binds exclusively and so refuses.
TEST(DashboardCli, ASecondDashboardOnATakenPortExitsOneNamingTheCause) {
  const int holder = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int yes = 1;
  setsockopt(holder, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  setsockopt(holder, SOL_SOCKET, SO_REUSEPORT, &yes, sizeof yes);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  ASSERT_EQ(bind(holder, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(listen(holder, 4), 0);
  socklen_t length = sizeof a;
  getsockname(holder, reinterpret_cast<sockaddr*>(&a), &length);
  const std::string port = std::to_string(ntohs(a.sin_port));
  ScratchDir dir;
  CliOptions o;
  o.deadline_s = 60;
  const CliRun run = run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--out", (dir.path() / "out").string(), "--web",
                                 "127.0.0.1:" + port, "--web-linger", "0"},
                                o);
  close(holder);
  EXPECT_FALSE(run.timed_out) << run.out << run.err;
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_THAT(run.err, HasSubstr("the dashboard cannot listen on 127.0.0.1:" + port + ": Address already in use"));
  EXPECT_THAT(run.out, ::testing::Not(HasSubstr("Dashboard:")));
}

} // namespace
} // namespace hemuro::test
