#pragma once
// Faults of whole nodes, for tests and campaigns of distributed runs (`--node-fault`):
//   kill NODE at T          SIGKILL to the node's process at simulated time T [s]
//   stop NODE at T [for D]  SIGSTOP (frozen: its sockets stay open, it answers nothing), and SIGCONT
//                           after D seconds when given (it then finds itself cut off: it was declared lost)
// The world node's hub sends them, and only to a node that joined with the process id of a process
// started by the same launcher as the world node (a sibling: `hemuro run --nodes N`), never to a pid a
// peer merely claims.

#include <string>
#include <vector>

namespace hemuro::cluster {

struct NodeFault {
  enum class Kind { kill, stop } kind = Kind::kill;
  std::string node;
  double at = 0.0;        // [s] simulated
  double duration = 0.0;  // [s] stop only; 0: until the run ends
  std::string text;       // as given
};

// Throws std::invalid_argument: "--node-fault 'explode node1 at 3': unknown node fault 'explode' (kill, stop)".
NodeFault parse_node_fault(const std::string& text);

} // namespace hemuro::cluster
