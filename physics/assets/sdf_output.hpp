#pragma once
// While alive, collects what libsdformat prints through sdf::Console, and what urdfdom prints
// through console_bridge (library_output.hpp), instead of letting it reach stderr, so that the world
// loader can put it into its errors and warnings. Process-wide, as LibraryOutputCapture.

#include "physics/assets/library_output.hpp"

#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace hemuro::physics {

class SdfOutputCapture {
public:
  SdfOutputCapture();
  ~SdfOutputCapture();
  SdfOutputCapture(const SdfOutputCapture&) = delete;
  SdfOutputCapture& operator=(const SdfOutputCapture&) = delete;

  // Everything printed so far: console_bridge's messages, then sdformat's, each in order.
  std::vector<CapturedMessage> messages() const;
  std::vector<std::string> errors() const { return errors_of(messages()); }

private:
  LibraryOutputCapture console_bridge_;  // first: it holds the lock
  std::ostringstream sdf_stream_;
  std::ostream* sdf_previous_ = nullptr;
};

} // namespace hemuro::physics
