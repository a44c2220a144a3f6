#include "physics/assets/importer_guard.hpp"

#include "physics/load_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace hemuro::physics {
namespace {

// ---- PLY ---------------------------------------------------------------------------------------

enum class Encoding { ascii, little_endian, big_endian };

struct ScalarType {
  std::size_t bytes = 0;
  bool is_float = false;
  bool is_signed = false;
};

std::optional<ScalarType> scalar_type(std::string_view name) {
  if (name == "char" || name == "int8") return ScalarType{1, false, true};
  if (name == "uchar" || name == "uint8") return ScalarType{1, false, false};
  if (name == "short" || name == "int16") return ScalarType{2, false, true};
  if (name == "ushort" || name == "uint16") return ScalarType{2, false, false};
  if (name == "int" || name == "int32") return ScalarType{4, false, true};
  if (name == "uint" || name == "uint32") return ScalarType{4, false, false};
  if (name == "float" || name == "float32") return ScalarType{4, true, true};
  if (name == "double" || name == "float64") return ScalarType{8, true, true};
  return std::nullopt;
}

struct Property {
  std::string name;
  ScalarType value;
  std::optional<ScalarType> list_count; // set for a list property
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::size_t header_line = 0;
  std::vector<Property> properties;
};

bool is_index_property(const Element& element, const Property& property) {
  return element.name == "face" && (property.name == "vertex_indices" || property.name == "vertex_index");
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t' || line[at] == '\r')) ++at;
    std::size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    if (end > at) out.push_back(line.substr(at, end - at));
    at = end;
  }
  return out;
}

class PlyReader {
public:
  PlyReader(const std::string& file, std::string_view bytes, std::size_t max_elements)
    : file_(file), bytes_(bytes), max_elements_(max_elements) {}

