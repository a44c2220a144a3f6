// xacro 1.14's in-order expansion (its eval_all), on a TinyXML document: each element's attributes
// and text are evaluated, xacro's elements act where they stand, a macro call is replaced by its
// body evaluated in a scope of its own. Comments are dropped (a URDF does not read them).

#include "physics/xacro.hpp"

#include "physics/assets/file_guard.hpp"
#include "physics/assets/xacro_builtins.hpp"
#include "physics/assets/xacro_output.hpp"
#include "physics/assets/xacro_scope.hpp"
#include "physics/assets/xacro_substitution.hpp"
#include "physics/assets/xacro_text.hpp"
#include "physics/load_error.hpp"
#include "physics/uri_resolver.hpp"

#include <fmt/format.h>
#include <tinyxml.h>

#include <algorithm>
#include <deque>
#include <optional>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace xacro {
namespace {

constexpr int max_nesting = 1000;            // evaluations inside each other: elements, macros, includes
constexpr int max_macro_nesting = 200;       // macro calls inside each other
constexpr int max_lazy_nesting = 500;        // properties whose evaluation needs another's
constexpr std::size_t max_nodes = 2'000'000; // XML nodes the expansion may make

// A problem at a node: thrown inside, a LoadError outside.
struct Failure {
  std::string file;
  int line = 0;
  std::string construct;
  std::string message;
};

std::size_t count_nodes(const TiXmlNode& n) {
  std::size_t total = 1;
  for (const TiXmlNode* c = n.FirstChild(); c; c = c->NextSibling()) total += count_nodes(*c);
  return total;
}

std::string shown(const std::string& s) { return s.size() > 60 ? s.substr(0, 57) + "..." : s; }

Value literal_of(Value v) { return v.is_text() ? literal(v.text) : v; }

class Expander;

// The names an expression sees at a node: the scope's properties, then xacro's built-ins.
class ScopeNames : public Names {
public:
  ScopeNames(Expander& x, Scope& scope, const TiXmlNode& at) : x_(x), scope_(scope), at_(at) {}
  std::optional<Value> lookup(const std::string& name) const override;
  std::optional<Value> member(const Value& scope, const std::string& name) const override;
  std::optional<std::string> arg(const std::string& name) const override;

private:
  Expander& x_;
  Scope& scope_;
  const TiXmlNode& at_;
};

class Expander {
public:
  Expander(const XacroOptions& options, const AssetLimits& limits)
    : args_(options.args), packages_(UriSearchPaths{options.package_paths, {}}), limits_(limits) {}

  XacroExpansion run(const fs::path& file) {
    try {
      TiXmlDocument doc;
      TiXmlElement& root = parse(file, doc);
      if (const char* target = root.Attribute("xacro:targetNamespace")) {
        const std::string ns = target;
        root.RemoveAttribute("xacro:targetNamespace");
        root.SetAttribute("xmlns", ns);
      }
      file_stack_.push_back(file);
      eval_all(root, global_macros_, global_scope_);
      XacroExpansion out;
      write_document(root, out.xml, out.origins);
      if (out.xml.size() > limits_.max_xml_bytes)
        throw LoadError(file.string(), "", fmt::format("the expansion is {} bytes, more than the limit of {} bytes",
                                                       out.xml.size(), limits_.max_xml_bytes));
      out.warnings = std::move(warnings_);
      out.files.assign(files_.begin(), files_.end());
      return out;
    } catch (const Failure& f) {
      throw LoadError(f.file, fmt::format("line {}, {}", f.line, f.construct), f.message);
    }
  }

  // A property visible from `scope`, evaluated now if it was lazy.
  std::optional<Value> lookup(Scope& scope, const std::string& name, const TiXmlNode& at) {
    Scope* holder = scope.holder(name);
    if (!holder) return std::nullopt;
    Scope::Entry& entry = holder->table.at(name);
    if (!entry.lazy) return entry.value;
    if (std::find(holder->resolving.begin(), holder->resolving.end(), name) != holder->resolving.end()) {
      std::string chain;
      for (const auto& n : holder->resolving) chain += n + " -> ";
      fail(at, "property '" + name + "'",
           "circular variable definition: " + chain + name + " (consider lazy_eval=\"false\")");
    }
    if (++lazy_nesting_ > max_lazy_nesting)
      fail(at, "property '" + name + "'", fmt::format("properties refer to each other more than {} deep", max_lazy_nesting));
    holder->resolving.push_back(name);
    const std::string raw = entry.value.text;
    const std::string origin = entry.origin;
    Value v;
    try {
      v = literal_of(eval_text(raw, *holder, at));
    } catch (Failure& f) {
      if (f.message.find("(property '") == std::string::npos)
        f.message += " (property '" + name + "', set at " + origin + ")";
      throw;
    }
    holder->resolving.pop_back();
    --lazy_nesting_;
    Scope::Entry& now = holder->table[name];
    now = {v, false, origin};
    return v;
  }

