#pragma once
// Faults of whole nodes, for tests and campaigns of distributed runs (`--node-fault`):
//   kill NODE at T          SIGKILL to the node's process at simulated time T [s]
//   stop NODE at T [for D]  SIGSTOP (frozen: its sockets stay open, it answers nothing), and SIGCONT
//                           after D seconds when given (it then finds itself cut off: it was declared lost)
//   cut NODE at T [for D]   a network partition between the node and the world node at T, healed after
//                           D seconds when given: the launcher's relay (cluster/relay.hpp) stops moving
//                           the bytes of the node's connections, both ways, keeping them open
// The world node's hub sends the signals, and only to a node that joined with the process id of a
// process started by the same launcher as the world node (a sibling: `hemuro run --nodes N`), never to
// a pid a peer merely claims. Cuts are made by that launcher, on the same clock (the origin the world
// node writes to its port file); the hub traces and times them as it does its signals.

#include <string>
#include <vector>

namespace hemuro::cluster {

struct NodeFault {
  enum class Kind { kill, stop, cut } kind = Kind::kill;
  std::string node;
  double at = 0.0;        // [s] simulated
  double duration = 0.0;  // [s] stop and cut only; 0: until the run ends
  std::string text;       // as given
};

// Throws std::invalid_argument: "--node-fault 'explode node1 at 3': unknown node fault 'explode' (kill, stop, cut)".
NodeFault parse_node_fault(const std::string& text);

// kill, stop, stop-for, cut, cut-for (with a duration): the kinds node chaos counts.
std::string kind_name(const NodeFault& fault);

} // namespace hemuro::cluster
