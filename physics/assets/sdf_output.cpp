#include "physics/assets/sdf_output.hpp"

#include <sdf/Console.hh>

#include <regex>

namespace hemuro::physics {

namespace {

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

SdfOutputCapture::SdfOutputCapture() {
  auto& stream = sdf::Console::Instance()->GetMsgStream();
  sdf_previous_ = stream.GetStream();
  stream.SetStream(&sdf_stream_);
}

SdfOutputCapture::~SdfOutputCapture() { sdf::Console::Instance()->GetMsgStream().SetStream(sdf_previous_); }

std::vector<CapturedMessage> SdfOutputCapture::messages() const {
  auto out = console_bridge_.messages();
  for (auto& m : parse_sdf_console(sdf_stream_.str())) out.push_back(std::move(m));
  return out;
}

} // namespace hemuro::physics
