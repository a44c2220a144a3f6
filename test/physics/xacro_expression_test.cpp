// The pure parts of hemuro's xacro: Python's float text, xacro's typing of text, its lexer of
// ${...} and $(...), and its macro parameter syntax.

#include "physics/assets/xacro_expression.hpp"
#include "physics/assets/xacro_numbers.hpp"
#include "physics/assets/xacro_text.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace hemuro::physics::xacro {
namespace {

using Kind = Value::Kind;

class NoNames : public Names {
public:
  std::optional<Value> lookup(const std::string&) const override { return std::nullopt; }
  std::optional<Value> member(const Value&, const std::string&) const override { return std::nullopt; }
  std::optional<std::string> arg(const std::string&) const override { return std::nullopt; }
};

std::string eval(const std::string& e) { return to_text(evaluate(e, NoNames{})); }

TEST(XacroNumbers, FloatsPrintAsPythonPrintsThem) {
  EXPECT_EQ(python_float(2.0), "2.0");
  EXPECT_EQ(python_float(-0.0), "-0.0");
  EXPECT_EQ(python_float(0.1), "0.1");
  EXPECT_EQ(python_float(1e15), "1000000000000000.0");
  EXPECT_EQ(python_float(1e16), "1e+16");
  EXPECT_EQ(python_float(1.5e16), "1.5e+16");
  EXPECT_EQ(python_float(0.0001), "0.0001");
  EXPECT_EQ(python_float(0.00001), "1e-05");
  EXPECT_EQ(python_float(123456789012345680.0), "1.2345678901234568e+17");
  EXPECT_EQ(python_float(5e-324), "5e-324");
  EXPECT_EQ(python_float(HUGE_VAL), "inf");
  EXPECT_EQ(python_float(std::nan("")), "nan");
}

TEST(XacroNumbers, TextReadAsPythonsIntAndFloatRead) {
  EXPECT_EQ(parse_python_int(" 12 "), 12);
  EXPECT_EQ(parse_python_int("-3"), -3);
  EXPECT_FALSE(parse_python_int("1.5"));
  EXPECT_FALSE(parse_python_int("99999999999999999999"));
  EXPECT_EQ(parse_python_float("1e3"), 1000.0);
  EXPECT_EQ(parse_python_float(".5"), 0.5);
  EXPECT_EQ(parse_python_float("-Infinity"), -HUGE_VAL);
  EXPECT_FALSE(parse_python_float("0x10"));
  EXPECT_FALSE(parse_python_float("1e"));
  EXPECT_EQ(floor_div(7.5, -2.0), -4.0);
  EXPECT_EQ(floor_mod(-7.5, 2.0), 0.5);
}

TEST(XacroLiteral, PropertyTextIsTypedAsTableEvalLiteral) {
  EXPECT_EQ(literal("3").kind, Kind::integer);
  EXPECT_EQ(literal("3.0").kind, Kind::real);
  EXPECT_EQ(literal("True").kind, Kind::boolean);
  EXPECT_EQ(literal("yes").kind, Kind::text);
  EXPECT_EQ(literal("1_0").kind, Kind::text);
  EXPECT_EQ(literal("'12'").text, "12");
  EXPECT_EQ(condition_value(Value::of(std::string{"1"})), true);
  EXPECT_EQ(condition_value(Value::of(std::string{"false"})), false);
  EXPECT_EQ(condition_value(Value::of(0.0)), false);
  EXPECT_FALSE(condition_value(Value::of(std::string{"1.0"}))) << "xacro reads text conditions with int()";
}

TEST(XacroExpression, PrecedenceAndAssociativity) {
  EXPECT_EQ(eval("2 ** 3 ** 2"), "512");
  EXPECT_EQ(eval("-2 ** 2"), "-4");
  EXPECT_EQ(eval("10 - 4 - 3"), "3");
  EXPECT_EQ(eval("2 + 3 * 4 % 5"), "4");
  EXPECT_EQ(eval("not 1 == 2"), "True");
  EXPECT_EQ(eval("1 | 2 ^ 3 & 4 << 1"), "3");
  EXPECT_EQ(eval("'a' 'b'"), "ab");
  EXPECT_EQ(eval("0x10 + 0o10 + 0b10"), "26");
  EXPECT_EQ(eval("1_000 + 1"), "1001");
  EXPECT_EQ(eval("math.pi == pi"), "True");
  EXPECT_EQ(eval("None"), "None");
}

TEST(XacroExpression, BadSyntaxAndBoundsAreErrors) {
  EXPECT_THROW(eval(""), ExpressionError);
  EXPECT_THROW(eval("1 +"), ExpressionError);
  EXPECT_THROW(eval("(1"), ExpressionError);
  EXPECT_THROW(eval("007"), ExpressionError);
  EXPECT_THROW(eval("1 = 1"), ExpressionError);
  EXPECT_THROW(eval("lambda: 1"), ExpressionError);
  EXPECT_THROW(eval("2 ** 64"), ExpressionError);
  EXPECT_THROW(eval("'x' * 10000000"), ExpressionError);
  EXPECT_THROW(eval(std::string(200, '(') + "1" + std::string(200, ')')), ExpressionError);
  EXPECT_THROW(eval("undefined_name"), ExpressionError);
}

TEST(XacroText, LexerSplitsAsXacros) {
  const auto pieces = split_text("a ${b} $(c d) $${e} $$(f) $g $");
  std::vector<std::string> got;
  for (const auto& p : pieces)
    got.push_back((p.kind == TextPiece::Kind::text ? "t:" : p.kind == TextPiece::Kind::expression ? "e:" : "x:") + p.content);
  EXPECT_THAT(got, ::testing::ElementsAre("t:a ", "e:b", "t: ", "x:c d", "t: ", "t:${", "t:e} ", "t:$(", "t:f) ",
                                          "t:$g ", "t:$"));
  EXPECT_THROW(split_text("${unclosed"), ExpressionError);
  EXPECT_THROW(split_text("$(unclosed"), ExpressionError);
  EXPECT_THROW(split_text("$$x"), ExpressionError);
}

TEST(XacroText, MacroParams) {
  const auto p = parse_macro_params("  a b:=1 c = 2 d:=^ e:=^|x f:='two words' g:=${h + 1} *blk **many k:=");
  std::vector<std::string> got;
  for (const auto& m : p)
    got.push_back(m.name + (m.forward ? "^" : "") + (m.fallback ? "=" + *m.fallback : ""));
  EXPECT_THAT(got, ::testing::ElementsAre("a", "b=1", "c=2", "d^", "e^=x", "f='two words'", "g=${h + 1}", "*blk", "**many", "k"));
  EXPECT_FALSE(p.back().has_default()) << "k:= is a parameter without a default";
  EXPECT_TRUE(is_python_name("wheel_radius"));
  EXPECT_FALSE(is_python_name("2wheels"));
  EXPECT_FALSE(is_python_name("lambda"));
}

} // namespace
} // namespace hemuro::physics::xacro
