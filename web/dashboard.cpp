#include "web/dashboard.hpp"

#include "web/page_assets.hpp"
#include "web/page_requests.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <charconv>
#include <future>
#include <stdexcept>

namespace hemuro::web {

namespace {

using nlohmann::json;
constexpr auto answer_timeout = std::chrono::seconds(10);  // [wall] for the run to answer a request
constexpr char token_cookie[] = "hemuro_token";

void reply_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

void reply_error(httplib::Response& res, int status, const std::string& message) {
  reply_json(res, status, {{"error", message}});
}

std::uint64_t number_or(const std::string& text, std::uint64_t fallback) {
  std::uint64_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  return ec == std::errc{} && end == text.data() + text.size() ? n : fallback;
}

// The token a request carries, where it carries one.
std::string token_of(const httplib::Request& req) {
  if (req.has_param("token")) return req.get_param_value("token");
  const std::string auth = req.get_header_value("Authorization");
  if (auth.rfind("Bearer ", 0) == 0) return auth.substr(7);
  const std::string cookies = req.get_header_value("Cookie");
  const std::string key = std::string(token_cookie) + "=";
  for (std::size_t at = 0; (at = cookies.find(key, at)) != std::string::npos; at += key.size()) {
    if (at > 0 && cookies[at - 1] != ' ' && cookies[at - 1] != ';') continue;
    const auto end = cookies.find(';', at);
    return cookies.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
  }
  return {};
}

template <class T>
std::optional<T> await(std::future<T> answer) {
  if (answer.wait_for(answer_timeout) != std::future_status::ready) return std::nullopt;
  return answer.get();  // may throw RunEnded
}

json mission_json(const runtime::OwnedMission& m) {
  json goals = json::array();
  for (const auto& g : m.spec.offer.goals) goals.push_back(g.name);
  return {{"owner", m.owner},     {"mission", m.spec.offer.mission}, {"task", m.spec.offer.task},
          {"goals", goals},       {"deadline", m.spec.offer.deadline}, {"phase", m.phase},
          {"auction", m.auction}, {"executor", m.executor},           {"reallocations", m.reallocations},
          {"end_reason", m.end_reason}};
}

} // namespace

Dashboard::Dashboard(Scene scene, std::shared_ptr<EventLog> log, std::shared_ptr<runtime::RunControl> control,
                     DashboardOptions options)
  : scene_(std::move(scene)), log_(std::move(log)), control_(std::move(control)), options_(std::move(options)),
    server_(std::make_unique<httplib::Server>()) {
  json j = json::parse(to_json(scene_));
  j["mode"] = control_ ? "live" : "replay";
  scene_json_ = j.dump(-1, ' ', false, json::error_handler_t::replace);
  route();
}

Dashboard::~Dashboard() { stop(); }

std::string Dashboard::status_json() const {
  json j;
  j["mode"] = control_ ? "live" : "replay";
  j["paused"] = control_ && control_->paused();
  j["can_pause"] = control_ && control_->can_pause() && !control_->ended();
  j["ended"] = log_->finished();
  j["events"] = log_->size();
  j["streams_open"] = counters_.streams_open.load();
  j["events_dropped"] = counters_.events_dropped.load();
  return j.dump();
}

void Dashboard::route() {
  httplib::Server& s = *server_;
  const std::size_t threads = options_.threads;
  s.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  s.set_payload_max_length(max_request_body);
  s.set_keep_alive_timeout(2);
  s.set_read_timeout(5);
  s.set_write_timeout(5);

  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    ++counters_.requests;
    if (options_.token.empty()) return httplib::Server::HandlerResponse::Unhandled;
    if (!token_matches(options_.token, token_of(req))) {
      ++counters_.refused;
      reply_error(res, 401, "this dashboard needs its token (printed when it started): add ?token=... to the address");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.has_param("token"))
      res.set_header("Set-Cookie", std::string(token_cookie) + "=" + options_.token + "; HttpOnly; SameSite=Strict; Path=/");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_exception_handler([this](const httplib::Request&, httplib::Response& res, std::exception_ptr e) {
    ++counters_.bad_requests;
    std::string what = "unknown error";
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      what = x.what();
    } catch (...) {
    }
    spdlog::warn("dashboard: a request failed: {}", what);
    reply_error(res, 500, "the request failed: " + what);
  });

