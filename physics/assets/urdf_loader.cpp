#include "physics/urdf_loader.hpp"

#include "physics/assets/inertia_check.hpp"
#include "physics/assets/file_guard.hpp"
#include "physics/assets/library_output.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/assets/shape_bounds.hpp"
#include "physics/planar_hull.hpp"
#include "physics/uri_resolver.hpp"
#include "physics/xacro.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <functional>
#include <map>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

struct JointOutline {
  std::string name, parent, child;
  int line = 0;
};

// Where a line of the text read is: "XML line N", or for an expanded xacro the line of its source.
using LineOrigin = std::function<std::string(int)>;

struct UrdfOutline {
  LineOrigin where;
  std::string robot_name;
  std::vector<std::string> links;              // file order
  std::vector<JointOutline> joints;            // file order
  std::map<std::string, std::size_t> collisions; // <collision> elements per link, as written
};

std::string attribute(const TiXmlElement& e, const char* name) {
  const char* value = e.Attribute(name);
  return value ? value : "";
}

std::string child_link(const TiXmlElement& joint, const char* tag) {
  const TiXmlElement* e = joint.FirstChildElement(tag);
  return e ? attribute(*e, "link") : "";
}

// A name that still holds xacro: the file was not expanded (or an escaped $${ left one).
void check_expanded(const fs::path& file, const std::string& what, const std::string& name) {
  if (name.find("${") != std::string::npos || name.find("$(") != std::string::npos)
    throw LoadError(file.string(), what + " '" + name + "'",
                    "the name holds xacro syntax that was not expanded (a .xacro file, or a URDF written by xacro "
                    "with $${ escapes?)");
}

UrdfOutline outline(const fs::path& file, const std::string& text, const AssetLimits& limits, LineOrigin where) {
  TiXmlDocument doc;
  doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error())
    throw LoadError(file.string(), fmt::format("{}, column {}", where(doc.ErrorRow()), doc.ErrorCol()),
                    std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr) throw LoadError(file.string(), "", "no XML root element");
  if (robot->ValueStr() != "robot")
    throw LoadError(file.string(), "<" + robot->ValueStr() + ">", "root element is not <robot>: not a URDF");
  UrdfOutline out;
  out.where = std::move(where);
  out.robot_name = attribute(*robot, "name");
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
    out.links.push_back(attribute(*e, "name"));
    std::size_t& n = out.collisions[out.links.back()];
    for (const TiXmlElement* c = e->FirstChildElement("collision"); c != nullptr; c = c->NextSiblingElement("collision")) ++n;
  }
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e != nullptr; e = e->NextSiblingElement("joint"))
    out.joints.push_back({attribute(*e, "name"), child_link(*e, "parent"), child_link(*e, "child"), e->Row()});
  if (out.links.empty()) throw LoadError(file.string(), "robot '" + out.robot_name + "'", "no <link> elements");
  check_expanded(file, "robot", out.robot_name);
  for (const auto& l : out.links) check_expanded(file, "link", l);
  for (const auto& j : out.joints) check_expanded(file, "joint", j.name);
  if (out.links.size() > limits.max_urdf_links || out.joints.size() > limits.max_urdf_links)
    throw LoadError(file.string(), "robot '" + out.robot_name + "'",
                    fmt::format("{} links and {} joints, more than the limit of {}", out.links.size(),
                                out.joints.size(), limits.max_urdf_links));
  return out;
}

