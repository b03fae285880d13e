// drop_in.h — one call of meshoptimizer's edge-collapse simplifier, as lodkit_simplify*, the
// lodkit_meshopt library's meshopt_simplify* (engine_integration/meshopt) and their tests make it.
#pragma once

#include <cstddef>

namespace lodkit::capi {

// The arguments of meshopt_simplifyWithAttributes, plus where meshopt_simplifyWithUpdate writes back.
// attributes may be NULL when attributeCount is 0; vertexLock may be NULL.
struct DropInCall {
  unsigned int* destination;
  const unsigned int* indices;
  size_t indexCount;
  const float* positions;
  size_t vertexCount;
  size_t positionStride;
  const float* attributes;
  size_t attributeStride;
  const float* attributeWeights;
  size_t attributeCount;
  const unsigned char* vertexLock;
  size_t targetIndexCount;
  float targetError;
  unsigned int options;
  float* resultError;
  // meshopt_simplifyWithUpdate: non-NULL (the same arrays as positions / attributes) to place each kept
  // vertex optimally and write its position and attributes back; NULL keeps input vertices as they are.
  float* updatedPositions = nullptr;
  float* updatedAttributes = nullptr;
};

// Simplifies as meshoptimizer would be asked to (option bits lodkit_Simplify*, the same values as
// meshopt_Simplify*), writing indices of the caller's vertices to call.destination and returning their
// count. On invalid input: writes nothing, returns 0, sets *resultError to 0 and leaves a message for
// lodkit_simplify_last_error().
size_t simplifyDropIn(const DropInCall& call);

// Records a message for lodkit_simplify_last_error(), sets *resultError (if any) to 0, returns 0.
size_t failDropIn(float* resultError, const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

// Clears the calling thread's message: the call succeeded.
void clearDropInError();

// The largest side of the bounding box of the given vertices (all vertexCount of them when `vertices`
// is NULL), skipping non-finite coordinates: meshoptimizer's meshopt_simplifyScale.
double largestExtent(const float* positions, size_t stride, const unsigned int* vertices, size_t count);

}  // namespace lodkit::capi
