// The dashboard's server over loopback: the page and its api, server-sent events, the token, bad
// and fuzzed requests refused cleanly, and a live run steered through it (missions added and
// cancelled through the owners' intake).

#include "history/jsonl.hpp"
#include "test/web/raw_client.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "web/dashboard.hpp"
#include "web/live_pump.hpp"
#include "web/page_requests.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <future>
#include <random>
#include <thread>

using namespace hemuro;
using ::testing::HasSubstr;
using nlohmann::json;

namespace {

const std::string source = HEMURO_SOURCE_DIR;

web::Scene small_scene() {
  web::Scene s;
  s.scenario = "tiny";
  s.robots = {{"Robo0", "generic_ugv", "ugv"}};
  s.positions = {{"Room01", {10.5, 5.5, 0}}};
  s.owners = {"CStation1"};
  s.stations = {{"CStation1", {9, 14, 0}, {{"CStation1/Spot1", {9, 14, 0}}}}};
  s.tasks = {{"inspectPlace", {1}}};
  s.map_svg = "<svg xmlns=\"http://www.w3.org/2000/svg\"><g class=\"frame\" data-x0=\"0\" data-y1=\"0\" data-ppm=\"1\"/></svg>";
  return s;
}

std::shared_ptr<web::EventLog> finished_log(int events) {
  auto log = std::make_shared<web::EventLog>();
  for (int i = 0; i < events; ++i) {
    history::Event e;
    e.time = i;
    e.kind = history::Kind::robot_sample;
    e.robot = "Robo0";
    e.position = {static_cast<double>(i), 1, 0};
    log->append(history::to_json_line(e));
  }
  log->finish();
  return log;
}

web::DashboardOptions loopback(std::string token = {}) {
  web::DashboardOptions o;
  o.endpoint = {"127.0.0.1", 0};
  o.token = std::move(token);
  return o;
}

httplib::Client client(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(5);
  c.set_read_timeout(10);
  return c;
}

// Reads the event stream until `finished` (or `enough` returns true); the events' JSON objects, in order.
std::vector<json> stream(httplib::Client& c, const std::string& path, const std::function<bool(const json&)>& enough = {}) {
  std::string buffer;
  std::vector<json> events;
  bool done = false;
  auto res = c.Get(path.c_str(), [&](const char* data, std::size_t n) {
    buffer.append(data, n);
    for (std::size_t end; (end = buffer.find("\n\n")) != std::string::npos; buffer.erase(0, end + 2)) {
      const std::string message = buffer.substr(0, end);
      if (message.find("event: finished") != std::string::npos) done = true;
      if (message.find("event: events") == std::string::npos) continue;
      const auto data_at = message.find("data: ");
      const json batch = json::parse(message.substr(data_at + 6));
      for (const auto& e : batch["events"]) {
        events.push_back(e);
        if (enough && enough(e)) done = true;
      }
    }
    return !done;
  });
  return events;
}

httplib::Result post(httplib::Client& c, const std::string& path, const std::string& body,
                     const char* type = "application/json") {
  return c.Post(path.c_str(), body, type);
}

} // namespace

TEST(Dashboard, ServesThePageTheSceneAndTheEventsOfAReplay) {
  web::Dashboard d(small_scene(), finished_log(500), nullptr, loopback());
  const int port = d.start();
  auto c = client(port);
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_THAT(page->body, HasSubstr("<script src=\"app.js\">"));
  auto js = c.Get("/app.js");
  ASSERT_TRUE(js);
  EXPECT_THAT(js->get_header_value("Content-Type"), HasSubstr("javascript"));
  EXPECT_THAT(js->body, HasSubstr("EventSource"));
  EXPECT_EQ(c.Get("/nothing-here")->status, 404);
  auto scene = json::parse(c.Get("/api/scene")->body);
  EXPECT_EQ(scene["mode"], "replay");
  EXPECT_EQ(scene["robots"][0]["name"], "Robo0");
  EXPECT_EQ(scene["tasks"]["inspectPlace"], json::array({1}));
  EXPECT_EQ(scene["stations"][0]["spots"][0]["name"], "CStation1/Spot1");

  const auto events = stream(c, "/api/events");
  ASSERT_EQ(events.size(), 500u);
  EXPECT_EQ(events[499]["position"][0], 499.0);
  EXPECT_EQ(stream(c, "/api/events?from=490").size(), 10u);

  // A replay cannot be steered.
  auto add = post(c, "/api/missions", R"({"task":"inspectPlace","goals":["Room01"],"deadline":10,"owner":"CStation1"})");
  ASSERT_TRUE(add);
  EXPECT_EQ(add->status, 409);
  EXPECT_THAT(add->body, HasSubstr("replay"));
  d.stop();
}

