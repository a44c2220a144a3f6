#pragma once
// The checks every loader makes before it hands a file to a library: that it is
// a readable regular file within a size bound and, for XML, that its elements
// do not nest deeper than the bound (TinyXML and libsdformat recurse per level).

#include "physics/asset_limits.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace hemuro::physics {

// Throws LoadError(file, "", ...) when `file` is missing, not a regular file,
// unreadable or larger than `max_bytes`; returns its size [bytes].
std::uintmax_t check_file(const std::filesystem::path& file, std::uintmax_t max_bytes, const std::string& what);

// The whole file as text, after check_file.
std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes, const std::string& what);

// Throws LoadError(file, "XML line N", ...) when elements nest deeper than `max_depth`.
// Comments, CDATA, processing instructions, declarations and quoted attributes are skipped.
void check_xml_depth(const std::string& text, const std::filesystem::path& file, std::size_t max_depth);

// Throws LoadError(file, "XML line N", ...) when `text` is not UTF-8: TinyXML 2.6.2, told the text is
// UTF-8, skips a multi-byte sequence by its first byte and reads past the end of a text cut inside one.
void check_utf8_xml(const std::string& text, const std::filesystem::path& file);

// check_file, read it, check_xml_depth, check_utf8_xml: the text of an XML asset.
std::string read_xml_file(const std::filesystem::path& file, const AssetLimits& limits, const std::string& what);

class LoadError;
// A mesh's LoadError as the tail of the referencing file's: "mesh 'F': element: message".
std::string nested_mesh_error(const LoadError& error);

} // namespace hemuro::physics
