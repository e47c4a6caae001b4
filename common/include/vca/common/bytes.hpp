#pragma once
// Bytes of a result that travels between processes (item_runner.hpp): doubles bit for bit
// (memcpy; NaN and -0 survive), integers as 64 bits, strings with their length. The ranks of one
// job run the same binary on the same architecture, so the native byte order is used.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace vca::common {

class ByteWriter {
 public:
  ByteWriter& f64(double v) { return raw(&v, sizeof v); }
  ByteWriter& u64(std::uint64_t v) { return raw(&v, sizeof v); }
  ByteWriter& i64(std::int64_t v) { return raw(&v, sizeof v); }
  ByteWriter& str(const std::string& s) {
    u64(s.size());
    bytes_ += s;
    return *this;
  }
  ByteWriter& strings(const std::vector<std::string>& v) {
    u64(v.size());
    for (const auto& s : v) str(s);
    return *this;
  }
  std::string take() { return std::move(bytes_); }

 private:
  ByteWriter& raw(const void* p, std::size_t n) {
    bytes_.append(static_cast<const char*>(p), n);
    return *this;
  }
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : b_(bytes) {}
  double f64() { return get<double>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::int64_t i64() { return get<std::int64_t>(); }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<std::string> strings() {
    std::vector<std::string> v(u64());
    for (auto& s : v) s = str();
    return v;
  }
  bool at_end() const { return pos_ == b_.size(); }

 private:
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  void need(std::size_t n) const {
    if (b_.size() - pos_ < n) throw std::runtime_error("ByteReader: truncated result");
  }
  const std::string& b_;
  std::size_t pos_ = 0;
};

}  // namespace vca::common
