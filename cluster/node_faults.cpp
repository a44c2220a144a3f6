#include "cluster/node_faults.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hemuro::cluster {

namespace {

double seconds(const std::string& option, const std::string& what, const std::string& word) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != word.size() || !std::isfinite(value) || value < 0 || value > 1e7)
    throw std::invalid_argument(option + ": " + what + " '" + word + "' is not a time in seconds from 0 to 1e7");
  return value;
}

} // namespace

NodeFault parse_node_fault(const std::string& text) {
  const std::string option = "--node-fault '" + text + "'";
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string word; in >> word;) w.push_back(word);
  const std::string expected = ": expected 'kill NODE at T', 'stop NODE at T [for D]' or 'cut NODE at T [for D]'";
  if (w.empty()) throw std::invalid_argument(option + expected);
  NodeFault f;
  f.text = text;
  if (w[0] == "kill") f.kind = NodeFault::Kind::kill;
  else if (w[0] == "stop") f.kind = NodeFault::Kind::stop;
  else if (w[0] == "cut") f.kind = NodeFault::Kind::cut;
  else throw std::invalid_argument(option + ": unknown node fault '" + w[0] + "' (kill, stop, cut)");
  const bool with_duration = w.size() == 6 && w[4] == "for" && f.kind != NodeFault::Kind::kill;
  if ((w.size() != 4 && !with_duration) || w[2] != "at") throw std::invalid_argument(option + expected);
  f.node = w[1];
  f.at = seconds(option, "the time", w[3]);
  if (with_duration) {
    f.duration = seconds(option, "the duration", w[5]);
    if (f.duration <= 0) throw std::invalid_argument(option + ": the duration must be > 0");
  }
  return f;
}

std::string kind_name(const NodeFault& fault) {
  switch (fault.kind) {
    case NodeFault::Kind::kill: return "kill";
    case NodeFault::Kind::stop: return fault.duration > 0 ? "stop-for" : "stop";
    case NodeFault::Kind::cut: return fault.duration > 0 ? "cut-for" : "cut";
  }
  return "kill";
}

} // namespace hemuro::cluster
