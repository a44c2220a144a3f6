#include "actors/scenario_tree.hpp"

#include "actors/directory.hpp"
#include "actors/service_front.hpp"

#include <caf/send.hpp>

namespace hemuro::actors {

namespace {

SupervisorSpec spec(std::string name, const Intensity& intensity, double delay) {
  SupervisorSpec s;
  s.name = std::move(name);
  s.intensity = intensity.restarts;
  s.period = intensity.period;
  s.restart_delay = delay;
  return s;
}

ChildSpec supervisor_child(Environment env, SupervisorSpec s) {
  const std::string name = s.name;
  return {name, Restart::permanent, true, [env, s](caf::actor_system& sys, std::uint32_t) {
            return caf::actor_cast<caf::actor>(spawn_supervisor(sys, env, s));
          }};
}

SupervisorSpec fleet_spec(Environment env, const std::vector<RobotAgentConfig>& robots, const SupervisionConfig& sv) {
  SupervisorSpec fleet = spec("fleet", sv.fleet, sv.restart_delay);
  for (const auto& r : robots)
    fleet.children.push_back({r.robot.name, Restart::permanent, false, [env, r](caf::actor_system& s, std::uint32_t) {
                                return caf::actor_cast<caf::actor>(spawn_robot_agent(s, env, r));
                              }});
  return fleet;
}

SupervisorSpec owners_spec(Environment env, const std::vector<OwnerConfig>& owners, const SupervisionConfig& sv) {
  SupervisorSpec spec_ = spec("owners", sv.owners, sv.restart_delay);
  for (const auto& o : owners) {
    ChildSpec child{owner_actor_name(o.name), Restart::permanent, false, [env, o](caf::actor_system& s, std::uint32_t) {
                      return caf::actor_cast<caf::actor>(spawn_mission_owner(s, env, o));
                    }};
    child.standby = o.standby;
    spec_.children.push_back(std::move(child));
  }
  return spec_;
}

SupervisorSpec stations_spec(Environment env, const std::vector<StationConfig>& stations, const SupervisionConfig& sv) {
  SupervisorSpec s = spec("stations", sv.stations, sv.restart_delay);
  for (const auto& st : stations) {
    ChildSpec child{st.name, Restart::permanent, false, [env, st](caf::actor_system& sys, std::uint32_t) {
                      return caf::actor_cast<caf::actor>(spawn_charging_station(sys, env, st));
                    }};
    child.standby = st.standby;
    s.children.push_back(std::move(child));
  }
  return s;
}

} // namespace

Supervisor spawn_station_supervisor(caf::actor_system& sys, Environment env, std::vector<StationConfig> stations,
                                    const SupervisionConfig& supervision) {
  return spawn_supervisor(sys, env, stations_spec(env, stations, supervision));
}

Supervisor spawn_owner_supervisor(caf::actor_system& sys, Environment env, std::vector<OwnerConfig> owners,
                                  const SupervisionConfig& supervision) {
  return spawn_supervisor(sys, env, owners_spec(env, owners, supervision));
}

Supervisor spawn_fleet_supervisor(caf::actor_system& sys, Environment env, std::vector<RobotAgentConfig> robots,
                                  const SupervisionConfig& supervision) {
  return spawn_supervisor(sys, env, fleet_spec(env, robots, supervision));
}

Supervisor spawn_scenario_supervisor(caf::actor_system& sys, Environment env, ScenarioTree tree) {
  const double delay = tree.supervision.restart_delay;

  SupervisorSpec services = spec("services", tree.supervision.services, delay);
  services.children.push_back({"directory", Restart::permanent, false,
                               [env, front = tree.directory_front](caf::actor_system& s, std::uint32_t) {
                                 auto h = caf::actor_cast<caf::actor>(spawn_directory(s, env));
                                 caf::anon_send(front, backend_atom::value, h);
                                 return h;
                               }});
  services.children.push_back({"logger", Restart::permanent, false,
                               [env, front = tree.logger_front, sinks = tree.sinks](caf::actor_system& s,
                                                                                    std::uint32_t incarnation) {
                                 auto h = caf::actor_cast<caf::actor>(spawn_logger(s, env, sinks));
                                 caf::anon_send(front, backend_atom::value, h);
                                 if (incarnation > 0)
                                   caf::anon_send(caf::actor_cast<proto::Logger>(h),
                                                  proto::LogLine{"Logger", "Restarted; lines sent while it was down are lost"});
                                 return h;
                               }});

  SupervisorSpec stations = stations_spec(env, tree.stations, tree.supervision);

  SupervisorSpec fleet = fleet_spec(env, tree.robots, tree.supervision);

  SupervisorSpec owners = owners_spec(env, tree.owners, tree.supervision);

  SupervisorSpec root = spec("scenario", tree.supervision.scenario, delay);
  root.children.push_back(supervisor_child(env, services));
  root.children.push_back(supervisor_child(env, stations));
  root.children.push_back(supervisor_child(env, fleet));
  root.children.push_back(supervisor_child(env, owners));
  root.children.back().deferred = tree.defer_owners;
  return spawn_supervisor(sys, env, root);
}

} // namespace hemuro::actors
