#include "runtime/outputs.hpp"

#include "history/jsonl.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <iomanip>
#include <mutex>
#include <sstream>

namespace hemuro::runtime {

namespace {

// spdlog's lines into an output stream (events.log.partial until it is committed).
class OutputSink final : public spdlog::sinks::base_sink<std::mutex> {
public:
  explicit OutputSink(std::shared_ptr<storage::OutputStream> out) : out_(std::move(out)) {}

protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t line;
    formatter_->format(msg, line);
    out_->write(std::string_view{line.data(), line.size()});
  }
  void flush_() override { out_->flush(); }

private:
  std::shared_ptr<storage::OutputStream> out_;
};

std::string local_time_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm local{};
  localtime_r(&now, &local);
  std::ostringstream os;
  os << std::put_time(&local, "%Y-%m-%d %H:%M:%S");
  return os.str();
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

void write_output(const std::filesystem::path& file, std::string_view content) { storage::write_output(file, content); }

void EventLog::commit() const {
  if (logger) logger->flush();
  if (file) file->commit();
}

EventLog open_event_log(const std::filesystem::path& file, bool continued) {
  EventLog log;
  // A resumed run continues the partial log its earlier process left, or the log it committed when it
  // was interrupted.
  std::error_code ec;
  if (continued && !std::filesystem::exists(storage::partial_of(file)) && std::filesystem::exists(file))
    std::filesystem::rename(file, storage::partial_of(file), ec);
  log.file = std::make_shared<storage::OutputStream>(file, continued);
  log.file->write(std::string{"[SYSTEM] Log "} + (continued ? "resumed" : "started") + " at: " + local_time_now() + "\n");
  log.file->flush();
  log.logger = std::make_shared<spdlog::logger>("events", std::make_shared<OutputSink>(log.file));
  log.logger->set_pattern("%v");
  log.logger->set_level(spdlog::level::info);
  log.logger->flush_on(spdlog::level::err);
  return log;
}

void write_missions_csv(const std::filesystem::path& file, const std::vector<history::MissionRow>& missions) {
  std::ostringstream out;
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
  write_output(file, out.str());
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
  if (!s.end_detail.empty()) j["end_detail"] = s.end_detail;
  j["resumed"] = !s.gaps.empty();
  if (!s.gaps.empty()) {
    nlohmann::ordered_json gaps = nlohmann::ordered_json::array();
    for (const auto& g : s.gaps) gaps.push_back({{"at_s", g.at_s}, {"wall_s", g.wall_s}, {"earlier_process", g.how}});
    j["gaps"] = gaps;
  }
  j["missions_declared"] = s.missions_declared;
  j["missions_offered"] = s.missions_offered;
  j["missions_completed"] = s.missions_completed;
  j["missions_failed"] = s.missions_failed;
  j["missions_failed_by_reason"] = s.missions_failed_by_reason;
  j["missions_cancelled"] = s.missions_cancelled;
  j["missions_lost"] = s.missions_lost;
  j["missions_unfinished"] = s.missions_unfinished;
  if (!s.open_missions.empty()) {
    nlohmann::ordered_json open = nlohmann::ordered_json::array();
    for (const auto& m : s.open_missions)
      open.push_back({{"mission", m.mission}, {"owner", m.owner}, {"executor", m.robot}, {"why", m.reason}});
    j["open_missions"] = open;
  }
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
  write_output(file, summary_json(summary));
}

void write_history_jsonl(const std::filesystem::path& file, const history::History& history) {
  std::string text;
  for (const auto& e : history) text += history::to_json_line(e) + '\n';
  write_output(file, text);
}

} // namespace hemuro::runtime
