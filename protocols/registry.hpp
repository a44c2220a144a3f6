#pragma once
// Registers every message type of every conversation with an actor system,
// so that all of them can be serialized (for the network and for tests).

namespace caf {
class actor_system_config;
}

namespace hemuro::proto {

void register_protocols(caf::actor_system_config& cfg);

} // namespace hemuro::proto
