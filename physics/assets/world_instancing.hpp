#pragma once
// libsdformat 12 costs about 2.5 MB and 16 ms per model element it reads (it
// copies its whole element description into each), so a world of 10,000 small
// models would need 25 GB. Published worlds repeat a few models many times:
// the models of a world that differ only in name and pose are read once, and
// placed once per instance. The plan holds only what a world can be split into
// safely (no world frames or joints, poses without relative_to).

#include "physics/asset_limits.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::physics {

struct ModelInstance {
  std::string name;    // as written; empty for an include without <name> (the model's own name)
  std::string include_uri; // an <include>'s <uri> as written; empty for an inline <model>
  bool has_pose = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); // world frame, when has_pose
};

struct InstancedWorld {
  std::string world_name;
  // Each batch an SDF document of whole worlds with one representative per group, its pose
  // removed; batches[b]'s models are groups[first_group[b]...] in order.
  std::vector<std::string> batches;
  std::vector<std::size_t> first_group;
  std::vector<std::vector<ModelInstance>> groups;
  std::size_t instances = 0;
};

// Nullopt when the world cannot be split this way, or gains nothing by it (then libsdformat reads it whole).
// Relative include URIs are made absolute against the world file's folder.
std::optional<InstancedWorld> plan_instances(const std::string& world_text, const std::filesystem::path& world_file,
                                             std::size_t models_per_batch);

} // namespace hemuro::physics
