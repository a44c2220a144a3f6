// What the whole-run tests share: the shipped scenarios prepared once, faults from their text, run options
// for tests, and a verdict as text.
#pragma once

#include "config/fault_schedule.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace hemuro::test {

inline const std::string source = HEMURO_SOURCE_DIR;

// A scenario of scenarios/, prepared once for the test program.
inline const runtime::PreparedRun& shipped(const std::string& name) {
  static std::map<std::string, runtime::PreparedRun> prepared;
  auto it = prepared.find(name);
  if (it == prepared.end()) it = prepared.emplace(name, runtime::prepare_run(source + "/scenarios/" + name + ".yaml")).first;
  return it->second;
}

inline config::FaultSpec fault(const std::string& text) {
  auto f = config::parse_fault(text);
  if (auto* why = std::get_if<std::string>(&f)) ADD_FAILURE() << *why;
  return std::get<config::FaultSpec>(f);
}

// Options of a test run: its faults, no fsync.
inline runtime::RunOptions test_options(const std::vector<std::string>& faults = {}) {
  runtime::RunOptions o;
  for (const auto& f : faults) o.faults.faults.push_back(fault(f));
  o.journal_sync = false;
  return o;
}

inline std::string verdict(const runtime::RunResult& r) {
  std::string out;
  for (const auto& v : r.summary.verdict.violations) out += v.invariant + ": " + v.detail + "\n";
  return out;
}

} // namespace hemuro::test
