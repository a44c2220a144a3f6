#include "physics/assets/library_output.hpp"

#include <console_bridge/console.h>

#include <mutex>

namespace hemuro::physics {

namespace {

std::mutex& capture_mutex() {
  static std::mutex mutex;
  return mutex;
}

class Collector : public console_bridge::OutputHandler {
public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    messages.push_back({level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR, text});
  }
  std::vector<CapturedMessage> messages;
};

} // namespace

std::vector<std::string> errors_of(const std::vector<CapturedMessage>& messages) {
  std::vector<std::string> out;
  for (const auto& m : messages)
    if (m.error) out.push_back(m.text);
  return out;
}

struct LibraryOutputCapture::State {
  std::unique_lock<std::mutex> lock{capture_mutex()};
  Collector collector;
};

LibraryOutputCapture::LibraryOutputCapture() : state_(std::make_unique<State>()) {
  console_bridge::useOutputHandler(&state_->collector);
}

LibraryOutputCapture::~LibraryOutputCapture() { console_bridge::restorePreviousOutputHandler(); }

std::vector<CapturedMessage> LibraryOutputCapture::messages() const { return state_->collector.messages; }

} // namespace hemuro::physics
