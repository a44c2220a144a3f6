#pragma once
// A YAML node with the file it came from and its path in the document, so
// that every accessor can fail with a ConfigError that names both.

#include "config/config_error.hpp"

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hemuro::config {

// A number as messages show it: 0.001, 36000, 1e-09.
std::string show_number(double v);

class Entry {
public:
  Entry(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  // Parses `file` (throws ConfigError for a missing file or malformed YAML).
  static Entry load_file(const std::string& file);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const { return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0; }
  const YAML::Node& node() const { return node_; }

  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  // Map access: `at` requires the key, `find` does not.
  Entry at(const std::string& key) const;
  std::optional<Entry> find(const std::string& key) const;
  bool has(const std::string& key) const { return find(key).has_value(); }
  // Fails on a key outside `allowed` (catches typos such as "deadlin").
  void only_keys(std::initializer_list<const char*> allowed) const;
  // Map members in file order.
  std::vector<std::pair<std::string, Entry>> members() const;
  // Sequence items.
  std::vector<Entry> items() const;

  std::string as_string() const;
  double as_double() const;
  long long as_int() const;
  bool as_bool() const;
  std::vector<std::string> as_strings() const; // a sequence of strings, or one string
  std::vector<double> as_doubles() const;

  // Typed lookups with defaults for optional keys.
  double get(const std::string& key, double fallback) const;
  std::string get(const std::string& key, const std::string& fallback) const;
  std::string get(const std::string& key, const char* fallback) const { return get(key, std::string{fallback}); }
  bool get_bool(const std::string& key, bool fallback) const;

  // A number that must lie in [lo, hi]; fails naming the bounds.
  double in_range(double lo, double hi) const;
  double positive() const;
  double non_negative() const;
  // Simulated seconds (limits.hpp): a duration in [min_duration, max_seconds], an instant in [0, max_seconds].
  double duration() const;
  double instant() const;
  // A name of a robot, station, spot, model or mission: printable UTF-8 of at most max_name_bytes.
  std::string name() const;

private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

} // namespace hemuro::config
