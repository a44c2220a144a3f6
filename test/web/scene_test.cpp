// The scene: what the dashboard shows besides the events, from a scenario, and through scene.json.

#include "runtime/prepared_run.hpp"
#include "web/scene.hpp"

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
