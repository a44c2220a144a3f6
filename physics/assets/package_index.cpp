#include "physics/assets/package_index.hpp"

#include "input/text_file.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool is_folder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

std::string trimmed(std::string s) {
  const auto space = [](unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && space(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t start = 0;
  while (start < s.size() && space(static_cast<unsigned char>(s[start]))) ++start;
  return s.substr(start);
}

// The <name> of a package.xml (a catkin package), or "" when the file does not say.
std::string package_name(const fs::path& manifest) {
  constexpr std::uintmax_t max_bytes = 1u << 20;
  std::error_code ec;
  if (fs::file_size(manifest, ec) > max_bytes || ec) return "";
  std::ifstream in(manifest, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (input::invalid_utf8_at(text.str()) != std::string::npos) return "";  // TinyXML would read past its end
  TiXmlDocument doc;
  doc.Parse(text.str().c_str(), nullptr, TIXML_ENCODING_UTF8);
  const TiXmlElement* root = doc.Error() ? nullptr : doc.RootElement();
  if (!root || root->ValueStr() != "package") return "";
  const TiXmlElement* name = root->FirstChildElement("name");
  return name && name->GetText() ? trimmed(name->GetText()) : "";
}

} // namespace

PackageIndex::PackageIndex(std::vector<fs::path> roots) : roots_(std::move(roots)) {}

std::optional<fs::path> PackageIndex::find(const std::string& name) {
  crawl_once();
  auto it = packages_.find(name);
  if (it == packages_.end()) return std::nullopt;
  return it->second;
}

std::size_t PackageIndex::folders_visited() {
  crawl_once();
  return visited_;
}

bool PackageIndex::stopped_early() {
  crawl_once();
  return stopped_;
}

void PackageIndex::crawl_once() {
  std::call_once(crawled_, [this] {
    for (const auto& root : roots_) crawl(root, 1);
  });
}

void PackageIndex::add(const fs::path& folder) {
  std::string name;
  if (is_file(folder / "package.xml")) name = package_name(folder / "package.xml");
  if (name.empty()) name = folder.lexically_normal().filename().string();
  if (name.empty()) name = folder.lexically_normal().parent_path().filename().string();
  packages_.try_emplace(name, folder.lexically_normal());
}

void PackageIndex::crawl(const fs::path& folder, int depth) {
  if (depth > max_depth || stopped_ || !is_folder(folder)) return;
  std::error_code ec;
  const std::string key = fs::canonical(folder, ec).string();
  if (ec || !seen_.emplace(key, true).second) return;
  if (++visited_ > max_folders) {
    stopped_ = true;
    return;
  }
  if (is_file(folder / "CATKIN_IGNORE")) return;
  if (is_file(folder / "package.xml") || is_file(folder / "manifest.xml")) {
    add(folder);
    return;
  }
  if (is_file(folder / "rospack_nosubdirs")) return;
  std::vector<fs::path> children;
  for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (is_folder(it->path())) children.push_back(it->path());
  }
  std::sort(children.begin(), children.end());
  for (const auto& child : children) crawl(child, depth + 1);
}

} // namespace hemuro::physics
