// Reading a fuzzer's bytes as typed values: every read succeeds (zeros once the bytes run out), so a
// target turns any input into some mesh and some options.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace lodkit::fuzz {

class FuzzInput {
 public:
  FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  size_t remaining() const { return size_ - offset_; }

  uint8_t byte() { return offset_ < size_ ? data_[offset_++] : 0; }

  uint32_t u32() {
    uint32_t value = 0;
    for (int k = 0; k < 4; ++k) value |= uint32_t(byte()) << (8 * k);
    return value;
  }

  // An integer in [0, bound) (0 when bound is 0).
  uint32_t below(uint32_t bound) { return bound == 0 ? 0 : u32() % bound; }

  // A float from four raw bytes: NaN, infinities, denormals and huge values all occur.
  float rawFloat() {
    const uint32_t bits = u32();
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

  // Mostly an ordinary coordinate in [-1, 1] (one byte picks), now and then a raw float.
  float coordinate() {
    const uint8_t kind = byte();
    if (kind < 240) return float(int32_t(u32() % 2001) - 1000) / 1000.0f;
    return rawFloat();
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t offset_ = 0;
};

}  // namespace lodkit::fuzz
