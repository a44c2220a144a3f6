#include "runtime/shards.hpp"

#include "physics/world_cache.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <numeric>
#include <stdexcept>

namespace hemuro::runtime {

namespace {

// splitmix64's finaliser: the rendezvous scores of one key for different shards must not be correlated.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t key_hash(const BatchRun& run) {
  std::string key = std::filesystem::path(run.scenario_file).filename().string();
  for (const auto& [name, value] : run.settings) key += '\0' + name + '=' + value;
  key += '\0' + (run.seed ? std::to_string(*run.seed) : std::string{"scenario"});
  return physics::content_hash(key);
}

std::size_t parse_count(const std::string& part, const std::string& text) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), n);
  if (part.empty() || ec != std::errc{} || end != part.data() + part.size())
    throw std::invalid_argument("--shard " + text + ": expected I/N, two whole numbers (shard I of N)");
  return n;
}

} // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw std::invalid_argument("--shard " + text + ": expected I/N (shard I of N)");
  const auto i = parse_count(text.substr(0, slash), text), n = parse_count(text.substr(slash + 1), text);
  if (n < 1 || n > 10000) throw std::invalid_argument("--shard " + text + ": N must be 1 to 10000");
  if (i < 1 || i > n) throw std::invalid_argument("--shard " + text + ": I must be 1 to N");
  return {i - 1, n};
}

std::string shard_text(const Shard& s) { return std::to_string(s.index + 1) + "/" + std::to_string(s.count); }

std::string shard_folder(const Shard& s) { return std::to_string(s.index + 1) + "-of-" + std::to_string(s.count); }

std::vector<std::size_t> assign_shards(const std::vector<BatchRun>& plan, std::size_t count) {
  if (count == 0) throw std::invalid_argument("assign_shards: no shards");
  std::vector<std::uint64_t> keys(plan.size());
  double total = 0.0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    keys[i] = key_hash(plan[i]);
    total += plan[i].cost;
  }
  std::vector<std::size_t> order(plan.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (plan[a].cost != plan[b].cost) return plan[a].cost > plan[b].cost;
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  const double capacity = total / static_cast<double>(count) * (1 + 1e-12);
  std::vector<double> load(count, 0.0);
  std::vector<std::size_t> shard_of(plan.size());
  std::vector<std::pair<std::uint64_t, std::size_t>> ranks(count);
  for (const auto i : order) {
    for (std::size_t s = 0; s < count; ++s) ranks[s] = {mix(keys[i] ^ mix(s + 1)), s};
    std::sort(ranks.begin(), ranks.end(), std::greater<>{});
    std::size_t chosen = ranks.front().second;
    bool fits = false;
    for (const auto& [score, s] : ranks)
      if (load[s] + plan[i].cost <= capacity) {
        chosen = s, fits = true;
        break;
      }
    if (!fits)
      for (const auto& [score, s] : ranks)
        if (load[s] < load[chosen]) chosen = s;
    load[chosen] += plan[i].cost;
    shard_of[i] = chosen;
  }
  return shard_of;
}

} // namespace hemuro::runtime
