// The scene: what the dashboard shows besides the events, from a scenario, and through scene.json.

#include "config/model_file.hpp"
#include "runtime/prepared_run.hpp"
#include "web/scene.hpp"

#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace hemuro;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "hemuro_scene_test";
  fs::create_directories(dir);
  return dir / name;
}

} // namespace

TEST(Scene, HoldsTheFleetThePlacesTheOwnersAndTheTasksAndSurvivesItsFile) {
  const auto prepared = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty.yaml");
  const web::Scene scene = web::scene_of(prepared.scenario, *prepared.world);
  ASSERT_EQ(scene.robots.size(), 2u);
  EXPECT_EQ(scene.robots[0].name, "Robo0");
  EXPECT_EQ(scene.robots[0].category, "ugv");
  EXPECT_TRUE(scene.positions.count("Reception"));
  EXPECT_EQ(scene.owners, std::vector<std::string>{"CStation1"});
  ASSERT_EQ(scene.stations.size(), 2u);
  ASSERT_EQ(scene.stations[0].spots.size(), 3u);
  EXPECT_EQ(scene.stations[0].spots[0].name, "CStation1/Spot1") << "as the history names it";
  EXPECT_EQ(scene.tasks.at("deliverSmallSample"), std::set<std::size_t>{2});
  EXPECT_THAT(scene.map_svg, HasSubstr("class=\"frame\""));

  const auto file = scratch("scene.json");
  web::write_scene(file, scene);
  const web::Scene back = web::read_scene(file);
  EXPECT_EQ(web::to_json(back), web::to_json(scene));
}

TEST(Scene, ABadSceneFileIsNamedWithWhatIsWrong) {
  EXPECT_THROW(web::read_scene(scratch("missing.json")), std::runtime_error);
  for (const char* text : {"not json", "[]", R"({"scenario":"x"})",
                           R"({"scenario":"x","robots":[],"positions":{"A":[1,2]},"stations":[],"owners":[],"tasks":{},"map_svg":""})"}) {
    const auto file = scratch("bad.json");
    std::ofstream(file) << text;
    try {
      web::read_scene(file);
      ADD_FAILURE() << "read: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.json")) << text;
    }
  }
}

TEST(Scene, TheRobotsOwnTasksAreNoMissionsToOffer) {
  const auto file = scratch("own_tasks.yaml");
  {
    std::ifstream in(std::string(HEMURO_SOURCE_DIR) + "/models/generic_ugv.yaml");
    std::ofstream out(file);
    out << in.rdbuf() << "  selfTest: {internal: true, steps: [goTo, takePicture]}\n";  // appended under tasks:
  }
  const auto model = config::load_robot_model(file.string());
  ASSERT_TRUE(model.tasks.count("selfTest"));
  EXPECT_TRUE(model.tasks.at("selfTest").internal);
  EXPECT_TRUE(planning::is_internal(model.tasks.at("lowBattery"))) << "always";
  EXPECT_FALSE(planning::is_internal(model.tasks.at("inspectPlace")));

  auto prepared = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty.yaml");
  prepared.scenario.models.at("generic_ugv").tasks["selfTest"] = model.tasks.at("selfTest");
  const web::Scene scene = web::scene_of(prepared.scenario, *prepared.world);
  EXPECT_FALSE(scene.tasks.count("lowBattery"));
  EXPECT_FALSE(scene.tasks.count("selfTest"));
  EXPECT_TRUE(scene.tasks.count("inspectPlace"));
  EXPECT_EQ(scene.internal_tasks, (std::set<std::string>{"lowBattery", "selfTest"}));
  EXPECT_EQ(scene.robots[0].colour, "#1f77b4") << "the report's colour for the first robot";

  // A scene.json written before the robots' own tasks were kept apart lists lowBattery as a task.
  auto old = nlohmann::json::parse(web::to_json(scene));
  old.erase("internal_tasks");
  old["tasks"]["lowBattery"] = {1};
  const auto old_file = scratch("old_scene.json");
  std::ofstream(old_file) << old.dump();
  const web::Scene read = web::read_scene(old_file);
  EXPECT_FALSE(read.tasks.count("lowBattery"));
  EXPECT_TRUE(read.internal_tasks.count("lowBattery"));
}
