#include "runtime/batch_identity.hpp"

#include "config/config_error.hpp"
#include "config/yaml_entry.hpp"
#include "physics/world_cache.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#ifndef HEMURO_VERSION
#define HEMURO_VERSION "unknown"
#endif

namespace hemuro::runtime {

namespace {

namespace fs = std::filesystem;

std::string hex(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string bytes_of(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw config::ConfigError(file, 0, "", "cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

std::string hemuro_version() { return HEMURO_VERSION; }

std::string scenario_files_digest(const std::string& scenario_file) {
  std::string all;
  std::set<std::string> seen;
  for (std::string file = scenario_file; !file.empty() && seen.insert(fs::weakly_canonical(file).string()).second;) {
    const std::string bytes = bytes_of(file);
    all += hex(physics::content_hash(bytes));
    // The loader has checked the file (limits, the cycle); here only where it extends is needed.
    const auto base = config::Entry::load_file(file).find("extends");
    if (!base) break;
    fs::path next = base->as_string();
    if (next.is_relative()) next = fs::path(file).parent_path() / next;
    file = next.lexically_normal().string();
  }
  return hex(physics::content_hash(all));
}

std::string run_identity(const BatchRun& run, const std::string& files_digest) {
  std::string key = hemuro_version() + '\0' + files_digest;
  for (const auto& [name, value] : run.settings) key += '\0' + name + '=' + value;
  key += '\0' + (run.seed ? std::to_string(*run.seed) : std::string{"the scenario's seed"});
  return hex(physics::content_hash(key));
}

std::vector<std::string> run_identities(const std::vector<BatchRun>& plan) {
  std::map<std::string, std::string> digests;
  std::vector<std::string> out;
  out.reserve(plan.size());
  for (const auto& run : plan) {
    auto it = digests.find(run.scenario_file);
    if (it == digests.end()) it = digests.emplace(run.scenario_file, scenario_files_digest(run.scenario_file)).first;
    out.push_back(run_identity(run, it->second));
  }
  return out;
}

std::string sweep_digest(const std::vector<std::string>& identities) {
  std::string all = hemuro_version();
  for (const auto& id : identities) all += '\0' + id;
  return hex(physics::content_hash(all));
}

} // namespace hemuro::runtime