  const std::map<std::string, std::string>& args() const { return args_; }

private:
  [[noreturn]] void fail(const TiXmlNode& at, const std::string& construct, const std::string& message) const {
    const auto* file = static_cast<const std::string*>(at.GetUserData());
    std::string context;  // the innermost calls, and the outermost
    for (std::size_t i = calls_.size(); i-- > 0;) {
      if (calls_.size() - i > 3 && i > 0) {
        if (calls_.size() - i == 4) context += fmt::format("; {} more calls", calls_.size() - 4);
        continue;
      }
      context += fmt::format("{} macro '{}' called at {}", context.empty() ? " (in" : ";", calls_[i].first, calls_[i].second);
    }
    if (!context.empty()) context += ")";
    throw Failure{file ? *file : std::string{"?"}, at.Row(), construct, message + context};
  }

  void warn(const TiXmlNode& at, const std::string& message) { warnings_.push_back(origin_of(at) + ": " + message); }

  struct Nesting {
    Nesting(int& n, const Expander& x, const TiXmlNode& at) : n_(n) {
      if (++n_ > max_nesting)
        x.fail(at, "<" + std::string(at.Value()) + ">",
               fmt::format("elements, macros and includes nest more than {} deep (a macro or include that calls "
                           "itself?)", max_nesting));
    }
    ~Nesting() { --n_; }
    int& n_;
  };

  // -- files --

  TiXmlElement& parse(const fs::path& file, TiXmlDocument& doc) {
    const std::string text = read_xml_file(file, limits_, "xacro");
    doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (doc.Error())
      throw LoadError(file.string(), fmt::format("XML line {}, column {}", doc.ErrorRow(), doc.ErrorCol()),
                      std::string("malformed XML: ") + doc.ErrorDesc());
    TiXmlElement* root = doc.RootElement();
    if (!root) throw LoadError(file.string(), "", "no XML root element");
    files_.push_back(file.string());
    tag_file(*root, &files_.back());
    made(*root, *root);
    return *root;
  }

  void made(const TiXmlNode& n, const TiXmlNode& at) {
    nodes_ += count_nodes(n);
    if (nodes_ > max_nodes)
      fail(at, "<" + std::string(at.Value()) + ">",
           fmt::format("the expansion makes more than {} XML nodes (macros that multiply at every level?)", max_nodes));
  }

  std::unique_ptr<TiXmlElement> copy(const TiXmlElement& e, const TiXmlNode& at) {
    made(e, at);
    return std::unique_ptr<TiXmlElement>(static_cast<TiXmlElement*>(e.Clone()));
  }

  const TiXmlElement* keep(std::unique_ptr<TiXmlElement> e) {
    kept_.push_back(std::move(e));
    return kept_.back().get();
  }

  // xmlutils.replace_node: `node` gives way to `by` (or its children), or to nothing.
  void replace(TiXmlElement& node, const TiXmlNode* by, bool content_only) {
    TiXmlNode* parent = node.Parent();
    if (by) {
      if (content_only) {
        for (const TiXmlNode* c = by->FirstChild(); c; c = c->NextSibling()) {
          made(*c, node);
          parent->InsertBeforeChild(&node, *c);
        }
      } else {
        made(*by, node);
        parent->InsertBeforeChild(&node, *by);
      }
    }
    parent->RemoveChild(&node);
  }

  // -- text --

  std::string text_of(const Value& v, const TiXmlNode& at, const std::string& construct) {
    try {
      return to_text(v);
    } catch (const ExpressionError& e) {
      fail(at, construct, e.what());
    }
  }

