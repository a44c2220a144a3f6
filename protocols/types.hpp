#pragma once
// Data that several conversations share, with the inspect overloads that let
// CAF serialize it. Everything here is a plain value: no pointers, no
// process-local handles, so that any message can cross a network.

#include "planning/category.hpp"
#include "planning/decomposition.hpp"
#include "planning/mission.hpp"
#include "planning/position.hpp"
#include "planning/robot_status.hpp"

#include <caf/meta/type_name.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::planning {

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Position& x) {
  return f(caf::meta::type_name("Position"), x.x, x.y, x.z);
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Goal& x) {
  return f(caf::meta::type_name("Goal"), x.name, x.position);
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MissionOffer& x) {
  return f(caf::meta::type_name("MissionOffer"), x.mission, x.task, x.goals, x.deadline, x.categories, x.models);
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MissionSpec& x) {
  return f(caf::meta::type_name("MissionSpec"), x.offer, x.offer_at, x.assign, x.emergency, x.expires_at);
}

} // namespace hemuro::planning

namespace hemuro::proto {

using planning::Category;
using planning::FailureReason;
using planning::Goal;
using planning::MissionOffer;
using planning::MissionSpec;
using planning::Position;
using planning::to_string;

using planning::RobotStatus;

} // namespace hemuro::proto
