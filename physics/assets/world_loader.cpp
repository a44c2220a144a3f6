#include "physics/world_loader.hpp"

#include "physics/assets/file_guard.hpp"
#include "physics/assets/include_walk.hpp"
#include "physics/assets/sdf_output.hpp"
#include "physics/assets/shape_bounds.hpp"
#include "physics/assets/world_instancing.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/uri_resolver.hpp"
#include "physics/waypoints_file.hpp"

#include <fmt/format.h>
#include <sdf/sdf.hh>
#include <spdlog/spdlog.h>
#include <tinyxml.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kModelsPerBatch = 64;       // distinct models per libsdformat read (bounds its memory)
constexpr std::size_t kWholeReadForErrors = 500;  // up to this many models, a failed shared read is redone whole
constexpr std::size_t kAbsurdPosesListed = 10;

Eigen::Isometry3d to_isometry(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  const auto& q = p.Rot();
  t.linear() = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
  return t;
}

Vec3 to_vec(const ignition::math::Vector3d& v) { return {v.X(), v.Y(), v.Z()}; }

UriSearchPaths search_paths(const fs::path& file, const WorldLoadOptions& options) {
  UriSearchPaths paths{{}, options.model_paths};
  if (options.use_environment) paths = with_environment(std::move(paths));
  for (const fs::path& extra : {file.parent_path() / "models", file.parent_path() / ".." / "models"}) {
    std::error_code ec;
    if (fs::is_directory(extra, ec)) paths.model_paths.push_back(extra.lexically_normal());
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

bool reserved_world_name(const sdf::Error& e) {
  return e.Code() == sdf::ErrorCode::RESERVED_NAME && e.Message().find("world name") != std::string::npos;
}

// A batch read from a string names no file: the world file stands for it, without line numbers.
struct SharedReadFailed {
  sdf::Errors errors;
};

class WorldReader {
public:
  WorldReader(fs::path file, const WorldLoadOptions& options)
    : file_(std::move(file)), resolver_(search_paths(file_, options)),
      meshes_(options.meshes ? options.meshes : std::make_shared<MeshLoader>()), limits_(meshes_->limits()),
      options_(options) {}

  std::shared_ptr<const StaticWorld> read() {
    const std::string text = read_xml_file(file_, limits_, "world");
    walk_ = walk_includes(file_, resolver_, limits_);
    world_->source_file = file_.string();
    bool done = false;
    if (options_.share_repeated_models)
      if (auto plan = plan_instances(text, file_, kModelsPerBatch)) done = read_shared(*plan);
    if (!done) read_whole();
    if (inertia_links_named_ == 0)
      for (const auto& m : invalid_inertia_) warn("sdformat: " + m + " (ignored: static geometry needs none)");
    report_mesh_failures();
    summarise();
    read_waypoints();
    for (const auto& w : world_->warnings) spdlog::warn("{}: {}", file_.string(), w);
    return world_;
  }

private:
  void warn(std::string text) { world_->warnings.push_back(std::move(text)); }

  // ---- reading through libsdformat

  sdf::ParserConfig config() {
    sdf::ParserConfig config;
    config.SetFindCallback([this](const std::string& uri) -> std::string {
      if (auto known = walk_.resolved.find(uri); known != walk_.resolved.end()) return known->second.string();
      auto result = resolver_.try_resolve(uri, file_);
      if (result.ok()) return result.path.string();
      unresolved_[uri] = result.error;
      return "";
    });
    return config;
  }

  void read_whole() {
    world_->shapes.clear(); // what a failed shared read left
    world_->warnings.clear();
    invalid_inertia_.clear();
    inertia_links_named_ = model_instances_ = 0;
    failed_meshes_.clear();
    mesh_failure_order_.clear();
    sdf::Root root;
    {
      SdfOutputCapture capture;
      const sdf::Errors errors = root.Load(file_.string(), config());
      check_errors(errors, capture, false);
    }
    if (root.WorldCount() == 0) throw LoadError(file_.string(), "<sdf>", "no <world> in the file");
    const sdf::World& world = *root.WorldByIndex(0);
    if (root.WorldCount() > 1)
      warn(fmt::format("{} worlds in the file: only the first, '{}', is loaded", root.WorldCount(), world.Name()));
    name_world(world.Name());
    for (uint64_t i = 0; i < world.ModelCount(); ++i) {
      const sdf::Model& model = *world.ModelByIndex(i);
      ignition::math::Pose3d pose;
      check_pose(model.SemanticPose().Resolve(pose, "world"), model, "model '" + model.Name() + "'");
      read_model(model, to_isometry(pose), model.Name(), false);
    }
  }

  // The world as batches of distinct models; false when it must be read whole to report its errors.
  bool read_shared(const InstancedWorld& plan) {
    name_world(plan.world_name);
    try {
      for (std::size_t b = 0; b < plan.batches.size(); ++b) {
        sdf::Root root;
        {
          SdfOutputCapture capture;
          const sdf::Errors errors = root.LoadSdfString(plan.batches[b], config());
          check_errors(errors, capture, true);
        }
        const sdf::World& world = *root.WorldByIndex(0);
        const std::size_t end = b + 1 < plan.batches.size() ? plan.first_group[b + 1] : plan.groups.size();
        for (std::size_t g = plan.first_group[b]; g < end; ++g) read_group(world, plan.groups[g]);
      }
    } catch (const SharedReadFailed& failed) {
      if (plan.instances <= kWholeReadForErrors) return false;
      throw_sdf_error(failed.errors, {});
    }
    return true;
  }

  void read_group(const sdf::World& world, const std::vector<ModelInstance>& group) {
    const ModelInstance& first = group.front();
    const std::string name = first.name.empty() ? included_model_name(first.include_uri) : first.name;
    if (name.empty() || !world.ModelNameExists(name)) return; // an include of a light or an actor: no collisions
    const sdf::Model& model = *world.ModelByName(name);
    for (const ModelInstance& instance : group) {
      Eigen::Isometry3d pose = instance.pose;
      if (!instance.has_pose) {
        ignition::math::Pose3d own;
        check_pose(model.SemanticPose().Resolve(own, "world"), model, "model '" + name + "'");
        pose = to_isometry(own);
      }
      read_model(model, pose, instance.name.empty() ? name : instance.name, false);
    }
  }

  // The name of the <model> in the file an include refers to ("" for a light or an actor).
  std::string included_model_name(const std::string& uri) const {
    const auto found = walk_.resolved.find(uri);
    if (found == walk_.resolved.end()) return "";
    const fs::path sdf = fs::is_directory(found->second) ? model_sdf_file(found->second) : found->second;
    TiXmlDocument doc;
    const std::string text = read_xml_file(sdf, limits_, "included model");
    doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
    const TiXmlElement* root = doc.RootElement();
    const TiXmlElement* model = root ? root->FirstChildElement("model") : nullptr;
    return model && model->Attribute("name") ? model->Attribute("name") : "";
  }

  void name_world(const std::string& name) {
    world_->name = name;
    if (name == "world")
      warn("world name 'world' is reserved by SDFormat 1.7 (libsdformat refuses it): tolerated, the world loads");
  }

  void check_errors(const sdf::Errors& errors, const SdfOutputCapture& capture, bool shared) {
    std::vector<const sdf::Error*> fatal;
    bool tolerated = false;
    for (const auto& e : errors) {
      if (e.Code() == sdf::ErrorCode::LINK_INERTIA_INVALID) {
        if (std::find(invalid_inertia_.begin(), invalid_inertia_.end(), e.Message()) == invalid_inertia_.end())
          invalid_inertia_.push_back(e.Message());
        tolerated = true;
      } else if (reserved_world_name(e)) {
        tolerated = true; // warned about by name_world
      } else if (e.Code() == sdf::ErrorCode::ELEMENT_DEPRECATED || e.Code() == sdf::ErrorCode::VERSION_DEPRECATED ||
                 e.Code() == sdf::ErrorCode::ATTRIBUTE_DEPRECATED) {
        warn("sdformat: " + location(e) + e.Message());
      } else {
        fatal.push_back(&e);
      }
    }
    // A tolerated error also fails the enclosing world with this generic one.
    if (tolerated)
      std::erase_if(fatal, [](const sdf::Error* e) {
        return e->Code() == sdf::ErrorCode::ELEMENT_INVALID && e->Message() == "Failed to load a world.";
      });
    for (const auto& m : capture.messages())
      if (!m.error) warn("sdformat: " + m.text);
    if (fatal.empty()) {
      if (!walk_.unresolved.empty()) {
        const auto& u = walk_.unresolved.front();
        throw LoadError(u.file.string(), u.element, "cannot resolve: " + u.reason);
      }
      if (!unresolved_.empty()) {
        const auto& [uri, why] = *unresolved_.begin();
        throw LoadError(file_.string(), "include '" + uri + "'", "cannot resolve: " + why);
      }
      return;
    }
    if (shared) {
      sdf::Errors kept;
      for (const auto* e : fatal) kept.push_back(*e);
      throw SharedReadFailed{kept};
    }
    for (const auto& text : capture.errors())
      if (text.find("Error parsing XML") != std::string::npos) throw_xml_error(file_, text);
    std::vector<sdf::Error> kept;
    for (const auto* e : fatal) kept.push_back(*e);
    throw_sdf_error(kept, capture.errors());
  }

  [[noreturn]] void throw_sdf_error(const std::vector<sdf::Error>& fatal, const std::vector<std::string>& console) {
    // A failed URI lookup first (it gets our resolver's reason), else the first error with
    // an XML path, which is the innermost one.
    auto pick = [&](auto predicate) { return std::find_if(fatal.begin(), fatal.end(), predicate); };
    auto it = pick([](const sdf::Error& e) { return e.Code() == sdf::ErrorCode::URI_LOOKUP; });
    if (it == fatal.end()) it = pick([](const sdf::Error& e) { return e.XmlPath().has_value(); });
    const sdf::Error& primary = it == fatal.end() ? fatal.front() : *it;
    std::string message = location(primary) + primary.Message();
    if (primary.Code() == sdf::ErrorCode::URI_LOOKUP)
      for (const auto& [uri, why] : unresolved_)
        if (primary.Message().find("[" + uri + "]") != std::string::npos) message = location(primary) + why;
    // sdformat's console often has the cause ("Unable to set value [1 one 1 ] for key[size]").
    std::size_t shown = 0;
    for (const auto& text : console) {
      // On failing to read SDF, sdformat also tries the file as a URDF: that complaint is noise here.
      if (text.find("Could not find the 'robot' element") != std::string::npos) continue;
      if (message.find(text) == std::string::npos && shown++ < 2) message += "; sdformat: " + text;
    }
    shown = 0;
    for (const auto& e : fatal)
      if (&e != &primary && shown++ < 2) message += "; also: " + location(e) + e.Message();
    std::string file = primary.FilePath().value_or(file_.string());
    if (file.empty() || file == "data-string") file = file_.string();
    throw LoadError(file, primary.XmlPath().value_or(""), message);
  }

  void check_pose(const sdf::Errors& errors, const sdf::Model& model, const std::string& element) {
    if (errors.empty()) return;
    const auto& e = errors.front();
    throw LoadError(defined_in(model.Element() ? model.Element()->FilePath() : ""), element,
                    "cannot resolve pose: " + location(e) + e.Message());
  }

  fs::path defined_in(const std::string& sdf_file) const {
    if (sdf_file.empty() || sdf_file == "data-string") return file_;
    return sdf_file;
  }

  // ---- models and collisions

  void read_model(const sdf::Model& model, const Eigen::Isometry3d& pose, const std::string& scoped_name,
                  bool static_parent) {
    if (++model_instances_ > limits_.max_world_models)
      throw LoadError(file_.string(), "model '" + scoped_name + "'",
                      fmt::format("more than {} model instances (nested ones included), the limit",
                                  limits_.max_world_models));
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

  void check_size(const Vec3& size, const sdf::Model& model, const std::string& element) const {
    if (!size.allFinite() || (size.array() <= 0.0).any())
      throw LoadError(defined_in(model.Element() ? model.Element()->FilePath() : "").string(), element,
                      fmt::format("size must be finite and positive, got ({}, {}, {})", size.x(), size.y(), size.z()));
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
      check_size(shape.size, model, origin + " / box");
      break;
    case sdf::GeometryType::CYLINDER:
      shape.kind = ShapeKind::cylinder;
      shape.size = Vec3(geometry.CylinderShape()->Radius(), geometry.CylinderShape()->Radius(),
                        geometry.CylinderShape()->Length());
      check_size(shape.size, model, origin + " / cylinder");
      break;
    case sdf::GeometryType::SPHERE:
      shape.kind = ShapeKind::sphere;
      shape.size = Vec3::Constant(geometry.SphereShape()->Radius());
      check_size(shape.size, model, origin + " / sphere");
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
      if (!shape.mesh) return; // reported with every other failing mesh
      break;
    default:
      warn(origin + ": geometry of this type (sdformat type " + std::to_string(static_cast<int>(geometry.Type())) +
           ") is not supported, skipped");
      return;
    }
    if (!shape.pose.matrix().allFinite())
      throw LoadError(defined_in(model.Element() ? model.Element()->FilePath() : "").string(), origin,
                      "pose is not finite (NaN or infinity)");
    world_->shapes.push_back(std::move(shape));
  }

  std::shared_ptr<const TriangleMesh> read_mesh_shape(const sdf::Mesh& mesh, const std::string& origin) {
    const fs::path referencing = defined_in(mesh.FilePath());
    const std::string element = origin + " / mesh";
    if (!mesh.Submesh().empty())
      warn(element + ": <submesh> '" + mesh.Submesh() + "' is not supported, the whole mesh is used");
    try {
      check_mesh_scale(to_vec(mesh.Scale()), referencing.string(), element);
      const UriResolution where = resolver_.try_resolve(mesh.Uri(), referencing);
      if (!where.ok())
        throw LoadError(referencing.string(), element,
                        "cannot resolve: " + where.error +
                          "; add the folder that holds the model with --model-path or GAZEBO_MODEL_PATH");
      const std::string key = where.path.string();
      if (auto failed = failed_meshes_.find(key); failed != failed_meshes_.end()) {
        ++failed->second.uses;
        return nullptr;
      }
      try {
        auto loaded = meshes_->load(where.path, to_vec(mesh.Scale()));
        mesh_files_.insert(key);
        return loaded;
      } catch (const LoadError& e) {
        failed_meshes_.emplace(key, MeshFailure{LoadError(referencing.string(), element, nested_mesh_error(e)), 1});
        mesh_failure_order_.push_back(key);
        return nullptr;
      }
    } catch (const LoadError& e) {
      const std::string key = std::string("\n") + e.what(); // unresolved URIs and bad scales, one entry each
      if (failed_meshes_.emplace(key, MeshFailure{e, 1}).second) mesh_failure_order_.push_back(key);
      return nullptr;
    }
  }

  void report_mesh_failures() const {
    if (mesh_failure_order_.empty()) return;
    const LoadError& first = failed_meshes_.at(mesh_failure_order_.front()).error;
    if (mesh_failure_order_.size() == 1) throw first;
    std::string message = fmt::format("{} collision meshes cannot be loaded:", mesh_failure_order_.size());
    for (std::size_t i = 0; i < mesh_failure_order_.size(); ++i) {
      const MeshFailure& f = failed_meshes_.at(mesh_failure_order_[i]);
      message += fmt::format(" [{}] {}{}", i + 1, f.error.what(), f.uses > 1 ? fmt::format(" (used {} times)", f.uses) : "");
    }
    throw LoadError(first.file(), first.element(), message);
  }

  // The extent without absurdly placed shapes (published worlds have static models at z = -7.6e8 m).
  void summarise() {
    std::size_t absurd = 0, triangles = 0;
    std::set<const TriangleMesh*> counted;
    for (const auto& shape : world_->shapes) {
      if (shape.mesh && counted.insert(shape.mesh.get()).second) triangles += shape.mesh->triangles.size();
      if (shape.kind == ShapeKind::plane) continue;
      const Eigen::AlignedBox3d bounds = shape_bounds(shape);
      const double reach = bounds.isEmpty() ? 0.0 : std::max(bounds.min().cwiseAbs().maxCoeff(), bounds.max().cwiseAbs().maxCoeff());
      if (!(reach <= limits_.absurd_distance)) {
        if (absurd++ < kAbsurdPosesListed)
          warn(fmt::format("{}: at ({:.4g}, {:.4g}, {:.4g}) m, more than {:g} m from the origin: an absurd pose, kept "
                           "out of the extent",
                           shape.origin, shape.pose.translation().x(), shape.pose.translation().y(),
                           shape.pose.translation().z(), limits_.absurd_distance));
        continue;
      }
      world_->extent.extend(bounds);
    }
    if (absurd > kAbsurdPosesListed) warn(fmt::format("{} more shapes with absurd poses", absurd - kAbsurdPosesListed));
    if (triangles > limits_.max_world_triangles)
      throw LoadError(file_.string(), "",
                      fmt::format("collision meshes hold {} triangles, more than the limit of {} for a world", triangles,
                                  limits_.max_world_triangles));
    for (const auto& f : walk_.files) world_->input_files.push_back(f.string());
    for (const auto& f : mesh_files_) world_->input_files.push_back(f);
  }

  void read_waypoints() {
    fs::path file = options_.waypoints_file ? *options_.waypoints_file : default_waypoints_file(file_);
    std::error_code ec;
    if (!options_.waypoints_file && !fs::exists(file, ec)) return;
    world_->waypoints = load_waypoints(file);
    world_->input_files.push_back(file.string());
  }

  struct MeshFailure {
    LoadError error;
    std::size_t uses = 0;
  };

  fs::path file_;
  UriResolver resolver_;
  std::shared_ptr<MeshLoader> meshes_;
  const AssetLimits& limits_;
  const WorldLoadOptions& options_;
  IncludeWalk walk_;
  std::shared_ptr<StaticWorld> world_ = std::make_shared<StaticWorld>();
  std::map<std::string, std::string> unresolved_; // URI -> why our resolver failed
  std::vector<std::string> invalid_inertia_;      // sdformat's messages
  std::size_t inertia_links_named_ = 0;
  std::size_t model_instances_ = 0;
  std::map<std::string, MeshFailure> failed_meshes_; // by resolved file (or the error, when unresolved)
  std::vector<std::string> mesh_failure_order_;
  std::set<std::string> mesh_files_;
};

} // namespace

std::shared_ptr<const StaticWorld> load_world(const fs::path& file, const WorldLoadOptions& options) {
  return WorldReader(file, options).read();
}

} // namespace hemuro::physics
