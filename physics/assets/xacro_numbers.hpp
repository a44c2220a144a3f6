#pragma once
// Python 3's numbers as xacro's expressions see them: the texts int() and float() read, and the
// arithmetic whose results differ from C++'s (floor division and modulo round towards -infinity).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hemuro::physics::xacro {

// Python's int(text) in base 10: surrounding whitespace, a sign, digits (single '_' between digits);
// nullopt when Python would refuse it or it does not fit 64 bits.
std::optional<std::int64_t> parse_python_int(std::string_view text);

// Python's float(text): surrounding whitespace, a sign, digits with an optional '.', fraction and
// exponent, or inf, infinity, nan in any case.
std::optional<double> parse_python_float(std::string_view text);

// a // b and a % b as Python computes them (b != 0).
std::int64_t floor_div(std::int64_t a, std::int64_t b);
std::int64_t floor_mod(std::int64_t a, std::int64_t b);
double floor_div(double a, double b);
double floor_mod(double a, double b);

} // namespace hemuro::physics::xacro
