#include "physics/world_loader.hpp"

#include "physics/assets/file_guard.hpp"
#include "physics/assets/library_output.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/assets/shape_bounds.hpp"
#include "physics/uri_resolver.hpp"
#include "physics/waypoints_file.hpp"

#include <fmt/format.h>
#include <sdf/sdf.hh>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>
#include <regex>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

Eigen::Isometry3d to_isometry(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  const auto& q = p.Rot();
  t.linear() = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
  return t;
}

Vec3 to_vec(const ignition::math::Vector3d& v) { return {v.X(), v.Y(), v.Z()}; }

std::vector<fs::path> search_paths(const fs::path& file, const std::vector<fs::path>& given) {
  std::vector<fs::path> paths = given;
  for (const fs::path& extra : {file.parent_path() / "models", file.parent_path() / ".." / "models"}) {
    std::error_code ec;
    if (fs::is_directory(extra, ec)) paths.push_back(extra.lexically_normal());
  }
  return paths;
}

std::string location(const sdf::Error& e) {
  return e.LineNumber() ? fmt::format("line {}: ", *e.LineNumber()) : std::string();
}

// sdformat reports malformed XML only on its console, e.g.
// "Error parsing XML in file [F]: Error=XML_ERROR_MISMATCHED_ELEMENT ... Line number=5: XMLElement name=link".
[[noreturn]] void throw_xml_error(const fs::path& file, const std::string& console) {
  static const std::regex pattern(R"(Error parsing XML in file \[([^\]]*)\]: (.*))");
  static const std::regex line(R"(Line number=(\d+))"), name(R"(XMLElement name=(\S+))");
  std::smatch m, l, n;
  std::regex_search(console, m, pattern);
  const std::string detail = m.size() > 2 ? m[2].str() : console;
  std::string element;
  if (std::regex_search(detail, l, line)) element = "XML line " + l[1].str();
  if (std::regex_search(detail, n, name)) element += (element.empty() ? "" : ", ") + ("<" + n[1].str() + ">");
  throw LoadError(m.size() > 1 && m[1].length() > 0 ? m[1].str() : file.string(), element,
                  "malformed XML: " + detail);
}

class WorldReader {
public:
  WorldReader(fs::path file, const WorldLoadOptions& options)
    : file_(std::move(file)), resolver_(UriSearchPaths{{}, search_paths(file_, options.model_paths)}),
      meshes_(options.meshes ? options.meshes : std::make_shared<MeshLoader>()), options_(options) {}

  std::shared_ptr<const StaticWorld> read() {
    std::error_code ec;
    if (!fs::exists(file_, ec)) throw LoadError(file_.string(), "", "world file does not exist");
    sdf::Root root;
    parse(root);
    if (root.WorldCount() == 0) throw LoadError(file_.string(), "<sdf>", "no <world> in the file");
    const sdf::World& world = *root.WorldByIndex(0);
    if (root.WorldCount() > 1)
      warn(fmt::format("{} worlds in the file: only the first, '{}', is loaded", root.WorldCount(), world.Name()));

    world_->name = world.Name();
    world_->source_file = file_.string();
    for (uint64_t i = 0; i < world.ModelCount(); ++i) {
      const sdf::Model& model = *world.ModelByIndex(i);
      ignition::math::Pose3d pose;
      check_pose(model.SemanticPose().Resolve(pose, "world"), model, "model '" + model.Name() + "'");
      read_model(model, to_isometry(pose), model.Name(), false);
    }
    if (inertia_links_named_ == 0)
      for (const auto& m : invalid_inertia_) warn("sdformat: " + m + " (ignored: static geometry needs none)");
    for (const auto& shape : world_->shapes) world_->extent.extend(shape_bounds(shape));
    read_waypoints();
    for (const auto& w : world_->warnings) spdlog::warn("{}: {}", file_.string(), w);
    return world_;
  }

private:
  void warn(std::string text) { world_->warnings.push_back(std::move(text)); }

