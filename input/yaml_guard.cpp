#include "input/yaml_guard.hpp"

#include "input/input_error.hpp"
#include "input/machine_memory.hpp"
#include "input/text_file.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <functional>
#include <istream>
#include <optional>
#include <streambuf>
#include <unordered_map>
#include <vector>

namespace hemuro::input {

namespace {

int line_of(const YAML::Mark& mark) { return mark.is_null() || mark.line < 0 ? 0 : mark.line + 1; }

// The text, handed to the parser in chunks, but never more than `max_ahead` bytes past the last
// event: yaml-cpp scans a value, or a flow list opening another, whole before its first event, and
// holds about 250 bytes of tokens per byte while it does. Past that it sees the end of the text.
class Window : public std::streambuf {
public:
  // `on_overrun` runs once, when the parser asks for more than `max_ahead` bytes past the last event.
  Window(const std::string& text, const int& last_event, std::uintmax_t max_ahead, std::function<void()> on_overrun)
    : text_(text), last_event_(last_event), max_ahead_(max_ahead), on_overrun_(std::move(on_overrun)) {}

  bool overrun() const { return overrun_; }

protected:
  int_type underflow() override {
    if (handed_ >= text_.size()) return traits_type::eof();
    if (handed_ > static_cast<std::size_t>(std::max(0, last_event_)) + max_ahead_) {
      if (!overrun_) on_overrun_();
      overrun_ = true;
      return traits_type::eof();
    }
    const std::size_t n = std::min<std::size_t>(4096, text_.size() - handed_);
    char* begin = const_cast<char*>(text_.data()) + handed_;
    setg(begin, begin, begin + n);
    handed_ += n;
    return traits_type::to_int_type(*begin);
  }

private:
  const std::string& text_;
  const int& last_event_;
  std::uintmax_t max_ahead_;
  std::function<void()> on_overrun_;
  std::size_t handed_ = 0;
  bool overrun_ = false;
};

class Guard : public YAML::EventHandler {
public:
  // `size`: the text's bytes (limits.nodes_per_byte nodes each, when that is above max_nodes).
  Guard(std::string file, const YamlLimits& limits, std::size_t size)
    : file_(std::move(file)), limits_(limits),
      max_nodes_(std::max<std::uint64_t>(limits.max_nodes, limits.nodes_per_byte * size)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    seen(mark);
    if (++documents_ > 1) fail(mark, "holds a second YAML document (a file holds one)");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (is_key()) note(mark, "a key must be text, not empty or null");
    node(mark, 1);
    close_anchor(anchor, 1);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const std::string name = "*" + anchor_names_[anchor];
    const bool key = is_key();
    auto size = anchor_sizes_.find(anchor);
    const bool cycle = size == anchor_sizes_.end();
    node(mark, cycle ? 1 : size->second,
         cycle ? "" : " (the alias " + name + " repeats " + std::to_string(size->second) + ")");
    if (key) note(mark, "a key must be text, not the alias " + name);
    if (cycle) note(mark, "the alias " + name + " is part of the node it names (a cycle)");
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    if (is_key()) {
      Frame& map = frames_.back();
      map.key = value;
      auto [first, inserted] = map.keys.try_emplace(value, line_of(mark));
      if (!inserted)
        note(mark, "duplicate key '" + printable(value) + "', at lines " + std::to_string(first->second) + " and " +
                     std::to_string(line_of(mark)));
    }
    node(mark, 1);
    if (invalid_utf8_at(value) != std::string::npos) note(mark, "the value is not UTF-8 text");
    close_anchor(anchor, 1);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

  void OnAnchor(const YAML::Mark&, const std::string& name) override { pending_anchor_ = name; }

private:
  struct Frame {
    bool is_map;
    bool expect_key = true;                       // maps: the next node is a key
    std::unordered_map<std::string, int> keys;    // maps: key -> its line
    std::string key;                              // maps: the last key
    std::size_t items = 0;                        // lists: items begun
    std::uint64_t nodes_before = 0;               // nodes counted before this collection
    YAML::anchor_t anchor = 0;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    std::vector<std::string> path;
    for (const Frame& f : frames_) {
      if (f.is_map && !f.key.empty()) path.push_back(f.key);
      if (!f.is_map && f.items > 0) path.push_back("[" + std::to_string(f.items - 1) + "]");
    }
    throw InputError(file_, line_of(mark), message, std::move(path));
  }

  // A problem of the content, reported once the whole document is known to be valid YAML.
  void note(const YAML::Mark& mark, const std::string& message) {
    if (first_problem_) return;
    try {
      fail(mark, message);
    } catch (const InputError& e) {
      first_problem_ = e;
    }
  }

public:
  // Throws the first problem of the content, if any.
  void finish() const {
    if (first_problem_) throw *first_problem_;
  }

  const int& last_event() const { return last_event_.pos; }

  // The parser read too far ahead: the problem, where the events stood then. What the parser makes of
  // the cut text after it does not count.
  void look_ahead_overrun() {
    try {
      fail(last_event_, "more than " + std::to_string(limits_.max_look_ahead) +
                          " bytes follow without a complete value (a value that long, or a flow list or map "
                          "opening another that long); that is the limit");
    } catch (const InputError& e) {
      look_ahead_problem_ = e;
    }
  }
  [[noreturn]] void fail_look_ahead() const { throw *look_ahead_problem_; }

private:
  void seen(const YAML::Mark& mark) {
    if (mark.pos > last_event_.pos) last_event_ = mark;
  }

  bool is_key() const { return !frames_.empty() && frames_.back().is_map && frames_.back().expect_key; }

  // Counts a node (an alias counts as the nodes it repeats) and moves its map to key or value.
  void node(const YAML::Mark& mark, std::uint64_t count, const std::string& detail = "") {
    seen(mark);
    if (!frames_.empty()) {
      Frame& parent = frames_.back();
      if (parent.is_map) parent.expect_key = !parent.expect_key;
      else ++parent.items;
    }
    nodes_ = count > max_nodes_ - std::min(nodes_, max_nodes_) ? max_nodes_ + 1 : nodes_ + count;
    if (nodes_ > max_nodes_)
      fail(mark, "more than " + std::to_string(max_nodes_) + " YAML nodes" + detail + "; that is the limit" +
                   (max_nodes_ > limits_.max_nodes ? " for a file of " + std::to_string(max_nodes_) + " bytes" : ""));
    if (limits_.memory && limits_.bytes_per_node && nodes_ > limits_.memory / limits_.bytes_per_node)
      fail(mark, "more than " + std::to_string(limits_.memory / limits_.bytes_per_node) + " YAML nodes" + detail +
                   ": read, they would take more than the " + show_bytes(static_cast<double>(limits_.memory)) +
                   " this process may use (" + std::to_string(limits_.bytes_per_node) + " bytes a node)");
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool is_map) {
    if (is_key()) note(mark, "a key must be text, not a map or a list");
    node(mark, 1);
    if (static_cast<int>(frames_.size()) >= limits_.max_depth)
      fail(mark, "maps and lists nested more than " + std::to_string(limits_.max_depth) + " levels deep; that is the limit");
    name_anchor(anchor);
    Frame frame;
    frame.is_map = is_map;
    frame.nodes_before = nodes_ - 1;
    frame.anchor = anchor;
    frames_.push_back(std::move(frame));
  }

  void close() {
    const Frame frame = std::move(frames_.back());
    frames_.pop_back();
    if (frame.anchor) anchor_sizes_[frame.anchor] = nodes_ - frame.nodes_before;
  }

  void name_anchor(YAML::anchor_t anchor) {
    if (anchor) anchor_names_[anchor] = pending_anchor_;
  }

  void close_anchor(YAML::anchor_t anchor, std::uint64_t size) {
    if (!anchor) return;
    name_anchor(anchor);
    anchor_sizes_[anchor] = size;
  }

  std::string file_;
  YamlLimits limits_;
  std::uint64_t max_nodes_;
  int documents_ = 0;
  std::uint64_t nodes_ = 0;
  std::vector<Frame> frames_;
  std::string pending_anchor_;
  std::unordered_map<YAML::anchor_t, std::string> anchor_names_;
  std::unordered_map<YAML::anchor_t, std::uint64_t> anchor_sizes_;  // only anchors whose node is complete
  std::optional<InputError> first_problem_;
  std::optional<InputError> look_ahead_problem_;
  YAML::Mark last_event_;  // the furthest event so far
};

} // namespace

void check_yaml_events(const std::string& text, const std::string& file, const YamlLimits& limits) {
  Guard guard(file, limits, text.size());
  Window window(text, guard.last_event(), limits.max_look_ahead, [&guard] { guard.look_ahead_overrun(); });
  std::istream in(&window);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(guard)) {}
  } catch (const YAML::Exception& e) {
    if (window.overrun()) guard.fail_look_ahead();
    throw InputError(file, line_of(e.mark), "not valid YAML: " + e.msg);
  } catch (const InputError&) {
    if (window.overrun()) guard.fail_look_ahead();  // what the parser made of the cut text does not count
    throw;
  }
  if (window.overrun()) guard.fail_look_ahead();
  guard.finish();
}

} // namespace hemuro::input
