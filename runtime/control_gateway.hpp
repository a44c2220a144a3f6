#pragma once
// Carries a RunControl's waiting requests into a run's actor system, each by a
// short-lived actor that speaks the protocols (protocols/intake.hpp,
// directory.hpp, trace.hpp) and fulfils the request's promise. Call it from the
// thread that drives the run (DriveOptions::between_steps).

#include "actors/environment.hpp"
#include "runtime/run_control.hpp"

#include <caf/actor_system.hpp>

#include <string>
#include <vector>

namespace hemuro::runtime {

// `owners`: the run's mission owners, whom a listing asks.
void carry_requests(caf::actor_system& sys, const actors::Environment& env, const std::vector<std::string>& owners,
                    RunControl& control);

} // namespace hemuro::runtime
