#include "runtime/batch_manifest.hpp"

#include "runtime/outputs.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hemuro::runtime {

namespace {

using nlohmann::json;
constexpr int manifest_format = 1;

} // namespace

std::filesystem::path shard_dir(const std::filesystem::path& batch_dir, const Shard& shard) {
  return batch_dir / "shards" / shard_folder(shard);
}

void write_manifest(const std::filesystem::path& folder, const ShardManifest& m) {
  json j;
  j["format"] = manifest_format;
  j["kind"] = m.kind;
  j["version"] = m.version;
  j["sweep_digest"] = m.sweep_digest;
  j["shard"] = m.shard.index + 1;
  j["shards"] = m.shard.count;
  j["complete"] = m.complete;
  j["made"] = m.made;
  j["resumed"] = m.resumed;
  j["jobs"] = m.jobs;
  j["prepare_wall_s"] = m.prepare_wall_s;
  j["wall_s"] = m.wall_s;
  j["world_loads"] = m.world_loads;
  j["urdf_loads"] = m.urdf_loads;
  j["allocators"] = m.allocators;
  j["plan"] = json::array();
  for (const auto& p : m.plan) j["plan"].push_back({p.identity, p.folder, p.shard + 1});
  std::filesystem::create_directories(folder);
  write_output(folder / "shard.json", j.dump(1) + "\n");
}

ShardManifest read_manifest(const std::filesystem::path& folder) {
  const auto file = folder / "shard.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": no such file (not a shard of a batch)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    const json j = json::parse(text.str());
    if (j.at("format").get<int>() != manifest_format) throw std::runtime_error("unknown format");
    ShardManifest m;
    m.kind = j.at("kind").get<std::string>();
    m.version = j.at("version").get<std::string>();
    m.sweep_digest = j.at("sweep_digest").get<std::string>();
    const auto index = j.at("shard").get<std::size_t>(), count = j.at("shards").get<std::size_t>();
    if (index < 1 || index > count) throw std::runtime_error("shard " + std::to_string(index) + " of " + std::to_string(count));
    m.shard = {index - 1, count};
    m.complete = j.at("complete").get<bool>();
    m.made = j.at("made").get<std::size_t>();
    m.resumed = j.at("resumed").get<std::size_t>();
    m.jobs = j.at("jobs").get<unsigned>();
    m.prepare_wall_s = j.at("prepare_wall_s").get<double>();
    m.wall_s = j.at("wall_s").get<double>();
    m.world_loads = j.at("world_loads").get<std::size_t>();
    m.urdf_loads = j.at("urdf_loads").get<std::size_t>();
    m.allocators = j.at("allocators").get<std::vector<std::string>>();
    for (const auto& p : j.at("plan")) {
      const auto shard = p.at(2).get<std::size_t>();
      if (shard < 1 || shard > count) throw std::runtime_error("a run of shard " + std::to_string(shard));
      m.plan.push_back({p.at(0).get<std::string>(), p.at(1).get<std::string>(), shard - 1});
    }
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not a shard manifest (" + e.what() + ")");
  }
}

} // namespace hemuro::runtime
