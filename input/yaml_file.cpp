#include "input/yaml_file.hpp"

#include "input/input_error.hpp"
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

} // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& file, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(file, 0, "is " + std::to_string(text.size()) + " bytes; the limit is " +
                                std::to_string(limits.max_bytes) + " bytes");
  check_text(text, file);
  check_yaml_events(text, file, limits);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "not valid YAML: " + e.msg);
  }
}

YAML::Node load_yaml_file(const std::filesystem::path& file, const YamlLimits& limits) {
  return load_yaml_text(read_text_file(file, limits.max_bytes), file.string(), limits);
}

} // namespace hemuro::input
