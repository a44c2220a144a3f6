#pragma once
// While alive, collects what urdfdom prints through console_bridge, instead of letting it reach
// stderr, so that loaders can put it into their errors and warnings. The console is process-wide: a
// capture holds a global lock for its lifetime. (libsdformat's console: sdf_output.hpp.)

#include <memory>
#include <string>
#include <vector>

namespace hemuro::physics {

struct CapturedMessage {
  bool error = false; // false: warning or information
  std::string text;   // without colour codes and source-location prefixes
};

// The errors among `messages`.
std::vector<std::string> errors_of(const std::vector<CapturedMessage>& messages);

class LibraryOutputCapture {
public:
  LibraryOutputCapture();
  ~LibraryOutputCapture();
  LibraryOutputCapture(const LibraryOutputCapture&) = delete;
  LibraryOutputCapture& operator=(const LibraryOutputCapture&) = delete;

  // Everything console_bridge printed so far, in order.
  std::vector<CapturedMessage> messages() const;
  std::vector<std::string> errors() const { return errors_of(messages()); }

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace hemuro::physics
