#include "config/parameters.hpp"

#include "config/yaml_entry.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

namespace hemuro::config {

namespace {

bool is_name_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }

bool is_name(const std::string& s) {
  if (s.empty() || !is_name_start(s[0])) return false;
  for (char c : s)
    if (!is_name_char(c)) return false;
  return true;
}

std::optional<ParameterType> parse_type(const std::string& text) {
  if (text == "int") return ParameterType::integer;
  if (text == "number") return ParameterType::number;
  if (text == "bool") return ParameterType::boolean;
  if (text == "string") return ParameterType::text;
  if (text == "choice") return ParameterType::choice;
  return std::nullopt;
}

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return v;
}

using Checked = CheckedValue;

Checked check_value(const ParameterDecl& decl, const std::string& text) {
  const auto range_error = [&](double v) -> std::string {
    if (decl.min && v < *decl.min) return "must be >= " + show(*decl.min) + " (got " + text + ")";
    if (decl.max && v > *decl.max) return "must be <= " + show(*decl.max) + " (got " + text + ")";
    return "";
  };
  switch (decl.type) {
  case ParameterType::integer: {
    const auto v = parse_integer(text);
    if (!v) return {"", "expected an int, got '" + text + "'"};
    return {std::to_string(*v), range_error(static_cast<double>(*v))};
  }
  case ParameterType::number: {
    const auto v = parse_number(text);
    if (!v) return {"", "expected a number, got '" + text + "'"};
    return {text, range_error(*v)};
  }
  case ParameterType::boolean:
    if (text == "true" || text == "false") return {text, ""};
    return {"", "expected true or false, got '" + text + "'"};
  case ParameterType::choice:
    for (const auto& o : decl.options)
      if (o == text) return {text, ""};
    return {"", "expected one of " + joined(decl.options) + ", got '" + text + "'"};
  case ParameterType::text:
    return {text, ""};
  }
  return {text, ""};
}

ParameterDecl read_one(const std::string& name, const Entry& e) {
  if (!is_name(name)) e.fail("a parameter name is letters, digits and '_', not starting with a digit");
  e.only_keys({"type", "default", "min", "max", "options", "help"});
  ParameterDecl d;
  d.name = name;
  d.file = e.file();
  d.line = e.line();
  const Entry type = e.at("type");
  const auto t = parse_type(type.as_string());
  if (!t) type.fail("unknown parameter type '" + type.as_string() + "' (known: int, number, bool, string, choice)");
  d.type = *t;
  d.help = e.get("help", "");
  const bool numeric = d.type == ParameterType::integer || d.type == ParameterType::number;
  for (const char* bound : {"min", "max"})
    if (auto b = e.find(bound)) {
      if (!numeric) b->fail(std::string{"only an int or a number has a "} + bound);
      (std::string{bound} == "min" ? d.min : d.max) = b->as_double();
    }
  if (d.min && d.max && *d.min > *d.max) e.at("max").fail("must be >= min");
  if (auto opts = e.find("options")) {
    if (d.type != ParameterType::choice) opts->fail("only a choice has options");
    if (opts->is_map()) {
      for (const auto& [option, sets] : opts->members()) {
        d.options.push_back(option);
        auto& assigned = d.sets[option];
        if (sets.node().IsNull()) continue;
        for (const auto& [target, value] : sets.members()) assigned[target] = value.as_string();
      }
    } else {
      d.options = opts->as_strings();
    }
    std::set<std::string> seen;
    for (const auto& o : d.options)
      if (!seen.insert(o).second) opts->fail("option '" + o + "' is listed twice");
    if (d.options.empty()) opts->fail("a choice needs at least one option");
  } else if (d.type == ParameterType::choice) {
    e.fail("a choice needs its options");
  }
  const Entry def = e.at("default");
  const Checked c = check_value(d, def.as_string());
  if (!c.error.empty()) def.fail(c.error);
  d.default_value = c.value;
  return d;
}

// Every parameter a choice's options set is declared, is not a choice, takes
// the value given, and no two choices set the same parameter.
void check_choice_sets(const Entry& section, const std::vector<ParameterDecl>& declared) {
  std::map<std::string, std::string> setter;
  for (const auto& d : declared) {
    for (const auto& [option, sets] : d.sets) {
      const Entry where = section.at(d.name).at("options").at(option);
      for (const auto& [target, value] : sets) {
        const ParameterDecl* t = nullptr;
        for (const auto& other : declared)
          if (other.name == target) t = &other;
        if (!t) where.at(target).fail("sets '" + target + "', which is not a declared parameter");
        if (t->type == ParameterType::choice) where.at(target).fail("a choice cannot set another choice ('" + target + "')");
        const Checked c = check_value(*t, value);
        if (!c.error.empty()) where.at(target).fail("parameter '" + target + "': " + c.error);
        auto [it, fresh] = setter.emplace(target, d.name);
        if (!fresh && it->second != d.name)
          where.at(target).fail("'" + target + "' is already set by the choice '" + it->second + "'");
      }
    }
  }
}

} // namespace

