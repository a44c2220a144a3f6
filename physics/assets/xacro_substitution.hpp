#pragma once
// roslaunch's substitution arguments as xacro 1.14 resolves them in $(...): $(arg name), $(find pkg),
// $(env VAR), $(optenv VAR [default]), $(cwd), $(dirname); and xacro:include's file names (relative to
// the including file, with *, ? and [...] globs in their last component, sorted as glob.glob sorts).
// $(eval) and $(anon) are ExpressionErrors naming them.

#include "physics/uri_resolver.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hemuro::physics::xacro {

struct Substitution {
  const std::map<std::string, std::string>& args;
  const UriResolver& packages;
  const std::filesystem::path& current_file;
};

// The value of $(content). Throws ExpressionError.
std::string substitute(const std::string& content, const Substitution& context);

// The files an include names: `spec` relative to `current_file`'s folder; a glob's matches (none is
// no error: xacro warns). Throws ExpressionError for a glob in a folder name.
std::vector<std::filesystem::path> include_files(const std::string& spec, const std::filesystem::path& current_file);

bool is_glob(const std::string& spec);

} // namespace hemuro::physics::xacro