  // eval_text: one piece keeps its type, several make a text.
  Value eval_text(const std::string& text, Scope& scope, const TiXmlNode& at) {
    if (text.find('$') == std::string::npos) return Value::of(text);
    std::vector<TextPiece> pieces;
    try {
      pieces = split_text(text);
    } catch (const ExpressionError& e) {
      fail(at, "'" + shown(text) + "'", e.what());
    }
    std::vector<Value> results;
    for (const auto& piece : pieces) {
      switch (piece.kind) {
      case TextPiece::Kind::text: results.push_back(Value::of(piece.content)); break;
      case TextPiece::Kind::expression: results.push_back(expression(piece.content, scope, at)); break;
      case TextPiece::Kind::extension: {
        const std::string construct = "$(" + shown(piece.content) + ")";
        const std::string inner = text_of(eval_text(piece.content, scope, at), at, construct);
        try {
          results.push_back(Value::of(substitute(inner, {args_, packages_, file_stack_.back()})));
        } catch (const ExpressionError& e) {
          fail(at, construct, e.what());
        }
        break;
      }
      }
    }
    if (results.size() == 1) return results.front();
    std::string joined;
    for (const auto& r : results) joined += text_of(r, at, "'" + shown(text) + "'");
    return Value::of(std::move(joined));
  }

  Value expression(const std::string& content, Scope& scope, const TiXmlNode& at) {
    const std::string construct = "${" + shown(content) + "}";
    const std::string inner = text_of(eval_text(content, scope, at), at, construct);
    try {
      return evaluate(inner, ScopeNames(*this, scope, at));
    } catch (const ExpressionError& e) {
      fail(at, construct, e.what());
    }
  }

  bool condition(const std::string& text, Scope& scope, const TiXmlElement& at, const std::string& construct) {
    const Value v = eval_text(text, scope, at);
    if (auto b = condition_value(v)) return *b;
    fail(at, construct,
         "Xacro conditional \"" + text + "\" evaluated to \"" + text_of(v, at, construct) +
           "\", which is not a boolean expression");
  }

  // -- attributes of xacro's elements --

  std::optional<std::string> attribute(const TiXmlElement& e, const char* name) {
    const char* v = e.Attribute(name);
    return v ? std::optional<std::string>{v} : std::nullopt;
  }

  // check_attrs: the required ones must be there; others than these are warned about.
  void check_attributes(const TiXmlElement& e, std::initializer_list<const char*> required,
                        std::initializer_list<const char*> optional) {
    for (const char* r : required)
      if (!e.Attribute(r)) fail(e, "<" + e.ValueStr() + ">", e.ValueStr() + ": missing attribute '" + r + "'");
    std::string extra;
    for (const TiXmlAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->NameTStr();
      bool known = name.rfind("xmlns:", 0) == 0;
      for (const char* k : required) known = known || name == k;
      for (const char* k : optional) known = known || name == k;
      if (!known) extra += (extra.empty() ? "" : ", ") + name;
    }
    if (!extra.empty()) warn(e, e.ValueStr() + ": unknown attribute(s): " + extra);
  }

  void set(Scope& target, const std::string& key, Value value, bool lazy, const TiXmlNode& at) {
    if (builtin(key)) warn(at, "redefining global symbol: " + key);
    value = literal_of(std::move(value));
    target.table[key] = {value, lazy && value.is_text(), origin_of(at)};
  }

  Scope& new_scope(Scope* parent, bool is_namespace) {
    scopes_.push_back(std::make_unique<Scope>());
    scopes_.back()->parent = parent;
    scopes_.back()->is_namespace = is_namespace;
    return *scopes_.back();
  }

  MacroScope& new_macros(MacroScope* parent) {
    macro_scopes_.push_back(std::make_unique<MacroScope>());
    macro_scopes_.back()->parent = parent;
    return *macro_scopes_.back();
  }

  // -- the walk --

