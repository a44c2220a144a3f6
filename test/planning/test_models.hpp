#pragma once
// Small robot models built in code for the planning tests, with the numbers
// of the reference note (generic robot, Clover).

#include "planning/robot_model.hpp"

namespace hemuro::planning::fixtures {

inline AtomicTaskSpec timed(std::string name, double cost, double duration) {
  AtomicTaskSpec s;
  s.name = std::move(name);
  s.action = ActionKind::timed;
  s.cost = cost;
  s.duration = duration;
  return s;
}

inline AtomicTaskSpec motion(std::string name, ActionKind action, double cost_per_m, double speed) {
  AtomicTaskSpec s;
  s.name = std::move(name);
  s.action = action;
  s.cost_per_m = cost_per_m;
  s.estimate_speed = speed;
  return s;
}

inline void add(RobotModel& m, AtomicTaskSpec s) { m.atomic_tasks[s.name] = std::move(s); }
inline void add_task(RobotModel& m, std::string task, std::vector<std::string> steps) {
  m.tasks[task] = DecompositionSpec{task, std::move(steps)};
}

inline RobotModel generic_robot() {
  RobotModel m;
  m.name = "generic_ugv";
  m.category = Category::ugv;
  m.battery.charge_rate = 10.0;
  add(m, motion("goTo", ActionKind::drive, 0.39683, 1.0));
  add(m, timed("pickUp", 1, 2));
  add(m, timed("dropOff", 1, 2));
  add(m, timed("measureTemperature", 1, 1));
  add(m, timed("takePicture", 1, 1));
  AtomicTaskSpec charge;
  charge.name = "chargeBattery";
  charge.action = ActionKind::charge;
  add(m, charge);
  add_task(m, "deliverSmallSample", {"goTo", "pickUp", "goTo", "dropOff"});
  add_task(m, "inspectPlace", {"goTo", "takePicture"});
  add_task(m, "measureTemperature", {"goTo", "measureTemperature"});
  add_task(m, "lowBattery", {"goTo", "chargeBattery"});
  return m;
}

inline RobotModel clover() {
  RobotModel m;
  m.name = "clover";
  m.category = Category::uav;
  m.motion.cruise_altitude = 1.5;
  m.battery.airborne_drain = 100.0 / 300.0;
  m.battery.charge_rate = 3.57;
  auto arm = timed("arm", 1, 1);
  arm.action = ActionKind::arm;
  auto disarm = timed("disarm", 1, 1);
  disarm.action = ActionKind::disarm;
  auto land = timed("land", 1, 3);
  land.action = ActionKind::land;
  AtomicTaskSpec take_off;
  take_off.name = "takeOff";
  take_off.action = ActionKind::take_off;
  take_off.cost_per_m = 1.0;
  take_off.duration = 10;
  take_off.altitude = 2.0;
  add(m, arm);
  add(m, disarm);
  add(m, land);
  add(m, take_off);
  add(m, motion("goTo", ActionKind::fly, 0.0, 0.8));
  add(m, motion("goToBasis", ActionKind::fly_home, 0.0, 0.8));
  add(m, timed("takePicture", 1, 1));
  add_task(m, "checkPosition", {"arm", "takeOff", "goTo", "goToBasis", "land"});
  std::vector<std::string> inspect{"arm", "takeOff"};
  for (int i = 0; i < 5; ++i) {
    inspect.push_back("goTo");
    inspect.push_back("takePicture");
  }
  inspect.push_back("goToBasis");
  inspect.push_back("land");
  add_task(m, "inspectArea", inspect);
  return m;
}

} // namespace hemuro::planning::fixtures
