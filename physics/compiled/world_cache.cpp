#include "physics/world_cache.hpp"

#include "physics/cache_folder.hpp"
#include "physics/compiled/byte_codec.hpp"
#include "physics/load_error.hpp"
#include "physics/navigation/occupancy_grid.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <map>
#include <system_error>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
constexpr char kMagic[8] = {'H', 'E', 'M', 'U', 'R', 'O', 'C', 'W'};

// 64-bit multiply-xorshift over 8-byte words, then the tail; streamable.
class Hasher {
public:
  void add(const char* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
      tail_ |= std::uint64_t(static_cast<unsigned char>(data[i])) << (8 * filled_);
      if (++filled_ == 8) {
        mix(tail_);
        tail_ = 0;
        filled_ = 0;
      }
    }
    length_ += size;
  }
  std::uint64_t result() const {
    Hasher copy = *this;
    copy.mix(copy.tail_ ^ (std::uint64_t(copy.filled_) << 56));
    copy.mix(length_);
    return copy.h_;
  }

private:
  void mix(std::uint64_t w) {
    h_ = (h_ ^ w) * 0x9e3779b97f4a7c15ull;
    h_ ^= h_ >> 29;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ull, tail_ = 0, length_ = 0;
  unsigned filled_ = 0;
};

struct InputStamp {
  std::int64_t size = -1; // -1: the file does not exist
  std::uint64_t hash = 0;
};

InputStamp stamp(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return {};
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  Hasher hasher;
  std::vector<char> block(1 << 20);
  std::int64_t size = 0;
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    hasher.add(block.data(), static_cast<std::size_t>(in.gcount()));
    size += in.gcount();
  }
  return {size, hasher.result()};
}

void put_slab(codec::Writer& w, const SlabSpec& s) {
  for (double v : {s.z_min, s.z_max, s.resolution, s.padding}) w.value(v);
}
SlabSpec get_slab(codec::Reader& r) {
  SlabSpec s;
  s.z_min = r.value<double>();
  s.z_max = r.value<double>();
  s.resolution = r.value<double>();
  s.padding = r.value<double>();
  return s;
}

