#pragma once
// Logging (thesis 4.1.7.1 and 4.2.1). Agents never print: they send LogLine
// to the logger, which stamps the simulated arrival time and writes
// `[12.3456 s][Agent] text` to events.log and `[Agent] text` to the terminal.
// What happens to missions and charging goes to the run's recorder as history
// (protocols/trace.hpp), not through the logger: a logger may crash and lose
// lines, the history may not.
//
//   any agent --LogLine--> logger     one-way only: nobody waits for the logger

#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::proto {

struct LogLine {
  std::string agent;
  std::string text;
};

using Logger = caf::typed_actor<caf::reacts_to<LogLine>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, LogLine& x) {
  return f(caf::meta::type_name("LogLine"), x.agent, x.text);
}

} // namespace hemuro::proto
