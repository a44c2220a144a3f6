#include "physics/assets/include_walk.hpp"

#include "physics/assets/builtin_models.hpp"
#include "physics/assets/file_guard.hpp"
#include "physics/load_error.hpp"

#include <fmt/format.h>
#include <tinyxml.h>

#include <algorithm>
#include <optional>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

std::string trimmed(const char* text) {
  std::string s = text ? text : "";
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

// Malformed XML gives an empty document: libsdformat names the error better.
TiXmlDocument parse(const fs::path& file, const AssetLimits& limits, const std::string& what) {
  const std::string text = read_xml_file(file, limits, what);
  TiXmlDocument doc;
  doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) doc.Clear();
  return doc;
}

std::vector<const TiXmlElement*> includes_in(const TiXmlDocument& doc) {
  std::vector<const TiXmlElement*> found, open;
  if (doc.RootElement()) open.push_back(doc.RootElement());
  while (!open.empty()) {
    const TiXmlElement* e = open.back();
    open.pop_back();
    if (e->ValueStr() == "include") {
      found.push_back(e);
      continue; // an include's children are its overrides, not more includes
    }
    for (const TiXmlElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) open.push_back(c);
  }
  std::sort(found.begin(), found.end(), [](auto* a, auto* b) { return a->Row() < b->Row(); });
  return found;
}

class Walker {
public:
  Walker(const UriResolver& resolver, const AssetLimits& limits) : resolver_(resolver), limits_(limits) {}

  IncludeWalk run(const fs::path& world_file) {
    visit(world_file, "world");
    return std::move(walk_);
  }

private:
  void visit(const fs::path& file, const std::string& what) {
    walk_.files.push_back(file);
    const TiXmlDocument doc = parse(file, limits_, what);
    for (const TiXmlElement* include : includes_in(doc)) {
      const std::string element = fmt::format("<include> at XML line {}", include->Row());
      const TiXmlElement* uri_element = include->FirstChildElement("uri");
      const std::string uri = uri_element ? trimmed(uri_element->GetText()) : "";
      if (uri.empty()) throw LoadError(file.string(), element, "no <uri>");
      if (++walk_.includes > limits_.max_world_models)
        throw LoadError(file.string(), element,
                        fmt::format("more than {} includes (the limit of model instances)", limits_.max_world_models));
      const auto target_or_none = resolve(uri, file, element);
      if (!target_or_none) continue;
      const fs::path& target = *target_or_none;
      const fs::path sdf = fs::is_directory(target) ? model_sdf_file(target) : target;
      std::error_code ec;
      if (!fs::is_regular_file(sdf, ec)) continue; // libsdformat reports it, naming the include
      const std::string key = fs::weakly_canonical(sdf).string();
      if (std::find(stack_.begin(), stack_.end(), key) != stack_.end())
        throw LoadError(file.string(), element, "'" + uri + "' includes itself (through " + chain(key) + ")");
      if (visited_.count(key)) continue;
      stack_.push_back(key);
      visit(sdf, "included model");
      stack_.pop_back();
      visited_.emplace(key, true);
    }
  }

  std::optional<fs::path> resolve(const std::string& uri, const fs::path& file, const std::string& element) {
    const UriResolution r = resolver_.try_resolve(uri, file);
    if (r.ok()) {
      if (fs::is_directory(r.path)) walk_.files.push_back(r.path / "model.config");
      return remember(uri, r.path);
    }
    constexpr std::string_view model = "model://";
    if (uri.starts_with(model)) {
      std::string name = uri.substr(model.size());
      if (const auto slash = name.find('/'); slash != std::string::npos) name.resize(slash);
      if (auto builtin = builtin_model(name)) return remember(uri, *builtin);
    }
    walk_.unresolved.push_back(
      {file, element, r.error + "; add the folder that holds the model with --model-path or GAZEBO_MODEL_PATH"});
    return std::nullopt;
  }

  fs::path remember(const std::string& uri, const fs::path& path) {
    walk_.resolved.emplace(uri, path);
    return path;
  }

  std::string chain(const std::string& back_to) const {
    std::string out;
    for (auto it = std::find(stack_.begin(), stack_.end(), back_to); it != stack_.end(); ++it) out += *it + " -> ";
    return out + back_to;
  }

  const UriResolver& resolver_;
  const AssetLimits& limits_;
  IncludeWalk walk_;
  std::vector<std::string> stack_;       // model files being walked, outermost first
  std::map<std::string, bool> visited_;  // model files already walked
};

} // namespace

fs::path model_sdf_file(const fs::path& folder) {
  const fs::path config = folder / "model.config";
  std::error_code ec;
  if (fs::exists(config, ec)) {
    const TiXmlDocument doc = parse(config, default_asset_limits(), "model.config");
    if (doc.RootElement())
      if (const TiXmlElement* sdf = doc.RootElement()->FirstChildElement("sdf"))
        if (const std::string name = trimmed(sdf->GetText()); !name.empty()) return folder / name;
  }
  return folder / "model.sdf";
}

IncludeWalk walk_includes(const fs::path& world_file, const UriResolver& resolver, const AssetLimits& limits) {
  return Walker(resolver, limits).run(world_file);
}

} // namespace hemuro::physics