// The joints must make the links one tree: every link one parent at most, one root, no cycle.
// urdfdom checks less (a cycle away from the root passes) and names less.
void check_tree(const fs::path& file, const UrdfOutline& outline) {
  std::map<std::string, const JointOutline*> parent_joint; // child link -> its joint
  std::map<std::string, std::vector<std::string>> children;
  std::map<std::string, bool> known;
  for (const auto& l : outline.links) known[l] = true;
  for (const auto& j : outline.joints) {
    const std::string element = fmt::format("joint '{}' ({})", j.name, outline.where(j.line));
    for (const std::string* link : {&j.parent, &j.child})
      if (!known.count(*link)) throw LoadError(file.string(), element, "refers to the unknown link '" + *link + "'");
    if (j.parent == j.child) throw LoadError(file.string(), element, "joins link '" + j.child + "' to itself");
    if (auto [it, fresh] = parent_joint.emplace(j.child, &j); !fresh)
      throw LoadError(file.string(), element,
                      fmt::format("link '{}' already has the parent joint '{}': a link has one parent", j.child,
                                  it->second->name));
    children[j.parent].push_back(j.child);
  }
  std::vector<std::string> roots;
  for (const auto& l : outline.links)
    if (!parent_joint.count(l)) roots.push_back(l);
  if (roots.empty()) {
    const JointOutline& j = *parent_joint.at(outline.links.front());
    throw LoadError(file.string(), fmt::format("joint '{}' ({})", j.name, outline.where(j.line)),
                    "the joints form a cycle through every link: there is no root link");
  }
  if (roots.size() > 1)
    throw LoadError(file.string(), "link '" + roots[1] + "'",
                    fmt::format("{} links have no parent joint ('{}', '{}', ...): the links are not one tree",
                                roots.size(), roots[0], roots[1]));
  std::map<std::string, bool> reached{{roots[0], true}};
  std::vector<std::string> open{roots[0]};
  while (!open.empty()) {
    const std::string link = open.back();
    open.pop_back();
    for (const auto& c : children[link])
      if (reached.emplace(c, true).second) open.push_back(c);
  }
  for (const auto& l : outline.links)
    if (!reached.count(l)) {
      const JointOutline& j = *parent_joint.at(l);
      throw LoadError(file.string(), fmt::format("joint '{}' ({})", j.name, outline.where(j.line)),
                      "link '" + l + "' is on a cycle of joints not connected to the root link '" + roots[0] + "'");
    }
}