  void check() {
    read_header();
    if (encoding_ == Encoding::ascii) {
      read_ascii_body();
    } else {
      read_binary_body();
    }
  }

private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw LoadError(file_, line > 0 ? fmt::format("line {}", line) : std::string{}, "PLY: " + what);
  }

  // The next line without its end; false at the end of the file.
  bool next_line(std::string_view& line) {
    if (at_ >= bytes_.size()) return false;
    const std::size_t end = bytes_.find('\n', at_);
    const std::size_t stop = end == std::string_view::npos ? bytes_.size() : end;
    line = bytes_.substr(at_, stop - at_);
    at_ = end == std::string_view::npos ? bytes_.size() : end + 1;
    ++line_;
    return true;
  }

  void read_header() {
    constexpr std::size_t max_header_bytes = 64 * 1024;
    std::string_view line;
    if (!next_line(line) || words(line) != std::vector<std::string_view>{"ply"}) fail(1, "the file does not start with 'ply'");
    bool format_seen = false;
    for (;;) {
      if (at_ > max_header_bytes) fail(line_, fmt::format("no 'end_header' in the first {} bytes", max_header_bytes));
      if (!next_line(line)) fail(line_, "the header ends without 'end_header'");
      for (const char c : line)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || static_cast<unsigned char>(c) > 0x7e)
          fail(line_, fmt::format("the header holds a byte that is not printable ASCII (0x{:02x})",
                                  static_cast<unsigned char>(c)));
      const auto w = words(line);
      if (w.empty()) continue;
      if (w[0] == "comment" || w[0] == "obj_info") continue;
      if (w[0] == "end_header") {
        if (!format_seen) fail(line_, "'end_header' before any 'format' line");
        return;
      }
      if (w[0] == "format") {
        if (format_seen) fail(line_, "a second 'format' line");
        if (w.size() != 3 || w[2] != "1.0") fail(line_, "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
        if (w[1] == "ascii") encoding_ = Encoding::ascii;
        else if (w[1] == "binary_little_endian") encoding_ = Encoding::little_endian;
        else if (w[1] == "binary_big_endian") encoding_ = Encoding::big_endian;
        else fail(line_, fmt::format("unknown format '{}'", w[1]));
        format_seen = true;
        continue;
      }
      if (w[0] == "element") {
        if (w.size() != 3) fail(line_, "expected 'element <name> <count>'");
        std::size_t count = 0;
        const auto [end, error] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
        if (error != std::errc{} || end != w[2].data() + w[2].size())
          fail(line_, fmt::format("element '{}' has a count '{}' that is not a whole number", w[1], w[2]));
        if (count > max_elements_)
          fail(line_, fmt::format("element '{}' declares {} instances, more than the limit of {}", w[1], count, max_elements_));
        elements_.push_back(Element{std::string{w[1]}, count, line_, {}});
        continue;
      }
      if (w[0] == "property") {
        if (elements_.empty()) fail(line_, "a 'property' before any 'element'");
        Property property;
        if (w.size() == 5 && w[1] == "list") {
          property.list_count = scalar_type(w[2]);
          const auto value = scalar_type(w[3]);
          if (!property.list_count || property.list_count->is_float || !value)
            fail(line_, "expected 'property list <integer type> <type> <name>'");
          property.value = *value;
          property.name = std::string{w[4]};
        } else if (w.size() == 3) {
          const auto value = scalar_type(w[1]);
          if (!value) fail(line_, fmt::format("unknown property type '{}'", w[1]));
          property.value = *value;
          property.name = std::string{w[2]};
        } else {
          fail(line_, "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
        }
        elements_.back().properties.push_back(std::move(property));
        continue;
      }
      fail(line_, fmt::format("unknown header keyword '{}'", w[0]));
    }
  }

  std::size_t vertex_count() const {
    for (const Element& element : elements_)
      if (element.name == "vertex") return element.count;
    return 0;
  }

  void check_value(double value, const Element& element, const Property& property, std::size_t instance,
                   std::size_t line) const {
    const std::string where = fmt::format("{} {} property '{}'", element.name, instance, property.name);
    if (!std::isfinite(value)) fail(line, where + " is not finite");
    if (is_index_property(element, property) && (value < 0 || value >= static_cast<double>(vertex_count())))
      fail(line, fmt::format("{}: vertex index {} is out of range (the file has {} vertices)", where, value, vertex_count()));
  }

  static bool parse_number(std::string_view word, bool integer, double& value) {
    if (word.empty()) return false;
    for (const char c : word) {
      const bool digit = c >= '0' && c <= '9';
      if (!digit && c != '-' && c != '+' && (integer || (c != '.' && c != 'e' && c != 'E'))) return false;
    }
    if (word.front() == '+') word.remove_prefix(1);
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    return error == std::errc{} && end == word.data() + word.size();
  }

  void read_ascii_body() {
    std::string_view line;
    for (const Element& element : elements_) {
      for (std::size_t i = 0; i < element.count; ++i) {
        if (!next_line(line))
          fail(line_, fmt::format("the file ends after {} of the {} '{}' instances declared on line {}", i,
                                  element.count, element.name, element.header_line));
        const auto w = words(line);
        std::size_t next = 0;
        auto take = [&](const Property& property, bool integer) {
          if (next >= w.size())
            fail(line_, fmt::format("{} {} ends before property '{}'", element.name, i, property.name));
          double value = 0;
          if (!parse_number(w[next], integer, value))
            fail(line_, fmt::format("{} {} property '{}': '{}' is not a{}", element.name, i, property.name,
                                    w[next], integer ? " whole number" : " number"));
          ++next;
          return value;
        };
        for (const Property& property : element.properties) {
          if (property.list_count) {
            const double count = take(property, true);
            if (count < 0 || count > 1024)
              fail(line_, fmt::format("{} {} property '{}' lists {} items (at most 1024)", element.name, i,
                                      property.name, count));
            for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
              check_value(take(property, !property.value.is_float), element, property, i, line_);
          } else {
            check_value(take(property, !property.value.is_float), element, property, i, line_);
          }
        }
        if (next != w.size())
          fail(line_, fmt::format("{} {} has {} values more than its properties", element.name, i, w.size() - next));
      }
    }
  }

  double read_binary(const ScalarType& type, const Element& element, std::size_t instance) {
    if (bytes_.size() - at_ < type.bytes)
      fail(0, fmt::format("the file ends inside {} {} (byte {})", element.name, instance, at_));
    std::uint64_t raw = 0;
    unsigned char buffer[8];
    std::memcpy(buffer, bytes_.data() + at_, type.bytes);
    at_ += type.bytes;
    const bool little = encoding_ == Encoding::little_endian;
    for (std::size_t b = 0; b < type.bytes; ++b)
      raw |= static_cast<std::uint64_t>(buffer[little ? b : type.bytes - 1 - b]) << (8 * b);
    if (type.is_float) return type.bytes == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw)))
                                              : std::bit_cast<double>(raw);
    if (!type.is_signed) return static_cast<double>(raw);
    const unsigned shift = 64 - 8 * static_cast<unsigned>(type.bytes);
    return static_cast<double>(static_cast<std::int64_t>(raw << shift) >> shift);
  }

  void read_binary_body() {
    for (const Element& element : elements_) {
      for (std::size_t i = 0; i < element.count; ++i) {
        for (const Property& property : element.properties) {
          if (property.list_count) {
            const double count = read_binary(*property.list_count, element, i);
            if (count < 0 || count > 1024)
              fail(0, fmt::format("{} {} property '{}' lists {} items (at most 1024)", element.name, i, property.name, count));
            for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
              check_value(read_binary(property.value, element, i), element, property, i, 0);
          } else {
            check_value(read_binary(property.value, element, i), element, property, i, 0);
          }
        }
      }
    }
  }

  const std::string& file_;
  std::string_view bytes_;
  std::size_t max_elements_;
  std::size_t at_ = 0;
  std::size_t line_ = 0;
  Encoding encoding_ = Encoding::ascii;
  std::vector<Element> elements_;
};

