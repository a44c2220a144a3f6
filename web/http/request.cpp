#include "web/http/request.hpp"

#include <algorithm>
#include <cctype>

namespace hemuro::web::http {

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

std::string lowered(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), lower);
  return out;
}

bool is_token_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

bool is_token(std::string_view s) { return !s.empty() && std::all_of(s.begin(), s.end(), is_token_char); }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Whether a comma-separated header value lists `token` (any case).
bool lists(std::string_view value, std::string_view token) {
  const std::string v = lowered(value);
  for (std::size_t at = 0; at <= v.size();) {
    const auto comma = std::min(v.find(',', at), v.size());
    if (trimmed(std::string_view(v).substr(at, comma - at)) == token) return true;
    at = comma + 1;
  }
  return false;
}

void parse_query(std::string_view text, std::map<std::string, std::string>& out) {
  for (std::size_t at = 0; at < text.size();) {
    const auto amp = std::min(text.find('&', at), text.size());
    const std::string_view pair = text.substr(at, amp - at);
    const auto eq = pair.find('=');
    const std::string name = percent_decode(pair.substr(0, eq), true);
    const std::string value = eq == std::string_view::npos ? "" : percent_decode(pair.substr(eq + 1), true);
    if (!name.empty()) out.emplace(name, value);
    at = amp + 1;
  }
}

} // namespace

std::string percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%' && i + 2 < text.size() && hex(text[i + 1]) >= 0 && hex(text[i + 2]) >= 0) {
      out += static_cast<char>(hex(text[i + 1]) * 16 + hex(text[i + 2]));
      i += 2;
    } else {
      out += plus_is_space && c == '+' ? ' ' : c;
    }
  }
  return out;
}

std::string Request::header(std::string_view name) const {
  const std::string key = lowered(name);
  for (const auto& [n, v] : headers)
    if (n == key) return v;
  return {};
}

std::string Request::param(const std::string& name) const {
  const auto it = query.find(name);
  return it == query.end() ? std::string{} : it->second;
}

RequestReader::State RequestReader::fail(int status, std::string message) {
  failure_ = {status, std::move(message)};
  return state_ = State::failed;
}

RequestReader::State RequestReader::feed(std::string_view bytes) {
  if (state_ != State::need_more) return state_;
  buffer_.append(bytes.data(), bytes.size());
  return parse();
}

RequestReader::State RequestReader::parse() {
  if (head_end_ == 0) {
    // Blank lines before a request line are ignored (RFC 9112, 2.2).
    std::size_t skip = 0;
    while (skip + 1 < buffer_.size() && buffer_[skip] == '\r' && buffer_[skip + 1] == '\n') skip += 2;
    if (skip > 0) buffer_.erase(0, skip);
    const auto end = buffer_.find("\r\n\r\n");
    if (end == std::string::npos) {
      if (buffer_.size() > limits_.max_head)
        return fail(431, "the request's head is larger than " + std::to_string(limits_.max_head) + " bytes");
      return State::need_more;
    }
    if (end > limits_.max_head)
      return fail(431, "the request's head is larger than " + std::to_string(limits_.max_head) + " bytes");
    head_end_ = end + 4;
    request_ = Request{};
    const std::string_view head(buffer_.data(), end);
    auto line_end = std::min(head.find("\r\n"), head.size());
    const std::string_view line = head.substr(0, line_end);
    const auto sp1 = line.find(' ');
    const auto sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
    if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos)
      return fail(400, "the request line is not 'METHOD /path HTTP/1.1'");
    request_.method = std::string(line.substr(0, sp1));
    request_.target = std::string(line.substr(sp1 + 1, sp2 - sp1 - 1));
    const std::string_view version = line.substr(sp2 + 1);
    if (!is_token(request_.method)) return fail(400, "the request's method is not a token");
    if (version != "HTTP/1.1" && version != "HTTP/1.0") {
      if (version.rfind("HTTP/", 0) == 0) return fail(505, "only HTTP/1.1 and HTTP/1.0 are served");
      return fail(400, "the request line is not 'METHOD /path HTTP/1.1'");
    }
    if (request_.target.empty() || request_.target.front() != '/')
      return fail(400, "the request's target must be a path from '/'");
    for (char c : request_.target)
      if (static_cast<unsigned char>(c) <= ' ' || c == 0x7f) return fail(400, "the request's target holds a control character");
    const auto question = request_.target.find('?');
    request_.path = percent_decode(std::string_view(request_.target).substr(0, question), false);
    if (question != std::string::npos) parse_query(std::string_view(request_.target).substr(question + 1), request_.query);

    bool has_length = false;
    body_length_ = 0;
    for (std::size_t at = line_end + 2; line_end < head.size() && at < head.size();) {
      const auto next = std::min(head.find("\r\n", at), head.size());
      const std::string_view h = head.substr(at, next - at);
      at = next + 2;
      if (h.empty()) continue;
      if (h.front() == ' ' || h.front() == '\t') return fail(400, "folded header lines are not accepted");
      const auto colon = h.find(':');
      if (colon == std::string_view::npos || !is_token(h.substr(0, colon)))
        return fail(400, "a header line is not 'Name: value'");
      if (request_.headers.size() == limits_.max_headers)
        return fail(431, "the request has more than " + std::to_string(limits_.max_headers) + " headers");
      std::string name = lowered(h.substr(0, colon));
      const std::string_view value = trimmed(h.substr(colon + 1));
      for (char c : value)
        if ((static_cast<unsigned char>(c) < ' ' && c != '\t') || c == 0x7f)
          return fail(400, "the header '" + name + "' holds a control character");
      if (name == "content-length") {
        if (value.empty() || value.size() > 12 || !std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; }))
          return fail(400, "Content-Length is not a number");
        const std::size_t n = std::stoull(std::string(value));
        if (has_length && n != body_length_) return fail(400, "two different Content-Length headers");
        has_length = true;
        body_length_ = n;
      }
      if (name == "transfer-encoding")
        return fail(501, "request bodies in chunks are not accepted: send Content-Length");
      request_.headers.emplace_back(std::move(name), std::string(value));
    }
    if (body_length_ > limits_.max_body)
      return fail(413, "the request body is larger than " + std::to_string(limits_.max_body) + " bytes");
    const std::string connection = request_.header("connection");
    request_.keep_alive = version == "HTTP/1.1" ? !lists(connection, "close") : lists(connection, "keep-alive");
  }
  if (buffer_.size() < head_end_ + body_length_) return State::need_more;
  request_.body = buffer_.substr(head_end_, body_length_);
  return state_ = State::complete;
}

Request RequestReader::take() {
  Request out = std::move(request_);
  buffer_.erase(0, head_end_ + body_length_);
  head_end_ = 0;
  body_length_ = 0;
  request_ = Request{};
  state_ = State::need_more;
  if (!buffer_.empty()) parse();
  return out;
}

} // namespace hemuro::web::http
