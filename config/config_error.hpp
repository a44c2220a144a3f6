#pragma once
// The error of every scenario or model file problem: the file, the entry (a
// path such as "missions[2].deadline") and what is wrong, plus the line.

#include <stdexcept>
#include <string>

namespace hemuro::config {

class ConfigError : public std::runtime_error {
public:
  ConfigError(std::string file, int line, std::string entry, std::string message)
    : std::runtime_error(render(file, line, entry, message)),
      file_(std::move(file)), line_(line), entry_(std::move(entry)), message_(std::move(message)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }  // 1-based; 0 when unknown
  const std::string& entry() const noexcept { return entry_; }
  const std::string& message() const noexcept { return message_; }

private:
  static std::string render(const std::string& file, int line, const std::string& entry, const std::string& message) {
    std::string out = file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
    if (!entry.empty()) out += entry + ": ";
    return out + message;
  }

  std::string file_;
  int line_;
  std::string entry_;
  std::string message_;
};

} // namespace hemuro::config
