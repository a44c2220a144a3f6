// The page's requests, checked before anything reaches the run: clear messages, and no input
// (however mangled) gets through unchecked or crashes the parser.

#include "web/page_requests.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

using namespace hemuro;
using ::testing::HasSubstr;

namespace {

web::Scene scene() {
  web::Scene s;
  s.positions = {{"Room01", {10.5, 5.5, 0}}, {"Reception", {0, 2, 0}}, {"BigRoom01", {3, 12, 0}}};
  s.owners = {"CStation1"};
  s.tasks = {{"inspectPlace", {1}}, {"deliverSmallSample", {2}}};
  return s;
}

std::string refusal(std::string_view body) {
  auto r = web::parse_add_mission(body, scene());
  if (auto* bad = std::get_if<web::BadRequest>(&r)) return bad->message;
  return "accepted";
}

} // namespace

TEST(PageRequests, AGoodMissionBecomesASpecWithTheGoalsPositions) {
  auto r = web::parse_add_mission(R"({"task":"deliverSmallSample","goals":["Room01","Reception"],"deadline":120,"owner":"CStation1"})",
                                  scene());
  ASSERT_TRUE(std::holds_alternative<web::AddMission>(r)) << std::get<web::BadRequest>(r).message;
  const auto& add = std::get<web::AddMission>(r);
  EXPECT_EQ(add.owner, "CStation1");
  EXPECT_EQ(add.spec.offer.task, "deliverSmallSample");
  ASSERT_EQ(add.spec.offer.goals.size(), 2u);
  EXPECT_EQ(add.spec.offer.goals[0].name, "Room01");
  EXPECT_DOUBLE_EQ(add.spec.offer.goals[0].position.x, 10.5);
  EXPECT_DOUBLE_EQ(add.spec.offer.deadline, 120);
  EXPECT_TRUE(add.spec.offer.mission.empty()) << "the server names it";
}

TEST(PageRequests, BadMissionsAreRefusedNamingTheFieldAndWhy) {
  EXPECT_THAT(refusal("not json"), HasSubstr("not JSON"));
  EXPECT_THAT(refusal("[1,2]"), HasSubstr("JSON object"));
  EXPECT_THAT(refusal(R"({"goals":["Room01"],"deadline":10,"owner":"CStation1"})"), HasSubstr("'task' is missing"));
  EXPECT_THAT(refusal(R"({"task":"fly","goals":["Room01"],"deadline":10,"owner":"CStation1"})"),
              HasSubstr("no robot of this run can do 'fly' (tasks: deliverSmallSample, inspectPlace)"));
  EXPECT_THAT(refusal(R"({"task":"inspectPlace","goals":"Room01","deadline":10,"owner":"CStation1"})"), HasSubstr("'goals'"));
  EXPECT_THAT(refusal(R"({"task":"inspectPlace","goals":[],"deadline":10,"owner":"CStation1"})"), HasSubstr("'goals'"));
  EXPECT_THAT(refusal(R"({"task":"inspectPlace","goals":["Mars"],"deadline":10,"owner":"CStation1"})"),
              HasSubstr("no position named 'Mars'"));
  EXPECT_THAT(refusal(R"({"task":"inspectPlace","goals":[3],"deadline":10,"owner":"CStation1"})"), HasSubstr("name of a position"));
  EXPECT_THAT(refusal(R"({"task":"inspectPlace","goals":["Room01","Reception"],"deadline":10,"owner":"CStation1"})"),
              HasSubstr("needs 1 goal(s), got 2"));
  for (const char* deadline : {"0", "-5", "\"10\"", "1e300", "null"})
    EXPECT_THAT(refusal(std::string(R"({"task":"inspectPlace","goals":["Room01"],"owner":"CStation1","deadline":)") + deadline + "}"),
                HasSubstr("'deadline'"))
      << deadline;
  EXPECT_THAT(refusal(R"({"task":"inspectPlace","goals":["Room01"],"deadline":10,"owner":"Robo9"})"),
              HasSubstr("no mission owner named 'Robo9' (owners: CStation1)"));
  EXPECT_THAT(refusal(std::string(web::max_request_body + 1, ' ')), HasSubstr("larger than"));
}

TEST(PageRequests, CancelAndPauseAreCheckedToo) {
  auto ok = web::parse_cancel_mission(R"({"owner":"CStation1","mission":"W3"})", scene());
  ASSERT_TRUE(std::holds_alternative<web::CancelMission>(ok));
  EXPECT_EQ(std::get<web::CancelMission>(ok).mission, "W3");
  EXPECT_TRUE(std::holds_alternative<web::BadRequest>(web::parse_cancel_mission(R"({"owner":"CStation1"})", scene())));
  EXPECT_TRUE(std::holds_alternative<web::BadRequest>(web::parse_cancel_mission(R"({"owner":"X","mission":"M1"})", scene())));
  EXPECT_TRUE(std::holds_alternative<web::BadRequest>(
    web::parse_cancel_mission(R"({"owner":"CStation1","mission":")" + std::string(65, 'M') + "\"}", scene())));
  auto pause = web::parse_set_paused(R"({"paused":true})");
  ASSERT_TRUE(std::holds_alternative<web::SetPaused>(pause));
  EXPECT_TRUE(std::get<web::SetPaused>(pause).paused);
  for (const char* bad : {R"({"paused":1})", R"({"paused":"yes"})", "{}", "true", ""})
    EXPECT_TRUE(std::holds_alternative<web::BadRequest>(web::parse_set_paused(bad))) << bad;
}

// Mangled bodies (a good one with bytes flipped, cut, or random) are either refused with a message
// or, when still a well-formed request, accepted only with values the scene knows.
TEST(PageRequests, FuzzedBodiesAreRefusedCleanlyOrStillValid) {
  const std::string good = R"({"task":"inspectPlace","goals":["Room01"],"deadline":120,"owner":"CStation1"})";
  std::mt19937 rng(7);
  const web::Scene s = scene();
  std::size_t refused = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string body = good;
    switch (i % 3) {
      case 0:
        for (int k = 0; k < 1 + static_cast<int>(rng() % 4); ++k) body[rng() % body.size()] = static_cast<char>(rng() % 256);
        break;
      case 1: body.resize(rng() % body.size()); break;
      default:
        body.assign(rng() % 64, '\0');
        for (auto& c : body) c = static_cast<char>(rng() % 256);
    }
    (void)web::parse_cancel_mission(body, s);
    (void)web::parse_set_paused(body);
    auto r = web::parse_add_mission(body, s);
    if (auto* bad = std::get_if<web::BadRequest>(&r)) {
      ++refused;
      ASSERT_FALSE(bad->message.empty());
      continue;
    }
    const auto& add = std::get<web::AddMission>(r);
    ASSERT_TRUE(s.tasks.count(add.spec.offer.task)) << body;
    ASSERT_EQ(add.owner, "CStation1") << body;
    for (const auto& g : add.spec.offer.goals) ASSERT_TRUE(s.positions.count(g.name)) << body;
    ASSERT_GT(add.spec.offer.deadline, 0) << body;
  }
  EXPECT_GT(refused, 15000u);
}
