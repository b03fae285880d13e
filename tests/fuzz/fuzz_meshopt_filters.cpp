// Fuzz target: the three EXT_meshopt_compression filters (meshopt_filters.h) on any data, count and
// stride: a stride a filter does not allow is refused, any other input decodes in place without reading
// or writing outside count × stride bytes (AddressSanitizer watches the copy's bounds).
#include <cstdint>
#include <cstring>
#include <memory>

#include "meshopt_filters.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const uint8_t filter = data[0] % 3, strideCode = data[1];
  const size_t stride = 4u * (1u + (strideCode & 7u));  // 4 … 32: legal and illegal strides
  const size_t count = (size - 2) / stride;
  // An exact-size heap copy, so any access past count × stride is a heap overflow.
  std::unique_ptr<uint8_t[]> copy(new uint8_t[count > 0 ? count * stride : 1]);
  if (count > 0) std::memcpy(copy.get(), data + 2, count * stride);
  switch (filter) {
    case 0:
      lodkit::decodeOctahedralFilter(copy.get(), count, stride);
      break;
    case 1:
      lodkit::decodeQuaternionFilter(copy.get(), count, stride);
      break;
    default:
      lodkit::decodeExponentialFilter(copy.get(), count, stride);
      break;
  }
  return 0;
}