std::string_view to_string(ParameterType type) {
  switch (type) {
  case ParameterType::integer: return "int";
  case ParameterType::number: return "number";
  case ParameterType::boolean: return "bool";
  case ParameterType::text: return "string";
  case ParameterType::choice: return "choice";
  }
  return "?";
}

std::vector<ParameterDecl> read_parameters(const Entry& section) {
  std::vector<ParameterDecl> declared;
  for (const auto& [name, e] : section.members()) declared.push_back(read_one(name, e));
  check_choice_sets(section, declared);
  return declared;
}

std::vector<Parameter> resolve_parameters(const std::vector<ParameterDecl>& declared, const ParameterSettings& settings,
                                          const std::string& scenario_file) {
  std::vector<std::string> names;
  for (const auto& d : declared) names.push_back(d.name);
  for (const auto& [name, value] : settings) {
    bool known = false;
    for (const auto& d : declared) known = known || d.name == name;
    if (!known)
      throw ConfigError(scenario_file, 0, "parameters",
                        "--set " + name + "=" + value + ": unknown parameter '" + name + "' (declared: " +
                          (names.empty() ? "none" : joined(names)) + ")");
  }
  std::vector<Parameter> out;
  for (const auto& d : declared) {
    Parameter p{d, d.default_value, false};
    if (auto it = settings.find(d.name); it != settings.end()) {
      const Checked c = check_value(d, it->second);
      if (!c.error.empty())
        throw ConfigError(d.file, d.line, "parameters." + d.name, "--set " + d.name + "=" + it->second + ": " + c.error);
      p.value = c.value;
      p.from_command_line = true;
    }
    out.push_back(std::move(p));
  }
  // What the chosen options set, unless the command line set it.
  for (const auto& chooser : out) {
    if (chooser.decl.type != ParameterType::choice) continue;
    auto sets = chooser.decl.sets.find(chooser.value);
    if (sets == chooser.decl.sets.end()) continue;
    for (auto& p : out)
      if (auto v = sets->second.find(p.decl.name); v != sets->second.end() && !p.from_command_line)
        p.value = check_value(p.decl, v->second).value;
  }
  return out;
}

namespace {

// Calls `on_name(name, position)` for each `$name` of `text` ($$ is a literal $); fails at `entry`
// where a $ starts no name.
template <class OnName>
void each_reference(const std::string& text, const Entry& entry, OnName on_name) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$') continue;
    if (i + 1 < text.size() && text[i + 1] == '$') {
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    while (end < text.size() && is_name_char(text[end])) ++end;
    const std::string name = text.substr(i + 1, end - i - 1);
    if (name.empty() || !is_name_start(name[0])) entry.fail("'$' starts a parameter name here (write '$$' for a '$')");
    on_name(name, i, end);
    i = end - 1;
  }
}

template <class OnScalar>
void each_scalar(const Entry& entry, OnScalar on_scalar) {
  const YAML::Node& node = entry.node();
  if (node.IsMap()) {
    for (const auto& [key, child] : entry.members()) each_scalar(child, on_scalar);
  } else if (node.IsSequence()) {
    for (const auto& item : entry.items()) each_scalar(item, on_scalar);
  } else if (node.IsScalar() && node.Scalar().find('$') != std::string::npos) {
    on_scalar(entry);
  }
}

} // namespace

void substitute_parameters(const Entry& entry, const std::vector<Parameter>& parameters, std::set<std::string>& used) {
  each_scalar(entry, [&](const Entry& scalar) {
    YAML::Node node = scalar.node();
    const std::string text = node.Scalar();
    const auto unescaped = [](const std::string& literal) {  // $$ is a literal $
      std::string out;
      for (std::size_t i = 0; i < literal.size(); ++i) {
        out += literal[i];
        if (literal[i] == '$' && i + 1 < literal.size() && literal[i + 1] == '$') ++i;
      }
      return out;
    };
    std::string out;
    std::size_t copied = 0;
    each_reference(text, scalar, [&](const std::string& name, std::size_t at, std::size_t end) {
      const Parameter* p = nullptr;
      for (const auto& candidate : parameters)
        if (candidate.decl.name == name) p = &candidate;
      if (!p) {
        std::vector<std::string> names;
        for (const auto& c : parameters) names.push_back(c.decl.name);
        scalar.fail("unknown parameter '$" + name + "' (declared: " + (names.empty() ? "none" : joined(names)) + ")");
      }
      out += unescaped(text.substr(copied, at - copied)) + p->value;
      copied = end;
      used.insert(name);
    });
    node = out + unescaped(text.substr(copied));
  });
}

void substitute_parameters(const Entry& entry, const std::vector<Parameter>& parameters) {
  std::set<std::string> used;
  substitute_parameters(entry, parameters, used);
}

std::set<std::string> referenced_parameters(const Entry& entry) {
  std::set<std::string> names;
  each_scalar(entry, [&](const Entry& scalar) {
    each_reference(scalar.node().Scalar(), scalar, [&](const std::string& name, std::size_t, std::size_t) { names.insert(name); });
  });
  return names;
}

CheckedValue check_parameter_value(const ParameterDecl& decl, const std::string& text) { return check_value(decl, text); }

std::pair<std::string, std::string> parse_setting(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("'" + text + "': expected name=value");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

} // namespace hemuro::config