TEST(Dashboard, WithATokenEveryRequestWithoutItIsRefused) {
  const std::string token = web::new_token();
  web::Dashboard d(small_scene(), finished_log(3), nullptr, loopback(token));
  auto c = client(d.start());
  for (const char* path : {"/", "/app.js", "/api/scene", "/api/status", "/api/events", "/api/missions"}) {
    auto res = c.Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 401) << path;
    EXPECT_THAT(res->body, HasSubstr("token")) << path;
  }
  EXPECT_EQ(post(c, "/api/clock", R"({"paused":true})")->status, 401);
  EXPECT_EQ(c.Get("/?token=not-the-token")->status, 401);
  EXPECT_EQ(c.Get(("/?token=" + token.substr(1)).c_str())->status, 401);

  auto page = c.Get(("/?token=" + token).c_str());
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  const std::string cookie = page->get_header_value("Set-Cookie");
  EXPECT_THAT(cookie, HasSubstr("hemuro_token=" + token));
  EXPECT_THAT(cookie, HasSubstr("HttpOnly"));
  EXPECT_EQ(c.Get("/api/scene", {{"Authorization", "Bearer " + token}})->status, 200);
  EXPECT_EQ(c.Get("/app.js", {{"Cookie", "other=1; hemuro_token=" + token}})->status, 200);
  EXPECT_EQ(c.Get("/app.js", {{"Cookie", "xhemuro_token=" + token}})->status, 401);
  EXPECT_EQ(d.counters().refused, 10u);
}

TEST(Dashboard, MalformedAndFuzzedBodiesAreRefusedCleanlyAndChangeNothing) {
  auto control = std::make_shared<runtime::RunControl>();  // no run behind it: nothing may reach it
  web::Dashboard d(small_scene(), finished_log(1), control, loopback());
  auto c = client(d.start());
  auto as_text = post(c, "/api/missions", R"({"task":"inspectPlace"})", "text/plain");
  EXPECT_EQ(as_text->status, 415);
  auto form = post(c, "/api/clock", "paused=true", "application/x-www-form-urlencoded");
  EXPECT_EQ(form->status, 415);
  auto huge = post(c, "/api/missions", std::string(web::max_request_body + 10, '{'));
  ASSERT_TRUE(huge);
  EXPECT_EQ(huge->status, 413);
  auto bad = post(c, "/api/missions", R"({"task":"inspectPlace","goals":["Mars"],"deadline":10,"owner":"CStation1"})");
  EXPECT_EQ(bad->status, 400);
  EXPECT_THAT(json::parse(bad->body)["error"].get<std::string>(), HasSubstr("no position named 'Mars'"));

  std::mt19937 rng(11);
  const std::string good = R"({"task":"inspectPlace","goals":["Room01"],"deadline":10,"owner":"CStation1"})";
  for (int i = 0; i < 300; ++i) {
    std::string body = good;
    for (int k = 0; k < 3; ++k) body[rng() % body.size()] = static_cast<char>(rng() % 256);
    if (i % 2) body.resize(rng() % body.size());
    for (const char* path : {"/api/missions", "/api/missions/cancel", "/api/clock"}) {
      auto res = post(c, path, body);
      ASSERT_TRUE(res) << path << ": no answer to a fuzzed body";
      ASSERT_GE(res->status, 400) << path << " took " << body;
      ASSERT_LT(res->status, 500) << path << ": " << res->body;
      ASSERT_TRUE(json::accept(res->body)) << res->body;
    }
  }
  EXPECT_FALSE(control->has_requests()) << "no refused request reached the run";
  EXPECT_FALSE(control->paused());
  EXPECT_EQ(c.Get("/api/status")->status, 200) << "and the server still answers";
}

