#include "config/yaml_entry.hpp"

#include "config/limits.hpp"

#include "input/input_error.hpp"
#include "input/text_file.hpp"
#include "input/yaml_file.hpp"

#include <cmath>
#include <cstdio>

namespace hemuro::config {

std::string show_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

namespace {

std::string show(double v) { return show_number(v); }

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + input::printable(n.Scalar()) + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

} // namespace

Entry Entry::load_file(const std::string& file) {
  YAML::Node root;
  try {
    root = input::load_yaml_file(file);
  } catch (const input::InputError& e) {
    throw ConfigError(e.file(), e.line(), e.entry(), e.message());
  }
  if (!root.IsMap()) throw ConfigError(file, 0, "", "expected a YAML map at the top level, found " + describe(root));
  return Entry{root, file, ""};
}

void Entry::fail(const std::string& message) const { throw ConfigError(file_, line(), path_, message); }

Entry Entry::at(const std::string& key) const {
  auto found = find(key);
  if (!found) fail("missing required key '" + key + "'");
  return *found;
}

std::optional<Entry> Entry::find(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map, found " + describe(node_));
  YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return Entry{child, file_, path_.empty() ? key : path_ + "." + key};
}

void Entry::only_keys(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map, found " + describe(node_));
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string known;
      for (const char* a : allowed) known += std::string{known.empty() ? "" : ", "} + a;
      Entry{kv.first, file_, path_.empty() ? key : path_ + "." + key}.fail("unknown key (expected one of: " + known + ")");
    }
  }
}

std::vector<std::pair<std::string, Entry>> Entry::members() const {
  if (!node_.IsMap()) fail("expected a map, found " + describe(node_));
  std::vector<std::pair<std::string, Entry>> out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    out.emplace_back(key, Entry{kv.second, file_, path_.empty() ? key : path_ + "." + key});
  }
  return out;
}

std::vector<Entry> Entry::items() const {
  if (!node_.IsSequence()) fail("expected a list, found " + describe(node_));
  std::vector<Entry> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  return out;
}

std::string Entry::as_string() const {
  if (!node_.IsScalar()) fail("expected a text value, found " + describe(node_));
  return node_.Scalar();
}

double Entry::as_double() const {
  if (!node_.IsScalar()) fail("expected a number, found " + describe(node_));
  try {
    double v = node_.as<double>();
    if (!std::isfinite(v)) fail("expected a finite number, found " + describe(node_));
    return v;
  } catch (const YAML::Exception&) {
    fail("expected a number, found " + describe(node_));
  }
}

long long Entry::as_int() const {
  if (!node_.IsScalar()) fail("expected an integer, found " + describe(node_));
  try {
    return node_.as<long long>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, found " + describe(node_));
  }
}

bool Entry::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false, found " + describe(node_));
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, found " + describe(node_));
  }
}

std::vector<std::string> Entry::as_strings() const {
  if (node_.IsScalar()) return {node_.Scalar()};
  std::vector<std::string> out;
  for (const auto& item : items()) out.push_back(item.as_string());
  return out;
}

std::vector<double> Entry::as_doubles() const {
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.as_double());
  return out;
}

double Entry::get(const std::string& key, double fallback) const {
  auto e = find(key);
  return e ? e->as_double() : fallback;
}

std::string Entry::get(const std::string& key, const std::string& fallback) const {
  auto e = find(key);
  return e ? e->as_string() : fallback;
}

bool Entry::get_bool(const std::string& key, bool fallback) const {
  auto e = find(key);
  return e ? e->as_bool() : fallback;
}

double Entry::in_range(double lo, double hi) const {
  const double v = as_double();
  if (v < lo || v > hi) fail("must be between " + show(lo) + " and " + show(hi) + " (got " + show(v) + ")");
  return v;
}

double Entry::positive() const {
  const double v = as_double();
  if (!(v > 0)) fail("must be > 0 (got " + show(v) + ")");
  return v;
}

double Entry::non_negative() const {
  const double v = as_double();
  if (v < 0) fail("must be >= 0 (got " + show(v) + ")");
  return v;
}

double Entry::duration() const { return in_range(limits::min_duration, limits::max_seconds); }

double Entry::instant() const { return in_range(0, limits::max_seconds); }

std::string Entry::name() const {
  const std::string text = as_string();
  if (text.empty()) fail("a name must not be empty");
  if (text.size() > limits::max_name_bytes)
    fail("a name is at most " + std::to_string(limits::max_name_bytes) + " bytes (got " + std::to_string(text.size()) + ")");
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) < 0xA0;  // U+0080..U+009F
    if (c < 0x20 || c == 0x7F || c1) fail("a name must be printable text (it holds a control character)");
  }
  return text;
}

} // namespace hemuro::config
