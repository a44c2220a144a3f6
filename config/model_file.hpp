#pragma once
// Robot model files (models/*.yaml; schema in docs/scenario-format.md): the
// model's category, motion, battery, atomic tasks and decomposable tasks.

#include "planning/robot_model.hpp"

#include <string>

namespace hemuro::config {

// Loads and checks a model file: every decomposition passes the consistency
// check. Throws ConfigError naming the file and the entry.
planning::RobotModel load_robot_model(const std::string& file);

} // namespace hemuro::config