TEST(Dashboard, ALiveRunTakesMissionsAndCancellationsFromThePageThroughItsOwners) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/empty.yaml");
  auto feed = std::make_shared<history::LiveFeed>();
  auto log = std::make_shared<web::EventLog>();
  auto control = std::make_shared<runtime::RunControl>();
  control->pause(true);
  web::LivePump pump(feed, log);
  web::Dashboard d(web::scene_of(prepared.scenario, *prepared.world), log, control, loopback());
  auto c = client(d.start());
  runtime::RunOptions options;
  options.live_feed = feed;
  options.control = control;
  options.drive.pace = 1000;
  auto running = std::async(std::launch::async, [&] { return runtime::run_scenario(prepared, options); });

  auto add = [&](const char* goal) {
    auto res = post(c, "/api/missions",
                    std::string(R"({"task":"inspectPlace","deadline":300,"owner":"CStation1","goals":[")") + goal + "\"]}");
    EXPECT_TRUE(res && res->status == 200) << (res ? res->body : "no answer");
    return res ? json::parse(res->body) : json{};
  };
  const auto kept = add("BigRoom02");
  const auto dropped = add("Stairs02");
  EXPECT_EQ(kept["accepted"], true);
  EXPECT_NE(kept["mission"], dropped["mission"]);
  auto cancel = post(c, "/api/missions/cancel",
                     json{{"owner", "CStation1"}, {"mission", dropped["mission"]}}.dump());
  EXPECT_EQ(cancel->status, 200) << cancel->body;
  auto unknown = post(c, "/api/missions/cancel", R"({"owner":"CStation1","mission":"W999"})");
  EXPECT_EQ(unknown->status, 422) << unknown->body;
  auto listed = c.Get("/api/missions");
  ASSERT_TRUE(listed);
  EXPECT_EQ(json::parse(listed->body).size(), prepared.scenario.missions.size() + 2);
  EXPECT_EQ(json::parse(post(c, "/api/clock", R"({"paused":false})")->body)["paused"], false);

  const auto events = stream(c, "/api/events");
  const auto result = running.get();
  auto ended_as = [&](const json& id) {
    for (const auto& e : events)
      if (e.value("mission", "") == id && (e["kind"] == "mission_completed" || e["kind"] == "mission_cancelled"))
        return e["kind"].get<std::string>();
    return std::string("not ended");
  };
  EXPECT_EQ(ended_as(kept["mission"]), "mission_completed");
  EXPECT_EQ(ended_as(dropped["mission"]), "mission_cancelled");
  EXPECT_EQ(result.summary.end_reason, "all_missions_done");
  EXPECT_GE(events.size(), result.history.size() - 2);
  EXPECT_EQ(post(c, "/api/clock", R"({"paused":true})")->status, 409) << "the run has ended";
}

TEST(Dashboard, ASecondDashboardOnItsPortFailsToStartNamingTheCause) {
  web::Dashboard first(small_scene(), finished_log(1), nullptr, loopback());
  const int port = first.start();
  web::DashboardOptions same = loopback();
  same.endpoint.port = port;
  web::Dashboard second(small_scene(), finished_log(1), nullptr, same);
  try {
    second.start();
    FAIL() << "two dashboards listen on port " << port;
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("127.0.0.1:" + std::to_string(port) + ": Address already in use"));
  }
  auto c = client(port);
  EXPECT_EQ(c.Get("/api/status")->status, 200) << "the first one still serves";
}

TEST(Dashboard, ATokenGivenByHandIsLongEnough) {
  EXPECT_THROW(web::Dashboard(small_scene(), finished_log(1), nullptr, loopback("abc")), std::invalid_argument);
  EXPECT_THROW(web::Dashboard(small_scene(), finished_log(1), nullptr, loopback("long enough; but=spaced")),
               std::invalid_argument);
  EXPECT_NO_THROW(web::Dashboard(small_scene(), finished_log(1), nullptr, loopback("sixteen-chars_ok")));
}

TEST(Dashboard, TheApiRefusesTheRobotsOwnTasksAndDeadlinesTooShort) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/empty.yaml");
  const web::Scene scene = web::scene_of(prepared.scenario, *prepared.world);
  EXPECT_FALSE(scene.tasks.count("lowBattery")) << "not offered in the add form";
  EXPECT_TRUE(scene.internal_tasks.count("lowBattery"));
  auto control = std::make_shared<runtime::RunControl>();  // no run behind it: nothing may reach it
  web::Dashboard d(scene, finished_log(1), control, loopback());
  auto c = client(d.start());
  auto low = post(c, "/api/missions", R"({"task":"lowBattery","goals":["Room01"],"deadline":300,"owner":"CStation1"})");
  ASSERT_TRUE(low);
  EXPECT_EQ(low->status, 400);
  EXPECT_THAT(json::parse(low->body)["error"].get<std::string>(),
              HasSubstr("'lowBattery' is one the robots run of their own accord"));
  auto quick = post(c, "/api/missions", R"({"task":"inspectPlace","goals":["Room01"],"deadline":0.001,"owner":"CStation1"})");
  EXPECT_EQ(quick->status, 400);
  EXPECT_THAT(json::parse(quick->body)["error"].get<std::string>(), HasSubstr("'deadline' must be from 1 to 1000000 s"));
  EXPECT_FALSE(control->has_requests());
  EXPECT_FALSE(json::parse(c.Get("/api/scene")->body)["tasks"].contains("lowBattery"));
}

