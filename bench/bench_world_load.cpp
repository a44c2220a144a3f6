// Loading worlds from source and from their compiled form (issue 11, item 2),
// and the large legitimate assets of issue 9. Each load runs in a child
// process of its own, so that its peak memory is its own:
//   <world>_cold_load_s        load_world from source (libsdformat, assimp), compiled and stored
//   <world>_cold_peak_rss_mb   VmHWM of that process
//   <world>_cached_load_s      the same world from the compiled-world cache
//   <world>_cached_peak_rss_mb VmHWM of that process
// for `hospital` (worlds/hospital) and `aws_warehouse` (the AWS RoboMaker small warehouse in
// ../shared/realdata beside the repository, or $HEMURO_REALDATA; skipped when absent), then
//   world_10k_models_load_s / _peak_rss_mb   a generated world of 10,000 small models
//   stl_<N>_triangles_load_s / _peak_rss_mb  a generated binary STL of N triangles (default 10 million;
//                                            `--stl-triangles N`, 0 to skip)
// Usage: bench_world_load [--stl-triangles N]

#include "physics/mesh_loader.hpp"
#include "physics/world_cache.hpp"
#include "physics/world_loader.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

namespace fs = std::filesystem;
using namespace hemuro::physics;

namespace {

double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

struct Figures {
  double seconds = -1, rss_mb = -1;
};

// Runs `load` in a child process; its wall time and peak memory.
Figures in_child(const std::function<void()>& load) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return {};
  std::fflush(stdout); // or the child's libraries may print the parent's buffered lines again
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipe_fds[0]);
    Figures f;
    try {
      const auto start = std::chrono::steady_clock::now();
      load();
      f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      f.rss_mb = peak_rss_mb();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_world_load: %s\n", e.what());
    }
    (void)!write(pipe_fds[1], &f, sizeof f);
    _exit(0);
  }
  close(pipe_fds[1]);
  Figures f;
  if (read(pipe_fds[0], &f, sizeof f) != sizeof f) f = {};
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return f;
}

void print(const std::string& name, const Figures& f) {
  std::printf("%s_load_s %.3f s\n", name.c_str(), f.seconds);
  std::printf("%s_peak_rss_mb %.1f MB\n", name.c_str(), f.rss_mb);
}

void cold_and_cached(const std::string& name, const fs::path& world, const WorldLoadOptions& options,
                     const fs::path& cache) {
  const Figures cold = in_child([&] {
    if (load_compiled_world(world, options, cache).from_cache) throw std::runtime_error("the cache was not cold");
  });
  const Figures cached = in_child([&] {
    if (!load_compiled_world(world, options, cache).from_cache) throw std::runtime_error("no compiled world");
  });
  print(name + "_cold", cold);
  print(name + "_cached", cached);
}

} // namespace

int main(int argc, char** argv) {
  std::size_t stl_triangles = 10'000'000;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--stl-triangles") == 0) stl_triangles = std::strtoull(argv[i + 1], nullptr, 10);

  const fs::path root = HEMURO_SOURCE_DIR;
  std::random_device rd;
  const fs::path scratch = fs::temp_directory_path() / ("hemuro_bench_world_load_" + std::to_string(rd()));
  fs::create_directories(scratch);

  cold_and_cached("hospital", root / "worlds" / "hospital" / "hospital.sdf", {}, scratch / "cache");

  const char* env = std::getenv("HEMURO_REALDATA");
  const fs::path realdata = env ? fs::path(env) : (root / ".." / "shared" / "realdata").lexically_normal();
  const fs::path warehouse = realdata / "small_warehouse";
  if (fs::exists(warehouse / "worlds" / "no_roof_small_warehouse.world")) {
    WorldLoadOptions options;
    options.model_paths.push_back(warehouse / "models");
    cold_and_cached("aws_warehouse", warehouse / "worlds" / "no_roof_small_warehouse.world", options, scratch / "cache");
  } else {
    std::fprintf(stderr, "bench_world_load: %s is absent: the AWS warehouse figures are skipped\n", warehouse.c_str());
  }

  {
    std::string body;
    for (int i = 0; i < 10000; ++i)
      body += "<model name=\"m" + std::to_string(i) + "\"><static>true</static><pose>" + std::to_string(i % 100) + " " +
              std::to_string(i / 100) +
              " 0 0 0 0</pose><link name=\"l\"><collision name=\"c\"><geometry><box><size>0.2 0.2 0.5</size></box>"
              "</geometry></collision></link></model>";
    const fs::path file = scratch / "world_10k.sdf";
    std::ofstream(file) << "<?xml version=\"1.0\"?><sdf version=\"1.7\"><world name=\"w\">" << body << "</world></sdf>";
    print("world_10k_models", in_child([&] { load_world(file); }));
  }

  if (stl_triangles > 0) {
    // A grid of squares in the plane z = 0, two triangles each.
    const fs::path file = scratch / "big.stl";
    {
      std::ofstream out(file, std::ios::binary);
      const std::string header(80, '\0');
      out.write(header.data(), 80);
      const auto count = static_cast<std::uint32_t>(stl_triangles);
      out.write(reinterpret_cast<const char*>(&count), 4);
      const std::size_t side = 2048;
      std::vector<char> record(50, 0);
      for (std::size_t t = 0; t < stl_triangles; ++t) {
        const std::size_t square = t / 2, x = square % side, y = square / side;
        const float a = float(x), b = float(y);
        const float v[9] = {a, b, 0, a + 1, b + (t % 2 ? 1.0f : 0.0f), 0, t % 2 ? a : a + 1, b + 1, 0};
        std::memcpy(record.data() + 12, v, sizeof v);
        out.write(record.data(), 50);
      }
    }
    print("stl_" + std::to_string(stl_triangles) + "_triangles", in_child([&] { read_mesh(file); }));
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  return 0;
}
