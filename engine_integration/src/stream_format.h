// stream_format.h — reading and writing one vertex's components in the C ABI's component types.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lodkit.h"

namespace lodkit::capi {

// Bytes per component of a lodkit_component_type value (rawValue of the field); 0 outside the enum.
size_t componentSize(int type);

// The name a message uses for a lodkit_semantic value ("TEXCOORD"); "unknown" outside the enum.
const char* semanticName(int semantic);

// Reads count components of the given type starting at source (any alignment) into floats, applying the
// normalization of lodkit.h (UNORM8 = value / 255, SNORM8 = max(value / 127, -1), ...).
void readComponents(const void* source, lodkit_component_type type, uint32_t count, float* values);

// The inverse: each float is clamped to the type's range and rounded to nearest (half away from zero)
// for the integer and normalized types; FLOAT32 is copied bit for bit.
void writeComponents(const float* values, uint32_t count, lodkit_component_type type, void* destination);

}  // namespace lodkit::capi
