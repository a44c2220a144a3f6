#pragma once
// Two XML documents compared element by element: the same tags in the same order, the same
// attributes with the same values (in any order, as XML has it), the same text; comments and the
// whitespace between elements do not count. Returns "" when they agree, else where they first differ.

#include <tinyxml.h>

#include <map>
#include <string>

namespace hemuro::physics::test {

inline std::string trimmed_text(const TiXmlElement& e) {
  std::string text;
  for (const TiXmlNode* c = e.FirstChild(); c; c = c->NextSibling())
    if (const TiXmlText* t = c->ToText()) text += t->ValueStr();
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

inline std::string compare_elements(const TiXmlElement& want, const TiXmlElement& got, const std::string& path) {
  const std::string here = path + "/" + want.ValueStr();
  if (want.ValueStr() != got.ValueStr()) return here + ": element <" + got.ValueStr() + "> instead";
  std::map<std::string, std::string> a, b;
  for (const TiXmlAttribute* x = want.FirstAttribute(); x; x = x->Next()) a[x->NameTStr()] = x->ValueStr();
  for (const TiXmlAttribute* x = got.FirstAttribute(); x; x = x->Next()) b[x->NameTStr()] = x->ValueStr();
  for (const auto& [name, value] : a) {
    auto it = b.find(name);
    if (it == b.end()) return here + ": no attribute " + name + " (want \"" + value + "\")";
    if (it->second != value) return here + ": " + name + "=\"" + it->second + "\", want \"" + value + "\"";
  }
  for (const auto& [name, value] : b)
    if (!a.count(name)) return here + ": an extra attribute " + name + "=\"" + value + "\"";
  if (trimmed_text(want) != trimmed_text(got))
    return here + ": text '" + trimmed_text(got) + "', want '" + trimmed_text(want) + "'";
  const TiXmlElement* w = want.FirstChildElement();
  const TiXmlElement* g = got.FirstChildElement();
  int index = 0;
  for (; w && g; w = w->NextSiblingElement(), g = g->NextSiblingElement(), ++index) {
    const std::string name = w->Attribute("name") ? std::string("[") + w->Attribute("name") + "]" : "";
    if (auto d = compare_elements(*w, *g, here + "#" + std::to_string(index) + name); !d.empty()) return d;
  }
  if (w) return here + ": element <" + w->ValueStr() + "> missing (child " + std::to_string(index) + ")";
  if (g) return here + ": an extra element <" + g->ValueStr() + "> (child " + std::to_string(index) + ")";
  return "";
}

inline std::string compare_xml(const std::string& want, const std::string& got) {
  TiXmlDocument a, b;
  a.Parse(want.c_str());
  b.Parse(got.c_str());
  if (a.Error()) return std::string("the expected document is not XML: ") + a.ErrorDesc();
  if (b.Error()) return std::string("the expansion is not XML: ") + b.ErrorDesc();
  return compare_elements(*a.RootElement(), *b.RootElement(), "");
}

} // namespace hemuro::physics::test
