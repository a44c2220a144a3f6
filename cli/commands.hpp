#pragma once
// The `hemuro` subcommands. Each returns the process exit code:
// 0 success; 1 bad input or an error (a message on stderr names the file and
// what is wrong); 2 (run only) the run ended with missions lost or unfinished.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::cli {

struct RunArgs {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::string out;            // "" = out/<scenario name>
  double realtime = 0.0;      // 0 = virtual time
  bool quiet = false;
};

int run_command(const RunArgs& args);
int check_scenario_command(const std::string& scenario);
int check_model_command(const std::string& urdf, const std::vector<std::string>& package_paths);
int check_world_command(const std::string& world, const std::vector<std::string>& model_paths,
                        const std::string& waypoints, bool compile = false);

} // namespace hemuro::cli