urdf::ModelInterfaceSharedPtr parse(const fs::path& file, const std::string& text, const UrdfOutline& outline,
                                    std::vector<std::string>& warnings) {
  LibraryOutputCapture capture;
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  std::string errors;
  for (const auto& m : capture.messages()) {
    if (m.error) errors += (errors.empty() ? "" : "; ") + m.text;
    else warnings.push_back("urdfdom: " + m.text);
  }
  if (!thrown.empty()) errors += (errors.empty() ? "" : "; ") + thrown;
  // urdfdom drops an element it cannot read (mass="heavy", <sphere/> without a radius, NaN) and goes on.
  if (!model || !errors.empty())
    throw LoadError(file.string(), "robot '" + outline.robot_name + "'",
                    "urdfdom rejects the file: " + (errors.empty() ? std::string("no reason given") : errors));
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

// Every link's pose in the root-link frame at the zero joint configuration.
std::map<std::string, Eigen::Isometry3d> link_poses(const urdf::ModelInterface& model) {
  std::map<std::string, Eigen::Isometry3d> poses;
  std::vector<urdf::LinkConstSharedPtr> open{model.getRoot()};
  poses[model.getRoot()->name] = Eigen::Isometry3d::Identity();
  while (!open.empty()) {
    auto link = open.back();
    open.pop_back();
    for (const auto& joint : link->child_joints) {
      poses[joint->child_link_name] = poses[link->name] * to_isometry(joint->parent_to_joint_origin_transform);
      if (auto child = model.getLink(joint->child_link_name)) open.push_back(child);
    }
  }
  return poses;
}

std::string joint_type(int type) {
  switch (type) {
  case urdf::Joint::REVOLUTE: return "revolute";
  case urdf::Joint::CONTINUOUS: return "continuous";
  case urdf::Joint::PRISMATIC: return "prismatic";
  case urdf::Joint::FLOATING: return "floating";
  case urdf::Joint::PLANAR: return "planar";
  case urdf::Joint::FIXED: return "fixed";
  default: return "unknown";
  }
}

Eigen::Matrix3d inertia_matrix(const urdf::Inertial& i) {
  Eigen::Matrix3d m;
  m << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  return m;
}

class UrdfReader {
public:
  UrdfReader(fs::path file, const std::vector<fs::path>& package_paths, MeshLoader& meshes,
             const std::map<std::string, std::string>& xacro_args)
    : file_(std::move(file)), package_paths_(package_paths), resolver_(UriSearchPaths{package_paths, {}}),
      meshes_(meshes), xacro_args_(xacro_args) {}

  std::shared_ptr<const RobotGeometry> read() {
    std::string text = read_xml_file(file_, meshes_.limits(), "URDF");
    auto robot = std::make_shared<RobotGeometry>();
    LineOrigin where = [](int line) { return fmt::format("XML line {}", line); };
    if (uses_xacro(file_, text)) {
      auto expansion = std::make_shared<XacroExpansion>(expand_xacro(file_, {xacro_args_, package_paths_}, meshes_.limits()));
      text = expansion->xml;
      for (const auto& w : expansion->warnings) robot->warnings.push_back("xacro: " + w);
      where = [expansion](int line) { return expansion->origin_of(line); };
    }
    const UrdfOutline names = outline(file_, text, meshes_.limits(), std::move(where));
    check_tree(file_, names);
    const auto model = parse(file_, text, names, robot->warnings);

    robot->name = model->getName();
    robot->source_file = file_.string();
    robot->root_link = model->getRoot()->name;
    const auto poses = link_poses(*model);
    for (const auto& name : names.links) {
      const auto link = model->getLink(name);
      if (!link) throw LoadError(file_.string(), "link '" + name + "'", "urdfdom did not keep this link");
      if (link->collision_array.size() != names.collisions.at(name))
        throw LoadError(file_.string(), "link '" + name + "'",
                        fmt::format("{} <collision> elements written, urdfdom kept {}", names.collisions.at(name),
                                    link->collision_array.size()));
      robot->links.push_back(read_link(*link, poses.at(name), robot->warnings));
    }
    for (const auto& j : names.joints) {
      const auto joint = model->getJoint(j.name);
      if (!joint) throw LoadError(file_.string(), "joint '" + j.name + "'", "urdfdom did not keep this joint");
      check_finite(to_isometry(joint->parent_to_joint_origin_transform), "joint '" + j.name + "' / origin");
      robot->joints.push_back({j.name, joint_type(joint->type), joint->parent_link_name, joint->child_link_name});
    }
    summarise(*robot);
    for (const auto& w : robot->warnings) spdlog::warn("{}: {}", file_.string(), w);
    return robot;
  }

private:
  LinkGeometry read_link(const urdf::Link& link, const Eigen::Isometry3d& pose, std::vector<std::string>& warnings) {
    LinkGeometry out;
    out.name = link.name;
    const std::string where = "link '" + link.name + "'";
    std::vector<Shape> local; // in the link frame, for the inertia check
    for (std::size_t i = 0; i < link.collision_array.size(); ++i) {
      const auto& collision = *link.collision_array[i];
      std::string element = where + " / collision " + std::to_string(i);
      if (!collision.name.empty()) element += " '" + collision.name + "'";
      if (!collision.geometry) {
        warnings.push_back(element + ": no geometry, skipped");
        continue;
      }
      Shape shape = read_shape(*collision.geometry, element);
      shape.pose = to_isometry(collision.origin);
      check_finite(shape.pose, element + " / origin");
      shape.origin = element;
      local.push_back(shape);
      shape.pose = pose * shape.pose;
      out.collisions.push_back(std::move(shape));
    }
    if (link.collision_array.empty()) warnings.push_back(where + ": no <collision>");

    if (!link.inertial) {
      warnings.push_back(where + ": no <inertial> (taken as massless)");
      return out;
    }
    const auto& inertial = *link.inertial;
    const Eigen::Isometry3d frame = to_isometry(inertial.origin);
    check_finite(frame, where + " / inertial / origin");
    if (!std::isfinite(inertial.mass) || !inertia_matrix(inertial).allFinite())
      throw LoadError(file_.string(), where + " / inertial", "mass and inertia must be finite numbers");
    out.mass = inertial.mass;
    out.inertia = frame.linear() * inertia_matrix(inertial) * frame.linear().transpose();
    double reach = 0;
    for (const auto& s : local) reach = std::max(reach, reach_from(s, frame.translation()));
    for (const auto& problem : check_inertia({inertial.mass, inertia_matrix(inertial), reach}))
      warnings.push_back(where + ": implausible inertial: " + problem);
    return out;
  }

  Shape read_shape(const urdf::Geometry& geometry, const std::string& element) {
    Shape shape;
    switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      shape.kind = ShapeKind::box;
      shape.size = Vec3(box.dim.x, box.dim.y, box.dim.z);
      check_size(shape.size, element + " / box", "size");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      shape.kind = ShapeKind::cylinder;
      shape.size = Vec3(cylinder.radius, cylinder.radius, cylinder.length);
      check_size(shape.size, element + " / cylinder", "radius and length");
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      shape.kind = ShapeKind::sphere;
      shape.size = Vec3::Constant(sphere.radius);
      check_size(shape.size, element + " / sphere", "radius");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      const Vec3 scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      check_mesh_scale(scale, file_.string(), element + " / mesh");
      const fs::path path = resolver_.resolve(mesh.filename, file_, element + " / mesh");
      shape.kind = ShapeKind::mesh;
      try {
        shape.mesh = meshes_.load(path, scale);
      } catch (const LoadError& e) {
        throw LoadError(file_.string(), element + " / mesh", nested_mesh_error(e));
      }
      break;
    }
    }
    return shape;
  }

  void check_finite(const Eigen::Isometry3d& pose, const std::string& element) const {
    if (!pose.matrix().allFinite())
      throw LoadError(file_.string(), element, "position and rotation must be finite numbers (no NaN or infinity)");
  }

  void check_size(const Vec3& size, const std::string& element, const char* what) const {
    if (!size.allFinite() || (size.array() <= 0.0).any())
      throw LoadError(file_.string(), element,
                      fmt::format("{} must be finite and positive, got ({}, {}, {})", what, size.x(), size.y(), size.z()));
  }

  static void summarise(RobotGeometry& robot) {
    robot.extent = Eigen::AlignedBox3d();
    std::vector<Eigen::Vector2d> outline;
    for (const auto& link : robot.links) {
      robot.total_mass += link.mass;
      for (const auto& shape : link.collisions) {
        robot.extent.extend(shape_bounds(shape));
        robot.footprint_radius = std::max(robot.footprint_radius, planar_reach(shape));
        planar_points(shape, outline);
      }
    }
    robot.footprint = planar_hull(std::move(outline));
    if (robot.footprint.size() < 3) robot.footprint.clear(); // no area: a circle of footprint_radius
  }

  fs::path file_;
  std::vector<fs::path> package_paths_;
  UriResolver resolver_;
  MeshLoader& meshes_;
  const std::map<std::string, std::string>& xacro_args_;
};

} // namespace

std::shared_ptr<const RobotGeometry> load_urdf(const fs::path& file, const std::vector<fs::path>& package_paths,
                                               MeshLoader& meshes, const std::map<std::string, std::string>& xacro_args) {
  return UrdfReader(file, package_paths, meshes, xacro_args).read();
}

std::shared_ptr<const RobotGeometry> load_urdf(const fs::path& file, const std::vector<fs::path>& package_paths,
                                               MeshLoader& meshes) {
  return load_urdf(file, package_paths, meshes, {});
}

std::shared_ptr<const RobotGeometry> load_urdf(const fs::path& file, const std::vector<fs::path>& package_paths) {
  MeshLoader meshes;
  return load_urdf(file, package_paths, meshes);
}

} // namespace hemuro::physics
