#pragma once
// The expanded document as text for the URDF loader: one element per line, so that each line of the
// text says where its element came from (the file and line that TinyXML recorded, carried through
// every copy). Nodes carry their file as user data: a `const std::string*` (tag_file()).

#include <string>
#include <vector>

class TiXmlElement;
class TiXmlNode;

namespace hemuro::physics::xacro {

// Marks `node` and everything under it as read from `file` (which must outlive them).
void tag_file(TiXmlNode& node, const std::string* file);

// "robot.urdf.xacro line 12": where `node` was written.
std::string origin_of(const TiXmlNode& node);

// Appends `root` as XML to `xml`, and each line's origin to `origins`.
void write_document(const TiXmlElement& root, std::string& xml, std::vector<std::string>& origins);

} // namespace hemuro::physics::xacro
