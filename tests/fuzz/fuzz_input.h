// Reads typed values off a fuzzer's byte string, so that every input decodes to something
// (bytes past the end read as 0). The encodings are documented here because
// tests/fuzz/make_scan_seeds.py writes seeds in them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace mm::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t remaining() const { return size_ - pos_; }

  std::uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  /// Two bytes, little-endian, as a fraction in [0, 1].
  double Unit() {
    const unsigned lo = Byte(), hi = Byte();
    return static_cast<double>(lo | (hi << 8)) / 65535.0;
  }

  double Real(double lo, double hi) { return lo + Unit() * (hi - lo); }

  /// A tag byte, then: tag < 128 the default (no more bytes); < 240 Real(lo, hi); 240-243 NaN;
  /// 244-247 +inf; 248-251 -inf; 252-255 -Real(lo, hi).
  double Param(double fallback, double lo, double hi) {
    const std::uint8_t tag = Byte();
    if (tag < 128) return fallback;
    if (tag < 240) return Real(lo, hi);
    if (tag < 244) return std::numeric_limits<double>::quiet_NaN();
    if (tag < 248) return std::numeric_limits<double>::infinity();
    if (tag < 252) return -std::numeric_limits<double>::infinity();
    return -Real(lo, hi);
  }

  /// A tag byte, then: tag < 128 the default; otherwise a second byte b gives b - 16.
  int IntParam(int fallback) {
    if (Byte() < 128) return fallback;
    return static_cast<int>(Byte()) - 16;
  }

  /// One laser range (m): a tag byte, then: tag < 200 Real(0, 30); 200-209 NaN; 210-219 +inf;
  /// 220-229 -inf; 230-239 -Real(0, 30); 240-249 exactly 0; 250-255 Real(1e3, 1e6).
  double Range() {
    const std::uint8_t tag = Byte();
    if (tag < 200) return Real(0.0, 30.0);
    if (tag < 210) return std::numeric_limits<double>::quiet_NaN();
    if (tag < 220) return std::numeric_limits<double>::infinity();
    if (tag < 230) return -std::numeric_limits<double>::infinity();
    if (tag < 240) return -Real(0.0, 30.0);
    if (tag < 250) return 0.0;
    return Real(1e3, 1e6);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace mm::fuzz
