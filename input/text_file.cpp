#include "input/text_file.hpp"

#include "input/input_error.hpp"

#include <fstream>

namespace hemuro::input {

namespace fs = std::filesystem;

namespace {

const char* what_it_is(fs::file_type type) {
  switch (type) {
  case fs::file_type::directory: return "a directory";
  case fs::file_type::character: return "a character device";
  case fs::file_type::block: return "a block device";
  case fs::file_type::fifo: return "a pipe (FIFO)";
  case fs::file_type::socket: return "a socket";
  default: return "not a regular file";
  }
}

std::string too_big(std::uintmax_t size, std::uintmax_t max_bytes, bool at_least) {
  return std::string{"is "} + (at_least ? "more than " : "") + std::to_string(size) +
         " bytes; the limit is " + std::to_string(max_bytes) + " bytes";
}

} // namespace

std::string read_text_file(const fs::path& file, std::uintmax_t max_bytes) {
  const std::string name = file.string();
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (status.type() == fs::file_type::not_found) throw InputError(name, 0, "no such file");
  if (ec) throw InputError(name, 0, "cannot be read: " + ec.message());
  if (status.type() != fs::file_type::regular)
    throw InputError(name, 0, std::string{"is "} + what_it_is(status.type()) + ", not a file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw InputError(name, 0, "cannot be read: " + ec.message());
  if (size > max_bytes) throw InputError(name, 0, too_big(size, max_bytes, false));

  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, 0, "cannot be opened for reading");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw InputError(name, 0, too_big(max_bytes, max_bytes, true));  // it grew
  }
  if (in.bad()) throw InputError(name, 0, "cannot be read (an I/O error)");
  return text;
}

std::size_t invalid_utf8_at(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length;
    char32_t code, min;
    if ((c & 0xE0) == 0xC0) length = 2, code = c & 0x1F, min = 0x80;
    else if ((c & 0xF0) == 0xE0) length = 3, code = c & 0x0F, min = 0x800;
    else if ((c & 0xF8) == 0xF0) length = 4, code = c & 0x07, min = 0x10000;
    else return i;
    if (i + length > n) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return i;
      code = (code << 6) | (s[i + k] & 0x3F);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += length;
  }
  return std::string_view::npos;
}

std::string printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_bytes) return out + "...";
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) {
      static const char hex[] = "0123456789ABCDEF";
      out += {'\\', 'x', hex[c >> 4], hex[c & 15]};
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

} // namespace hemuro::input
