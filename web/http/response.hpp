#pragma once
// What the dashboard's server answers: a status, a body and its type, a few
// headers; or an event stream (text/event-stream), which the server writes as
// the stream gives it, without a thread of its own, until the stream is done
// or the client goes.

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hemuro::web::http {

using Clock = std::chrono::steady_clock;

class EventStream {
public:
  virtual ~EventStream() = default;
  // The next bytes for the client (empty: nothing now); asked on every tick of the server's loop once
  // the client has taken the previous bytes.
  virtual std::string next(Clock::time_point now) = 0;
  // Nothing more will come: the connection is closed once what was given is sent.
  virtual bool done() const = 0;
};

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  // besides Content-Type and Content-Length
  std::shared_ptr<EventStream> stream;                       // set: an event stream, the body unused

  // {"error": message} with that status.
  static Response error(int status, const std::string& message);
  static Response json(int status, std::string body);
};

const char* reason_phrase(int status);

// The status line, the headers and the body, as sent; for a stream, the head only (and Connection: close).
std::string serialize(const Response& response, bool keep_alive);

} // namespace hemuro::web::http
