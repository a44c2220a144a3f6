#include "web/dashboard.hpp"

#include "web/http/listener.hpp"
#include "web/page_assets.hpp"
#include "web/page_requests.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <future>
#include <optional>
#include <stdexcept>

namespace hemuro::web {

namespace {

using nlohmann::json;
using http::Request;
using http::Response;
constexpr auto answer_timeout = std::chrono::seconds(10);  // [wall] for the run to answer a request
constexpr char token_cookie[] = "hemuro_token";

Response json_response(int status, const json& body) {
  return Response::json(status, body.dump(-1, ' ', false, json::error_handler_t::replace));
}

std::uint64_t number_or(const std::string& text, std::uint64_t fallback) {
  std::uint64_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  return ec == std::errc{} && end == text.data() + text.size() ? n : fallback;
}

// The token a request carries, where it carries one.
std::string token_of(const Request& req) {
  if (req.has_param("token")) return req.param("token");
  const std::string auth = req.header("Authorization");
  if (auth.rfind("Bearer ", 0) == 0) return auth.substr(7);
  const std::string cookies = req.header("Cookie");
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

double steady_seconds() {
  return std::chrono::duration<double>(http::Clock::now().time_since_epoch()).count();
}

} // namespace

Dashboard::Dashboard(Scene scene, std::shared_ptr<EventLog> log, std::shared_ptr<runtime::RunControl> control,
                     DashboardOptions options)
  : scene_(std::move(scene)), log_(std::move(log)), control_(std::move(control)), options_(std::move(options)),
    gate_(options_.gate ? options_.gate : std::make_shared<IntakeGate>(options_.intake)) {
  if (auto why = token_problem(options_.token); !options_.token.empty() && why)
    throw std::invalid_argument("the dashboard's token " + *why);
  json j = json::parse(to_json(scene_));
  j["mode"] = control_ ? "live" : "replay";
  scene_json_ = j.dump(-1, ' ', false, json::error_handler_t::replace);
  server_ = std::make_unique<http::Server>(
    routes(), [this](const Request& req) { return check_token(req); }, options_.server);
}

Dashboard::~Dashboard() { stop(); }

std::string Dashboard::status_json() const {
  json j;
  j["mode"] = control_ ? "live" : "replay";
  j["paused"] = control_ && control_->paused();
  j["can_pause"] = control_ && control_->can_pause() && !control_->ended();
  j["ended"] = log_->finished();
  j["events"] = log_->size();
  j["streams_open"] = streams_->open.load();
  j["events_dropped"] = streams_->events_dropped.load();
  j["intake"] = {{"open", gate_->open()},
                 {"max_open", gate_->limits().max_open},
                 {"rate", gate_->limits().rate},
                 {"burst", gate_->limits().burst}};
  return j.dump();
}

std::optional<Response> Dashboard::check_token(const Request& req) {
  ++requests_;
  if (options_.token.empty() || token_matches(options_.token, token_of(req))) return std::nullopt;
  ++refused_;
  return Response::error(401, "this dashboard needs its token (printed when it started): add ?token=... to the address");
}

std::vector<http::Route> Dashboard::routes() {
  using http::Dispatch;
  std::vector<http::Route> r;
  // The token given in the address becomes a cookie, so that the page's own requests carry it.
  auto add = [&](std::string method, std::string path, Dispatch dispatch, http::Handler handler) {
    r.push_back({std::move(method), std::move(path), dispatch,
                 [this, handler = std::move(handler)](const Request& req) {
                   Response res = handler(req);
                   if (!options_.token.empty() && req.has_param("token"))
                     res.headers.emplace_back("Set-Cookie", std::string(token_cookie) + "=" + options_.token +
                                                               "; HttpOnly; SameSite=Strict; Path=/");
                   return res;
                 }});
  };
  auto asset = [](const std::string& name) {
    return [name](const Request&) {
      const auto a = page_asset(name);
      Response res;
      res.content_type = std::string(a->type);
      res.body = std::string(a->content);
      res.headers.emplace_back("Cache-Control", "no-cache");
      return res;
    };
  };
  add("GET", "/", Dispatch::now, asset("index.html"));
  add("GET", "/index.html", Dispatch::now, asset("index.html"));
  add("GET", "/app.js", Dispatch::now, asset("app.js"));
  add("GET", "/style.css", Dispatch::now, asset("style.css"));
  add("GET", "/api/scene", Dispatch::now, [this](const Request&) { return Response::json(200, scene_json_); });
  add("GET", "/api/status", Dispatch::now, [this](const Request&) { return Response::json(200, status_json()); });
  add("GET", "/api/events", Dispatch::now, [this](const Request& req) {
    std::uint64_t cursor = number_or(req.header("Last-Event-ID"), 0);
    if (req.has_param("from")) cursor = number_or(req.param("from"), 0);
    Response res;
    res.stream = std::make_shared<LogStream>(log_, cursor, options_.stream, streams_);
    return res;
  });

  auto live_only = [this]() -> std::optional<Response> {
    if (control_) return std::nullopt;
    return Response::error(409, "this is a replay of a finished run: nothing can change it");
  };
  auto json_body = [this](const Request& req) -> std::optional<Response> {
    if (req.header("Content-Type").rfind("application/json", 0) == 0) return std::nullopt;
    ++bad_requests_;
    return Response::error(415, "the request body must be JSON (Content-Type: application/json)");
  };
  auto bad = [this](const std::string& message) {
    ++bad_requests_;
    return Response::error(400, message);
  };
  auto run_ended = [] { return Response::error(409, "the run has ended: it takes no more requests"); };
  auto no_answer = [] { return Response::error(504, "the run did not answer in time"); };

  add("GET", "/api/missions", Dispatch::worker, [this, live_only, run_ended, no_answer](const Request&) {
    if (auto refused = live_only()) return *refused;
    try {
      const auto missions = await(control_->missions());
      if (!missions) return no_answer();
      json out = json::array();
      for (const auto& m : *missions) out.push_back(mission_json(m));
      return json_response(200, out);
    } catch (const runtime::RunEnded&) {
      return run_ended();
    }
  });

  auto reply_of = [](const runtime::IntakeReply& reply) {
    return json_response(reply.accepted ? 200 : 422,
                         {{"mission", reply.mission}, {"accepted", reply.accepted}, {"reason", reply.reason}});
  };
  add("POST", "/api/missions", Dispatch::worker,
      [this, live_only, json_body, bad, reply_of, run_ended, no_answer](const Request& req) {
        if (auto refused = live_only()) return *refused;
        if (auto refused = json_body(req)) return *refused;
        auto parsed = parse_add_mission(req.body, scene_);
        if (auto* why = std::get_if<BadRequest>(&parsed)) return bad(why->message);
        auto& add = std::get<AddMission>(parsed);
        const std::string id = "W" + std::to_string(next_mission_++);
        add.spec.offer.mission = id;
        if (auto limited = gate_->reserve(req.remote, id, steady_seconds())) {
          ++intake_limited_;
          return Response::error(429, *limited);
        }
        try {
          const auto reply = await(control_->submit(add.owner, add.spec));
          if (!reply) return no_answer();  // still counted open: the run may yet book it
          if (!reply->accepted) gate_->release(id);
          return reply_of(*reply);
        } catch (const runtime::RunEnded&) {
          gate_->release(id);
          return run_ended();
        }
      });
  add("POST", "/api/missions/cancel", Dispatch::worker,
      [this, live_only, json_body, bad, reply_of, run_ended, no_answer](const Request& req) {
        if (auto refused = live_only()) return *refused;
        if (auto refused = json_body(req)) return *refused;
        auto parsed = parse_cancel_mission(req.body, scene_);
        if (auto* why = std::get_if<BadRequest>(&parsed)) return bad(why->message);
        const auto& cancel = std::get<CancelMission>(parsed);
        try {
          const auto reply = await(control_->withdraw(cancel.owner, cancel.mission, "cancelled from the dashboard"));
          return reply ? reply_of(*reply) : no_answer();
        } catch (const runtime::RunEnded&) {
          return run_ended();
        }
      });
  add("POST", "/api/clock", Dispatch::now, [this, live_only, json_body, bad, run_ended](const Request& req) {
    if (auto refused = live_only()) return *refused;
    if (auto refused = json_body(req)) return *refused;
    auto parsed = parse_set_paused(req.body);
    if (auto* why = std::get_if<BadRequest>(&parsed)) return bad(why->message);
    if (control_->ended()) return run_ended();
    if (!control_->pause(std::get<SetPaused>(parsed).paused))
      return Response::error(409, "this run's clock cannot pause (a real-time run)");
    return Response::json(200, status_json());
  });
  return r;
}

int Dashboard::start() {
  port_ = server_->start(options_.endpoint.host, options_.endpoint.port);
  return port_;
}

void Dashboard::stop() {
  if (server_) server_->stop();
}

std::vector<std::string> Dashboard::urls() const {
  const auto& host = options_.endpoint.host;
  std::vector<std::string> hosts;
  if (http::is_wildcard(host)) hosts = http::host_addresses(host != "0.0.0.0");
  if (hosts.empty()) hosts.push_back(host);
  std::vector<std::string> out;
  for (const auto& h : hosts) {
    std::string url = "http://" + (h.find(':') != std::string::npos ? "[" + h + "]" : h) + ":" + std::to_string(port_) + "/";
    if (!options_.token.empty()) url += "?token=" + options_.token;
    out.push_back(std::move(url));
  }
  return out;
}

std::string Dashboard::url() const { return urls().front(); }

DashboardCounters Dashboard::counters() const {
  DashboardCounters c;
  c.requests = requests_.load();
  c.refused = refused_.load();
  c.bad_requests = bad_requests_.load();
  c.intake_limited = intake_limited_.load();
  c.streams_opened = streams_->opened.load();
  c.streams_open = streams_->open.load();
  c.events_dropped = streams_->events_dropped.load();
  c.server = server_->counters();
  return c;
}

} // namespace hemuro::web
