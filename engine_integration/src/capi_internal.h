// capi_internal.h — what the C ABI's translation units share: the context, the caller's allocator, a
// fixed-size error message, and arrays allocated through the allocator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "lodkit.h"
#include "lodkit/status.h"

namespace lodkit::capi {

// The caller's allocator, or malloc/free. Copied into each context.
struct Allocator {
  lodkit_allocator callbacks = {nullptr, nullptr, nullptr};

  void* allocate(size_t bytes) const;  // NULL on failure or when bytes == 0
  void release(void* pointer) const;   // NULL allowed
};

// Room for a message naming what and where; longer messages are cut (they stay NUL-terminated).
constexpr size_t kMessageCapacity = 1024;

// printf-style formatting into a fixed buffer, so reporting an error never allocates.
void formatMessage(char* buffer, size_t capacity, const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

// A trivially copyable array whose storage comes from an Allocator. Empty arrays hold no storage.
// Move-only; reset() or the destructor gives the storage back.
template <typename T>
class AllocatedArray {
  static_assert(std::is_trivially_copyable<T>::value, "AllocatedArray holds plain data only");

 public:
  AllocatedArray() = default;
  AllocatedArray(const AllocatedArray&) = delete;
  AllocatedArray& operator=(const AllocatedArray&) = delete;
  ~AllocatedArray() { reset(); }

  // Replaces the contents with a copy of source[0, count). False (and empty) when allocation fails.
  bool assign(const Allocator& allocator, const T* source, size_t count) {
    reset();
    if (count == 0) return true;
    if (count > SIZE_MAX / sizeof(T)) return false;
    T* storage = static_cast<T*>(allocator.allocate(count * sizeof(T)));
    if (storage == nullptr) return false;
    std::memcpy(storage, source, count * sizeof(T));
    data_ = storage;
    size_ = count;
    allocator_ = &allocator;
    return true;
  }

  void reset() {
    if (data_ != nullptr) allocator_->release(data_);
    data_ = nullptr;
    size_ = 0;
    allocator_ = nullptr;
  }

  const T* data() const { return data_; }
  size_t size() const { return size_; }
  const T& operator[](size_t i) const { return data_[i]; }

 private:
  T* data_ = nullptr;
  size_t size_ = 0;
  const Allocator* allocator_ = nullptr;
};

lodkit_result toResult(StatusCode code);

}  // namespace lodkit::capi

struct lodkit_context {
  lodkit::capi::Allocator allocator;
  char lastError[lodkit::capi::kMessageCapacity] = {0};
  // The last lodkit_asset_write's warnings: NUL-terminated lines, and where each starts.
  lodkit::capi::AllocatedArray<char> writeWarningText;
  lodkit::capi::AllocatedArray<size_t> writeWarningStarts;
};

namespace lodkit::capi {

// Records a failure on the context (when there is one) and returns its code, so call sites read
// `return fail(context, LODKIT_ERROR_..., "what and where", ...);`.
lodkit_result fail(lodkit_context* context, lodkit_result code, const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

// Clears the context's message (a call that succeeds leaves "").
inline lodkit_result succeed(lodkit_context* context) {
  if (context != nullptr) context->lastError[0] = '\0';
  return LODKIT_OK;
}

// The integer a caller stored in an enum field. C lets a caller store any int there, and loading a value
// outside the enumerators as the C++ enum type is undefined behaviour, so every enum field coming from a
// caller is read through this (and checked) before it is used as an enum.
template <typename Enum>
int rawValue(const Enum& field) {
  static_assert(sizeof(Enum) == sizeof(int), "lodkit.h enums are int-sized");
  int value;
  std::memcpy(&value, &field, sizeof(value));
  return value;
}

// Reads the struct_size a caller wrote, for structs that start with it: 0 for a NULL pointer.
template <typename T>
size_t declaredSize(const T* value) {
  return value == nullptr ? 0 : value->struct_size;
}

// Copies the caller's version of a size-prefixed struct over a struct already holding defaults: only
// the fields that fit in the caller's struct_size are taken. The caller has checked that struct_size
// covers at least the first published version.
template <typename T>
void readVersionedStruct(const T& source, T* withDefaults) {
  size_t bytes = source.struct_size < sizeof(T) ? source.struct_size : sizeof(T);
  std::memcpy(static_cast<void*>(withDefaults), &source, bytes);
  withDefaults->struct_size = sizeof(T);
}

}  // namespace lodkit::capi
