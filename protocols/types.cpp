#include "protocols/types.hpp"

#include "protocols/faults.hpp"

namespace hemuro::proto {

std::string_view to_string(FaultKind k) {
  switch (k) {
    case FaultKind::crash: return "crash";
    case FaultKind::kill: return "kill";
    case FaultKind::mute: return "mute";
  }
  return "?";
}

} // namespace hemuro::proto