// ---- Collada -----------------------------------------------------------------------------------

std::size_t line_of(std::string_view text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.' || c == ':';
}

} // namespace

void check_ply(const std::string& file, std::string_view bytes, std::size_t max_elements) {
  PlyReader(file, bytes, max_elements).check();
}

void check_collada_arrays(const std::string& file, std::string_view xml) {
  struct Array {
    std::string_view name;
    bool floats;
  };
  static constexpr Array arrays[] = {{"p", false},         {"vcount", false}, {"v", false},
                                     {"h", false},         {"int_array", false}, {"float_array", true}};
  std::size_t at = 0;
  while ((at = xml.find('<', at)) != std::string_view::npos) {
    std::size_t name_end = at + 1;
    while (name_end < xml.size() && is_name_char(xml[name_end])) ++name_end;
    const std::string_view name = xml.substr(at + 1, name_end - at - 1);
    const Array* array = nullptr;
    for (const Array& candidate : arrays)
      if (candidate.name == name) array = &candidate;
    const std::size_t close = xml.find('>', name_end);
    if (array == nullptr || close == std::string_view::npos || xml[close - 1] == '/') {
      at = name_end;
      continue;
    }
    const std::size_t text_end = xml.find('<', close + 1);
    if (text_end == std::string_view::npos)
      throw LoadError(file, fmt::format("line {}", line_of(xml, at)), fmt::format("<{}> is never closed", name));
    for (std::size_t i = close + 1; i < text_end; ++i) {
      const char c = xml[i];
      const bool ok = (c >= '0' && c <= '9') || c == '-' || c == '+' || c == ' ' || c == '\n' || c == '\r' ||
                      c == '\t' || (array->floats && (c == '.' || c == 'e' || c == 'E'));
      if (!ok)
        throw LoadError(file, fmt::format("line {}", line_of(xml, i)),
                        fmt::format("<{}> holds '{}', which is not part of a{} number", name,
                                    std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c)
                                                                                : fmt::format("\\x{:02x}", static_cast<unsigned char>(c)),
                                    array->floats ? "" : " whole"));
    }
    at = text_end;
  }
}

} // namespace hemuro::physics