  void eval_all(TiXmlElement& node, MacroScope& macros, Scope& scope) {
    Nesting nesting(nesting_, *this, node);
    std::vector<std::string> names;
    for (const TiXmlAttribute* a = node.FirstAttribute(); a; a = a->Next()) names.push_back(a->NameTStr());
    for (const auto& name : names) {
      if (name.rfind("xacro:", 0) == 0) {
        node.RemoveAttribute(name);
        continue;
      }
      const std::string construct = "attribute " + name + "=\"" + shown(*node.Attribute(name)) + "\"";
      node.SetAttribute(name, text_of(eval_text(*node.Attribute(name), scope, node), node, construct));
    }
    node.RemoveAttribute("xmlns:xacro");
    TiXmlNode* child = node.FirstChild();
    while (child) {
      TiXmlNode* next = child->NextSibling();
      if (TiXmlElement* e = child->ToElement()) {
        if (e->ValueStr() == "xacro:element") {
          rename(*e, scope);
          continue;  // again, under its new name
        }
        element(*e, macros, scope);
      } else if (TiXmlText* t = child->ToText(); t && !t->CDATA()) {
        t->SetValue(text_of(eval_text(t->ValueStr(), scope, *t), *t, "text '" + shown(t->ValueStr()) + "'"));
      } else if (child->ToComment()) {
        node.RemoveChild(child);
      }
      child = next;
    }
  }

  void element(TiXmlElement& e, MacroScope& macros, Scope& scope) {
    const std::string& tag = e.ValueStr();
    if (tag == "xacro:insert_block") return insert_block(e, macros, scope);
    if (tag == "xacro:include") return include(e, macros, scope);
    if (tag == "xacro:property") return property(e, scope);
    if (tag == "xacro:macro") return define_macro(e, macros);
    if (tag == "xacro:arg") return argument(e, scope);
    if (tag == "xacro:attribute") return parent_attribute(e, scope);
    if (tag == "xacro:if" || tag == "xacro:unless") return conditional(e, macros, scope, tag == "xacro:if");
    if (tag == "xacro:call" || tag.rfind("xacro:", 0) == 0) return call(e, macros, scope);
    eval_all(e, macros, scope);
  }

  void rename(TiXmlElement& e, Scope& scope) {
    if (!e.Attribute("xacro:name")) fail(e, "<xacro:element>", "xacro:element: missing attribute 'xacro:name'");
    const std::string name = text_of(eval_text(e.Attribute("xacro:name"), scope, e), e, "<xacro:element>");
    if (name.empty()) fail(e, "<xacro:element>", "xacro:element: empty name");
    if (name == "xacro:element") fail(e, "<xacro:element>", "xacro:element: names itself xacro:element");
    e.RemoveAttribute("xacro:name");
    e.SetValue(name);
  }

  void insert_block(TiXmlElement& e, MacroScope& macros, Scope& scope) {
    check_attributes(e, {"name"}, {});
    const std::string name = *attribute(e, "name");
    const std::string construct = "<xacro:insert_block name=\"" + name + "\">";
    const bool many = scope.holder("**" + name) != nullptr;
    if (!many && !scope.holder("*" + name)) fail(e, construct, "Undefined block \"" + name + "\"");
    const Value block = *lookup(scope, (many ? "**" : "*") + name, e);
    if (block.kind != Value::Kind::block) fail(e, construct, "'" + name + "' is not a block");
    auto copied = copy(*static_cast<const TiXmlElement*>(block.ref), e);
    eval_all(*copied, macros, scope);
    replace(e, copied.get(), many);
  }

