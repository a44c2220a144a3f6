#pragma once
// The bookkeeping both backends share: status transitions, odometer, airborne
// time and the command timeout.

#include "physics/world.hpp"

#include <string>

namespace hemuro::physics {

inline void begin_motion(RobotState& state) {
  state.motion.phase = MotionPhase::active;
  state.motion.failure.clear();
  state.motion.distance = 0.0;
  state.motion.elapsed = 0.0;
}

inline void finish_motion(RobotState& state, MotionPhase phase, std::string failure = {}) {
  state.motion.phase = phase;
  state.motion.failure = std::move(failure);
}

inline bool motion_active(const RobotState& state) { return state.motion.phase == MotionPhase::active; }

// After a step of dt seconds that moved the robot from `previous` to state.pose.position.
inline void account_step(RobotState& state, const Vec3& previous, bool was_airborne, double dt) {
  const double travelled = (state.pose.position - previous).norm();
  state.odometer += travelled;
  state.motion.distance += travelled;
  state.motion.elapsed += dt;
  if (was_airborne || state.airborne) state.airborne_time += dt;
  state.velocity = dt > 0.0 ? Vec3((state.pose.position - previous) / dt) : Vec3::Zero();
}

// Fails an active command that has run past its timeout; true when it did.
inline bool enforce_timeout(RobotState& state, double timeout) {
  if (!motion_active(state) || !(state.motion.elapsed > timeout)) return false;
  finish_motion(state, MotionPhase::failed, "timeout");
  return true;
}

} // namespace hemuro::physics
