#pragma once
// The project's own worlds and robots (worlds/, models/urdf/) as the physics
// tests use them: bodies with the limits of models/*.yaml and the geometry of
// their URDFs.

#include "physics/body.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/world_loader.hpp"

#include <filesystem>
#include <string>

namespace hemuro::physics::test {

inline std::filesystem::path source_dir() { return HEMURO_SOURCE_DIR; }

inline std::shared_ptr<const StaticWorld> project_world(const std::string& name) {
  return load_world(source_dir() / "worlds" / name / (name + ".sdf"));
}

// A body of one of the project's models with its URDF geometry; radius and
// height from the geometry.
inline BodySpec project_body(const std::string& model) {
  BodySpec body;
  body.model = model;
  DriveLimits& limits = body.limits;
  if (model == "rosbot2") {
    body.drive = DriveKind::skid_steer;
    limits.max_speed = 0.5;
    limits.max_accel = 1.0;
    limits.max_yaw_rate = 1.5;
    limits.arrival_tolerance = 0.2;
  } else if (model == "p3dx") {
    body.drive = DriveKind::differential;
    limits.max_speed = 0.32;
    limits.max_accel = 0.8;
    limits.max_yaw_rate = 1.2;
    limits.arrival_tolerance = 0.2;
  } else if (model == "clover") {
    body.drive = DriveKind::quadrotor;
    limits.max_speed = 0.8;
    limits.max_accel = 1.0;
    limits.max_yaw_rate = 1.5;
    limits.arrival_tolerance = 0.2;
    limits.climb_rate = 0.5;
    limits.cruise_altitude = 1.5;
  } else {
    body.drive = DriveKind::unicycle;
    limits.max_speed = 1.0;
    limits.arrival_tolerance = 0.1;
  }
  body.geometry = load_urdf(source_dir() / "models" / "urdf" / (model + ".urdf"), {source_dir() / "models"});
  body.radius = body.geometry->footprint_radius;
  body.height = body.geometry->extent.max().z();
  return body;
}

} // namespace hemuro::physics::test
