#include "physics/assets/xacro_expression.hpp"

#include "physics/assets/xacro_builtins.hpp"
#include "physics/assets/xacro_numbers.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace hemuro::physics::xacro {

namespace {

using Kind = Value::Kind;

constexpr int max_nesting = 100;

struct Token {
  enum class Type { number, text, name, op, end };
  Type type = Type::end;
  std::string text;   // a name, an operator, a string's value
  Value number;
  std::size_t at = 0; // offset in the expression
};

bool name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || (c & 0x80); }
bool name_char(char c) { return name_start(c) || (c >= '0' && c <= '9'); }
bool digit(char c) { return c >= '0' && c <= '9'; }

[[noreturn]] void fail(const std::string& message) { throw ExpressionError(message); }

// Python's number literals: 42, 0x2A, 0o52, 0b101010, 1_000, 4.2, .5, 1., 1e-3.
Value read_number(std::string_view s, std::size_t& i) {
  const std::size_t start = i;
  auto digits_of = [&](auto accept) {
    std::string out;
    while (i < s.size() && (accept(s[i]) || (s[i] == '_' && i + 1 < s.size() && accept(s[i + 1])))) {
      if (s[i] != '_') out += s[i];
      ++i;
    }
    return out;
  };
  if (s[i] == '0' && i + 1 < s.size() && std::string_view("xXoObB").find(s[i + 1]) != std::string_view::npos) {
    const char kind = static_cast<char>(s[i + 1] | 0x20);
    i += 2;
    const int base = kind == 'x' ? 16 : kind == 'o' ? 8 : 2;
    const std::string d = digits_of([&](char c) {
      const int v = digit(c) ? c - '0' : (c | 0x20) >= 'a' && (c | 0x20) <= 'f' ? (c | 0x20) - 'a' + 10 : 99;
      return v < base;
    });
    if (d.empty()) fail("invalid number literal '" + std::string(s.substr(start, i - start)) + "'");
    std::int64_t v = 0;
    for (char c : d) {
      const int digit_value = digit(c) ? c - '0' : (c | 0x20) - 'a' + 10;
      if (__builtin_mul_overflow(v, base, &v) || __builtin_add_overflow(v, digit_value, &v))
        fail("the number " + std::string(s.substr(start, i - start)) + " is beyond 64-bit integers");
    }
    return Value::of(v);
  }
  std::string text = digits_of(digit);
  bool is_float = false;
  if (i < s.size() && s[i] == '.') {
    is_float = true;
    ++i;
    text += "." + digits_of(digit);
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    if (j < s.size() && digit(s[j])) {
      is_float = true;
      text += 'e';
      text += s.substr(i + 1, j - i - 1);
      i = j;
      text += digits_of(digit);
    }
  }
  if (i < s.size() && (s[i] == 'j' || s[i] == 'J')) fail("complex numbers are not supported");
  if (i < s.size() && name_char(s[i])) fail("invalid number literal '" + std::string(s.substr(start, i + 1 - start)) + "'");
  if (is_float) return Value::of(parse_python_float(text).value());
  if (text.size() > 1 && text[0] == '0' && text.find_first_not_of('0') != std::string::npos)
    fail("leading zeros in the number '" + text + "' are not allowed (Python 3)");
  const auto v = parse_python_int(text);
  if (!v) fail("the number " + text + " is beyond 64-bit integers");
  return Value::of(*v);
}

