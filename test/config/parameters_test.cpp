// Scenario parameters: declaration, --set, choices, substitution, errors.

#include "config/config_error.hpp"
#include "config/parameters.hpp"
#include "config/reference_results.hpp"
#include "config/scenario_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace hemuro::config;
using ::testing::HasSubstr;

namespace {

const std::string fixtures = std::string{HEMURO_SOURCE_DIR} + "/test/config/fixtures/";
const std::string params = fixtures + "parameters.yaml";

std::string value_of(const Scenario& s, const std::string& name) {
  for (const auto& p : s.parameters)
    if (p.decl.name == name) return p.value;
  ADD_FAILURE() << "no parameter " << name;
  return "";
}

ConfigError error_loading(const std::string& file, const ParameterSettings& settings = {}) {
  try {
    load_scenario(file, settings);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << file << " loaded without an error";
  return ConfigError("", 0, "", "");
}

// A scratch scenario file whose parameters section is `declaration`.
class DeclarationFile {
public:
  explicit DeclarationFile(const std::string& declaration) {
    path_ = (std::filesystem::temp_directory_path() / ("hemuro_parameters_" + std::to_string(::getpid()) + ".yaml")).string();
    std::ofstream out(path_);
    out << "parameters:\n" << declaration << "\n"
        << "positions: {A: [0, 0]}\n"
        << "models: [" << HEMURO_SOURCE_DIR << "/models/generic_ugv.yaml]\n"
        << "robots: [{name: R1, model: generic_ugv, start: A}]\n"
        << "missions: [{task: inspectPlace, goals: [A], deadline: 50, owner: R1}]\n";
  }
  ~DeclarationFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

} // namespace

TEST(Parameters, DefaultsAreSubstitutedWhereTheScenarioNamesThem) {
  const Scenario s = load_scenario(params);
  EXPECT_EQ(s.name, "params_2");
  ASSERT_EQ(s.references.size(), 2u);
  EXPECT_EQ(s.references[0].source, "a $5 paper") << "'$$' is a literal '$'";
  ASSERT_EQ(s.robots.size(), 2u) << "robot_count: $fleet keeps the first two";
  EXPECT_EQ(s.robots[1].name, "R2");
  EXPECT_DOUBLE_EQ(s.robots[0].battery, 80.0);
  ASSERT_EQ(s.missions.size(), 1u);
  EXPECT_DOUBLE_EQ(s.missions[0].deadline, 90.0) << "the default choice 'relaxed' sets deadline";
  EXPECT_FALSE(s.missions[0].emergency);
  EXPECT_EQ(s.auction.allocator, "joint");
  ASSERT_EQ(s.parameters.size(), 7u);
  EXPECT_EQ(s.parameters[0].decl.name, "fleet") << "declaration order";
  EXPECT_EQ(s.parameters[0].decl.help, "robots used");
  EXPECT_FALSE(s.parameters[0].from_command_line);
}

TEST(Parameters, SettingsOverrideDefaultsAndChoicesSetTheirParameters) {
  const Scenario s = load_scenario(params, {{"fleet", "3"}, {"start_battery", "55.5"}, {"rounds", "4"},
                                            {"emergency", "true"}, {"pace", "tight"}, {"allocator", "contract_net"}});
  EXPECT_EQ(s.robots.size(), 3u);
  EXPECT_DOUBLE_EQ(s.robots[2].battery, 55.5);
  ASSERT_EQ(s.missions.size(), 4u);
  EXPECT_EQ(s.missions[3].id, "M04");
  EXPECT_DOUBLE_EQ(s.missions[0].deadline, 30.0);
  EXPECT_TRUE(s.missions[0].emergency);
  EXPECT_EQ(s.auction.allocator, "contract_net");
  EXPECT_EQ(value_of(s, "deadline"), "30");
  EXPECT_TRUE(s.parameters[0].from_command_line);
}

TEST(Parameters, TheCommandLineWinsOverAChoice) {
  const Scenario s = load_scenario(params, {{"pace", "tight"}, {"deadline", "45"}});
  EXPECT_DOUBLE_EQ(s.missions[0].deadline, 45.0);
}

TEST(Parameters, ReferencesMatchOnTheirParameters) {
  const Scenario two = load_scenario(params);
  const auto* r = matching_reference(two.references, two.parameters);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->source, "another");
  const Scenario three_tight = load_scenario(params, {{"fleet", "3"}, {"pace", "tight"}});
  r = matching_reference(three_tight.references, three_tight.parameters);
  ASSERT_NE(r, nullptr);
  EXPECT_DOUBLE_EQ(r->makespan_s, 12.5);
  const Scenario three = load_scenario(params, {{"fleet", "3"}});
  EXPECT_EQ(matching_reference(three.references, three.parameters), nullptr);
}

TEST(Parameters, AnUnknownSettingNamesTheDeclaredOnes) {
  const auto e = error_loading(params, {{"flet", "3"}});
  EXPECT_EQ(e.entry(), "parameters");
  EXPECT_THAT(e.message(), HasSubstr("--set flet=3: unknown parameter 'flet' (declared: fleet, start_battery, rounds"));
}

TEST(Parameters, IllTypedSettingsNameTheParameterAndItsLine) {
  auto e = error_loading(params, {{"fleet", "two"}});
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.entry(), "parameters.fleet");
  EXPECT_EQ(e.message(), "--set fleet=two: expected an int, got 'two'");
  e = error_loading(params, {{"fleet", "2.5"}});
  EXPECT_EQ(e.message(), "--set fleet=2.5: expected an int, got '2.5'");
  e = error_loading(params, {{"start_battery", "lots"}});
  EXPECT_EQ(e.message(), "--set start_battery=lots: expected a number, got 'lots'");
  e = error_loading(params, {{"emergency", "yes please"}});
  EXPECT_EQ(e.message(), "--set emergency=yes please: expected true or false, got 'yes please'");
  e = error_loading(params, {{"pace", "frantic"}});
  EXPECT_EQ(e.message(), "--set pace=frantic: expected one of relaxed, tight, got 'frantic'");
  e = error_loading(params, {{"fleet", "4"}});
  EXPECT_EQ(e.message(), "--set fleet=4: must be <= 3 (got 4)");
  e = error_loading(params, {{"start_battery", "-1"}});
  EXPECT_EQ(e.message(), "--set start_battery=-1: must be >= 0 (got -1)");
}

