#include "physics/assets/world_instancing.hpp"

#include <ignition/math/Pose3.hh>
#include <tinyxml.h>

#include <map>
#include <set>
#include <sstream>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

std::string text_of(const TiXmlElement* e) {
  if (!e || !e->GetText()) return "";
  std::string s = e->GetText();
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string print(const TiXmlNode& node) {
  TiXmlPrinter printer;
  printer.SetIndent("");
  printer.SetLineBreak("");
  node.Accept(&printer);
  return printer.CStr();
}

// "x y z roll pitch yaw" with no attributes (so no relative_to, degrees or quaternions).
std::optional<Eigen::Isometry3d> parse_pose(const TiXmlElement& pose) {
  if (pose.FirstAttribute() != nullptr) return std::nullopt;
  std::istringstream in(text_of(&pose));
  double v[6];
  for (double& x : v)
    if (!(in >> x)) return std::nullopt;
  std::string rest;
  if (in >> rest) return std::nullopt;
  const ignition::math::Pose3d p(v[0], v[1], v[2], v[3], v[4], v[5]);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  const auto& q = p.Rot();
  t.linear() = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
  return t;
}

} // namespace

std::optional<InstancedWorld> plan_instances(const std::string& world_text, const fs::path& world_file,
                                             std::size_t models_per_batch) {
  TiXmlDocument doc;
  doc.Parse(world_text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error() || !doc.RootElement() || doc.RootElement()->ValueStr() != "sdf") return std::nullopt;
  const TiXmlElement* sdf = doc.RootElement();
  const TiXmlElement* world = sdf->FirstChildElement("world");
  if (!world || world->NextSiblingElement("world")) return std::nullopt;

  InstancedWorld plan;
  plan.world_name = world->Attribute("name") ? world->Attribute("name") : "";
  std::map<std::string, std::size_t> group_of; // key (element without name and pose) -> group
  std::vector<TiXmlElement> representatives;
  std::set<std::string> names;
  for (const TiXmlElement* e = world->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->ValueStr();
    if (tag == "frame" || tag == "joint") return std::nullopt; // models may be posed relative to these
    if (tag != "model" && tag != "include") continue;
    TiXmlElement key = *e;
    ModelInstance instance;
    if (const TiXmlElement* pose = e->FirstChildElement("pose")) {
      auto parsed = parse_pose(*pose);
      if (!parsed || pose->NextSiblingElement("pose")) return std::nullopt;
      instance.has_pose = true;
      instance.pose = *parsed;
      key.RemoveChild(key.FirstChildElement("pose"));
    }
    if (tag == "model") {
      instance.name = e->Attribute("name") ? e->Attribute("name") : "";
      key.RemoveAttribute("name");
    } else {
      instance.name = text_of(e->FirstChildElement("name"));
      instance.include_uri = text_of(e->FirstChildElement("uri"));
      if (TiXmlElement* n = key.FirstChildElement("name")) key.RemoveChild(n);
      if (TiXmlElement* uri = key.FirstChildElement("uri")) {
        const std::string written = text_of(uri);
        if (!written.empty() && written.find("://") == std::string::npos && fs::path(written).is_relative()) {
          uri->Clear();
          uri->LinkEndChild(new TiXmlText((world_file.parent_path() / written).lexically_normal().string()));
        }
      }
    }
    // Duplicate or unknown names are libsdformat's to report: read the world whole.
    if (!instance.name.empty() && !names.insert(instance.name).second) return std::nullopt;
    const std::string printed = print(key);
    auto [it, fresh] = group_of.emplace(printed, plan.groups.size());
    if (fresh) {
      plan.groups.emplace_back();
      TiXmlElement representative = key;
      if (tag == "model") representative.SetAttribute("name", instance.name);
      else if (!instance.name.empty()) {
        auto* name = new TiXmlElement("name");
        name->LinkEndChild(new TiXmlText(instance.name));
        representative.LinkEndChild(name);
      }
      representatives.push_back(representative);
    }
    plan.groups[it->second].push_back(std::move(instance));
    ++plan.instances;
  }
  // Nothing to share and one batch: read whole. Batches bound libsdformat's memory even without sharing.
  if (plan.groups.empty() || (plan.groups.size() == plan.instances && plan.instances <= models_per_batch))
    return std::nullopt;
  for (const auto& group : plan.groups) // includes without <name> share the model's name: libsdformat's to report
    if (group.size() > 1)
      for (const auto& instance : group)
        if (instance.name.empty()) return std::nullopt;

  TiXmlElement sdf_shell = *sdf;
  sdf_shell.Clear();
  for (std::size_t first = 0; first < representatives.size(); first += models_per_batch) {
    TiXmlElement batch_world("world");
    batch_world.SetAttribute("name", "hemuro_instances");
    for (std::size_t g = first; g < std::min(representatives.size(), first + models_per_batch); ++g)
      batch_world.InsertEndChild(representatives[g]);
    TiXmlElement batch_sdf = sdf_shell;
    batch_sdf.InsertEndChild(batch_world);
    plan.batches.push_back("<?xml version=\"1.0\"?>" + print(batch_sdf));
    plan.first_group.push_back(first);
  }
  return plan;
}

} // namespace hemuro::physics