std::string read_string(std::string_view s, std::size_t& i) {
  const char quote = s[i];
  if (s.substr(i, 3) == std::string(3, quote)) fail("triple-quoted strings are not supported");
  ++i;
  std::string out;
  while (i < s.size() && s[i] != quote) {
    char c = s[i++];
    if (c == '\\' && i < s.size()) {
      const char e = s[i++];
      switch (e) {
      case 'n': c = '\n'; break;
      case 't': c = '\t'; break;
      case 'r': c = '\r'; break;
      case '0': c = '\0'; break;
      case '\\': case '\'': case '"': c = e; break;
      case '\n': continue;
      default: out += '\\'; c = e; break;
      }
    }
    out += c;
  }
  if (i >= s.size()) fail("a string is not closed");
  ++i;
  return out;
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  static const char* const two[] = {"**", "//", "<<", ">>", "<=", ">=", "==", "!="};
  while (true) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    Token t;
    t.at = i;
    if (i >= s.size()) {
      out.push_back(t);
      return out;
    }
    const char c = s[i];
    if (digit(c) || (c == '.' && i + 1 < s.size() && digit(s[i + 1]))) {
      t.type = Token::Type::number;
      t.number = read_number(s, i);
    } else if (c == '\'' || c == '"') {
      t.type = Token::Type::text;
      t.text = read_string(s, i);
    } else if (name_start(c)) {
      const std::size_t start = i;
      while (i < s.size() && name_char(s[i])) ++i;
      t.type = Token::Type::name;
      t.text = std::string(s.substr(start, i - start));
      if (i < s.size() && (s[i] == '\'' || s[i] == '"')) {
        if (t.text == "r" || t.text == "u" || t.text == "b" || t.text == "f")
          fail("string prefixes (" + t.text + "'...') are not supported");
      }
    } else {
      t.type = Token::Type::op;
      t.text = std::string(1, c);
      for (const char* op : two)
        if (s.substr(i, 2) == op) t.text = op;
      i += t.text.size();
      if (std::string_view("+-*/%<>()[],.~&|^=:!{};@").find(c) == std::string_view::npos)
        fail("unexpected character '" + std::string(1, c) + "'");
    }
    out.push_back(std::move(t));
  }
}

bool keyword(const std::string& name) {
  static const char* const words[] = {"and",   "or",     "not",   "if",     "else",  "in",     "is",     "lambda",
                                      "for",   "def",    "class", "return", "yield", "import", "from",   "as",
                                      "while", "with",   "try",   "except", "raise", "del",    "global", "nonlocal",
                                      "pass",  "assert", "break", "continue", "elif", "finally", "await", "async"};
  for (const char* w : words)
    if (name == w) return true;
  return false;
}

// A recursive-descent parser over Python's expression grammar that evaluates as it goes: a branch
// that Python would not evaluate (and, or, if-else) is parsed with `run` false.
class Parser {
public:
  Parser(std::string_view text, const Names& names) : text_(text), tokens_(tokenize(text)), names_(names) {}

  Value parse_all() {
    if (peek().type == Token::Type::end) fail("an empty expression");
    Value v = expression(true);
    if (peek().type != Token::Type::end) unexpected();
    return v;
  }

private:
  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  const Token& next() { return tokens_[std::min(pos_++, tokens_.size() - 1)]; }
  bool is_op(const char* op, std::size_t ahead = 0) const {
    return peek(ahead).type == Token::Type::op && peek(ahead).text == op;
  }
  bool is_word(const char* w, std::size_t ahead = 0) const {
    return peek(ahead).type == Token::Type::name && peek(ahead).text == w;
  }
  void expect(const char* op) {
    if (!is_op(op)) unexpected(std::string{"'"} + op + "' expected");
    next();
  }
  [[noreturn]] void unexpected(const std::string& what = "") const {
    const Token& t = peek();
    const std::string at = t.type == Token::Type::end ? "the end" : "'" + std::string(text_.substr(t.at, 20)) + "'";
    if (is_op("[")) fail("lists and subscripts are not supported (at " + at + ")");
    if (is_op("{")) fail("dicts and sets are not supported (at " + at + ")");
    if (is_word("lambda")) fail("lambda is not supported");
    if (is_word("for")) fail("comprehensions are not supported");
    fail("invalid syntax at " + at + (what.empty() ? "" : ": " + what));
  }

  struct Depth {
    explicit Depth(int& d) : d_(d) {
      if (++d_ > max_nesting) fail("the expression nests more than " + std::to_string(max_nesting) + " levels");
    }
    ~Depth() { --d_; }
    int& d_;
  };

  // expression := or_test ['if' or_test 'else' expression]. `a` is parsed before its condition, so
  // it is parsed without running first, and run from its start again when the condition holds.
  Value expression(bool run) {
    Depth depth(depth_);
    if (!ternary_ahead()) return or_test(run);
    const std::size_t start = pos_;
    or_test(false);
    next();  // if
    const bool condition = truth(or_test(run));
    if (!is_word("else")) unexpected("'else' expected");
    next();
    Value b = expression(run && !condition);
    if (!(run && condition)) return b;
    const std::size_t end = pos_;
    pos_ = start;
    Value a = or_test(true);
    pos_ = end;
    return a;
  }

