#pragma once
// Option values parsed strictly: the whole text must be the value, and a UsageError says which
// option and what is wrong (CLI11's own conversions accept "-1" for an unsigned seed and say "stod").

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hemuro::cli {

class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// An integer in [0, 2^64 - 1], in decimal.
std::uint64_t parse_seed(const std::string& text);

// A finite factor > 0; "" (the option without a value) is 1.
double parse_realtime(const std::string& text);

// The largest --realtime factor for a world stepped at `rate_hz`: the world steps on timers of
// 1 / (rate_hz * factor) wall seconds, each advancing the world by 1 / rate_hz, so below about half
// a millisecond per step the world falls behind the wall clock and every motion times out.
double max_realtime(double rate_hz);

// The candidate nearest `word` by edits (insert, delete, replace, swap two neighbours; ties: the first),
// when at most 2 edits away or the start of `word` or of a candidate; "" when none is.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

// "unknown subcommand 'rn' (did you mean 'run'?)", or with the list of subcommands when none is near.
std::string unknown_subcommand(const std::string& word, const std::vector<std::string>& subcommands);

} // namespace hemuro::cli