// 100 stream clients that never read and 500 idle connections, from 200 addresses, against a log
// that keeps growing: the status still answers within the client's 1 s timeouts, every time.
TEST(Dashboard, ManyStreamsAndIdleConnectionsDoNotStarveTheStatus) {
  auto log = std::make_shared<web::EventLog>();
  std::atomic<bool> feeding{true};
  std::thread feeder([&] {
    history::Event e;
    e.kind = history::Kind::robot_sample;
    e.robot = "Robo0";
    for (int i = 0; feeding; ++i) {
      e.time = i;
      std::vector<std::string> lines(50, history::to_json_line(e));
      log->append(std::move(lines));
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  web::Dashboard d(small_scene(), log, nullptr, loopback());
  const int port = d.start();
  std::vector<int> sockets;
  for (int i = 0; i < 100; ++i) {
    sockets.push_back(test::connect_from("127.0.0." + std::to_string(2 + i), port));
    test::send_all(sockets.back(), "GET /api/events HTTP/1.1\r\nHost: x\r\n\r\n");
  }
  for (int i = 0; i < 500; ++i) sockets.push_back(test::connect_from("127.0.0." + std::to_string(102 + i % 100), port));
  for (int probe = 0; probe < 5; ++probe) {
    httplib::Client c("127.0.0.1", port);
    c.set_connection_timeout(1);
    c.set_read_timeout(1);
    auto status = c.Get("/api/status");
    ASSERT_TRUE(status) << "probe " << probe << ": no answer within 1 s (" << httplib::to_string(status.error()) << ")";
    EXPECT_EQ(status->status, 200);
    EXPECT_LE(json::parse(status->body)["streams_open"].get<int>(), 64);
  }
  const auto k = d.counters();
  EXPECT_EQ(k.server.streams_open, 64u) << "the bound; the others were told 503";
  EXPECT_EQ(k.server.streams_refused, 36u);
  EXPECT_GT(k.server.connections_evicted, 0u) << "idle connections made room for the probes";
  feeding = false;
  feeder.join();
  for (int fd : sockets) close(fd);
}

// 1,000 missions as fast as a client can post them: those beyond the bound on open missions added
// from outside are answered 429, and the owners hold no more than the bound allows.
TEST(Dashboard, AFloodOfMissionsIsAnswered429BeyondTheBound) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/empty.yaml");
  auto feed = std::make_shared<history::LiveFeed>();
  auto log = std::make_shared<web::EventLog>();
  auto control = std::make_shared<runtime::RunControl>();
  control->pause(true);
  web::DashboardOptions o = loopback();
  o.intake = {1000.0, 1000.0, 20};
  web::Dashboard d(web::scene_of(prepared.scenario, *prepared.world), log, control, o);
  web::LivePump pump(feed, log, [gate = d.gate()](const history::Event& e) { gate->observe(e); });
  auto c = client(d.start());
  runtime::RunOptions options;
  options.live_feed = feed;
  options.control = control;
  auto running = std::async(std::launch::async, [&] { return runtime::run_scenario(prepared, options); });
  std::map<int, int> answers;
  std::string limited;
  for (int i = 0; i < 1000; ++i) {
    auto res = post(c, "/api/missions", R"({"task":"inspectPlace","goals":["BigRoom02"],"deadline":300,"owner":"CStation1"})");
    ASSERT_TRUE(res);
    ++answers[res->status];
    if (res->status == 429) limited = json::parse(res->body)["error"];
  }
  EXPECT_EQ(answers[200], 20);
  EXPECT_EQ(answers[429], 980);
  EXPECT_THAT(limited, HasSubstr("at most 20 missions added from outside may be open at once"));
  auto held = c.Get("/api/missions");
  ASSERT_TRUE(held);
  EXPECT_EQ(json::parse(held->body).size(), prepared.scenario.missions.size() + 20) << "the run holds no more";
  EXPECT_EQ(d.counters().intake_limited, 980u);
  // Once they have ended, missions may be added again.
  control->pause(false);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (d.gate()->open() > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(d.gate()->open(), 0u) << "every added mission ended and was counted out";
  control->stop();
  running.get();
}

TEST(Dashboard, AWildcardBindPrintsTheAddressesOfTheHostNotTheWildcard) {
  web::DashboardOptions o = loopback(web::new_token());
  o.endpoint.host = "0.0.0.0";
  web::Dashboard d(small_scene(), finished_log(1), nullptr, o);
  const int port = d.start();
  const auto urls = d.urls();
  ASSERT_FALSE(urls.empty());
  for (const auto& url : urls) {
    EXPECT_THAT(url, ::testing::Not(HasSubstr("0.0.0.0"))) << url;
    EXPECT_THAT(url, HasSubstr(":" + std::to_string(port) + "/?token=" + o.token)) << url;
  }
  EXPECT_EQ(urls.back(), "http://127.0.0.1:" + std::to_string(port) + "/?token=" + o.token) << "loopback last";
  EXPECT_EQ(d.url(), urls.front());
  auto c = client(port);
  EXPECT_EQ(c.Get(("/api/status?token=" + o.token).c_str())->status, 200) << "and it answers on them";
}
