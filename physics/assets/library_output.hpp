#pragma once
// While alive, collects what urdfdom (through console_bridge) and libsdformat
// (through sdf::Console) print, instead of letting it reach stderr, so that
// loaders can put it into their errors and warnings. Both consoles are
// process-wide: a capture holds a global lock for its lifetime.

#include <memory>
#include <string>
#include <vector>

namespace hemuro::physics {

struct CapturedMessage {
  bool error = false; // false: warning or information
  std::string text;   // without colour codes and source-location prefixes
};

class LibraryOutputCapture {
public:
  LibraryOutputCapture();
  ~LibraryOutputCapture();
  LibraryOutputCapture(const LibraryOutputCapture&) = delete;
  LibraryOutputCapture& operator=(const LibraryOutputCapture&) = delete;

  // Everything printed so far: console_bridge's messages, then sdformat's, each in order.
  std::vector<CapturedMessage> messages() const;
  std::vector<std::string> errors() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace hemuro::physics
