#include "planning/book_fact.hpp"

#include <array>
#include <charconv>
#include <cstdio>
#include <vector>

namespace hemuro::planning {

namespace {

constexpr std::array<std::string_view, 9> kind_names{"submitted",   "offered",   "awarded", "started",  "reallocated",
                                                     "completed",   "failed",    "cancelled", "in_doubt"};

void put(std::string& out, std::string_view text) {
  if (!out.empty()) out += '\t';
  for (char c : text) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
}

void put(std::string& out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  put(out, std::string_view{buf});
}

void put(std::string& out, std::uint64_t v) { put(out, std::string_view{std::to_string(v)}); }

class Fields {
public:
  explicit Fields(std::string_view line) {
    std::string field;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '\t') {
        fields_.push_back(std::move(field));
        field.clear();
      } else if (c == '\\' && i + 1 < line.size()) {
        const char n = line[++i];
        field += n == 't' ? '\t' : n == 'n' ? '\n' : n;
      } else {
        field += c;
      }
    }
    fields_.push_back(std::move(field));
  }

  bool done() const { return next_ == fields_.size(); }

  std::string text(const char* what) {
    if (next_ >= fields_.size()) throw std::string{"missing "} + what;
    return fields_[next_++];
  }

  double number(const char* what) {
    const std::string t = text(what);
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc{} || end != t.data() + t.size()) throw std::string{"bad "} + what + " '" + t + "'";
    return v;
  }

  std::uint64_t count(const char* what, std::uint64_t limit) {
    const std::string t = text(what);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc{} || end != t.data() + t.size() || v > limit) throw std::string{"bad "} + what + " '" + t + "'";
    return v;
  }

private:
  std::vector<std::string> fields_;
  std::size_t next_ = 0;
};

constexpr std::uint64_t max_list = 100000;

} // namespace

bool BookFact::must_sync() const {
  return kind == Kind::started || kind == Kind::completed || kind == Kind::failed || kind == Kind::cancelled ||
         kind == Kind::in_doubt;
}

std::string_view to_string(BookFact::Kind kind) { return kind_names.at(static_cast<std::size_t>(kind)); }

std::string encode(const BookFact& f) {
  std::string out;
  put(out, to_string(f.kind));
  put(out, f.time);
  put(out, f.mission);
  put(out, std::uint64_t{f.auction});
  put(out, f.robot);
  put(out, f.reason);
  put(out, f.detail);
  put(out, f.value);
  if (f.kind == BookFact::Kind::started && f.begin_by > f.time) put(out, f.begin_by);
  if (f.kind != BookFact::Kind::submitted) return out;
  const MissionSpec& s = f.spec;
  put(out, s.offer.mission);
  put(out, s.offer.task);
  put(out, std::uint64_t{s.offer.goals.size()});
  for (const auto& g : s.offer.goals) {
    put(out, g.name);
    put(out, g.position.x);
    put(out, g.position.y);
    put(out, g.position.z);
  }
  put(out, s.offer.deadline);
  put(out, std::uint64_t{s.offer.categories.size()});
  for (auto c : s.offer.categories) put(out, to_string(c));
  put(out, std::uint64_t{s.offer.models.size()});
  for (const auto& m : s.offer.models) put(out, m);
  put(out, s.offer_at);
  put(out, s.assign);
  put(out, std::uint64_t{s.emergency ? 1u : 0u});
  put(out, s.expires_at);
  return out;
}

std::variant<BookFact, std::string> decode(std::string_view line) {
  try {
    Fields in(line);
    BookFact f;
    const std::string kind = in.text("kind");
    std::size_t k = 0;
    while (k < kind_names.size() && kind_names[k] != kind) ++k;
    if (k == kind_names.size()) return "unknown fact '" + kind + "'";
    f.kind = static_cast<BookFact::Kind>(k);
    f.time = in.number("time");
    f.mission = in.text("mission");
    f.auction = static_cast<std::uint32_t>(in.count("auction", 0xffffffffu));
    f.robot = in.text("robot");
    f.reason = in.text("reason");
    f.detail = in.text("detail");
    f.value = in.number("value");
    if (f.kind == BookFact::Kind::started) f.begin_by = in.done() ? 0.0 : in.number("begin_by");
    if (f.kind == BookFact::Kind::submitted) {
      MissionSpec& s = f.spec;
      s.offer.mission = in.text("offer mission");
      s.offer.task = in.text("task");
      for (auto n = in.count("goal count", max_list); n > 0; --n) {
        Goal g;
        g.name = in.text("goal name");
        g.position.x = in.number("goal x");
        g.position.y = in.number("goal y");
        g.position.z = in.number("goal z");
        s.offer.goals.push_back(std::move(g));
      }
      s.offer.deadline = in.number("deadline");
      for (auto n = in.count("category count", max_list); n > 0; --n) {
        const std::string c = in.text("category");
        auto parsed = parse_category(c);
        if (!parsed) return "unknown category '" + c + "'";
        s.offer.categories.push_back(*parsed);
      }
      for (auto n = in.count("model count", max_list); n > 0; --n) s.offer.models.push_back(in.text("model"));
      s.offer_at = in.number("offer_at");
      s.assign = in.text("assign");
      s.emergency = in.count("emergency", 1) == 1;
      s.expires_at = in.number("expires_at");
    }
    if (!in.done()) return "trailing fields after a " + kind + " fact";
    return f;
  } catch (const std::string& why) {
    return why;
  }
}

} // namespace hemuro::planning
