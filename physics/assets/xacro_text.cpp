#include "physics/assets/xacro_text.hpp"

#include "physics/assets/xacro_expression.hpp"

namespace hemuro::physics::xacro {

namespace {

bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

std::string shown(std::string_view s) { return std::string(s.substr(0, 80)) + (s.size() > 80 ? "..." : ""); }

// The end of the default that starts at `p` (re_macro_arg's alternatives, in its order), or npos.
std::size_t default_end(std::string_view s, std::size_t p) {
  const auto ends_here = [&](std::size_t e) { return e == s.size() || space(s[e]); };
  for (const char* open : {"${", "$("}) {
    if (s.substr(p, 2) != open) continue;
    const char close = open[1] == '{' ? '}' : ')';
    for (std::size_t k = s.find(close, p + 2); k != std::string_view::npos; k = s.find(close, k + 1))
      if (ends_here(k + 1)) return k + 1;
  }
  std::size_t e = p;
  while (e < s.size() && !space(s[e])) {
    if (s[e] == '\'' || s[e] == '"') {
      const std::size_t close = s.find(s[e], e + 1);
      if (close == std::string_view::npos) break;
      e = close + 1;
    } else {
      while (e < s.size() && !space(s[e]) && s[e] != '\'' && s[e] != '"') ++e;
    }
  }
  if (e > p && ends_here(e)) return e;
  if (ends_here(p)) return p;  // an empty default
  return std::string_view::npos;
}

} // namespace

std::vector<TextPiece> split_text(std::string_view text) {
  std::vector<TextPiece> out;
  std::size_t pos = 0;
  const std::size_t n = text.size();
  while (pos < n) {
    if (text[pos] != '$') {
      const std::size_t end = std::min(n, text.find('$', pos));
      out.push_back({TextPiece::Kind::text, std::string(text.substr(pos, end - pos))});
      pos = end;
      continue;
    }
    std::size_t run = pos;
    while (run < n && text[run] == '$') ++run;
    if (run - pos >= 2 && run < n && (text[run] == '{' || text[run] == '(')) {  // $${ and $$(: one $ less
      out.push_back({TextPiece::Kind::text, std::string(text.substr(pos + 1, run - pos))});
      pos = run + 1;
      continue;
    }
    if (pos + 1 < n && (text[pos + 1] == '{' || text[pos + 1] == '(')) {
      const char close = text[pos + 1] == '{' ? '}' : ')';
      const std::size_t end = text.find(close, pos + 2);
      if (end != std::string_view::npos) {
        out.push_back({close == '}' ? TextPiece::Kind::expression : TextPiece::Kind::extension,
                       std::string(text.substr(pos + 2, end - pos - 2))});
        pos = end + 1;
        continue;
      }
    } else if (pos + 1 < n && text[pos + 1] != '$') {  // $ before plain text
      std::size_t end = pos + 1;
      while (end < n && text[end] != '{' && text[end] != '(' && text[end] != '$') ++end;
      out.push_back({TextPiece::Kind::text, std::string(text.substr(pos, end - pos))});
      pos = end;
      continue;
    } else if (pos + 1 == n) {
      out.push_back({TextPiece::Kind::text, "$"});
      ++pos;
      continue;
    }
    throw ExpressionError("invalid expression: " + shown(text.substr(pos)) +
                          (text.substr(pos, 2) == "${"   ? " (a ${ without its })"
                           : text.substr(pos, 2) == "$(" ? " (a $( without its ))"
                                                         : " (write $$ only before { or ()"));
  }
  return out;
}

std::vector<MacroParam> parse_macro_params(std::string_view s) {
  std::vector<MacroParam> out;
  std::size_t i = 0;
  while (true) {
    while (i < s.size() && space(s[i])) ++i;
    if (i >= s.size()) return out;
    MacroParam p;
    std::size_t end = i;
    while (end < s.size() && !space(s[end]) && s[end] != ':' && s[end] != '=') ++end;
    p.name = std::string(s.substr(i, end - i));
    // re_macro_arg: name \s* :?= \s* (^|?)? default (\s+|$)
    std::size_t j = end;
    while (j < s.size() && space(s[j])) ++j;
    if (j < s.size() && s[j] == ':') ++j;
    bool matched = false;
    if (!p.name.empty() && j < s.size() && s[j] == '=') {
      ++j;
      while (j < s.size() && space(s[j])) ++j;
      std::size_t d = j;
      bool forward = false;
      if (d < s.size() && s[d] == '^') {
        forward = true;
        ++d;
        if (d < s.size() && s[d] == '|') ++d;
      }
      const std::size_t e = default_end(s, d);
      if (e != std::string_view::npos) {
        matched = true;
        p.forward = forward;
        if (e > d) p.fallback = std::string(s.substr(d, e - d));
        i = e;
      }
    }
    if (!matched) {  // no default: the first word
      end = i;
      while (end < s.size() && !space(s[end])) ++end;
      p.name = std::string(s.substr(i, end - i));
      i = end;
    }
    out.push_back(std::move(p));
  }
}

bool is_python_name(std::string_view name) {
  static const char* const keywords[] = {"False", "None",   "True",    "and",      "as",     "assert", "async",
                                         "await", "break",  "class",   "continue", "def",    "del",    "elif",
                                         "else",  "except", "finally", "for",      "from",   "global", "if",
                                         "import", "in",    "is",      "lambda",   "nonlocal", "not",  "or",
                                         "pass",  "raise",  "return",  "try",      "while",  "with",   "yield"};
  if (name.empty()) return false;
  const auto start = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || (c & 0x80); };
  if (!start(name[0])) return false;
  for (char c : name)
    if (!start(c) && !(c >= '0' && c <= '9')) return false;
  for (const char* k : keywords)
    if (name == k) return false;
  return true;
}

} // namespace hemuro::physics::xacro
