#pragma once
// A large run's detail per robot, on demand: one page per robot
// (robots/NNNN_<name>.html, linked from the report's robots table) with its
// figures, its timeline, its battery and the missions it ran, so that the
// report itself stays an aggregate that opens in seconds whatever the fleet.

#include "report/run_report.hpp"
#include "report/run_story.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::report {

// "robots/0007_Thor.html": the scenario's index, then the name with anything but letters, digits,
// '-', '_' and '.' as '_'.
std::string robot_page_path(std::size_t index, const std::string& robot);

// The story of each robot alone (in scenario order), split in one pass; each keeps the run's times.
std::vector<RunStory> stories_by_robot(const RunStory& story);

// `missions`: the mission rows whose last executor is the robot.
std::string robot_page_html(const RunReportInput& in, const RunStory& robot_story,
                            const std::vector<const history::MissionRow*>& missions);

// Writes every robot's page under dir/robots/; returns their paths relative to dir, in scenario order.
std::vector<std::string> write_robot_pages(const std::filesystem::path& dir, const RunReportInput& in, const RunStory& story);

} // namespace hemuro::report
