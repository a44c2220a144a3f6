#pragma once
// What is wrong with a file and where: the file, the line (1-based, 0 when unknown), the entry (the
// keys and [items] leading to the node, when the problem is at a node) and the problem. Readers in
// other layers catch it and rethrow their own error type.

#include <stdexcept>
#include <string>
#include <vector>

namespace hemuro::input {

class InputError : public std::runtime_error {
public:
  InputError(std::string file, int line, std::string message, std::vector<std::string> path = {})
    : std::runtime_error(render(file, line, path, message)), file_(std::move(file)), line_(line),
      message_(std::move(message)), path_(std::move(path)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& message() const noexcept { return message_; }
  // Map keys and list items ("[2]") from the top of the document; empty when not at a node.
  const std::vector<std::string>& path() const noexcept { return path_; }
  // The path as scenario files name entries: "missions[2].goals".
  std::string entry() const { return join(path_); }

  static std::string join(const std::vector<std::string>& path) {
    std::string out;
    for (const auto& p : path) out += (out.empty() || p.front() == '[' ? "" : ".") + p;
    return out;
  }

private:
  static std::string render(const std::string& file, int line, const std::vector<std::string>& path,
                            const std::string& message) {
    std::string out = file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
    if (!path.empty()) out += join(path) + ": ";
    return out + message;
  }

  std::string file_;
  int line_;
  std::string message_;
  std::vector<std::string> path_;
};

} // namespace hemuro::input