  // Whether an `if` of a conditional expression follows at this level, before this expression ends.
  bool ternary_ahead() const {
    int level = 0;
    for (std::size_t i = pos_; i < tokens_.size(); ++i) {
      const Token& t = tokens_[i];
      if (t.type == Token::Type::end) return false;
      if (t.type == Token::Type::op) {
        if (t.text == "(" || t.text == "[" || t.text == "{") ++level;
        else if (t.text == ")" || t.text == "]" || t.text == "}") {
          if (level-- == 0) return false;
        } else if (t.text == "," && level == 0) return false;
      } else if (t.type == Token::Type::name && level == 0) {
        if (t.text == "if") return true;
        if (t.text == "else") return false;
      }
    }
    return false;
  }

  Value or_test(bool run) {
    Value a = and_test(run);
    while (is_word("or")) {
      next();
      const bool done = run && truth(a);
      Value b = and_test(run && !done);
      if (run && !done) a = b;
    }
    return a;
  }

  Value and_test(bool run) {
    Value a = not_test(run);
    while (is_word("and")) {
      next();
      const bool done = run && !truth(a);
      Value b = not_test(run && !done);
      if (run && !done) a = b;
    }
    return a;
  }

  Value not_test(bool run) {
    if (is_word("not")) {
      next();
      Depth depth(depth_);
      const Value v = not_test(run);
      return run ? Value::of(!truth(v)) : Value{};
    }
    return comparison(run);
  }

  // Chained: a < b < c is a < b and b < c, with b evaluated once.
  Value comparison(bool run) {
    Value left = bit_or(run);
    Value result = Value::of(true);
    bool chained = false;
    while (true) {
      std::string op;
      if (peek().type == Token::Type::op && (peek().text == "<" || peek().text == ">" || peek().text == "==" ||
                                             peek().text == ">=" || peek().text == "<=" || peek().text == "!="))
        op = next().text;
      else if (is_word("in")) op = (next(), "in");
      else if (is_word("not") && is_word("in", 1)) op = (next(), next(), "not in");
      else if (is_word("is")) fail("'is' is not supported (use ==)");
      else if (is_op("=")) fail("assignment is not supported (use == to compare)");
      else break;
      chained = true;
      const bool live = run && truth(result);
      Value right = bit_or(live);
      if (live) result = Value::of(compare(op, left, right));
      left = right;
    }
    return chained ? (run ? result : Value{}) : left;
  }

  template <class Next>
  Value binary_chain(bool run, std::initializer_list<const char*> ops, Next next_level) {
    Value a = next_level(run);
    while (true) {
      const char* found = nullptr;
      for (const char* op : ops)
        if (is_op(op)) found = op;
      if (!found) return a;
      next();
      Value b = next_level(run);
      if (run) a = arithmetic(found, a, b);
    }
  }

  Value bit_or(bool run) {
    return binary_chain(run, {"|"}, [&](bool r) {
      return binary_chain(r, {"^"}, [&](bool r2) {
        return binary_chain(r2, {"&"}, [&](bool r3) {
          return binary_chain(r3, {"<<", ">>"}, [&](bool r4) { return arith(r4); });
        });
      });
    });
  }

  Value arith(bool run) {
    return binary_chain(run, {"+", "-"}, [&](bool r) { return term(r); });
  }

  Value term(bool run) {
    return binary_chain(run, {"*", "/", "//", "%"}, [&](bool r) { return factor(r); });
  }

  Value factor(bool run) {
    if (is_op("-") || is_op("+") || is_op("~")) {
      const std::string op = next().text;
      Depth depth(depth_);
      const Value v = factor(run);
      return run ? unary(op, v) : Value{};
    }
    return power(run);
  }

  Value power(bool run) {
    Value base = primary(run);
    if (!is_op("**")) return base;
    next();
    Depth depth(depth_);
    const Value exponent = factor(run);
    return run ? arithmetic("**", base, exponent) : Value{};
  }

  Value primary(bool run) {
    Value v = atom(run);
    while (true) {
      if (is_op(".")) {
        next();
        if (peek().type != Token::Type::name) unexpected("a name expected after '.'");
        const std::string name = next().text;
        if (run) v = attribute(v, name);
      } else if (is_op("(")) {
        next();
        std::vector<Value> args;
        while (!is_op(")")) {
          if (peek().type == Token::Type::name && is_op("=", 1)) fail("keyword arguments are not supported");
          if (is_op("*") || is_op("**")) fail("argument unpacking is not supported");
          args.push_back(expression(run));
          if (is_op(",")) next();
          else if (!is_op(")")) unexpected("',' or ')' expected");
        }
        next();
        if (run) v = call(v, args);
      } else if (is_op("[")) {
        unexpected();
      } else {
        return v;
      }
    }
  }

