#pragma once
// ROS packages under search folders, found as rospack finds them in ROS_PACKAGE_PATH: each folder is
// searched recursively; a folder holding a package.xml is a package named by its <name> (a
// manifest.xml: by the folder's name) and is not searched further; folders holding CATKIN_IGNORE
// and those whose name starts with '.' are skipped, a rospack_nosubdirs stops the descent; of two
// packages with one name the first found wins (the search folders in order, each folder's
// sub-folders by name). The crawl runs once, on the first look-up, within bounds on depth and on
// the folders visited, and follows no symbolic link twice.

#include <cstddef>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::physics {

class PackageIndex {
public:
  static constexpr std::size_t max_folders = 200'000;
  static constexpr int max_depth = 1000;  // rospack's MAX_CRAWL_DEPTH

  explicit PackageIndex(std::vector<std::filesystem::path> roots);

  std::optional<std::filesystem::path> find(const std::string& name);

  // What the crawl saw: folders visited, and whether it stopped at max_folders.
  std::size_t folders_visited();
  bool stopped_early();

private:
  void crawl_once();
  void crawl(const std::filesystem::path& folder, int depth);
  void add(const std::filesystem::path& folder);

  std::vector<std::filesystem::path> roots_;
  std::once_flag crawled_;
  std::map<std::string, std::filesystem::path> packages_;
  std::map<std::string, bool> seen_;  // canonical folders visited
  std::size_t visited_ = 0;
  bool stopped_ = false;
};

} // namespace hemuro::physics
