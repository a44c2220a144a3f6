#include "physics/assets/xacro_builtins.hpp"

#include "physics/assets/xacro_numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <numbers>

namespace hemuro::physics::xacro {

namespace {

using Kind = Value::Kind;
using Args = std::vector<Value>;
using Function = std::function<Value(const Args&)>;

constexpr std::size_t max_text_bytes = 1u << 20;  // a string an expression may build

[[noreturn]] void fail(const std::string& message) { throw ExpressionError(message); }

bool is_integral(const Value& v) { return v.kind == Kind::boolean || v.kind == Kind::integer; }
bool is_number(const Value& v) { return is_integral(v) || v.kind == Kind::real; }
std::int64_t int_of(const Value& v) { return v.kind == Kind::boolean ? (v.boolean ? 1 : 0) : v.integer; }
double real_of(const Value& v) { return v.kind == Kind::real ? v.real : static_cast<double>(int_of(v)); }

std::string quoted(const Value& v) { return v.is_text() ? "'" + v.text + "'" : to_text(v); }

[[noreturn]] void operands(const std::string& op, const Value& a, const Value& b) {
  fail("unsupported operand type(s) for " + op + ": '" + type_name(a) + "' and '" + type_name(b) + "'");
}

// a op b on 64-bit integers, or the error Python would not give (its integers have no bound).
template <class Op>
std::int64_t checked(Op op, std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (op(a, b, &r)) fail("an integer beyond 64 bits (hemuro's xacro computes integers in 64 bits)");
  return r;
}

bool add(std::int64_t a, std::int64_t b, std::int64_t* r) { return __builtin_add_overflow(a, b, r); }
bool sub(std::int64_t a, std::int64_t b, std::int64_t* r) { return __builtin_sub_overflow(a, b, r); }
bool mul(std::int64_t a, std::int64_t b, std::int64_t* r) { return __builtin_mul_overflow(a, b, r); }

Value text_of(std::string s) {
  if (s.size() > max_text_bytes) fail("a string of more than " + std::to_string(max_text_bytes) + " bytes");
  return Value::of(std::move(s));
}

Value repeat(const std::string& s, std::int64_t n) {
  if (n <= 0 || s.empty()) return Value::of(std::string{});
  if (static_cast<double>(s.size()) * static_cast<double>(n) > max_text_bytes)
    fail("a string of more than " + std::to_string(max_text_bytes) + " bytes");
  std::string out;
  for (std::int64_t i = 0; i < n; ++i) out += s;
  return Value::of(std::move(out));
}

Value int_power(std::int64_t base, std::int64_t exponent) {
  std::int64_t result = 1;
  while (exponent > 0) {
    if (exponent & 1) result = checked(mul, result, base);
    exponent >>= 1;
    if (exponent > 0) base = checked(mul, base, base);
  }
  return Value::of(result);
}

Value real_power(double a, double b) {
  if (a == 0.0 && b < 0) fail("ZeroDivisionError: 0.0 cannot be raised to a negative power");
  if (a < 0 && std::isfinite(b) && b != std::floor(b)) fail("a negative number to a fractional power is complex");
  const double r = std::pow(a, b);
  if (std::isinf(r) && std::isfinite(a) && std::isfinite(b)) fail("OverflowError: numerical result out of range");
  return Value::of(r);
}

// A float function of math: NaN from numbers is Python's "math domain error", infinity its range error.
Function real_function(double (*f)(double), bool log_like = false) {
  return [f, log_like](const Args& a) {
    if (a.size() != 1) fail("takes exactly one argument (" + std::to_string(a.size()) + " given)");
    if (!is_number(a[0])) fail("must be real number, not " + type_name(a[0]));
    const double x = real_of(a[0]);
    const double r = f(x);
    if (std::isnan(r) && !std::isnan(x)) fail("ValueError: math domain error");
    if (std::isinf(r) && std::isfinite(x)) fail(log_like ? "ValueError: math domain error" : "OverflowError: math range error");
    return Value::of(r);
  };
}

double number_arg(const Args& a, std::size_t i, const char* fn) {
  if (i >= a.size()) fail(std::string{fn} + "() is missing an argument");
  if (!is_number(a[i])) fail(std::string{fn} + "() needs a number, not " + type_name(a[i]));
  return real_of(a[i]);
}

std::int64_t int_arg(const Args& a, std::size_t i, const char* fn) {
  if (i >= a.size()) fail(std::string{fn} + "() is missing an argument");
  if (!is_integral(a[i])) fail(std::string{fn} + "() needs an integer, not " + type_name(a[i]));
  return int_of(a[i]);
}

void arity(const Args& a, std::size_t lo, std::size_t hi, const char* fn) {
  if (a.size() < lo || a.size() > hi)
    fail(std::string{fn} + "() takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
         " argument(s) (" + std::to_string(a.size()) + " given)");
}

std::int64_t to_int(double x, const char* fn) {
  if (std::isnan(x)) fail(std::string{"ValueError: cannot convert float NaN to integer ("} + fn + ")");
  if (std::isinf(x)) fail(std::string{"OverflowError: cannot convert float infinity to integer ("} + fn + ")");
  if (x >= 9.2233720368547758e18 || x < -9.2233720368547758e18) fail("an integer beyond 64 bits");
  return static_cast<std::int64_t>(x);
}

Value integer_of(double x, double (*round)(double), const char* fn) {
  if (!std::isfinite(x)) return Value::of(to_int(x, fn));
  return Value::of(to_int(round(x), fn));
}

Value python_int(const Args& a) {
  arity(a, 0, 1, "int");
  if (a.empty()) return Value::of(std::int64_t{0});
  const Value& v = a[0];
  if (is_integral(v)) return Value::of(int_of(v));
  if (v.kind == Kind::real) return Value::of(to_int(std::trunc(v.real), "int"));
  if (v.is_text()) {
    if (auto i = parse_python_int(v.text)) return Value::of(*i);
    fail("ValueError: invalid literal for int() with base 10: " + quoted(v));
  }
  fail("int() argument must be a string or a number, not '" + type_name(v) + "'");
}

Value python_float_of(const Args& a) {
  arity(a, 0, 1, "float");
  if (a.empty()) return Value::of(0.0);
  const Value& v = a[0];
  if (is_number(v)) return Value::of(real_of(v));
  if (v.is_text()) {
    if (auto d = parse_python_float(v.text)) return Value::of(*d);
    fail("ValueError: could not convert string to float: " + quoted(v));
  }
  fail("float() argument must be a string or a number, not '" + type_name(v) + "'");
}

std::size_t code_points(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

Value extreme(const Args& a, bool smallest, const char* fn) {
  if (a.empty()) fail(std::string{fn} + "() expected at least 1 argument, got 0");
  if (a.size() == 1) {
    if (!a[0].is_text() || a[0].text.empty()) fail(std::string{fn} + "() of one argument needs a non-empty string");
    unsigned char best = static_cast<unsigned char>(a[0].text[0]);
    for (unsigned char c : a[0].text) best = smallest ? std::min(best, c) : std::max(best, c);
    return Value::of(std::string(1, static_cast<char>(best)));
  }
  Value best = a[0];
  for (std::size_t i = 1; i < a.size(); ++i)
    if (compare(smallest ? "<" : ">", a[i], best)) best = a[i];
  return best;
}

Value python_round(const Args& a) {
  arity(a, 1, 2, "round");
  const bool digits_given = a.size() == 2 && a[1].kind != Kind::none;
  if (is_integral(a[0]) && !digits_given) return Value::of(int_of(a[0]));
  const double x = number_arg(a, 0, "round");
  if (!digits_given) return integer_of(x, std::nearbyint, "round");  // half to even
  const std::int64_t n = int_arg(a, 1, "round");
  if (is_integral(a[0])) {
    if (n >= 0) return Value::of(int_of(a[0]));
    const double scale = std::pow(10.0, static_cast<double>(-n));
    return Value::of(to_int(std::nearbyint(static_cast<double>(int_of(a[0])) / scale) * scale, "round"));
  }
  if (!std::isfinite(x) || n > 300) return Value::of(x);
  if (n < 0) {
    const double scale = std::pow(10.0, static_cast<double>(-n));
    return Value::of(std::nearbyint(x / scale) * scale);
  }
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(n), x);  // correctly rounded, ties to even
  return Value::of(std::strtod(buf, nullptr));
}

Value python_abs(const Args& a) {
  arity(a, 1, 1, "abs");
  if (is_integral(a[0])) {
    const std::int64_t i = int_of(a[0]);
    if (i == std::numeric_limits<std::int64_t>::min()) fail("an integer beyond 64 bits");
    return Value::of(i < 0 ? -i : i);
  }
  return Value::of(std::fabs(number_arg(a, 0, "abs")));
}

Value python_repr(const Args& a) {
  arity(a, 1, 1, "repr");
  const Value& v = a[0];
  if (!v.is_text()) return Value::of(to_text(v));
  const char q = v.text.find('\'') != std::string::npos && v.text.find('"') == std::string::npos ? '"' : '\'';
  std::string out(1, q);
  for (char c : v.text) {
    if (c == '\\' || c == q) out += '\\';
    out += c;
  }
  return Value::of(out + q);
}

std::int64_t gcd(std::int64_t x, std::int64_t y) {
  if (x == std::numeric_limits<std::int64_t>::min() || y == std::numeric_limits<std::int64_t>::min())
    fail("an integer beyond 64 bits");
  x = std::abs(x);
  y = std::abs(y);
  while (y) {
    const std::int64_t t = x % y;
    x = y;
    y = t;
  }
  return x;
}

Value combinations(std::int64_t n, std::int64_t k, bool ordered) {
  if (n < 0 || k < 0) fail("ValueError: n and k must be non-negative integers");
  if (k > n) return Value::of(std::int64_t{0});
  std::int64_t r = 1;
  const std::int64_t steps = ordered ? k : std::min(k, n - k);
  for (std::int64_t i = 1; i <= steps; ++i) {
    r = checked(mul, r, n - steps + i);
    if (!ordered) r /= i;
  }
  return Value::of(r);
}

const std::map<std::string, Function>& functions() {
  static const std::map<std::string, Function> table = [] {
    std::map<std::string, Function> t;
    auto unary_real = [&](const char* name, double (*f)(double), bool log_like = false) {
      t[std::string{"math."} + name] = real_function(f, log_like);
    };
    unary_real("sin", std::sin);
    unary_real("cos", std::cos);
    unary_real("tan", std::tan);
    unary_real("asin", std::asin);
    unary_real("acos", std::acos);
    unary_real("atan", std::atan);
    unary_real("sinh", std::sinh);
    unary_real("cosh", std::cosh);
    unary_real("tanh", std::tanh);
    unary_real("asinh", std::asinh);
    unary_real("acosh", std::acosh);
    unary_real("atanh", std::atanh, true);
    unary_real("sqrt", std::sqrt);
    unary_real("exp", std::exp);
    unary_real("expm1", std::expm1);
    unary_real("log10", std::log10, true);
    unary_real("log2", std::log2, true);
    unary_real("log1p", std::log1p, true);
    unary_real("fabs", std::fabs);
    unary_real("erf", std::erf);
    unary_real("erfc", std::erfc);
    unary_real("gamma", std::tgamma, true);
    unary_real("lgamma", std::lgamma, true);
    t["math.degrees"] = [](const Args& a) { arity(a, 1, 1, "degrees"); return Value::of(number_arg(a, 0, "degrees") * (180.0 / std::numbers::pi)); };
    t["math.radians"] = [](const Args& a) { arity(a, 1, 1, "radians"); return Value::of(number_arg(a, 0, "radians") * (std::numbers::pi / 180.0)); };
    t["math.log"] = [](const Args& a) {
      arity(a, 1, 2, "log");
      const double x = number_arg(a, 0, "log");
      if (x <= 0) fail("ValueError: math domain error");
      if (a.size() == 1) return Value::of(std::log(x));
      const double base = number_arg(a, 1, "log");
      if (base <= 0 || base == 1) fail(base == 1 ? "ZeroDivisionError: float division by zero" : "ValueError: math domain error");
      return Value::of(std::log(x) / std::log(base));
    };
    t["math.atan2"] = [](const Args& a) { arity(a, 2, 2, "atan2"); return Value::of(std::atan2(number_arg(a, 0, "atan2"), number_arg(a, 1, "atan2"))); };
    t["math.pow"] = [](const Args& a) {
      arity(a, 2, 2, "pow");
      const double x = number_arg(a, 0, "pow"), y = number_arg(a, 1, "pow");
      if (x == 0.0 && y < 0) fail("ValueError: math domain error");
      return real_power(x, y);
    };
    t["math.fmod"] = [](const Args& a) {
      arity(a, 2, 2, "fmod");
      const double y = number_arg(a, 1, "fmod");
      if (y == 0) fail("ValueError: math domain error");
      return Value::of(std::fmod(number_arg(a, 0, "fmod"), y));
    };
    t["math.remainder"] = [](const Args& a) {
      arity(a, 2, 2, "remainder");
      const double y = number_arg(a, 1, "remainder");
      if (y == 0) fail("ValueError: math domain error");
      return Value::of(std::remainder(number_arg(a, 0, "remainder"), y));
    };
    t["math.copysign"] = [](const Args& a) { arity(a, 2, 2, "copysign"); return Value::of(std::copysign(number_arg(a, 0, "copysign"), number_arg(a, 1, "copysign"))); };
    t["math.ldexp"] = [](const Args& a) {
      arity(a, 2, 2, "ldexp");
      const std::int64_t e = int_arg(a, 1, "ldexp");
      return Value::of(std::ldexp(number_arg(a, 0, "ldexp"), static_cast<int>(std::clamp<std::int64_t>(e, -100000, 100000))));
    };
    t["math.hypot"] = [](const Args& a) {
      double sum = 0;
      for (std::size_t i = 0; i < a.size(); ++i) sum = std::hypot(sum, number_arg(a, i, "hypot"));
      return Value::of(sum);
    };
    t["math.floor"] = [](const Args& a) {
      arity(a, 1, 1, "floor");
      return is_integral(a[0]) ? Value::of(int_of(a[0])) : integer_of(number_arg(a, 0, "floor"), std::floor, "floor");
    };
    t["math.ceil"] = [](const Args& a) {
      arity(a, 1, 1, "ceil");
      return is_integral(a[0]) ? Value::of(int_of(a[0])) : integer_of(number_arg(a, 0, "ceil"), std::ceil, "ceil");
    };
    t["math.trunc"] = [](const Args& a) {
      arity(a, 1, 1, "trunc");
      return is_integral(a[0]) ? Value::of(int_of(a[0])) : integer_of(number_arg(a, 0, "trunc"), std::trunc, "trunc");
    };
    t["math.isnan"] = [](const Args& a) { arity(a, 1, 1, "isnan"); return Value::of(std::isnan(number_arg(a, 0, "isnan"))); };
    t["math.isinf"] = [](const Args& a) { arity(a, 1, 1, "isinf"); return Value::of(std::isinf(number_arg(a, 0, "isinf"))); };
    t["math.isfinite"] = [](const Args& a) { arity(a, 1, 1, "isfinite"); return Value::of(std::isfinite(number_arg(a, 0, "isfinite"))); };
    t["math.isclose"] = [](const Args& a) {
      arity(a, 2, 2, "isclose");
      const double x = number_arg(a, 0, "isclose"), y = number_arg(a, 1, "isclose");
      return Value::of(x == y || std::fabs(x - y) <= 1e-9 * std::max(std::fabs(x), std::fabs(y)));
    };
    t["math.factorial"] = [](const Args& a) {
      arity(a, 1, 1, "factorial");
      const std::int64_t n = int_arg(a, 0, "factorial");
      if (n < 0) fail("ValueError: factorial() not defined for negative values");
      return combinations(n, n, true);
    };
    t["math.gcd"] = [](const Args& a) { arity(a, 2, 2, "gcd"); return Value::of(gcd(int_arg(a, 0, "gcd"), int_arg(a, 1, "gcd"))); };
    t["math.isqrt"] = [](const Args& a) {
      arity(a, 1, 1, "isqrt");
      const std::int64_t n = int_arg(a, 0, "isqrt");
      if (n < 0) fail("ValueError: isqrt() argument must be nonnegative");
      auto r = static_cast<std::int64_t>(std::sqrt(static_cast<double>(n)));
      while (r > 0 && r > n / r) --r;
      while ((r + 1) <= n / (r + 1)) ++r;
      return Value::of(r);
    };
    t["math.comb"] = [](const Args& a) { arity(a, 2, 2, "comb"); return combinations(int_arg(a, 0, "comb"), int_arg(a, 1, "comb"), false); };
    t["math.perm"] = [](const Args& a) { arity(a, 2, 2, "perm"); return combinations(int_arg(a, 0, "perm"), int_arg(a, 1, "perm"), true); };
    t["python.int"] = python_int;
    t["python.float"] = python_float_of;
    t["python.str"] = [](const Args& a) {
      arity(a, 0, 1, "str");
      return a.empty() ? Value::of(std::string{}) : text_of(to_text(a[0]));
    };
    t["python.len"] = [](const Args& a) {
      arity(a, 1, 1, "len");
      if (!a[0].is_text()) fail("object of type '" + type_name(a[0]) + "' has no len()");
      return Value::of(static_cast<std::int64_t>(code_points(a[0].text)));
    };
    t["python.min"] = [](const Args& a) { return extreme(a, true, "min"); };
    t["python.max"] = [](const Args& a) { return extreme(a, false, "max"); };
    t["python.round"] = python_round;
    t["python.abs"] = python_abs;
    t["python.repr"] = python_repr;
    return t;
  }();
  return table;
}

// Names xacro offers that need what hemuro does not evaluate (lists, dicts, files, messages).
const char* unsupported(const std::string& name) {
  static const std::map<std::string, const char*> names = {
    {"list", "lists"}, {"dict", "dicts"}, {"map", "map()"}, {"sorted", "sorted() (lists)"}, {"range", "range() (lists)"},
    {"load_yaml", "load_yaml (YAML files)"}, {"dotify", "dotify (dicts)"}, {"abs_filename", "abs_filename"},
    {"tokenize", "tokenize (lists)"}, {"fatal", "xacro.fatal"}, {"message", "xacro.message"},
    {"warning", "xacro.warning"}, {"error", "xacro.error"}, {"print_location", "xacro.print_location"},
    {"all", "all() (iterables)"}, {"any", "any() (iterables)"}, {"sum", "sum() (iterables)"},
    {"zip", "zip()"}, {"enumerate", "enumerate()"}, {"filter", "filter()"}, {"tuple", "tuples"}, {"set", "sets"},
    {"frozenset", "sets"}, {"divmod", "divmod() (tuples)"}, {"frexp", "frexp() (tuples)"}, {"modf", "modf() (tuples)"},
    {"fsum", "fsum() (iterables)"}, {"prod", "prod() (iterables)"}, {"dist", "dist() (iterables)"},
    {"complex", "complex numbers"}, {"type", "type()"}, {"isinstance", "isinstance()"}, {"issubclass", "issubclass()"},
    {"hash", "hash()"}, {"ord", "ord()"}, {"reversed", "reversed()"}, {"slice", "slices"}};
  auto it = names.find(name);
  return it == names.end() ? nullptr : it->second;
}

Value function(const std::string& qualified) {
  Value v;
  v.kind = Kind::function;
  v.text = qualified;
  return v;
}

Value module(const std::string& name) {
  Value v = Value::scope(nullptr);
  v.text = name;
  return v;
}

std::optional<Value> math_member(const std::string& name) {
  if (name == "pi") return Value::of(std::numbers::pi);
  if (name == "e") return Value::of(std::numbers::e);
  if (name == "tau") return Value::of(2 * std::numbers::pi);
  if (name == "inf") return Value::of(HUGE_VAL);
  if (name == "nan") return Value::of(std::nan(""));
  if (functions().count("math." + name)) return function("math." + name);
  if (unsupported(name)) return function("unsupported." + name);
  return std::nullopt;
}

} // namespace

bool truth(const Value& v) {
  switch (v.kind) {
  case Kind::none: return false;
  case Kind::boolean: return v.boolean;
  case Kind::integer: return v.integer != 0;
  case Kind::real: return v.real != 0.0;
  case Kind::text: return !v.text.empty();
  default: return true;
  }
}

bool compare(const std::string& op, const Value& a, const Value& b) {
  if (op == "in" || op == "not in") {
    if (!a.is_text() || !b.is_text())
      fail("'in <" + type_name(b) + ">' requires strings here (hemuro's xacro has no lists), not " + type_name(a));
    return (b.text.find(a.text) != std::string::npos) == (op == "in");
  }
  int order = 0;  // a <=> b
  bool comparable = true;
  if (is_number(a) && is_number(b)) {
    if (is_integral(a) && is_integral(b)) order = int_of(a) < int_of(b) ? -1 : int_of(a) > int_of(b) ? 1 : 0;
    else {
      const double x = real_of(a), y = real_of(b);
      if (std::isnan(x) || std::isnan(y)) return op == "!=";
      order = x < y ? -1 : x > y ? 1 : 0;
    }
  } else if (a.is_text() && b.is_text()) {
    order = a.text.compare(b.text) < 0 ? -1 : a.text == b.text ? 0 : 1;
  } else if (a.kind == Kind::none && b.kind == Kind::none) {
    order = 0;
  } else {
    comparable = false;
  }
  if (op == "==") return comparable ? order == 0 : (a.ref != nullptr && a.ref == b.ref);
  if (op == "!=") return comparable ? order != 0 : !(a.ref != nullptr && a.ref == b.ref);
  if (!comparable || a.kind == Kind::none)
    fail("'" + op + "' not supported between instances of '" + type_name(a) + "' and '" + type_name(b) + "'");
  if (op == "<") return order < 0;
  if (op == ">") return order > 0;
  if (op == "<=") return order <= 0;
  return order >= 0;
}

Value arithmetic(const std::string& op, const Value& a, const Value& b) {
  if (op == "+" && a.is_text() && b.is_text()) return text_of(a.text + b.text);
  if (op == "*" && a.is_text() && is_integral(b)) return repeat(a.text, int_of(b));
  if (op == "*" && is_integral(a) && b.is_text()) return repeat(b.text, int_of(a));
  if (op == "%" && a.is_text()) fail("string formatting with % is not supported");
  if (!is_number(a) || !is_number(b)) operands(op, a, b);
  const bool ints = is_integral(a) && is_integral(b);
  if (op == "&" || op == "|" || op == "^" || op == "<<" || op == ">>") {
    if (!ints) operands(op, a, b);
    const std::int64_t x = int_of(a), y = int_of(b);
    if (op == "&") return Value::of(x & y);
    if (op == "|") return Value::of(x | y);
    if (op == "^") return Value::of(x ^ y);
    if (y < 0) fail("ValueError: negative shift count");
    if (op == ">>") return Value::of(y >= 64 ? (x < 0 ? -1 : 0) : x >> y);
    if (x != 0 && (y >= 63 || (x << y) >> y != x)) fail("an integer beyond 64 bits");
    return Value::of(x << y);
  }
  if (ints) {
    const std::int64_t x = int_of(a), y = int_of(b);
    if (op == "+") return Value::of(checked(add, x, y));
    if (op == "-") return Value::of(checked(sub, x, y));
    if (op == "*") return Value::of(checked(mul, x, y));
    if (op == "/") {
      if (y == 0) fail("ZeroDivisionError: division by zero");
      return Value::of(static_cast<double>(x) / static_cast<double>(y));
    }
    if (op == "//" || op == "%") {
      if (y == 0) fail("ZeroDivisionError: integer division or modulo by zero");
      if (x == std::numeric_limits<std::int64_t>::min() && y == -1) {
        if (op == "%") return Value::of(std::int64_t{0});
        fail("an integer beyond 64 bits");
      }
      return Value::of(op == "//" ? floor_div(x, y) : floor_mod(x, y));
    }
    if (op == "**") return y >= 0 ? int_power(x, y) : real_power(static_cast<double>(x), static_cast<double>(y));
  }
  const double x = real_of(a), y = real_of(b);
  if (op == "+") return Value::of(x + y);
  if (op == "-") return Value::of(x - y);
  if (op == "*") return Value::of(x * y);
  if (op == "/") {
    if (y == 0) fail("ZeroDivisionError: float division by zero");
    return Value::of(x / y);
  }
  if (op == "//" || op == "%") {
    if (y == 0) fail(op == "//" ? "ZeroDivisionError: float divmod()" : "ZeroDivisionError: float modulo");
    return Value::of(op == "//" ? floor_div(x, y) : floor_mod(x, y));
  }
  if (op == "**") return real_power(x, y);
  fail("unknown operator " + op);
}

Value unary(const std::string& op, const Value& v) {
  if (op == "~") {
    if (!is_integral(v)) fail("bad operand type for unary ~: '" + type_name(v) + "'");
    return Value::of(~int_of(v));
  }
  if (!is_number(v)) fail("bad operand type for unary " + op + ": '" + type_name(v) + "'");
  if (op == "+") return v.kind == Kind::real ? v : Value::of(int_of(v));
  if (v.kind == Kind::real) return Value::of(-v.real);
  if (int_of(v) == std::numeric_limits<std::int64_t>::min()) fail("an integer beyond 64 bits");
  return Value::of(-int_of(v));
}

std::optional<Value> builtin(const std::string& name) {
  if (name == "math" || name == "python" || name == "xacro") return module(name);
  static const char* const python_globals[] = {"int", "float", "str", "len", "min", "max", "round"};
  for (const char* g : python_globals)
    if (name == g) return function(std::string{"python."} + g);
  if (auto m = math_member(name)) return m;
  if (unsupported(name)) return function("unsupported." + name);
  return std::nullopt;
}

std::optional<Value> builtin_member(const std::string& module_name, const std::string& name) {
  if (module_name == "math") return math_member(name);
  if (module_name == "python") {
    if (name == "True") return Value::of(true);
    if (name == "False") return Value::of(false);
    if (functions().count("python." + name)) return function("python." + name);
    if (unsupported(name)) return function("unsupported." + name);
    return std::nullopt;
  }
  if (module_name == "xacro") {
    if (name == "arg") return function("xacro.arg");
    if (unsupported(name)) return function("unsupported." + name);
  }
  return std::nullopt;
}

Value call_builtin(const std::string& name, const std::vector<Value>& args) {
  if (name.rfind("unsupported.", 0) == 0) {
    const std::string what = name.substr(12);
    fail(std::string{unsupported(what)} + " is not supported by hemuro's xacro (" + what + "())");
  }
  auto it = functions().find(name);
  if (it == functions().end()) fail("'" + name + "' is not callable");
  try {
    return it->second(args);
  } catch (const ExpressionError& e) {
    const std::string short_name = name.substr(name.find('.') + 1);
    const std::string message = e.what();
    if (message.find("()") != std::string::npos || message.rfind("ValueError", 0) == 0 ||
        message.rfind("Overflow", 0) == 0 || message.rfind("ZeroDivision", 0) == 0 || message.rfind("an integer", 0) == 0)
      throw;
    fail(short_name + "(): " + message);
  }
}

} // namespace hemuro::physics::xacro