  Value atom(bool run) {
    const Token& t = peek();
    switch (t.type) {
    case Token::Type::number: next(); return t.number;
    case Token::Type::text: {
      std::string s;
      while (peek().type == Token::Type::text) s += next().text;  // 'a' 'b' is 'ab'
      return Value::of(std::move(s));
    }
    case Token::Type::name: {
      const std::string name = next().text;
      if (name == "True") return Value::of(true);
      if (name == "False") return Value::of(false);
      if (name == "None") return Value::none();
      if (keyword(name)) {
        --pos_;
        unexpected();
      }
      return run ? lookup(name) : Value{};
    }
    case Token::Type::op:
      if (t.text == "(") {
        next();
        if (is_op(")")) fail("tuples are not supported");
        Value v = expression(run);
        if (is_op(",")) fail("tuples are not supported");
        expect(")");
        return v;
      }
      unexpected();
    case Token::Type::end: unexpected("an operand expected");
    }
    unexpected();
  }

  Value lookup(const std::string& name) const {
    if (auto v = names_.lookup(name)) return *v;
    if (auto b = builtin(name)) return *b;
    fail("name '" + name + "' is not defined");
  }

  Value attribute(const Value& v, const std::string& name) const {
    if (v.kind == Kind::name_space && v.ref == nullptr) {
      if (auto b = builtin_member(v.text, name)) return *b;
      fail("module '" + v.text + "' has no attribute '" + name + "' (or hemuro's xacro does not support it)");
    }
    if (v.kind == Kind::name_space) {
      if (auto m = names_.member(v, name)) return *m;
      fail("name '" + name + "' is not defined in the namespace");
    }
    fail("'" + type_name(v) + "' object has no attribute '" + name + "'");
  }

  Value call(const Value& f, const std::vector<Value>& args) const {
    if (f.kind != Kind::function) fail("'" + type_name(f) + "' object is not callable");
    if (f.text == "xacro.arg") {
      if (args.size() != 1 || !args[0].is_text()) fail("xacro.arg() takes the argument's name");
      if (auto a = names_.arg(args[0].text)) return Value::of(*a);
      fail("undefined substitution argument '" + args[0].text + "'");
    }
    return call_builtin(f.text, args);
  }

  std::string_view text_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  const Names& names_;
};

} // namespace

std::string type_name(const Value& v) {
  switch (v.kind) {
  case Kind::none: return "NoneType";
  case Kind::boolean: return "bool";
  case Kind::integer: return "int";
  case Kind::real: return "float";
  case Kind::text: return "str";
  case Kind::name_space: return "namespace";
  case Kind::function: return "builtin_function_or_method";
  case Kind::block: return "block";
  }
  return "?";
}

Value evaluate(std::string_view expression, const Names& names) {
  return Parser(expression, names).parse_all();
}

std::string to_text(const Value& v) {
  switch (v.kind) {
  case Kind::none: return "None";
  case Kind::boolean: return v.boolean ? "True" : "False";
  case Kind::integer: return std::to_string(v.integer);
  case Kind::real: return python_float(v.real);
  case Kind::text: return v.text;
  case Kind::function: return "<built-in function " + v.text + ">";
  case Kind::name_space: fail("a namespace is not text (name one of its properties: ns.name)");
  case Kind::block: fail("a block is not text (insert it with xacro:insert_block)");
  }
  return "";
}

Value literal(const std::string& text) {
  if (text.size() >= 2 && text.front() == '\'' && text.back() == '\'') return Value::of(text.substr(1, text.size() - 2));
  if (text.find('_') != std::string::npos) return Value::of(text);
  if (auto i = parse_python_int(text)) return Value::of(*i);
  if (auto d = parse_python_float(text)) return Value::of(*d);
  if (text == "true" || text == "True") return Value::of(true);
  if (text == "false" || text == "False") return Value::of(false);
  return Value::of(text);
}

std::optional<bool> condition_value(const Value& v) {
  if (v.is_text()) {
    if (v.text == "true" || v.text == "True") return true;
    if (v.text == "false" || v.text == "False") return false;
    if (auto i = parse_python_int(v.text)) return *i != 0;
    return std::nullopt;
  }
  return truth(v);
}

} // namespace hemuro::physics::xacro
