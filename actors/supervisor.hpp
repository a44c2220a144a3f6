#pragma once
// Supervisor (Erlang/OTP's, on CAF links): starts its children, restarts them
// when they end abnormally, and gives up when they crash too often.
//   receives: exit messages of its children (linked, trapped); InjectFault, routed by name to the
//             child it names, or down to the child supervisors; its restart timer; start_deferred_atom,
//             which starts the children held back (ChildSpec::deferred), once; release_atom, which starts
//             the standbys released since (ChildSpec::standby) and passes on to the child supervisors
//   sends:    InjectFault or a kill to the child a fault targets; traces of downs and restarts
//   strategy: one_for_one restarts the child that ended; all_for_one ends the others too and
//             restarts all of them (for children that share state)
//   intensity: more than `intensity` restarts within `period` seconds and the supervisor ends itself
//             abnormally, so that its own supervisor decides (OTP's default is 1 restart in 5 s; a
//             robot's bad day lasts longer, so ours are scenario-sized)
//   permanent faults: a child that ends with a PermanentFault (a journal whose header no restart can
//             read) is not restarted: the supervisor says why, once, and gives up at once with the same
//             fault, and so does every supervisor above it, up to the root (the run ends: the message
//             is the scenario's actor_down reason)
//   ends:     every child, when it is told to end (they are linked)

#include "actors/actor_base.hpp"

#include <caf/atom.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hemuro::actors {

enum class Strategy : std::uint8_t { one_for_one, all_for_one };

// permanent: restarted after any exit but a shutdown; temporary: never restarted.
enum class Restart : std::uint8_t { permanent, temporary };

struct ChildSpec {
  std::string name;                       // as the history names it: "Thor", "CStation1/owner", "directory"
  Restart restart = Restart::permanent;
  bool supervisor = false;                // faults are routed through it to its own children
  // Spawns the child; `incarnation` counts its starts (0 = first). It is linked by the supervisor.
  std::function<caf::actor(caf::actor_system& sys, std::uint32_t incarnation)> start;
  bool deferred = false;                  // started only when the supervisor is told (start_deferred_atom): a
                                          // world node's owners, once every node's robots are in the directory
  // Non-null: a standby, held back while it is true (the child runs on another node). Whoever clears
  // it sends release_atom to the tree; from then on the child is started, and restarted, as any other
  // (a supervisor restarted later starts it too: the flag is shared with every copy of the spec).
  std::shared_ptr<const std::atomic<bool>> standby = nullptr;
};

struct SupervisorSpec {
  std::string name;                       // e.g. "fleet"
  Strategy strategy = Strategy::one_for_one;
  int intensity = 3;                      // restarts allowed ...
  double period = 60.0;                   // ... within this many seconds
  double restart_delay = 1.0;             // [s] before a child is started again
  std::vector<ChildSpec> children;
};

using start_deferred_atom = caf::atom_constant<caf::atom("startdefer")>;
using release_atom = caf::atom_constant<caf::atom("release")>;

using Supervisor = caf::typed_actor<caf::reacts_to<proto::InjectFault>, caf::reacts_to<start_deferred_atom>,
                                    caf::reacts_to<release_atom>>;

Supervisor spawn_supervisor(caf::actor_system& sys, Environment env, SupervisorSpec spec);

// The exit reason of a supervisor that gave up.
inline constexpr std::string_view gave_up = "supervisor gave up";

// A fault that no restart can mend: thrown by an actor (its exit reason then says "permanent fault: ...").
class PermanentFault : public std::runtime_error {
public:
  explicit PermanentFault(const std::string& why);
};

// The fault's text when `reason` is a permanent fault's exit reason; empty otherwise.
std::string permanent_fault(const caf::error& reason);

} // namespace hemuro::actors
