// context.cpp — version, result names, contexts, the allocator, error messages and struct defaults.
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "capi_internal.h"

namespace lodkit::capi {

void* Allocator::allocate(size_t bytes) const {
  if (bytes == 0) return nullptr;
  if (callbacks.allocate != nullptr) return callbacks.allocate(callbacks.user_data, bytes);
  return std::malloc(bytes);
}

void Allocator::release(void* pointer) const {
  if (pointer == nullptr) return;
  if (callbacks.deallocate != nullptr) {
    callbacks.deallocate(callbacks.user_data, pointer);
  } else {
    std::free(pointer);
  }
}

void formatMessage(char* buffer, size_t capacity, const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(buffer, capacity, format, arguments);
  va_end(arguments);
}

lodkit_result fail(lodkit_context* context, lodkit_result code, const char* format, ...) {
  if (context != nullptr) {
    va_list arguments;
    va_start(arguments, format);
    std::vsnprintf(context->lastError, sizeof(context->lastError), format, arguments);
    va_end(arguments);
  }
  return code;
}

lodkit_result toResult(StatusCode code) {
  switch (code) {
    case StatusCode::Ok:
      return LODKIT_OK;
    case StatusCode::InvalidArgument:
      return LODKIT_ERROR_INVALID_ARGUMENT;
    case StatusCode::SizeMismatch:
      return LODKIT_ERROR_SIZE_MISMATCH;
    case StatusCode::IndexOutOfRange:
      return LODKIT_ERROR_INDEX_OUT_OF_RANGE;
    case StatusCode::NonFinite:
      return LODKIT_ERROR_NON_FINITE;
    case StatusCode::TooManyAttributes:
      return LODKIT_ERROR_TOO_MANY_ATTRIBUTES;
    case StatusCode::Cancelled:
      return LODKIT_ERROR_CANCELLED;
    case StatusCode::EmptyMesh:
      return LODKIT_ERROR_EMPTY_MESH;
  }
  return LODKIT_ERROR_INVALID_ARGUMENT;
}

}  // namespace lodkit::capi

using lodkit::capi::fail;

extern "C" {

uint32_t lodkit_version(void) {
  return LODKIT_VERSION;
}

const char* lodkit_version_string(void) {
#define LODKIT_STRINGIFY_VALUE(x) #x
#define LODKIT_STRINGIFY(x) LODKIT_STRINGIFY_VALUE(x)
  return LODKIT_STRINGIFY(LODKIT_VERSION_MAJOR) "." LODKIT_STRINGIFY(
      LODKIT_VERSION_MINOR) "." LODKIT_STRINGIFY(LODKIT_VERSION_PATCH);
#undef LODKIT_STRINGIFY
#undef LODKIT_STRINGIFY_VALUE
}

const char* lodkit_result_name(lodkit_result result) {
  switch (lodkit::capi::rawValue(result)) {
    case LODKIT_OK:
      return "ok";
    case LODKIT_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case LODKIT_ERROR_SIZE_MISMATCH:
      return "size mismatch";
    case LODKIT_ERROR_INDEX_OUT_OF_RANGE:
      return "index out of range";
    case LODKIT_ERROR_NON_FINITE:
      return "non-finite value";
    case LODKIT_ERROR_TOO_MANY_ATTRIBUTES:
      return "too many attributes";
    case LODKIT_ERROR_CANCELLED:
      return "cancelled";
    case LODKIT_ERROR_EMPTY_MESH:
      return "empty mesh";
    case LODKIT_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case LODKIT_ERROR_IO:
      return "i/o error";
    case LODKIT_ERROR_UNSUPPORTED:
      return "unsupported";
  }
  return "unknown";
}

lodkit_result lodkit_context_create(const lodkit_allocator* allocator, lodkit_context** out_context) {
  if (out_context == nullptr) return LODKIT_ERROR_INVALID_ARGUMENT;
  *out_context = nullptr;
  lodkit::capi::Allocator chosen;
  if (allocator != nullptr) {
    if (allocator->allocate == nullptr || allocator->deallocate == nullptr)
      return LODKIT_ERROR_INVALID_ARGUMENT;
    chosen.callbacks = *allocator;
  }
  void* storage = chosen.allocate(sizeof(lodkit_context));
  if (storage == nullptr) return LODKIT_ERROR_OUT_OF_MEMORY;
  lodkit_context* context = new (storage) lodkit_context;
  context->allocator = chosen;
  *out_context = context;
  return LODKIT_OK;
}

void lodkit_context_destroy(lodkit_context* context) {
  if (context == nullptr) return;
  lodkit::capi::Allocator allocator = context->allocator;
  context->~lodkit_context();
  allocator.release(context);
}

const char* lodkit_last_error(const lodkit_context* context) {
  if (context == nullptr) return "lodkit_last_error: context is NULL";
  return context->lastError;
}

void lodkit_mesh_desc_init(lodkit_mesh_desc* mesh) {
  if (mesh == nullptr) return;
  std::memset(static_cast<void*>(mesh), 0, sizeof(*mesh));
  mesh->struct_size = sizeof(*mesh);
  mesh->index_type = LODKIT_INDEX_UINT32;
  mesh->stream_size = sizeof(lodkit_vertex_stream);
  mesh->submesh_size = sizeof(lodkit_submesh);
}

void lodkit_chain_options_init(lodkit_chain_options* options) {
  if (options == nullptr) return;
  std::memset(static_cast<void*>(options), 0, sizeof(*options));
  options->struct_size = sizeof(*options);
  options->target_kind = LODKIT_TARGET_RATIO;
  options->max_error = std::numeric_limits<double>::infinity();
  options->metric = LODKIT_METRIC_HOPPE99;
  options->placement = LODKIT_PLACEMENT_OPTIMAL;
  options->memoryless = 1;
  options->preserve_volume = 1;
  options->max_normal_rotation_degrees = 60.0;
  options->measure_error = 1;
  options->measure_samples = 0;
  options->pixel_error = 1.0;
  options->screen_height_pixels = 1080.0;
  options->keep_straight_borders = 1;
  options->refine_endpoints = 1;
  options->threads = 0;
  options->allow_sloppy = 0;
  options->attribute_fit = 0;
}

}  // extern "C"
