#include "modules/module.hpp"
#include "optimize/milp_module.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using hemuro::modules::ModuleError;

void search(const std::string& path) { ::setenv("HEMURO_MODULE_PATH", path.c_str(), 1); }

// The message of the ModuleError that opening `name` throws ("" when it opens).
std::string error_opening(const std::string& name) {
  try {
    hemuro::modules::open_table(name, "a test");
  } catch (const ModuleError& e) {
    return e.what();
  }
  return "";
}

fs::path empty_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hemuro_modules_test_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Modules, EveryModuleOfTheBuildOpens) {
  search(HEMURO_MODULE_DIR);
  std::istringstream names(HEMURO_BUILT_MODULES);
  int opened = 0;
  for (std::string name; std::getline(names, name, ',');) {
    EXPECT_EQ(error_opening(name), "") << name;
    ++opened;
  }
  EXPECT_GE(opened, 3) << HEMURO_BUILT_MODULES;
}

TEST(Modules, TheMilpModuleSolvesThroughItsTable) {
  search(HEMURO_MODULE_DIR);
  const auto& milp = hemuro::modules::table<hemuro::optimize::MilpModule>("milp", "a test");
  const hemuro::planning::ScheduleProblem problem{{"A", "B"}, {"M1", "M2"}, {{5, 4}, {3, 6}}, {}};
  const auto solved = milp.make_milp_solver()->solve(problem, 5.0);
  EXPECT_TRUE(solved.optimal);
  EXPECT_DOUBLE_EQ(solved.best.makespan, 4.0);  // A does M2, B does M1
  // Opened once: the same table again.
  EXPECT_EQ(&hemuro::modules::table<hemuro::optimize::MilpModule>("milp", "again"), &milp);
}

TEST(Modules, AMissingModuleNamesWhatNeedsItAndWhereItWasLookedFor) {
  const fs::path a = empty_folder("a"), b = empty_folder("b");
  search(a.string() + ":" + b.string());
  const std::string message = error_opening("milp");
  EXPECT_NE(message.find("a test needs hemuro's milp module, which is missing"), std::string::npos) << message;
  EXPECT_NE(message.find((a / "libhemuro_milp.so").string()), std::string::npos) << message;
  EXPECT_NE(message.find((b / "libhemuro_milp.so").string()), std::string::npos) << message;
  EXPECT_NE(message.find("HEMURO_MODULE_PATH"), std::string::npos) << message;
}

TEST(Modules, TheSearchPathIsHemuroModulePathWhenSetElseBesideTheExecutable) {
  search("/one::/two:");
  const auto set = hemuro::modules::search_path();
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[0], fs::path("/one"));
  EXPECT_EQ(set[1], fs::path("/two"));
  ::unsetenv("HEMURO_MODULE_PATH");
  const auto beside = hemuro::modules::search_path();
  ASSERT_EQ(beside.size(), 2u);
  const fs::path exe = fs::read_symlink("/proc/self/exe").parent_path();
  EXPECT_EQ(beside[0].filename(), "hemuro");  // <exe>/../lib/hemuro, installed
  EXPECT_EQ(beside[1], exe / "modules");       // the build tree
}

TEST(Modules, ALibraryThatIsNoModuleIsRefused) {
  search(HEMURO_STRAY_MODULES);
  const std::string message = error_opening("no_entry");
  EXPECT_NE(message.find("libhemuro_no_entry.so is none (no hemuro_module_abi"), std::string::npos) << message;
}

TEST(Modules, AModuleOfAnotherBuildIsRefused) {
  search(HEMURO_STRAY_MODULES);
  const std::string message = error_opening("other_build");
  EXPECT_NE(message.find("libhemuro_other_build.so belongs to another build (hemuro 0.0.0 build elsewhere, this is " +
                         std::string{hemuro::modules::abi()} + ")"),
            std::string::npos)
    << message;
}

TEST(Modules, AFileThatCannotBeLoadedSaysWhy) {
  const fs::path dir = empty_folder("broken");
  std::ofstream(dir / "libhemuro_broken.so") << "not an ELF file\n";
  search(dir.string());
  const std::string message = error_opening("broken");
  EXPECT_NE(message.find("libhemuro_broken.so cannot be loaded: "), std::string::npos) << message;
}

} // namespace
