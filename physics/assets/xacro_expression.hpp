#pragma once
// The expressions of xacro's ${...}, evaluated as xacro 1.14 (ROS Noetic) evaluates them with
// Python 3: numbers (int and float, with Python's arithmetic and float repr), strings, True, False,
// None, arithmetic, comparisons (chained), and / or / not, `a if c else b`, the math module's
// functions and constants (directly and as math.*), int, float, str, len, min, max, round,
// python.abs and xacro.arg('name'). What Python has beyond that (lists, dicts, lambdas, keyword
// arguments, load_yaml) is an ExpressionError naming it. Pure: names come through `Names`.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hemuro::physics::xacro {

class ExpressionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A Python value as far as xacro's expressions need one.
struct Value {
  enum class Kind { none, boolean, integer, real, text, name_space, function, block };
  Kind kind = Kind::none;
  bool boolean = false;
  std::int64_t integer = 0;
  double real = 0.0;
  std::string text;             // text; a function's or a built-in namespace's name
  const void* ref = nullptr;    // name_space (the expander's scope, null for math / python / xacro), block

  static Value none() { return {}; }
  static Value of(bool b) { Value v; v.kind = Kind::boolean; v.boolean = b; return v; }
  static Value of(std::int64_t i) { Value v; v.kind = Kind::integer; v.integer = i; return v; }
  static Value of(double d) { Value v; v.kind = Kind::real; v.real = d; return v; }
  static Value of(std::string s) { Value v; v.kind = Kind::text; v.text = std::move(s); return v; }
  static Value scope(const void* ref) { Value v; v.kind = Kind::name_space; v.ref = ref; return v; }
  static Value element(const void* ref) { Value v; v.kind = Kind::block; v.ref = ref; return v; }
  bool is_text() const { return kind == Kind::text; }
};

// Where the names of an expression come from: the expander's scopes and its arguments.
class Names {
public:
  virtual ~Names() = default;
  // A property (or a namespace) visible here; nullopt when none has the name.
  virtual std::optional<Value> lookup(const std::string& name) const = 0;
  // `name` in the namespace `scope` (a Value of kind name_space with a ref).
  virtual std::optional<Value> member(const Value& scope, const std::string& name) const = 0;
  // xacro.arg('name'): the value of a substitution argument.
  virtual std::optional<std::string> arg(const std::string& name) const = 0;
};

// Evaluates `expression` (the text between ${ and }). Throws ExpressionError.
Value evaluate(std::string_view expression, const Names& names);

// Python's str(value): 1.5707963267948966, 2.0, 1e-05, True, None.
std::string to_text(const Value& value);

// Python's name of the value's type, for messages: 'int', 'str', 'NoneType'.
std::string type_name(const Value& value);

// Python's repr of a float: the shortest text that reads back as `v`.
std::string python_float(double v);

// How xacro types a property's or a macro parameter's text (Table._eval_literal): 'quoted' loses its
// quotes, text without '_' that Python's int() or float() reads is a number, true/True/false/False
// a bool; anything else stays text.
Value literal(const std::string& text);

// xacro's get_boolean_value: true/True/false/False, an int's text, or a value's truth; nullopt when
// the value is none of these ("not a boolean expression").
std::optional<bool> condition_value(const Value& value);

} // namespace hemuro::physics::xacro
