#include "input/yaml_file.hpp"

#include "input/input_error.hpp"
#include "input/machine_memory.hpp"
#include "input/text_file.hpp"
#include "input/yaml_guard.hpp"

#include <algorithm>
#include <cstdio>

namespace hemuro::input {

namespace {

// Line and column (1-based) of a byte offset.
std::pair<int, std::size_t> position_of(const std::string& text, std::size_t offset) {
  const auto before = text.begin() + static_cast<std::ptrdiff_t>(offset);
  const int line = 1 + static_cast<int>(std::count(text.begin(), before, '\n'));
  const std::size_t line_start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t column = offset - (line_start == std::string::npos || offset == 0 ? 0 : line_start + 1) + 1;
  return {line, column};
}

// YAML is text: no control characters other than tab and line breaks (a NUL or a UTF-16 byte order
// mark would also make the parser read the file as UTF-16 or UTF-32). Values must be UTF-8: the guard
// checks each, naming its entry.
void check_text(const std::string& text, const std::string& file) {
  if (text.rfind("\xFF\xFE", 0) == 0 || text.rfind("\xFE\xFF", 0) == 0)
    throw InputError(file, 1, "starts with a UTF-16 byte order mark: a YAML file here is UTF-8 text");
  const auto control = std::find_if(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7F;
  });
  if (control == text.end()) return;
  const auto [line, column] = position_of(text, static_cast<std::size_t>(control - text.begin()));
  char code[8];
  std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(*control));
  throw InputError(file, line, std::string{"holds a control character ("} + code + ") at column " + std::to_string(column));
}

// The limits with the memory this process may use filled in, and what bounds it, for messages.
struct Sized {
  YamlLimits limits;
  std::string why;  // "" when max_bytes was given
};

Sized sized(const YamlLimits& given) {
  Sized out{given, ""};
  if (out.limits.memory == 0) {
    const MachineMemory m = machine_memory();
    out.limits.memory = m.limit ? m.limit : ~std::uint64_t{0};
    out.why = m.limited_by;
  }
  if (out.limits.max_bytes == 0) {
    out.limits.max_bytes = out.limits.memory / 4;
    out.why = "a quarter of the " + show_bytes(static_cast<double>(out.limits.memory)) + " this process may use" +
              (out.why.empty() ? "" : ": " + out.why);
  } else {
    out.why.clear();
  }
  return out;
}

YAML::Node load_checked(const std::string& text, const std::string& file, const Sized& s) {
  if (text.size() > s.limits.max_bytes)
    throw InputError(file, 0, "is " + std::to_string(text.size()) + " bytes; the limit is " +
                                std::to_string(s.limits.max_bytes) + " bytes" + (s.why.empty() ? "" : " (" + s.why + ")"));
  check_text(text, file);
  check_yaml_events(text, file, s.limits);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "not valid YAML: " + e.msg);
  }
}

} // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& file, const YamlLimits& limits) {
  return load_checked(text, file, sized(limits));
}

YAML::Node load_yaml_file(const std::filesystem::path& file, const YamlLimits& limits) {
  const Sized s = sized(limits);
  std::string text;
  try {
    text = read_text_file(file, s.limits.max_bytes);
  } catch (const InputError& e) {
    if (s.why.empty() || e.message().find("; the limit is") == std::string::npos) throw;
    throw InputError(e.file(), e.line(), e.message() + " (" + s.why + ")");
  }
  return load_checked(text, file.string(), s);
}

} // namespace hemuro::input