  void include(TiXmlElement& e, MacroScope& macros, Scope& scope) {
    check_attributes(e, {"filename"}, {"ns", "optional"});
    const std::string spec_text = *attribute(e, "filename");
    const std::string construct = "<xacro:include filename=\"" + shown(spec_text) + "\">";
    MacroScope* ns_macros = &macros;
    Scope* ns_scope = &scope;
    if (auto ns = attribute(e, "ns"); ns && !ns->empty()) {
      const std::string name = text_of(eval_text(*ns, scope, e), e, construct);
      ns_macros = &new_macros(nullptr);
      macros.table[name] = ns_macros;
      ns_scope = &new_scope(&scope, true);
      scope.table[name] = {Value::scope(ns_scope), false, origin_of(e)};
    }
    const bool optional = attribute(e, "optional") && condition_value(Value::of(*attribute(e, "optional"))).value_or(false);
    for (const TiXmlNode* c = e.FirstChild(); c; c = c->NextSibling())
      if (c->ToElement()) {
        warn(e, "Child elements of a <xacro:include> tag are ignored");
        break;
      }
    const std::string spec = text_of(eval_text(spec_text, scope, e), e, construct);
    std::vector<fs::path> files;
    try {
      files = include_files(spec, file_stack_.back());
    } catch (const ExpressionError& x) {
      fail(e, construct, x.what());
    }
    if (files.empty()) warn(e, "Include tag's filename spec \"" + spec + "\" matched no files.");
    std::vector<std::unique_ptr<TiXmlDocument>> included;
    for (const auto& file : files) {
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        if (optional) continue;
        fail(e, construct, "No such file or directory: " + file.string());
      }
      for (const auto& open : file_stack_)
        if (fs::equivalent(open, file, ec))
          fail(e, construct, "'" + file.string() + "' includes itself (through " + file_stack_.back().string() + ")");
      included.push_back(std::make_unique<TiXmlDocument>());
      TiXmlElement* root = nullptr;
      try {
        root = &parse(file, *included.back());
      } catch (const LoadError& x) {
        fail(e, construct, x.what());
      }
      file_stack_.push_back(file);
      eval_all(*root, *ns_macros, *ns_scope);
      file_stack_.pop_back();
    }
    TiXmlNode* parent = e.Parent();
    for (const auto& doc : included)
      for (const TiXmlNode* c = doc->RootElement()->FirstChild(); c; c = c->NextSibling()) {
        made(*c, e);
        parent->InsertBeforeChild(&e, *c);
      }
    parent->RemoveChild(&e);
  }

  void property(TiXmlElement& e, Scope& scope) {
    check_attributes(e, {"name"}, {"value", "default", "remove", "scope", "lazy_eval"});
    const std::string construct = "<xacro:property name=\"" + shown(*attribute(e, "name")) + "\">";
    std::string name = text_of(eval_text(*attribute(e, "name"), scope, e), e, construct);
    if (!is_python_name(name)) fail(e, construct, "Property names must be valid python identifiers: " + name);
    if (name.rfind("__", 0) == 0) fail(e, construct, "Property names must not start with double underscore: " + name);
    const auto remove_text = attribute(e, "remove");
    const bool remove = condition(remove_text.value_or("false"), scope, e, construct);
    std::optional<std::string> value = attribute(e, "value");
    const auto fallback = attribute(e, "default");
    const auto where = attribute(e, "scope");
    if (int{value.has_value()} + int{fallback.has_value()} + int{remove} > 1)
      fail(e, construct, "Property attributes default, value, and remove are mutually exclusive: " + name);
    if (remove && scope.holder(name)) {
      scope.erase(name);
      return replace(e, nullptr, false);
    }
    if (fallback) {
      if (where) warn(e, name + ": default property value can only be defined on local scope");
      if (scope.holder(name)) return replace(e, nullptr, false);
      value = fallback;
    }
    Value v;
    if (!value) {  // a property block
      name = "**" + name;
      v = Value::element(keep(copy(e, e)));
    } else {
      v = Value::of(*value);
    }
    bool lazy = condition(attribute(e, "lazy_eval").value_or("true"), scope, e, construct);
    Scope* target = &scope;
    if (where == "global") {
      target = &scope.top();
      lazy = false;
    } else if (where == "parent") {
      if (!scope.parent) {
        warn(e, name + ": no parent scope at global scope");
        return replace(e, nullptr, false);
      }
      target = scope.parent;
      lazy = false;
      if (!scope.is_namespace)
        while (target->is_namespace && target->parent) target = target->parent;
    }
    if (!lazy && v.is_text()) v = eval_text(v.text, scope, e);
    set(*target, name, v, lazy, e);
    replace(e, nullptr, false);
  }

  void define_macro(TiXmlElement& e, MacroScope& macros) {
    check_attributes(e, {"name"}, {"params"});
    std::string name = *attribute(e, "name");
    const std::string construct = "<xacro:macro name=\"" + shown(name) + "\">";
    if (name == "call") fail(e, construct, "Invalid use of macro name 'call'");
    if (name.find('.') != std::string::npos)
      fail(e, construct, "macro names must not contain '.' (reserved for namespaces): " + name);
    if (name.rfind("xacro:", 0) == 0) {
      warn(e, "macro names must not contain prefix 'xacro:': " + name);
      name = name.substr(6);
    }
    auto macro = std::make_shared<Macro>();
    macro->name = name;
    macro->params = parse_macro_params(attribute(e, "params").value_or(""));
    macro->body = copy(e, e);
    macros.table[name] = std::shared_ptr<const Macro>(std::move(macro));
    replace(e, nullptr, false);
  }

