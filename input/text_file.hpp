#pragma once
// Reading a whole file that may be hostile, within a size limit.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace hemuro::input {

// The file's bytes. Throws InputError naming the file when it does not exist ("no such file"), is a
// directory, a device or anything else than a regular file, cannot be read, or holds more than
// `max_bytes` (checked before reading, and again while reading).
std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

// The offset of the first byte that does not start a valid UTF-8 sequence (overlong forms,
// surrogates and code points past U+10FFFF are invalid), or std::string_view::npos.
std::size_t invalid_utf8_at(std::string_view text);

// `text` as it may appear in a message: control characters as \xNN (so that a hostile value cannot
// drive the terminal), cut after `max_bytes` with "...".
std::string printable(std::string_view text, std::size_t max_bytes = 80);

} // namespace hemuro::input