TEST(Parameters, AnUndeclaredReferenceNamesItsValue) {
  const auto e = error_loading(fixtures + "undeclared_parameter.yaml");
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(e.entry(), "robots[0].battery");
  EXPECT_EQ(e.message(), "unknown parameter '$batery' (declared: battery)");
}

TEST(Parameters, ASubstitutedValueIsCheckedWhereItIsUsed) {
  DeclarationFile file("  b: {type: number, default: 150}\nrobot_count: 1");
  // No range on the parameter: run.max_time's own check catches it.
  std::ofstream(file.path(), std::ios::app) << "run: {max_time: $b}\n";
  const Scenario s = load_scenario(file.path(), {{"b", "12"}});
  EXPECT_DOUBLE_EQ(s.max_time, 12.0);
  const auto e = error_loading(file.path(), {{"b", "-3"}});
  EXPECT_EQ(e.entry(), "run.max_time");
  EXPECT_EQ(e.message(), "must be between 0.001 and 1000000 (got -3)");
}

TEST(Parameters, BadDeclarationsAreNamed) {
  struct Case {
    const char* declaration;
    const char* entry;
    const char* message;
  };
  const Case cases[] = {
    {"  n: {type: integer, default: 1}", "parameters.n.type",
     "unknown parameter type 'integer' (known: int, number, bool, string, choice)"},
    {"  n: {type: int}", "parameters.n", "missing required key 'default'"},
    {"  n: {type: int, default: 9, max: 5}", "parameters.n.default", "must be <= 5 (got 9)"},
    {"  n: {type: string, default: x, min: 1}", "parameters.n.min", "only an int or a number has a min"},
    {"  n: {type: choice, default: a}", "parameters.n", "a choice needs its options"},
    {"  n: {type: choice, default: c, options: [a, b]}", "parameters.n.default", "expected one of a, b, got 'c'"},
    {"  n: {type: choice, default: a, options: {a: {m: 1}}}", "parameters.n.options.a.m",
     "sets 'm', which is not a declared parameter"},
    {"  n: {type: choice, default: a, options: {a: {m: x}}}\n  m: {type: int, default: 1}", "parameters.n.options.a.m",
     "parameter 'm': expected an int, got 'x'"},
    {"  n: {type: int, default: 1, colour: red}", "parameters.n.colour",
     "unknown key (expected one of: type, default, min, max, options, help)"},
    {"  2n: {type: int, default: 1}", "parameters.2n",
     "a parameter name is letters, digits and '_', not starting with a digit"},
  };
  for (const auto& c : cases) {
    DeclarationFile file(c.declaration);
    const auto e = error_loading(file.path());
    EXPECT_EQ(e.entry(), c.entry) << c.declaration;
    EXPECT_EQ(e.message(), c.message) << c.declaration;
    EXPECT_GT(e.line(), 1) << c.declaration;
  }
}

