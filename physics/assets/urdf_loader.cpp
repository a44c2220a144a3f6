#include "physics/urdf_loader.hpp"

#include "physics/assets/inertia_check.hpp"
#include "physics/assets/library_output.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/assets/shape_bounds.hpp"
#include "physics/uri_resolver.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <map>
#include <sstream>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw LoadError(file.string(), "", "file does not exist");
  if (!fs::is_regular_file(file, ec)) throw LoadError(file.string(), "", "not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(file.string(), "", "file cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw LoadError(file.string(), "", "file cannot be read");
  return text.str();
}

// Names of the <robot>'s direct children called `tag`, in file order.
std::vector<std::string> child_names(const TiXmlElement& robot, const char* tag) {
  std::vector<std::string> names;
  for (const TiXmlElement* e = robot.FirstChildElement(tag); e != nullptr; e = e->NextSiblingElement(tag)) {
    const char* name = e->Attribute("name");
    names.emplace_back(name ? name : "");
  }
  return names;
}

struct UrdfOutline {
  std::string robot_name;
  std::vector<std::string> links;  // file order
  std::vector<std::string> joints; // file order
};

UrdfOutline outline(const fs::path& file, const std::string& text) {
  TiXmlDocument doc;
  doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error())
    throw LoadError(file.string(), fmt::format("XML line {}, column {}", doc.ErrorRow(), doc.ErrorCol()),
                    std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr) throw LoadError(file.string(), "", "no XML root element");
  if (robot->ValueStr() != "robot")
    throw LoadError(file.string(), "<" + robot->ValueStr() + ">", "root element is not <robot>: not a URDF");
  UrdfOutline out;
  out.robot_name = robot->Attribute("name") ? robot->Attribute("name") : "";
  out.links = child_names(*robot, "link");
  out.joints = child_names(*robot, "joint");
  if (out.links.empty()) throw LoadError(file.string(), "robot '" + out.robot_name + "'", "no <link> elements");
  return out;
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
  if (!model)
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
  UrdfReader(fs::path file, const std::vector<fs::path>& package_paths, MeshLoader& meshes)
    : file_(std::move(file)), resolver_(UriSearchPaths{package_paths, {}}), meshes_(meshes) {}

  std::shared_ptr<const RobotGeometry> read() {
    const std::string text = read_text(file_);
    const UrdfOutline names = outline(file_, text);
    auto robot = std::make_shared<RobotGeometry>();
    const auto model = parse(file_, text, names, robot->warnings);

    robot->name = model->getName();
    robot->source_file = file_.string();
    robot->root_link = model->getRoot()->name;
    const auto poses = link_poses(*model);
    for (const auto& name : names.links) {
      const auto link = model->getLink(name);
      if (!link) throw LoadError(file_.string(), "link '" + name + "'", "urdfdom did not keep this link");
      robot->links.push_back(read_link(*link, poses.at(name), robot->warnings));
    }
    for (const auto& name : names.joints) {
      const auto joint = model->getJoint(name);
      if (!joint) throw LoadError(file_.string(), "joint '" + name + "'", "urdfdom did not keep this joint");
      robot->joints.push_back({name, joint_type(joint->type), joint->parent_link_name, joint->child_link_name});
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
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      shape.kind = ShapeKind::cylinder;
      shape.size = Vec3(cylinder.radius, cylinder.radius, cylinder.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      shape.kind = ShapeKind::sphere;
      shape.size = Vec3::Constant(sphere.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      const fs::path path = resolver_.resolve(mesh.filename, file_, element + " / mesh");
      const Vec3 scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      shape.kind = ShapeKind::mesh;
      try {
        shape.mesh = meshes_.load(path, scale);
      } catch (const LoadError& e) {
        throw LoadError(file_.string(), element + " / mesh", "mesh '" + e.file() + "': " + e.message());
      }
      break;
    }
    }
    return shape;
  }

  static void summarise(RobotGeometry& robot) {
    robot.extent = Eigen::AlignedBox3d();
    for (const auto& link : robot.links) {
      robot.total_mass += link.mass;
      for (const auto& shape : link.collisions) {
        robot.extent.extend(shape_bounds(shape));
        robot.footprint_radius = std::max(robot.footprint_radius, planar_reach(shape));
      }
    }
  }

  fs::path file_;
  UriResolver resolver_;
  MeshLoader& meshes_;
};

} // namespace

std::shared_ptr<const RobotGeometry> load_urdf(const fs::path& file, const std::vector<fs::path>& package_paths,
                                               MeshLoader& meshes) {
  return UrdfReader(file, package_paths, meshes).read();
}

std::shared_ptr<const RobotGeometry> load_urdf(const fs::path& file, const std::vector<fs::path>& package_paths) {
  MeshLoader meshes;
  return load_urdf(file, package_paths, meshes);
}

} // namespace hemuro::physics