  auto asset = [](const std::string& name) {
    return [name](const httplib::Request&, httplib::Response& res) {
      const auto a = page_asset(name);
      res.set_content(std::string(a->content), std::string(a->type).c_str());
      res.set_header("Cache-Control", "no-cache");
    };
  };
  s.Get("/", asset("index.html"));
  s.Get("/index.html", asset("index.html"));
  s.Get("/app.js", asset("app.js"));
  s.Get("/style.css", asset("style.css"));
  s.Get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(scene_json_, "application/json");
  });
  s.Get("/api/status", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(status_json(), "application/json");
  });

  s.Get("/api/events", [this](const httplib::Request& req, httplib::Response& res) {
    auto cursor = std::make_shared<std::uint64_t>(number_or(req.get_header_value("Last-Event-ID"), 0));
    if (req.has_param("from")) *cursor = number_or(req.get_param_value("from"), 0);
    ++counters_.streams_opened;
    ++counters_.streams_open;
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
      "text/event-stream",
      [this, cursor, last = std::chrono::steady_clock::time_point{}](std::size_t, httplib::DataSink& sink) mutable {
        if (stopping_) return false;
        std::this_thread::sleep_until(last + options_.interval);
        last = std::chrono::steady_clock::now();
        const LogBatch batch = log_->read(*cursor, options_.batch, options_.max_lag, std::chrono::milliseconds(500));
        std::string message;
        if (batch.skipped > 0) {
          counters_.events_dropped += batch.skipped;
          message += "event: dropped\ndata: {\"count\":" + std::to_string(batch.skipped) + "}\n\n";
        }
        if (!batch.events.empty()) {
          message += "id: " + std::to_string(*cursor) + "\nevent: events\ndata: {\"first\":" + std::to_string(batch.first) +
                     ",\"events\":[";
          for (std::size_t i = 0; i < batch.events.size(); ++i) (message += i ? "," : "") += batch.events[i];
          message += "]}\n\n";
        }
        if (batch.finished) {
          message += "event: finished\ndata: {}\n\n";
          if (batch.events.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(500));
        }
        if (message.empty()) message = ": waiting\n\n";
        return sink.write(message.data(), message.size());
      },
      [this](bool) { --counters_.streams_open; });
  });

  auto live_only = [this](httplib::Response& res) {
    if (control_) return true;
    reply_error(res, 409, "this is a replay of a finished run: nothing can change it");
    return false;
  };
  auto json_body = [this](const httplib::Request& req, httplib::Response& res) {
    if (req.get_header_value("Content-Type").rfind("application/json", 0) == 0) return true;
    ++counters_.bad_requests;
    reply_error(res, 415, "the request body must be JSON (Content-Type: application/json)");
    return false;
  };
  auto bad = [this](httplib::Response& res, const std::string& message) {
    ++counters_.bad_requests;
    reply_error(res, 400, message);
  };
  auto run_ended = [](httplib::Response& res) { reply_error(res, 409, "the run has ended: it takes no more requests"); };
  auto no_answer = [](httplib::Response& res) { reply_error(res, 504, "the run did not answer in time"); };

  s.Get("/api/missions", [this, live_only, run_ended, no_answer](const httplib::Request&, httplib::Response& res) {
    if (!live_only(res)) return;
    try {
      const auto missions = await(control_->missions());
      if (!missions) return no_answer(res);
      json out = json::array();
      for (const auto& m : *missions) out.push_back(mission_json(m));
      reply_json(res, 200, out);
    } catch (const runtime::RunEnded&) {
      run_ended(res);
    }
  });

  auto intake = [this, run_ended, no_answer](httplib::Response& res, std::future<runtime::IntakeReply> answer) {
    try {
      const auto reply = await(std::move(answer));
      if (!reply) return no_answer(res);
      reply_json(res, reply->accepted ? 200 : 422,
                 {{"mission", reply->mission}, {"accepted", reply->accepted}, {"reason", reply->reason}});
    } catch (const runtime::RunEnded&) {
      run_ended(res);
    }
  };
  s.Post("/api/missions", [this, live_only, json_body, bad, intake](const httplib::Request& req, httplib::Response& res) {
    if (!live_only(res) || !json_body(req, res)) return;
    auto parsed = parse_add_mission(req.body, scene_);
    if (auto* why = std::get_if<BadRequest>(&parsed)) return bad(res, why->message);
    auto& add = std::get<AddMission>(parsed);
    add.spec.offer.mission = "W" + std::to_string(next_mission_++);
    intake(res, control_->submit(add.owner, add.spec));
  });
  s.Post("/api/missions/cancel",
         [this, live_only, json_body, bad, intake](const httplib::Request& req, httplib::Response& res) {
           if (!live_only(res) || !json_body(req, res)) return;
           auto parsed = parse_cancel_mission(req.body, scene_);
           if (auto* why = std::get_if<BadRequest>(&parsed)) return bad(res, why->message);
           const auto& cancel = std::get<CancelMission>(parsed);
           intake(res, control_->withdraw(cancel.owner, cancel.mission, "cancelled from the dashboard"));
         });
  s.Post("/api/clock", [this, live_only, json_body, bad, run_ended](const httplib::Request& req, httplib::Response& res) {
    if (!live_only(res) || !json_body(req, res)) return;
    auto parsed = parse_set_paused(req.body);
    if (auto* why = std::get_if<BadRequest>(&parsed)) return bad(res, why->message);
    if (control_->ended()) return run_ended(res);
    if (!control_->pause(std::get<SetPaused>(parsed).paused))
      return reply_error(res, 409, "this run's clock cannot pause (a real-time run)");
    res.set_content(status_json(), "application/json");
  });
}

int Dashboard::start() {
  const auto& e = options_.endpoint;
  port_ = e.port == 0 ? server_->bind_to_any_port(e.host) : (server_->bind_to_port(e.host, e.port) ? e.port : -1);
  if (port_ <= 0)
    throw std::runtime_error("the dashboard cannot listen on " + e.host + ":" + std::to_string(e.port) +
                             " (address in use or not this machine's)");
  listener_ = std::thread([this] { server_->listen_after_bind(); });
  return port_;
}

void Dashboard::stop() {
  stopping_ = true;
  if (server_) server_->stop();
  if (listener_.joinable()) listener_.join();
}

std::string Dashboard::url() const {
  const auto& host = options_.endpoint.host;
  std::string url = "http://" + (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
                    std::to_string(port_) + "/";
  if (!options_.token.empty()) url += "?token=" + options_.token;
  return url;
}

DashboardCounters Dashboard::counters() const {
  return {counters_.requests.load(),       counters_.refused.load(),     counters_.bad_requests.load(),
          counters_.streams_opened.load(), counters_.streams_open.load(), counters_.events_dropped.load()};
}

} // namespace hemuro::web
