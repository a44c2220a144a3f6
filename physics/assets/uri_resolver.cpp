#include "physics/uri_resolver.hpp"

#include "physics/assets/package_index.hpp"
#include "physics/load_error.hpp"

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

bool path_exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

std::string list(const std::vector<fs::path>& dirs) {
  if (dirs.empty()) return "(none given)";
  std::string out;
  for (const auto& d : dirs) out += (out.empty() ? "" : ", ") + d.string();
  return out;
}

// The last component of a directory path, ignoring a trailing separator.
std::string directory_name(const fs::path& dir) {
  fs::path normal = dir.lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

// Splits "pkg/rest/of/path" into ("pkg", "rest/of/path").
std::pair<std::string, std::string> split_first(std::string_view rest) {
  const auto slash = rest.find('/');
  if (slash == std::string_view::npos) return {std::string(rest), ""};
  return {std::string(rest.substr(0, slash)), std::string(rest.substr(slash + 1))};
}

UriResolution found(fs::path p) { return {std::move(p), ""}; }
UriResolution failed(std::string why) { return {{}, std::move(why)}; }

// The folders that serve `name` directly: root/name, or a root named `name` when `allow_self` is set.
std::vector<fs::path> serving_folders(const std::string& name, const std::vector<fs::path>& roots, bool allow_self) {
  std::vector<fs::path> serving;
  for (const auto& root : roots) {
    if (is_dir(root / name)) serving.push_back(root / name);
    else if (allow_self && directory_name(root) == name && is_dir(root)) serving.push_back(root);
  }
  return serving;
}

// The first of `serving` that has `rest` (the folder itself when `rest` is empty).
UriResolution search(const std::string& uri, const std::string& kind, const std::string& name,
                     const std::string& rest, const std::vector<fs::path>& roots, const std::vector<fs::path>& serving,
                     const std::string& searched_note = "") {
  if (name.empty()) return failed("URI '" + uri + "' names no " + kind);
  for (const auto& base : serving) {
    fs::path candidate = rest.empty() ? base : base / rest;
    if (path_exists(candidate)) return found(candidate.lexically_normal());
  }
  if (serving.empty())
    return failed("unknown " + kind + " '" + name + "' in URI '" + uri + "' (searched: " + list(roots) + searched_note + ")");
  return failed("no file '" + rest + "' in " + kind + " '" + name + "' for URI '" + uri +
                "' (looked in: " + list(serving) + ")");
}

UriResolution local(const std::string& uri, std::string_view path_text, const fs::path& referencing_file) {
  fs::path p{std::string(path_text)};
  if (p.empty()) return failed("empty URI");
  if (p.is_relative()) p = referencing_file.parent_path() / p;
  if (path_exists(p)) return found(p.lexically_normal());
  return failed("file '" + p.lexically_normal().string() + "' of URI '" + uri + "' does not exist");
}

} // namespace

UriSearchPaths with_environment(UriSearchPaths given) {
  auto append = [](std::vector<fs::path>& to, const char* variable) {
    const char* value = std::getenv(variable);
    if (!value) return;
    std::string_view rest(value);
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      const std::string_view part = rest.substr(0, colon);
      if (!part.empty() && std::find(to.begin(), to.end(), fs::path(part)) == to.end()) to.emplace_back(part);
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  };
  for (const char* variable : {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH"})
    append(given.model_paths, variable);
  append(given.package_paths, "ROS_PACKAGE_PATH");
  return given;
}

std::vector<fs::path> robot_package_paths(const fs::path& urdf, std::vector<fs::path> given) {
  UriSearchPaths paths;
  paths.package_paths = std::move(given);
  for (const fs::path& beside : {urdf.parent_path(), urdf.parent_path().parent_path()}) paths.package_paths.push_back(beside);
  return with_environment(std::move(paths)).package_paths;
}

UriResolver::UriResolver(UriSearchPaths paths)
  : paths_(std::move(paths)), packages_(std::make_shared<PackageIndex>(paths_.package_paths)) {}

namespace {

std::vector<fs::path> package_folders(const std::string& name, const UriSearchPaths& paths, PackageIndex& index) {
  std::vector<fs::path> serving = serving_folders(name, paths.package_paths, true);
  if (serving.empty())
    if (auto crawled = index.find(name)) serving.push_back(*crawled);
  return serving;
}

std::string crawl_note(PackageIndex& index) {
  return ", and their sub-folders for a package.xml: " + std::to_string(index.folders_visited()) + " folders" +
         (index.stopped_early() ? ", stopped at the limit of " + std::to_string(PackageIndex::max_folders) : "");
}

} // namespace

UriResolution UriResolver::find_package(const std::string& name) const {
  const std::string uri = "$(find " + name + ")";
  const auto serving = package_folders(name, paths_, *packages_);
  if (serving.empty()) return search(uri, "package", name, "", paths_.package_paths, serving, crawl_note(*packages_));
  return found(serving.front().lexically_normal());
}

UriResolution UriResolver::try_resolve(const std::string& uri, const fs::path& referencing_file) const {
  const std::string_view text{uri};
  constexpr std::string_view package = "package://", model = "model://", file = "file://";
  if (text.starts_with(package)) {
    auto [name, rest] = split_first(text.substr(package.size()));
    if (name.empty()) return failed("URI '" + uri + "' names no package");
    const auto serving = package_folders(name, paths_, *packages_);
    return search(uri, "package", name, rest, paths_.package_paths, serving,
                  serving.empty() ? crawl_note(*packages_) : "");
  }
  if (text.starts_with(model)) {
    auto [name, rest] = split_first(text.substr(model.size()));
    return search(uri, "model", name, rest, paths_.model_paths, serving_folders(name, paths_.model_paths, false));
  }
  if (text.starts_with(file)) return local(uri, text.substr(file.size()), referencing_file);
  if (const auto scheme = text.find("://"); scheme != std::string_view::npos)
    return failed("unsupported URI scheme '" + std::string(text.substr(0, scheme)) + "://' in '" + uri + "'");
  return local(uri, text, referencing_file);
}

fs::path UriResolver::resolve(const std::string& uri, const fs::path& referencing_file,
                              const std::string& element) const {
  auto result = try_resolve(uri, referencing_file);
  if (!result.ok()) throw LoadError(referencing_file.string(), element, "cannot resolve: " + result.error);
  return result.path;
}

} // namespace hemuro::physics