TEST(Parameters, RobotCountMustFitTheList) {
  DeclarationFile file("  n: {type: int, default: 1}\nrobot_count: $n");
  EXPECT_EQ(load_scenario(file.path()).robots.size(), 1u);
  const auto e = error_loading(file.path(), {{"n", "2"}});
  EXPECT_EQ(e.entry(), "robot_count");
  EXPECT_EQ(e.message(), "must be between 1 and the 1 robots listed (got 2)");
}

TEST(Parameters, ParseSetting) {
  EXPECT_EQ(parse_setting("robots=4"), (std::pair<std::string, std::string>{"robots", "4"}));
  EXPECT_EQ(parse_setting("name=a=b"), (std::pair<std::string, std::string>{"name", "a=b"}));
  EXPECT_THROW(parse_setting("robots"), std::invalid_argument);
  EXPECT_THROW(parse_setting("=4"), std::invalid_argument);
}

TEST(Parameters, TheShippedScenariosDeclareTheThesisConfigurations) {
  const std::string scenarios = std::string{HEMURO_SOURCE_DIR} + "/scenarios/";
  Scenario h = load_scenario(scenarios + "hospital.yaml");
  EXPECT_EQ(h.robots.size(), 2u);
  EXPECT_EQ(h.missions.size(), 8u);
  EXPECT_DOUBLE_EQ(h.missions[0].deadline, 160.0) << "the original code's deadlines by default";
  EXPECT_DOUBLE_EQ(h.models.at("rosbot2").motion.max_speed, 0.5);
  h = load_scenario(scenarios + "hospital.yaml",
                    {{"robots", "4"}, {"rounds", "4"}, {"deadlines", "table9"}, {"speeds", "thesis_average"}});
  ASSERT_EQ(h.robots.size(), 4u);
  EXPECT_EQ(h.robots[2].name, "Athena");
  EXPECT_EQ(h.robots[3].name, "Zeus");
  EXPECT_DOUBLE_EQ(h.robots[3].battery, 60.0);
  EXPECT_EQ(h.missions.size(), 32u);
  EXPECT_DOUBLE_EQ(h.missions[0].deadline, 50.0) << "Table 9: inspections 50 s";
  EXPECT_DOUBLE_EQ(h.missions[2].deadline, 100.0) << "Table 9: deliveries 100 s";
  EXPECT_DOUBLE_EQ(h.models.at("rosbot2").motion.max_speed, 0.2) << "a model's motion set by the scenario";
  EXPECT_DOUBLE_EQ(h.models.at("p3dx").motion.max_speed, 0.2);
  const auto* ref = matching_reference(h.references, h.parameters);
  ASSERT_NE(ref, nullptr);
  EXPECT_EQ(ref->source, "thesis Table 14 #6");
  const Scenario ugv = load_scenario(scenarios + "warehouse_ugv.yaml", {{"allocator", "contract_net"}});
  EXPECT_EQ(ugv.auction.allocator, "contract_net") << "warehouse.yaml's parameters, inherited";
  EXPECT_EQ(matching_reference(ugv.references, ugv.parameters)->source, "thesis Table 15 #2");
}

TEST(Parameters, AModelsMotionOverrideIsChecked) {
  DeclarationFile file("  s: {type: number, default: 0.3}");
  std::string text;
  {
    std::ifstream in(file.path());
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string models = "models: [" + std::string{HEMURO_SOURCE_DIR} + "/models/generic_ugv.yaml]";
  const std::string with = "models: [{file: " + std::string{HEMURO_SOURCE_DIR} + "/models/generic_ugv.yaml, motion: {max_speed: $s, max_sped: 1}}]";
  text.replace(text.find(models), models.size(), with);
  std::ofstream(file.path()) << text;
  const auto e = error_loading(file.path());
  EXPECT_EQ(e.entry(), "models[0].motion.max_sped");
  EXPECT_THAT(e.message(), HasSubstr("unknown key (expected one of: max_speed, max_accel, max_yaw_rate)"));
}
