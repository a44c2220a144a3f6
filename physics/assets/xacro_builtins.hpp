#pragma once
// Python's operators and the functions xacro 1.14 puts in reach of an expression (math's, int,
// float, str, len, min, max, round; python.abs), over xacro::Value. Each throws ExpressionError
// with Python's words (TypeError, ZeroDivisionError, math domain error) or names what hemuro does
// not support.

#include "physics/assets/xacro_expression.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hemuro::physics::xacro {

bool truth(const Value& v);

// <, >, ==, >=, <=, !=, in, not in.
bool compare(const std::string& op, const Value& a, const Value& b);

// + - * / // % ** & | ^ << >>.
Value arithmetic(const std::string& op, const Value& a, const Value& b);

// - + ~.
Value unary(const std::string& op, const Value& v);

// A global name of xacro's expressions (pi, sin, int, math, python, xacro, ...), or nullopt.
std::optional<Value> builtin(const std::string& name);

// `module.name` for math, python and xacro.
std::optional<Value> builtin_member(const std::string& module, const std::string& name);

// Calls the built-in function `name` (as builtin() names it: "math.sin", "python.int").
Value call_builtin(const std::string& name, const std::vector<Value>& args);

} // namespace hemuro::physics::xacro
