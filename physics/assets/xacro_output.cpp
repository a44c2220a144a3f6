#include "physics/assets/xacro_output.hpp"

#include "physics/xacro.hpp"

#include <tinyxml.h>

namespace hemuro::physics {

bool uses_xacro(const std::filesystem::path& file, const std::string& text) {
  if (file.extension() == ".xacro") return true;
  for (const char* mark : {"xmlns:xacro", "<xacro:", "${", "$("})
    if (text.find(mark) != std::string::npos) return true;
  return false;
}

std::string XacroExpansion::origin_of(int xml_line) const {
  if (xml_line >= 1 && static_cast<std::size_t>(xml_line) <= origins.size()) return origins[xml_line - 1];
  return "XML line " + std::to_string(xml_line);
}

namespace xacro {

namespace {

std::string escaped(const std::string& s, bool attribute) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += attribute ? "&quot;" : "\""; break;
    case '\n': out += "&#10;"; break;
    case '\r': out += "&#13;"; break;
    case '\t': out += attribute ? "&#9;" : "\t"; break;
    default: out += c;
    }
  }
  return out;
}

class Writer {
public:
  Writer(std::string& xml, std::vector<std::string>& origins) : xml_(xml), origins_(origins) {}

  void element(const TiXmlElement& e, int depth) {
    const std::string origin = origin_of(e);
    std::string line(static_cast<std::size_t>(2 * depth), ' ');
    line += "<" + e.ValueStr();
    for (const TiXmlAttribute* a = e.FirstAttribute(); a; a = a->Next())
      line += " " + a->NameTStr() + "=\"" + escaped(a->ValueStr(), true) + "\"";
    const TiXmlNode* first = e.FirstChild();
    bool elements = false;
    std::string text;
    for (const TiXmlNode* c = first; c; c = c->NextSibling()) {
      if (c->ToElement()) elements = true;
      else if (const TiXmlText* t = c->ToText()) text += t->ValueStr();
    }
    if (!first || (!elements && text.empty())) return emit(line + "/>", origin);
    if (!elements) return emit(line + ">" + escaped(text, false) + "</" + e.ValueStr() + ">", origin);
    emit(line + ">", origin);
    for (const TiXmlNode* c = first; c; c = c->NextSibling()) {
      if (const TiXmlElement* child = c->ToElement()) element(*child, depth + 1);
      else if (const TiXmlText* t = c->ToText())
        emit(std::string(static_cast<std::size_t>(2 * depth + 2), ' ') + escaped(t->ValueStr(), false), origin);
    }
    emit(std::string(static_cast<std::size_t>(2 * depth), ' ') + "</" + e.ValueStr() + ">", origin);
  }

  void emit(const std::string& line, const std::string& origin) {
    xml_ += line;
    xml_ += '\n';
    origins_.push_back(origin);
  }

private:
  std::string& xml_;
  std::vector<std::string>& origins_;
};

} // namespace

void tag_file(TiXmlNode& node, const std::string* file) {
  node.SetUserData(const_cast<std::string*>(file));
  for (TiXmlNode* c = node.FirstChild(); c; c = c->NextSibling()) tag_file(*c, file);
}

std::string origin_of(const TiXmlNode& node) {
  const auto* file = static_cast<const std::string*>(node.GetUserData());
  return (file ? *file : std::string{"?"}) + " line " + std::to_string(node.Row());
}

void write_document(const TiXmlElement& root, std::string& xml, std::vector<std::string>& origins) {
  Writer writer(xml, origins);
  writer.emit("<?xml version=\"1.0\"?>", origin_of(root));
  writer.element(root, 0);
}

} // namespace xacro
} // namespace hemuro::physics
