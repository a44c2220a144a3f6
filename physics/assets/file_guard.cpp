#include "physics/assets/file_guard.hpp"

#include "input/text_file.hpp"
#include "physics/load_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

std::uintmax_t check_file(const fs::path& file, std::uintmax_t max_bytes, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw LoadError(file.string(), "", what + " file does not exist");
  if (!fs::is_regular_file(file, ec)) throw LoadError(file.string(), "", what + " path is not a regular file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw LoadError(file.string(), "", what + " file cannot be read: " + ec.message());
  if (size > max_bytes)
    throw LoadError(file.string(), "",
                    fmt::format("{} file is {} bytes, more than the limit of {} bytes", what, size, max_bytes));
  if (!std::ifstream(file, std::ios::binary).good()) throw LoadError(file.string(), "", what + " file cannot be read");
  return size;
}

std::string read_text_file(const fs::path& file, std::uintmax_t max_bytes, const std::string& what) {
  check_file(file, max_bytes, what);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw LoadError(file.string(), "", what + " file cannot be read");
  return text.str();
}

void check_xml_depth(const std::string& text, const fs::path& file, std::size_t max_depth) {
  std::size_t depth = 0, line = 1, i = 0;
  const std::size_t n = text.size();
  auto skip_past = [&](const char* end) {
    const std::size_t found = text.find(end, i);
    const std::size_t stop = found == std::string::npos ? n : found + std::char_traits<char>::length(end);
    for (; i < stop; ++i)
      if (text[i] == '\n') ++line;
  };
  while (i < n) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c != '<') {
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      skip_past("-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      skip_past("]]>");
    } else if (i + 1 < n && (text[i + 1] == '?' || text[i + 1] == '!')) {
      skip_past(">");
    } else if (i + 1 < n && text[i + 1] == '/') {
      if (depth > 0) --depth;
      skip_past(">");
    } else {
      // A start tag: find its end outside quoted attribute values.
      char quote = 0;
      ++i;
      for (; i < n; ++i) {
        const char t = text[i];
        if (t == '\n') ++line;
        if (quote) {
          if (t == quote) quote = 0;
        } else if (t == '"' || t == '\'') {
          quote = t;
        } else if (t == '>') {
          break;
        }
      }
      const bool self_closing = i < n && i > 0 && text[i - 1] == '/';
      ++i;
      if (!self_closing && ++depth > max_depth)
        throw LoadError(file.string(), fmt::format("XML line {}", line),
                        fmt::format("elements nest more than {} deep (the limit)", max_depth));
    }
  }
}

void check_utf8_xml(const std::string& text, const fs::path& file) {
  const std::size_t at = input::invalid_utf8_at(text);
  if (at == std::string::npos) return;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  throw LoadError(file.string(), fmt::format("XML line {}", line),
                  fmt::format("byte {} is not UTF-8 text (XML assets are read as UTF-8)", at));
}

std::string read_xml_file(const fs::path& file, const AssetLimits& limits, const std::string& what) {
  std::string text = read_text_file(file, limits.max_xml_bytes, what);
  check_xml_depth(text, file, limits.max_xml_depth);
  check_utf8_xml(text, file);
  return text;
}

std::string nested_mesh_error(const LoadError& error) {
  return "mesh '" + error.file() + "': " + (error.element().empty() ? "" : error.element() + ": ") + error.message();
}

} // namespace hemuro::physics