  void parse(sdf::Root& root) {
    sdf::ParserConfig config;
    config.SetFindCallback([this](const std::string& uri) -> std::string {
      auto result = resolver_.try_resolve(uri, file_);
      if (result.ok()) return result.path.string();
      unresolved_[uri] = result.error;
      return "";
    });
    LibraryOutputCapture capture;
    const sdf::Errors errors = root.Load(file_.string(), config);

    std::vector<const sdf::Error*> fatal;
    bool tolerated = false;
    for (const auto& e : errors) {
      if (e.Code() == sdf::ErrorCode::LINK_INERTIA_INVALID) {
        invalid_inertia_.push_back(e.Message());
        tolerated = true;
      } else if (e.Code() == sdf::ErrorCode::ELEMENT_DEPRECATED || e.Code() == sdf::ErrorCode::VERSION_DEPRECATED ||
                 e.Code() == sdf::ErrorCode::ATTRIBUTE_DEPRECATED) {
        warn("sdformat: " + location(e) + e.Message());
      } else {
        fatal.push_back(&e);
      }
    }
    // A tolerated link error also fails the enclosing world with this generic one.
    if (tolerated)
      std::erase_if(fatal, [](const sdf::Error* e) {
        return e->Code() == sdf::ErrorCode::ELEMENT_INVALID && e->Message() == "Failed to load a world.";
      });
    for (const auto& m : capture.messages())
      if (!m.error) warn("sdformat: " + m.text);
    if (fatal.empty()) return;

    for (const auto& text : capture.errors())
      if (text.find("Error parsing XML") != std::string::npos) throw_xml_error(file_, text);
    throw_sdf_error(fatal, capture.errors());
  }

  [[noreturn]] void throw_sdf_error(const std::vector<const sdf::Error*>& fatal, const std::vector<std::string>& console) {
    // A failed URI lookup first (it gets our resolver's reason), else the first error with
    // an XML path, which is the innermost one.
    auto pick = [&](auto predicate) { return std::find_if(fatal.begin(), fatal.end(), predicate); };
    auto it = pick([](const sdf::Error* e) { return e->Code() == sdf::ErrorCode::URI_LOOKUP; });
    if (it == fatal.end()) it = pick([](const sdf::Error* e) { return e->XmlPath().has_value(); });
    const sdf::Error* primary = it == fatal.end() ? fatal.front() : *it;
    std::string message = location(*primary) + primary->Message();
    if (primary->Code() == sdf::ErrorCode::URI_LOOKUP)
      for (const auto& [uri, why] : unresolved_)
        if (primary->Message().find("[" + uri + "]") != std::string::npos) message = location(*primary) + why;
    // sdformat's console often has the cause ("Unable to set value [1 one 1 ] for key[size]").
    std::size_t shown = 0;
    for (const auto& text : console) {
      // On failing to read SDF, sdformat also tries the file as a URDF: that complaint is noise here.
      if (text.find("Could not find the 'robot' element") != std::string::npos) continue;
      if (message.find(text) == std::string::npos && shown++ < 2) message += "; sdformat: " + text;
    }
    shown = 0;
    for (const auto* e : fatal)
      if (e != primary && shown++ < 2) message += "; also: " + location(*e) + e->Message();
    throw LoadError(primary->FilePath().value_or(file_.string()), primary->XmlPath().value_or(""), message);
  }

  void check_pose(const sdf::Errors& errors, const sdf::Model& model, const std::string& element) {
    if (errors.empty()) return;
    const auto& e = errors.front();
    throw LoadError(model.Element() ? model.Element()->FilePath() : file_.string(), element,
                    "cannot resolve pose: " + location(e) + e.Message());
  }

  void read_model(const sdf::Model& model, const Eigen::Isometry3d& pose, const std::string& scoped_name,
                  bool static_parent) {
    const bool is_static = static_parent || model.Static();
    if (!is_static && model.LinkCount() > 0)
      warn("model '" + scoped_name + "' is not static: its collisions are used as static geometry");
    for (uint64_t i = 0; i < model.LinkCount(); ++i) {
      const sdf::Link& link = *model.LinkByIndex(i);
      const std::string link_name = "model '" + scoped_name + "' / link '" + link.Name() + "'";
      if (!invalid_inertia_.empty() && !link.Inertial().MassMatrix().IsValid()) {
        warn(link_name + ": invalid inertia, ignored (static geometry needs none)");
        ++inertia_links_named_;
      }
      for (uint64_t c = 0; c < link.CollisionCount(); ++c) read_collision(*link.CollisionByIndex(c), model, pose, link_name);
    }
    for (uint64_t i = 0; i < model.ModelCount(); ++i) {
      const sdf::Model& nested = *model.ModelByIndex(i);
      const std::string nested_name = scoped_name + "::" + nested.Name();
      ignition::math::Pose3d relative;
      check_pose(nested.SemanticPose().Resolve(relative, "__model__"), nested, "model '" + nested_name + "'");
      read_model(nested, pose * to_isometry(relative), nested_name, is_static);
    }
  }

