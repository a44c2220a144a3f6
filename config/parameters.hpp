#pragma once
// Scenario parameters: a scenario's `parameters:` section declares named,
// typed values with defaults; `$name` in any value of the scenario is
// replaced by the parameter's value before the scenario is read
// (docs/scenario-format.md, "Parameters"). `hemuro run --set name=value` and
// `hemuro batch --sweep name=v1,v2` set them.
//
// A value comes from, in this order: the command line (--set), the option
// of a choice parameter that sets it, its default.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::config {

class Entry;

enum class ParameterType { integer, number, boolean, text, choice };

std::string_view to_string(ParameterType type);

struct ParameterDecl {
  std::string name;
  ParameterType type = ParameterType::text;
  std::string default_value;                          // canonical text, checked against the type
  std::optional<double> min, max;                     // integer, number
  std::vector<std::string> options;                   // choice: its options, in file order
  std::map<std::string, std::map<std::string, std::string>> sets; // choice: option -> parameter -> value
  std::string help;
  std::string file;                                   // where it was declared, for errors
  int line = 0;
};

// A parameter with the value a scenario was read with.
struct Parameter {
  ParameterDecl decl;
  std::string value;        // canonical text
  bool from_command_line = false;
  bool in_effect = true;    // some entry of the resolved scenario uses it, or a choice of it sets one that does
};

// --set name=value pairs.
using ParameterSettings = std::map<std::string, std::string>;

// Reads a `parameters:` section. Throws ConfigError naming the entry.
std::vector<ParameterDecl> read_parameters(const Entry& section);

// The value of every declared parameter, in declaration order. Throws
// ConfigError naming the scenario file, the parameter's line and the setting
// for an unknown name, a value of the wrong type or outside its range.
std::vector<Parameter> resolve_parameters(const std::vector<ParameterDecl>& declared, const ParameterSettings& settings,
                                          const std::string& scenario_file);

// Replaces every `$name` in the scalar values under `entry` (in place, keeping
// their lines); `$$` is a literal `$`. Throws ConfigError at the value for an
// undeclared name.
void substitute_parameters(const Entry& entry, const std::vector<Parameter>& parameters);
// The same, adding the names it replaced to `used`.
void substitute_parameters(const Entry& entry, const std::vector<Parameter>& parameters, std::set<std::string>& used);

// The parameter names that `$name` refers to in the scalar values under `entry`, which stays as it is.
std::set<std::string> referenced_parameters(const Entry& entry);

// The canonical text of `text` as a value of `decl` (error empty), or why it is not one.
struct CheckedValue {
  std::string value;
  std::string error;
};
CheckedValue check_parameter_value(const ParameterDecl& decl, const std::string& text);

// Parses `name=value`; throws std::invalid_argument naming the text otherwise.
std::pair<std::string, std::string> parse_setting(const std::string& text);

} // namespace hemuro::config
