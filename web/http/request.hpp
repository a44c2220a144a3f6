#pragma once
// An HTTP/1.1 request as the dashboard's server reads it, bytes in: a request
// line, headers and a body of Content-Length bytes, each within a bound. The
// reader is fed whatever the socket gave and says when a request is complete
// or why the bytes are not one (with the status to answer); what follows a
// complete request stays for the next one on the connection.
//
//   bytes --feed()--> RequestReader --complete--> take() -> Request
//                                   --failed----> failure(): status (400, 413, 431, 501, 505) and message

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hemuro::web::http {

struct Request {
  std::string method;                                       // GET, POST, ... as sent
  std::string target;                                       // as sent: "/api/events?from=3"
  std::string path;                                         // percent-decoded, without the query
  std::map<std::string, std::string> query;                 // decoded; the first of repeated names
  std::vector<std::pair<std::string, std::string>> headers; // names in lower case, in order
  std::string body;
  bool keep_alive = true;                                   // HTTP/1.1 unless "Connection: close"
  std::string remote;                                       // the client's address (set by the server)

  // The first header of that name (any case), "" when there is none.
  std::string header(std::string_view name) const;
  bool has_param(const std::string& name) const { return query.count(name) != 0; }
  std::string param(const std::string& name) const;
};

struct RequestLimits {
  std::size_t max_head = 8 * 1024;    // [bytes] request line and headers
  std::size_t max_body = 16 * 1024;   // [bytes]
  std::size_t max_headers = 64;
};

struct RequestFailure {
  int status = 400;
  std::string message;
};

class RequestReader {
public:
  enum class State { need_more, complete, failed };

  explicit RequestReader(RequestLimits limits = {}) : limits_(limits) {}

  State feed(std::string_view bytes);
  State state() const { return state_; }
  // Whether any byte of a request has arrived (a connection that sent none is idle).
  bool started() const { return !buffer_.empty() || state_ != State::need_more; }
  // The complete request; the reader then reads the bytes after it (a pipelined request).
  Request take();
  const RequestFailure& failure() const { return failure_; }

private:
  State parse();
  State fail(int status, std::string message);

  RequestLimits limits_;
  std::string buffer_;
  State state_ = State::need_more;
  std::size_t head_end_ = 0;         // past the blank line, once it is found
  std::size_t body_length_ = 0;
  Request request_;
  RequestFailure failure_;
};

// %XX and (in a query) '+' decoded; malformed escapes are kept as they are.
std::string percent_decode(std::string_view text, bool plus_is_space);

} // namespace hemuro::web::http
