#pragma once
// xacro's tables: properties by scope (the document's, a macro call's, an include's namespace),
// each looked up through its parents, and macros likewise. A property set as text that does not read
// as a number or a bool is evaluated lazily, on its first use, in the scope that holds it.

#include "physics/assets/xacro_expression.hpp"
#include "physics/assets/xacro_text.hpp"

#include <tinyxml.h>

#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace hemuro::physics::xacro {

struct Scope {
  struct Entry {
    Value value;
    bool lazy = false;       // value is the unevaluated text
    std::string origin;      // where it was set: "robot.xacro line 12"
  };

  Scope* parent = nullptr;   // null: the document's scope
  bool is_namespace = false; // an include's ns
  std::map<std::string, Entry> table;
  std::vector<std::string> resolving;  // lazy properties being evaluated, for circular definitions

  // The scope along the chain that holds `key`, or null.
  Scope* holder(const std::string& key) {
    for (Scope* s = this; s; s = s->parent)
      if (s->table.count(key)) return s;
    return nullptr;
  }
  // The document's scope.
  Scope& top() {
    Scope* s = this;
    while (s->parent) s = s->parent;
    return *s;
  }
  // Removes `key` from this scope and every scope above it.
  void erase(const std::string& key) {
    for (Scope* s = this; s; s = s->parent) s->table.erase(key);
  }
};

struct Macro {
  std::string name;
  std::unique_ptr<TiXmlElement> body;  // the xacro:macro element, as defined
  std::vector<MacroParam> params;
};

struct MacroScope {
  MacroScope* parent = nullptr;
  std::map<std::string, std::variant<std::shared_ptr<const Macro>, MacroScope*>> table;  // macros and namespaces

  const std::variant<std::shared_ptr<const Macro>, MacroScope*>* find(const std::string& key) const {
    for (const MacroScope* s = this; s; s = s->parent)
      if (auto it = s->table.find(key); it != s->table.end()) return &it->second;
    return nullptr;
  }
};

} // namespace hemuro::physics::xacro
