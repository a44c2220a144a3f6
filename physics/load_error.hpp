#pragma once
// The one error type of every physics loader: which file, which element, what
// is wrong. Loaders throw it; the CLI prints what() and exits non-zero.

#include <stdexcept>
#include <string>

namespace hemuro::physics {

class LoadError : public std::runtime_error {
public:
  LoadError(std::string file, std::string element, std::string message)
    : std::runtime_error(file + ": " + (element.empty() ? "" : element + ": ") + message),
      file_(std::move(file)), element_(std::move(element)), message_(std::move(message)) {}

  const std::string& file() const noexcept { return file_; }
  const std::string& element() const noexcept { return element_; } // e.g. "link 'base' / collision 0"
  const std::string& message() const noexcept { return message_; }

private:
  std::string file_;
  std::string element_;
  std::string message_;
};

} // namespace hemuro::physics