  void argument(TiXmlElement& e, Scope& scope) {
    check_attributes(e, {"name", "default"}, {});
    const std::string name = *attribute(e, "name");
    if (!args_.count(name))
      args_[name] = text_of(eval_text(*attribute(e, "default"), scope, e), e, "<xacro:arg name=\"" + shown(name) + "\">");
    replace(e, nullptr, false);
  }

  void parent_attribute(TiXmlElement& e, Scope& scope) {
    for (const char* r : {"name", "value"})
      if (!e.Attribute(r)) fail(e, "<xacro:attribute>", std::string{"xacro:attribute: missing attribute '"} + r + "'");
    const std::string name = text_of(eval_text(*attribute(e, "name"), scope, e), e, "<xacro:attribute>");
    const std::string value = text_of(eval_text(*attribute(e, "value"), scope, e), e, "<xacro:attribute>");
    if (name.empty()) fail(e, "<xacro:attribute>", "xacro:attribute: empty name");
    if (TiXmlElement* parent = e.Parent()->ToElement()) parent->SetAttribute(name, value);
    replace(e, nullptr, false);
  }

  void conditional(TiXmlElement& e, MacroScope& macros, Scope& scope, bool when_true) {
    check_attributes(e, {"value"}, {});
    const std::string text = *attribute(e, "value");
    const std::string construct = "<" + e.ValueStr() + " value=\"" + shown(text) + "\">";
    if (condition(text, scope, e, construct) == when_true) {
      eval_all(e, macros, scope);
      replace(e, &e, true);
    } else {
      replace(e, nullptr, false);
    }
  }

  struct Resolved {
    MacroScope* macros = nullptr;
    Scope* scope = nullptr;
    std::shared_ptr<const Macro> macro;
  };

  // resolve_macro: the name itself, then ns.name through the namespaces of included files.
  std::optional<Resolved> resolve(const std::string& name, MacroScope& macros, Scope& scope, const TiXmlNode& at) {
    const auto as_macro = [](const auto* entry) -> std::shared_ptr<const Macro> {
      if (!entry) return nullptr;
      if (auto m = std::get_if<std::shared_ptr<const Macro>>(entry)) return *m;
      return nullptr;
    };
    if (auto m = as_macro(macros.find(name))) return Resolved{&macros, &scope, m};
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const std::size_t dot = name.find('.', start);
      parts.push_back(name.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    if (parts.size() == 1) return std::nullopt;
    MacroScope* ms = &macros;
    Scope* ss = &scope;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      const auto* entry = ms->find(parts[i]);
      if (!entry || !std::holds_alternative<MacroScope*>(*entry)) return std::nullopt;
      ms = std::get<MacroScope*>(*entry);
      const auto v = lookup(*ss, parts[i], at);
      if (!v || v->kind != Value::Kind::name_space || !v->ref) return std::nullopt;
      ss = static_cast<Scope*>(const_cast<void*>(v->ref));
    }
    if (auto m = as_macro(ms->find(parts.back()))) return Resolved{ms, ss, m};
    return std::nullopt;
  }

  Value default_of(const MacroParam& p, Scope& scope, const TiXmlElement& at, const std::string& construct) {
    if (p.forward) {
      if (auto v = lookup(scope, p.name, at)) return *v;
      if (!p.fallback) fail(at, construct, "Undefined property to forward: " + p.name);
    }
    return eval_text(*p.fallback, scope, at);
  }