  void read_collision(const sdf::Collision& collision, const sdf::Model& model, const Eigen::Isometry3d& model_pose,
                      const std::string& link_name) {
    const std::string origin = link_name + " / collision '" + collision.Name() + "'";
    ignition::math::Pose3d in_model;
    check_pose(collision.SemanticPose().Resolve(in_model, "__model__"), model, origin);
    const sdf::Geometry& geometry = *collision.Geom();
    Shape shape;
    shape.pose = model_pose * to_isometry(in_model);
    shape.origin = origin;
    switch (geometry.Type()) {
    case sdf::GeometryType::BOX:
      shape.kind = ShapeKind::box;
      shape.size = to_vec(geometry.BoxShape()->Size());
      break;
    case sdf::GeometryType::CYLINDER:
      shape.kind = ShapeKind::cylinder;
      shape.size = Vec3(geometry.CylinderShape()->Radius(), geometry.CylinderShape()->Radius(),
                        geometry.CylinderShape()->Length());
      break;
    case sdf::GeometryType::SPHERE:
      shape.kind = ShapeKind::sphere;
      shape.size = Vec3::Constant(geometry.SphereShape()->Radius());
      break;
    case sdf::GeometryType::PLANE: {
      shape.kind = ShapeKind::plane;
      const Vec3 normal = (shape.pose.linear() * to_vec(geometry.PlaneShape()->Normal())).normalized();
      shape.size = normal;
      shape.plane_offset = normal.dot(shape.pose.translation());
      break;
    }
    case sdf::GeometryType::MESH:
      shape.kind = ShapeKind::mesh;
      shape.mesh = read_mesh_shape(*geometry.MeshShape(), origin);
      break;
    default:
      warn(origin + ": geometry of this type (sdformat type " + std::to_string(static_cast<int>(geometry.Type())) +
           ") is not supported, skipped");
      return;
    }
    world_->shapes.push_back(std::move(shape));
  }

  std::shared_ptr<const TriangleMesh> read_mesh_shape(const sdf::Mesh& mesh, const std::string& origin) {
    const fs::path defined_in = mesh.FilePath().empty() ? file_ : fs::path(mesh.FilePath());
    const std::string element = origin + " / mesh";
    if (!mesh.Submesh().empty())
      warn(element + ": <submesh> '" + mesh.Submesh() + "' is not supported, the whole mesh is used");
    const fs::path path = resolver_.resolve(mesh.Uri(), defined_in, element);
    try {
      return meshes_->load(path, to_vec(mesh.Scale()));
    } catch (const LoadError& e) {
      throw LoadError(defined_in.string(), element, nested_mesh_error(e));
    }
  }

  void read_waypoints() {
    if (options_.waypoints_file) {
      world_->waypoints = load_waypoints(*options_.waypoints_file);
      return;
    }
    const fs::path beside = default_waypoints_file(file_);
    std::error_code ec;
    if (fs::exists(beside, ec)) world_->waypoints = load_waypoints(beside);
  }

  fs::path file_;
  UriResolver resolver_;
  std::shared_ptr<MeshLoader> meshes_;
  const WorldLoadOptions& options_;
  std::shared_ptr<StaticWorld> world_ = std::make_shared<StaticWorld>();
  std::map<std::string, std::string> unresolved_; // URI -> why our resolver failed
  std::vector<std::string> invalid_inertia_;      // sdformat's messages
  std::size_t inertia_links_named_ = 0;
};

} // namespace

std::shared_ptr<const StaticWorld> load_world(const fs::path& file, const WorldLoadOptions& options) {
  return WorldReader(file, options).read();
}

} // namespace hemuro::physics
