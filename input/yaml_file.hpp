#pragma once
// YAML files that may be hostile, checked event by event before any node is built: one document,
// printable UTF-8 text, at most `limits.max_depth` levels, `limits.max_nodes` nodes (aliases counted
// as what they repeat, so an alias bomb stops after a few events), no alias to a node it is part of,
// no duplicate key, keys that are text, and the parser never more than `limits.max_look_ahead` bytes
// ahead of its last event. Time and memory stay linear in the file's size.

#include "input/limits.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace hemuro::input {

// Reads `file` (text_file.hpp), checks it and returns its document. Throws InputError naming the
// file and the line.
YAML::Node load_yaml_file(const std::filesystem::path& file, const YamlLimits& limits = {});

// The same for text in memory; `file` names it in errors.
YAML::Node load_yaml_text(const std::string& text, const std::string& file, const YamlLimits& limits = {});

} // namespace hemuro::input