  void call(TiXmlElement& e, MacroScope& macros, Scope& scope) {
    if (e.ValueStr() == "xacro:call") {
      if (!e.Attribute("macro")) fail(e, "<xacro:call>", "xacro:call is missing the 'macro' attribute");
      const std::string name = text_of(eval_text(e.Attribute("macro"), scope, e), e, "<xacro:call>");
      e.RemoveAttribute("macro");
      e.SetValue("xacro:" + name);
    }
    const std::string tag = e.ValueStr();
    const std::string construct = "<" + tag + ">";
    const auto found = resolve(tag.substr(6), macros, scope, e);
    if (!found) {
      const auto* entry = macros.find(tag.substr(6));
      fail(e, construct, entry ? tag.substr(6) + " is the namespace of an include, not a macro"
                               : "unknown macro name: " + tag + " (or an xacro element hemuro does not support)");
    }
    if (static_cast<int>(calls_.size()) >= max_macro_nesting)
      fail(e, construct, fmt::format("macro calls nest more than {} deep (a macro that calls itself?)", max_macro_nesting));
    const Macro& m = *found->macro;
    Scope& local = new_scope(found->scope, false);
    MacroScope& local_macros = new_macros(found->macros);
    std::vector<std::string> open;
    for (const auto& p : m.params) open.push_back(p.name);
    std::vector<std::string> given;
    for (const TiXmlAttribute* a = e.FirstAttribute(); a; a = a->Next()) given.push_back(a->NameTStr());
    for (const auto& name : given) {
      auto it = std::find(open.begin(), open.end(), name);
      if (it == open.end()) fail(e, construct, "Invalid parameter \"" + name + "\" of macro '" + m.name + "'");
      open.erase(it);
      set(local, name, eval_text(*e.Attribute(name), *found->scope, e), false, e);
      e.SetAttribute(name, "");
    }
    eval_all(e, *found->macros, *found->scope);  // the blocks, in the caller's scope
    const TiXmlElement* block = e.FirstChildElement();
    for (const auto& p : m.params) {
      auto it = std::find(open.begin(), open.end(), p.name);
      if (it == open.end() || p.name[0] != '*') continue;
      if (!block) fail(e, construct, "Not enough blocks for macro '" + m.name + "' (" + p.name + ")");
      open.erase(it);
      set(local, p.name, Value::element(keep(copy(*block, e))), false, e);
      block = block->NextSiblingElement();
    }
    if (block) fail(e, construct, "Unused block \"" + block->ValueStr() + "\" for macro '" + m.name + "'");
    for (const auto& p : m.params) {
      auto it = std::find(open.begin(), open.end(), p.name);
      if (it == open.end() || p.name[0] == '*' || !p.has_default()) continue;
      open.erase(it);
      set(local, p.name, default_of(p, *found->scope, e, construct), false, e);
    }
    if (!open.empty()) {
      std::string list;
      for (const auto& n : open) list += (list.empty() ? "" : ",") + n;
      fail(e, construct, "Undefined parameters [" + list + "] of macro '" + m.name + "'");
    }
    calls_.emplace_back(m.name, origin_of(e));
    auto body = copy(*m.body, e);
    eval_all(*body, local_macros, local);
    calls_.pop_back();
    replace(e, body.get(), true);
  }

  std::map<std::string, std::string> args_;
  UriResolver packages_;
  const AssetLimits& limits_;
  Scope global_scope_;
  MacroScope global_macros_;
  std::deque<std::unique_ptr<Scope>> scopes_;
  std::deque<std::unique_ptr<MacroScope>> macro_scopes_;
  std::deque<std::unique_ptr<TiXmlElement>> kept_;   // blocks and property blocks
  std::deque<std::string> files_;                     // every file read (nodes point at these)
  std::vector<fs::path> file_stack_;                  // the file being expanded, and those including it
  std::vector<std::pair<std::string, std::string>> calls_;  // macro name, call site
  std::vector<std::string> warnings_;
  std::size_t nodes_ = 0;
  int nesting_ = 0;
  int lazy_nesting_ = 0;
};

std::optional<Value> ScopeNames::lookup(const std::string& name) const {
  if (name.rfind("__", 0) == 0) throw ExpressionError("Use of invalid name(s): " + name);
  return x_.lookup(scope_, name, at_);
}

std::optional<Value> ScopeNames::member(const Value& scope, const std::string& name) const {
  if (name.rfind("__", 0) == 0) throw ExpressionError("Use of invalid name(s): " + name);
  return x_.lookup(*static_cast<Scope*>(const_cast<void*>(scope.ref)), name, at_);
}

std::optional<std::string> ScopeNames::arg(const std::string& name) const {
  auto it = x_.args().find(name);
  if (it == x_.args().end()) return std::nullopt;
  return it->second;
}

} // namespace
} // namespace xacro

XacroExpansion expand_xacro(const fs::path& file, const XacroOptions& options, const AssetLimits& limits) {
  return xacro::Expander(options, limits).run(file);
}

} // namespace hemuro::physics
