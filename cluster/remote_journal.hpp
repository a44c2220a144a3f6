#pragma once
// The journals of the mission owners a node other than the world node hosts: kept on the world node,
// through its hub (protocols/cluster.hpp: JournalAppend, JournalRead), under the node's lease. Every
// append waits for the hub's answer, so an owner acts only on what the world node holds (written
// through to its operating system, and on its disk for the records that must be synced). A refusal
// (the lease ended: the node was declared lost; or the world node is gone) throws
// storage::JournalError, which ends the owner as a full disk would.

#include "protocols/cluster.hpp"
#include "storage/journal.hpp"

#include <caf/actor_system.hpp>

#include <chrono>
#include <memory>

namespace hemuro::cluster {

struct RemoteJournalOptions {
  std::uint64_t lease = 0;
  std::chrono::milliseconds timeout{3000};  // for each answer: past it, the world node is taken as gone
};

std::shared_ptr<storage::JournalStore> remote_journals(caf::actor_system& sys, proto::NodeHub hub,
                                                       RemoteJournalOptions options);

} // namespace hemuro::cluster
