#pragma once
// Turns the URIs found in robot and world descriptions into existing files:
// package://pkg/rest, model://name/rest, file://path and plain paths.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace hemuro::physics {

struct UriSearchPaths {
  // A directory D serves package://pkg/... (and xacro's $(find pkg)) when D/pkg exists or D itself is
  // named pkg; failing that, the folders under each D are searched for the package.xml whose <name>
  // is pkg, as rospack searches ROS_PACKAGE_PATH (package_index.hpp).
  std::vector<std::filesystem::path> package_paths;
  // A directory P serves model://name/... when P/name exists (GAZEBO_MODEL_PATH convention).
  std::vector<std::filesystem::path> model_paths;
};

// `given` followed by the folders of GAZEBO_MODEL_PATH, GZ_SIM_RESOURCE_PATH and
// IGN_GAZEBO_RESOURCE_PATH (model paths) and ROS_PACKAGE_PATH (package paths),
// each a colon-separated list, as Gazebo and ROS read them.
UriSearchPaths with_environment(UriSearchPaths given);

// Where a robot description's packages are looked up, for every command alike: `given`, the folder of
// `urdf` and the folder above it (a package's urdf/ beside its meshes/), then ROS_PACKAGE_PATH.
std::vector<std::filesystem::path> robot_package_paths(const std::filesystem::path& urdf,
                                                       std::vector<std::filesystem::path> given);

struct UriResolution {
  std::filesystem::path path; // the existing file or directory; empty when unresolved
  std::string error;          // why it could not be resolved, naming the directories searched
  bool ok() const { return error.empty(); }
};

class PackageIndex;

class UriResolver {
public:
  explicit UriResolver(UriSearchPaths paths);

  // Plain and file:// paths that are relative are taken relative to the
  // directory of `referencing_file`. Throws LoadError(referencing_file, element, ...)
  // naming the URI and the directories searched when no existing file matches.
  std::filesystem::path resolve(const std::string& uri, const std::filesystem::path& referencing_file,
                                const std::string& element) const;

  UriResolution try_resolve(const std::string& uri, const std::filesystem::path& referencing_file) const;

  const UriSearchPaths& search_paths() const { return paths_; }

  // The folder of the ROS package `name`, as package:// and $(find name) take it.
  UriResolution find_package(const std::string& name) const;

private:
  UriSearchPaths paths_;
  std::shared_ptr<PackageIndex> packages_;  // the package_paths' package.xml files, crawled on first need
};

} // namespace hemuro::physics
