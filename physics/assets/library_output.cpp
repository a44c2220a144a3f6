#include "physics/assets/library_output.hpp"

#include <console_bridge/console.h>
#include <sdf/Console.hh>

#include <iostream>
#include <mutex>
#include <regex>
#include <sstream>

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

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

// sdf::Console writes "<colour>Error [parser.cc:719]<reset> text"; a message may span lines.
std::vector<CapturedMessage> parse_sdf_console(const std::string& raw) {
  static const std::regex colour("\x1b\\[[0-9;]*m");
  static const std::regex prefix(R"(^(Error|Warning|Msg|Dbg) \[[^\]]*\] ?)");
  const std::string text = std::regex_replace(raw, colour, "");
  std::vector<CapturedMessage> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, prefix)) {
      out.push_back({m[1] == "Error", trim(m.suffix().str())});
    } else if (!trim(line).empty()) {
      if (out.empty()) out.push_back({false, ""});
      std::string& text = out.back().text;
      if (!text.empty()) text += ' ';
      text += trim(line);
    }
  }
  return out;
}

} // namespace

struct LibraryOutputCapture::State {
  std::unique_lock<std::mutex> lock{capture_mutex()};
  Collector collector;
  std::ostringstream sdf_stream;
  std::ostream* sdf_previous = nullptr;
};

LibraryOutputCapture::LibraryOutputCapture() : state_(std::make_unique<State>()) {
  console_bridge::useOutputHandler(&state_->collector);
  auto& stream = sdf::Console::Instance()->GetMsgStream();
  state_->sdf_previous = stream.GetStream();
  stream.SetStream(&state_->sdf_stream);
}

LibraryOutputCapture::~LibraryOutputCapture() {
  sdf::Console::Instance()->GetMsgStream().SetStream(state_->sdf_previous);
  console_bridge::restorePreviousOutputHandler();
}

std::vector<CapturedMessage> LibraryOutputCapture::messages() const {
  auto out = state_->collector.messages;
  for (auto& m : parse_sdf_console(state_->sdf_stream.str())) out.push_back(std::move(m));
  return out;
}

std::vector<std::string> LibraryOutputCapture::errors() const {
  std::vector<std::string> out;
  for (const auto& m : messages())
    if (m.error) out.push_back(m.text);
  return out;
}

} // namespace hemuro::physics
