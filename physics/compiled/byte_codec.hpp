#pragma once
// Little building blocks of the compiled-world format: values appended in the
// machine's own byte order (an entry is read back on the machine that wrote
// it), and a reader that throws CodecError instead of reading past the end.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hemuro::physics::codec {

// Copyable as bytes: trivially copyable types, and Eigen's fixed-size vectors (plain arrays of
// scalars, though not trivially copyable by the letter).
template <typename T>
constexpr bool plain = std::is_trivially_copyable_v<T> || requires { typename T::Scalar; };

struct CodecError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Writer {
public:
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    out_ += s;
  }
  template <typename T>
  void array(const std::vector<T>& items) {
    static_assert(plain<T>);
    value<std::uint64_t>(items.size());
    out_.append(reinterpret_cast<const char*>(items.data()), items.size() * sizeof(T));
  }
  std::string& bytes() { return out_; }

private:
  std::string out_;
};

class Reader {
public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = count(1);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <typename T>
  std::vector<T> array() {
    static_assert(plain<T>);
    const auto n = count(sizeof(T));
    std::vector<T> items(n);
    if (n) std::memcpy(items.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return items;
  }
  // A count of items of `size` bytes that the rest of the input can hold.
  std::uint64_t count(std::size_t size) {
    const auto n = value<std::uint64_t>();
    if (size > 0 && n > (bytes_.size() - at_) / size) throw CodecError("count past the end");
    return n;
  }
  bool done() const { return at_ == bytes_.size(); }

private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) throw CodecError("truncated");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

} // namespace hemuro::physics::codec
