#pragma once
// The two small grammars of xacro 1.14 besides its expressions: the pieces of a text (plain text,
// ${expression}, $(extension), $${ and $$( escapes) and a macro's params attribute
// (`a b:=1 c:=^ d:=^|2 *origin **content`). Pure.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::physics::xacro {

struct TextPiece {
  enum class Kind { text, expression, extension };
  Kind kind = Kind::text;
  std::string content;  // expression and extension: what is between the brackets
};

// Splits `text` as xacro's lexer does. Throws ExpressionError("invalid expression: ...") where it
// fails (a ${ or $( without its closing bracket, a $$ before neither { nor ().
std::vector<TextPiece> split_text(std::string_view text);

struct MacroParam {
  std::string name;                      // "radius", "*origin", "**content"
  bool forward = false;                  // :=^ takes the caller's property of the same name
  std::optional<std::string> fallback;   // the default's text (after := or =)
  bool has_default() const { return forward || fallback.has_value(); }
};

// The parameters of a params attribute, in order.
std::vector<MacroParam> parse_macro_params(std::string_view params);

// A Python identifier that is not a keyword, as xacro requires of property names.
bool is_python_name(std::string_view name);

} // namespace hemuro::physics::xacro
