#include "physics/assets/binary_stl.hpp"

#include "physics/load_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <vector>

namespace hemuro::physics {
namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kHeader = 84; // 80 bytes of text, a 32-bit triangle count
constexpr std::uintmax_t kRecord = 50; // normal, three vertices (12 floats), attribute count
constexpr std::size_t kBlock = 65536;  // triangles read at once

std::uint32_t read_u32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

float read_float(const unsigned char* p) {
  const std::uint32_t bits = read_u32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// Vertex indices by position, open addressing over the vertices themselves.
class VertexIndex {
public:
  // Sized for `expected` vertices (a closed mesh has about half as many vertices as triangles).
  VertexIndex(std::vector<Eigen::Vector3f>& vertices, std::size_t expected)
    : vertices_(vertices), slots_(std::bit_ceil(std::max<std::size_t>(2 * expected, 1u << 16)), kEmpty) {}

  // Brings the slot `v` hashes to into the cache ahead of index_of(v): the table is far larger than
  // the caches, and each lookup would otherwise wait for memory.
  void prefetch(const Eigen::Vector3f& v) const { __builtin_prefetch(&slots_[hash(v) & (slots_.size() - 1)]); }

  std::uint32_t index_of(const Eigen::Vector3f& v) {
    if ((vertices_.size() + 1) * 2 > slots_.size()) grow();
    std::size_t slot = hash(v) & (slots_.size() - 1);
    while (slots_[slot] != kEmpty) {
      if (same(vertices_[slots_[slot]], v)) return slots_[slot];
      slot = (slot + 1) & (slots_.size() - 1);
    }
    vertices_.push_back(v);
    return slots_[slot] = static_cast<std::uint32_t>(vertices_.size() - 1);
  }

private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;

  static std::array<std::uint32_t, 3> bits(const Eigen::Vector3f& v) {
    std::array<std::uint32_t, 3> b;
    std::memcpy(b.data(), v.data(), sizeof b);
    return b;
  }
  static bool same(const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return bits(a) == bits(b); }
  // Float bits of round coordinates differ only in their high bits: a full 64-bit finaliser
  // (MurmurHash3's) spreads them into the low bits that pick the slot.
  static std::uint64_t mix(std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    return h ^ (h >> 33);
  }
  static std::size_t hash(const Eigen::Vector3f& v) {
    const auto b = bits(v);
    return static_cast<std::size_t>(mix((std::uint64_t(b[0]) | std::uint64_t(b[1]) << 32) ^ mix(b[2] + 0x9e3779b97f4a7c15ull)));
  }
  void grow() {
    std::vector<std::uint32_t>(slots_.size() * 2, kEmpty).swap(slots_);
    for (std::uint32_t i = 0; i < vertices_.size(); ++i) {
      std::size_t slot = hash(vertices_[i]) & (slots_.size() - 1);
      while (slots_[slot] != kEmpty) slot = (slot + 1) & (slots_.size() - 1);
      slots_[slot] = i;
    }
  }

  std::vector<Eigen::Vector3f>& vertices_;
  std::vector<std::uint32_t> slots_;
};

} // namespace

bool is_binary_stl(const fs::path& file, std::uintmax_t size) {
  if (size < kHeader) return false;
  std::ifstream in(file, std::ios::binary);
  unsigned char header[kHeader];
  if (!in.read(reinterpret_cast<char*>(header), kHeader)) return false;
  return size == kHeader + kRecord * std::uintmax_t(read_u32(header + 80));
}

std::shared_ptr<TriangleMesh> read_binary_stl(const fs::path& file, const AssetLimits& limits) {
  std::ifstream in(file, std::ios::binary);
  unsigned char header[kHeader];
  if (!in.read(reinterpret_cast<char*>(header), kHeader)) throw LoadError(file.string(), "", "truncated STL header");
  const std::size_t count = read_u32(header + 80);
  if (count > limits.max_mesh_triangles)
    throw LoadError(file.string(), "",
                    fmt::format("mesh has {} triangles, more than the limit of {} for one collision mesh; "
                                "decimate it (e.g. MeshLab's quadric edge collapse, Blender's Decimate modifier)",
                                count, limits.max_mesh_triangles));
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->triangles.reserve(count);
  VertexIndex index(mesh->vertices, count / 2);
  std::vector<unsigned char> block(kBlock * kRecord);
  for (std::size_t done = 0; done < count;) {
    const std::size_t n = std::min(kBlock, count - done);
    if (!in.read(reinterpret_cast<char*>(block.data()), static_cast<std::streamsize>(n * kRecord)))
      throw LoadError(file.string(), fmt::format("triangle {}", done), "truncated binary STL");
    auto corner_of = [&](std::size_t c) {
      const unsigned char* p = block.data() + (c / 3) * kRecord + 12 + (c % 3) * 12; // past the facet normal
      return Eigen::Vector3f(read_float(p), read_float(p + 4), read_float(p + 8));
    };
    constexpr std::size_t kAhead = 16; // corners prefetched ahead of the one looked up
    for (std::size_t c = 0; c < std::min(kAhead, 3 * n); ++c) index.prefetch(corner_of(c));
    for (std::size_t t = 0; t < n; ++t) {
      std::array<std::uint32_t, 3> triangle;
      for (std::size_t corner = 0; corner < 3; ++corner) {
        const std::size_t c = 3 * t + corner;
        if (c + kAhead < 3 * n) index.prefetch(corner_of(c + kAhead));
        const Eigen::Vector3f v = corner_of(c);
        if (!v.allFinite())
          throw LoadError(file.string(), fmt::format("triangle {}", done + t),
                          "vertex is not finite (NaN or infinity); re-export the mesh");
        triangle[corner] = index.index_of(v);
      }
      mesh->triangles.push_back(triangle);
    }
    done += n;
  }
  mesh->vertices.shrink_to_fit();
  return mesh;
}

} // namespace hemuro::physics
