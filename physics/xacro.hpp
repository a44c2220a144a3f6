#pragma once
// xacro, expanded natively (Debian 12 ships no xacro), as xacro 1.14 (ROS Noetic) expands a file:
// properties (lazy, with default, remove, scope and property blocks), ${...} expressions (Python's
// arithmetic, comparisons, and / or / not, a if c else b, math's functions, int, float, str, len,
// min, max, round), macros with parameters, defaults (:=, ^, ^|) and block parameters (*name,
// **name), xacro:insert_block, xacro:if / xacro:unless, xacro:include (relative, $(find pkg),
// globs, ns, optional), xacro:arg, $(arg), $(find), $(env), $(optenv), $(cwd), $(dirname),
// xacro:call, xacro:element, xacro:attribute, xacro:targetNamespace. What it does not support
// (load_yaml, lists, $(eval), $(anon), ...) is a LoadError naming the construct, the file and the
// line. The URDF loader expands every .xacro file and every URDF that uses xacro through it.

#include "physics/asset_limits.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hemuro::physics {

struct XacroOptions {
  std::map<std::string, std::string> args;               // $(arg name): these win over xacro:arg defaults
  std::vector<std::filesystem::path> package_paths;      // $(find pkg), as package:// (uri_resolver.hpp)
};

struct XacroExpansion {
  std::string xml;                                       // the expanded document
  // Where each line of `xml` comes from (line n at index n - 1): "base.urdf.xacro line 12".
  std::vector<std::string> origins;
  std::vector<std::string> warnings;                     // what xacro would warn about
  std::vector<std::string> files;                        // every file read, the first one first

  // "base.urdf.xacro line 12" for a line of `xml`; "XML line N" past the end.
  std::string origin_of(int xml_line) const;
};

// Whether a robot description must be expanded: its name ends in .xacro, or its text uses xacro
// (the xacro namespace, an xacro: element, ${ or $().
bool uses_xacro(const std::filesystem::path& file, const std::string& text);

// Expands `file`. Throws LoadError(file of the construct, "line N, <construct>", what is wrong).
XacroExpansion expand_xacro(const std::filesystem::path& file, const XacroOptions& options,
                            const AssetLimits& limits = default_asset_limits());

} // namespace hemuro::physics
