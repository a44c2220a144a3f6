#include "runtime/outputs.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace hemuro::runtime {

namespace {

std::ofstream open_out(const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw std::runtime_error(file.string() + ": cannot be written");
  return out;
}

std::string csv_time(double t) {
  if (t < 0) return "";
  std::ostringstream os;
  os << std::fixed << std::setprecision(4) << t;
  return os.str();
}

} // namespace

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string{"\"\""} : std::string{c};
  return out + "\"";
}

std::shared_ptr<spdlog::logger> open_event_log(const std::filesystem::path& file) {
  {
    auto out = open_out(file);
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm local{};
    localtime_r(&now, &local);
    out << "[SYSTEM] Log started at: " << std::put_time(&local, "%Y-%m-%d %H:%M:%S") << "\n";
  }
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), false);
  auto logger = std::make_shared<spdlog::logger>("events", sink);
  logger->set_pattern("%v");
  logger->set_level(spdlog::level::info);
  logger->flush_on(spdlog::level::err);
  return logger;
}

void write_missions_csv(const std::filesystem::path& file, const std::vector<history::MissionRow>& missions) {
  auto out = open_out(file);
  out << "mission,task,owner,executor,offered_s,allocated_s,started_s,finished_s,deadline_s,estimated_s,actual_s,"
         "status,auctions,reallocations,reallocation_reasons\n";
  for (const auto& m : missions) {
    std::string reasons;
    for (const auto& r : m.reasons) reasons += (reasons.empty() ? "" : ";") + r;
    out << csv_field(m.id) << ',' << csv_field(m.task) << ',' << csv_field(m.owner) << ',' << csv_field(m.executor)
        << ',' << csv_time(m.offered) << ',' << csv_time(m.allocated) << ',' << csv_time(m.started) << ','
        << csv_time(m.finished) << ',' << csv_time(m.deadline) << ',' << csv_time(m.allocated >= 0 ? m.estimated : -1)
        << ',' << csv_time(m.actual) << ',' << m.status << ',' << m.auctions << ',' << m.reallocations << ','
        << csv_field(reasons) << '\n';
  }
}

std::string summary_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["seed"] = s.seed;
  j["allocator"] = s.allocator;
  j["backend"] = s.backend;
  j["time"] = s.realtime_requested > 0 ? "realtime" : "virtual";
  if (s.realtime_requested > 0) j["realtime_requested"] = s.realtime_requested;
  j["end_reason"] = s.end_reason;
  j["missions_declared"] = s.missions_declared;
  j["missions_offered"] = s.missions_offered;
  j["missions_completed"] = s.missions_completed;
  j["missions_failed"] = s.missions_failed;
  j["missions_cancelled"] = s.missions_cancelled;
  j["missions_lost"] = s.missions_lost;
  j["missions_unfinished"] = s.missions_unfinished;
  j["failed_by_reason"] = s.failed_by_reason;
  nlohmann::ordered_json waiting = nlohmann::ordered_json::object();
  for (const auto& [mission, reasons] : s.waiting_reasons) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& r : reasons) list.push_back({{"robot", r.robot}, {"kind", planning::to_string(r.kind)}, {"reason", r.reason}});
    waiting[mission] = list;
  }
  j["waiting_reasons"] = waiting;
  nlohmann::ordered_json realloc;
  realloc["total"] = s.reallocations;
  for (const auto& [reason, n] : s.reallocations_by_reason) realloc[reason] = n;
  j["reallocations"] = realloc;
  j["charging_requests"] = s.charging_requests;
  j["charging"] = {{"granted", s.charging_granted},
                   {"completed", s.charging_completed},
                   {"aborted", s.charging_aborted},
                   {"no_offer", s.charging_no_offer}};
  j["makespan_s"] = s.makespan_s;
  j["sim_end_s"] = s.sim_end_s;
  j["wall_s"] = s.wall_s;
  j["realtime_factor"] = s.realtime_factor;
  j["messages"] = s.messages;
  j["messages_by_receiver"] = s.messages_by_receiver;
  j["collisions"] = {{"robot_world", s.collisions_robot_world}, {"robot_robot", s.collisions_robot_robot}};
  nlohmann::ordered_json robots = nlohmann::ordered_json::object();
  for (const auto& [name, r] : s.robots)
    robots[name] = {{"missions_completed", r.missions_completed}, {"distance_m", r.distance_m}, {"airborne_s", r.airborne_s},
                    {"battery_end", r.battery_end}, {"status_end", r.status_end}};
  j["robots"] = robots;
  j["faults_injected"] = s.faults_injected;
  j["link_faults"] = s.link_faults;
  j["restarts"] = s.restarts;
  j["service_messages_lost"] = s.service_messages_lost;
  nlohmann::ordered_json verdict;
  verdict["ok"] = s.verdict.ok();
  verdict["invariants"] = history::invariant_names();
  verdict["missions_checked"] = s.verdict.missions;
  verdict["events_checked"] = s.verdict.events;
  nlohmann::ordered_json violations = nlohmann::ordered_json::array();
  for (const auto& v : s.verdict.violations)
    violations.push_back({{"invariant", v.invariant}, {"time_s", v.time}, {"detail", v.detail}});
  verdict["violations"] = violations;
  j["verdict"] = verdict;
  // A name that is not UTF-8 is replaced, never thrown at the end of a run.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void write_summary_json(const std::filesystem::path& file, const RunSummary& summary) {
  auto out = open_out(file);
  out << summary_json(summary);
}

} // namespace hemuro::runtime