std::shared_ptr<CompiledWorld> decode(const std::string& bytes) {
  codec::Reader r(bytes);
  for (char c : kMagic)
    if (r.value<char>() != c) return nullptr;
  if (r.value<std::uint32_t>() != kCompiledWorldFormat) return nullptr;
  for (auto n = r.count(1); n > 0; --n) {
    const std::string path = r.text();
    InputStamp was;
    was.size = r.value<std::int64_t>();
    was.hash = r.value<std::uint64_t>();
    const InputStamp now = stamp(path);
    if (now.size != was.size || now.hash != was.hash) {
      spdlog::debug("compiled world: {} changed, compiling again", path);
      return nullptr;
    }
  }
  auto world = std::make_shared<StaticWorld>();
  world->name = r.text();
  world->source_file = r.text();
  for (auto n = r.count(1); n > 0; --n) world->warnings.push_back(r.text());
  for (auto n = r.count(1); n > 0; --n) world->input_files.push_back(r.text());
  if (r.value<std::uint8_t>() == 0) {
    Vec3 lo, hi;
    for (int i = 0; i < 3; ++i) lo[i] = r.value<double>();
    for (int i = 0; i < 3; ++i) hi[i] = r.value<double>();
    world->extent = Eigen::AlignedBox3d(lo, hi);
  }
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;
  for (auto n = r.count(1); n > 0; --n) {
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->vertices = r.array<Eigen::Vector3f>();
    mesh->triangles = r.array<std::array<std::uint32_t, 3>>();
    for (const auto& t : mesh->triangles)
      for (auto i : t)
        if (i >= mesh->vertices.size()) throw codec::CodecError("vertex index out of range");
    meshes.push_back(std::move(mesh));
  }
  for (auto n = r.count(1); n > 0; --n) {
    Shape shape;
    const auto kind = r.value<std::uint8_t>();
    if (kind > static_cast<std::uint8_t>(ShapeKind::mesh)) throw codec::CodecError("bad shape kind");
    shape.kind = static_cast<ShapeKind>(kind);
    for (int i = 0; i < 16; ++i) shape.pose.matrix().data()[i] = r.value<double>();
    for (int i = 0; i < 3; ++i) shape.size[i] = r.value<double>();
    shape.plane_offset = r.value<double>();
    const auto mesh = r.value<std::int64_t>();
    if (mesh >= static_cast<std::int64_t>(meshes.size())) throw codec::CodecError("bad mesh index");
    if (mesh >= 0) shape.mesh = meshes[static_cast<std::size_t>(mesh)];
    if (shape.kind == ShapeKind::mesh && !shape.mesh) throw codec::CodecError("mesh shape without a mesh");
    shape.origin = r.text();
    world->shapes.push_back(std::move(shape));
  }
  for (auto n = r.count(1); n > 0; --n) {
    const std::string name = r.text();
    Vec3 p;
    for (int i = 0; i < 3; ++i) p[i] = r.value<double>();
    world->waypoints[name] = p;
  }
  auto compiled = std::make_shared<CompiledWorld>(std::move(world));
  for (auto n = r.count(1); n > 0; --n) {
    auto grids = std::make_shared<SlabGrids>();
    grids->slab = get_slab(r);
    Vec2 origin;
    origin.x() = r.value<double>();
    origin.y() = r.value<double>();
    const double resolution = r.value<double>();
    const auto width = r.value<std::int32_t>(), height = r.value<std::int32_t>();
    const auto cells = r.array<std::uint8_t>();
    auto distance = std::make_shared<std::vector<float>>(r.array<float>());
    if (width < 0 || height < 0 || cells.size() != std::size_t(width) * std::size_t(height) ||
        distance->size() != cells.size())
      throw codec::CodecError("bad grid size");
    auto grid = std::make_shared<OccupancyGrid>(origin, resolution, width, height);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (cells[i]) grid->set(i, true);
    grids->obstacles = std::move(grid);
    grids->distance = std::move(distance);
    compiled->add_slab_grids(std::move(grids));
  }
  for (auto n = r.count(1); n > 0; --n) {
    const SlabSpec slab = get_slab(r);
    const double clearance = r.value<double>(), snap = r.value<double>();
    std::vector<Eigen::Vector2d> polygon;
    for (auto corners = r.count(16); corners > 0; --corners) {
      const double x = r.value<double>(), y = r.value<double>();
      polygon.emplace_back(x, y);
    }
    compiled->ground_map(slab, clearance, snap, polygon); // a threshold of the stored distance field
  }
  if (!r.done()) throw codec::CodecError("trailing bytes");
  return compiled;
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace

std::uint64_t content_hash(const std::string& bytes) {
  Hasher h;
  h.add(bytes.data(), bytes.size());
  return h.result();
}

std::optional<fs::path> world_cache_folder() {
  if (const char* dir = std::getenv("HEMURO_CACHE_DIR"); dir && std::string(dir) == "off") return std::nullopt;
  return default_cache_folder() / "worlds";
}

std::string encode_compiled_world(const CompiledWorld& compiled) {
  const StaticWorld& world = compiled.world();
  codec::Writer w;
  for (char c : kMagic) w.value(c);
  w.value(kCompiledWorldFormat);
  w.value<std::uint64_t>(world.input_files.size());
  for (const auto& file : world.input_files) {
    const InputStamp s = stamp(file);
    w.text(file);
    w.value(s.size);
    w.value(s.hash);
  }
  w.text(world.name);
  w.text(world.source_file);
  w.value<std::uint64_t>(world.warnings.size());
  for (const auto& warning : world.warnings) w.text(warning);
  w.value<std::uint64_t>(world.input_files.size());
  for (const auto& file : world.input_files) w.text(file);
  w.value<std::uint8_t>(world.extent.isEmpty() ? 1 : 0);
  if (!world.extent.isEmpty())
    for (const Vec3& corner : {world.extent.min(), world.extent.max()})
      for (int i = 0; i < 3; ++i) w.value(corner[i]);
  std::map<const TriangleMesh*, std::int64_t> mesh_index; // shared meshes stay shared
  std::vector<const TriangleMesh*> meshes;
  for (const auto& shape : world.shapes)
    if (shape.mesh && mesh_index.emplace(shape.mesh.get(), meshes.size()).second) meshes.push_back(shape.mesh.get());
  w.value<std::uint64_t>(meshes.size());
  for (const TriangleMesh* mesh : meshes) {
    w.array(mesh->vertices);
    w.array(mesh->triangles);
  }
  w.value<std::uint64_t>(world.shapes.size());
  for (const auto& shape : world.shapes) {
    w.value(static_cast<std::uint8_t>(shape.kind));
    for (int i = 0; i < 16; ++i) w.value(shape.pose.matrix().data()[i]);
    for (int i = 0; i < 3; ++i) w.value(shape.size[i]);
    w.value(shape.plane_offset);
    w.value<std::int64_t>(shape.mesh ? mesh_index.at(shape.mesh.get()) : -1);
    w.text(shape.origin);
  }
  w.value<std::uint64_t>(world.waypoints.size());
  for (const auto& [name, p] : world.waypoints) {
    w.text(name);
    for (int i = 0; i < 3; ++i) w.value(p[i]);
  }
  const auto grids = compiled.all_slab_grids();
  w.value<std::uint64_t>(grids.size());
  for (const auto& g : grids) {
    put_slab(w, g->slab);
    w.value(g->obstacles->origin().x());
    w.value(g->obstacles->origin().y());
    w.value(g->obstacles->resolution());
    w.value<std::int32_t>(g->obstacles->width());
    w.value<std::int32_t>(g->obstacles->height());
    w.array(g->obstacles->cells());
    w.array(*g->distance);
  }
  const auto maps = compiled.all_map_specs();
  w.value<std::uint64_t>(maps.size());
  for (const auto& m : maps) {
    put_slab(w, m.slab);
    w.value(m.clearance);
    w.value(m.snap_distance);
    w.value<std::uint64_t>(m.polygon.size());
    for (const auto& p : m.polygon) {
      w.value(p.x());
      w.value(p.y());
    }
  }
  return std::move(w.bytes());
}

std::shared_ptr<CompiledWorld> decode_compiled_world(const std::string& bytes) {
  try {
    return decode(bytes);
  } catch (const codec::CodecError& e) {
    spdlog::debug("compiled world unreadable ({}): compiling again", e.what());
    return nullptr;
  }
}

fs::path compiled_world_file(const fs::path& file, const WorldLoadOptions& options, const fs::path& folder) {
  std::error_code ec;
  std::string key = fmt::format("format {}\nworld {}\n", kCompiledWorldFormat, fs::weakly_canonical(file, ec).string());
  for (const auto& p : options.model_paths) key += "model path " + fs::weakly_canonical(p, ec).string() + "\n";
  if (options.use_environment)
    for (const char* variable : {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "ROS_PACKAGE_PATH"})
      if (const char* value = std::getenv(variable)) key += fmt::format("{}={}\n", variable, value);
  if (options.waypoints_file) key += "waypoints " + fs::weakly_canonical(*options.waypoints_file, ec).string() + "\n";
  key += fmt::format("share {}\n", options.share_repeated_models);
  return folder / fmt::format("{}-{:016x}.hcw", file.stem().string(), content_hash(key));
}

bool store_compiled_world(const CompiledWorld& world, const fs::path& cache_file) {
  const bool ok = write_file_atomically(cache_file, encode_compiled_world(world));
  if (!ok) spdlog::warn("cannot write the compiled world {}", cache_file.string());
  return ok;
}

CompiledWorldLoad load_compiled_world(const fs::path& file, const WorldLoadOptions& options, const fs::path& folder) {
  CompiledWorldLoad out;
  out.cache_file = compiled_world_file(file, options, folder);
  if (auto cached = decode_compiled_world(read_all(out.cache_file))) {
    out.world = std::move(cached);
    out.from_cache = true;
    return out;
  }
  out.world = std::make_shared<CompiledWorld>(load_world(file, options));
  if (!store_compiled_world(*out.world, out.cache_file)) out.cache_file.clear();
  return out;
}

} // namespace hemuro::physics
