// meshopt_filters.h — the three post-decompression filters of EXT_meshopt_compression, decoded in plain
// scalar float arithmetic (internal to lodkit_pipeline; gltf_source.cpp applies them to decoded views).
//
// Why not meshoptimizer's meshopt_decodeFilter*: natively Debian's libmeshoptimizer takes its SSE path,
// which scales 8-bit octahedral normals by _mm_rsqrt_ps (an approximation whose last bits depend on the
// CPU) and rounds with cvtps (ties to even), while the same sources under em++ take an exact scalar
// path. The specification allows that (its Appendix B specifies results "to one unit in last place"),
// but then native and WASM decode different normals and simplify differently. These functions follow
// the specification's reference decoders (KhronosGroup/glTF, extensions/2.0/Vendor/
// EXT_meshopt_compression/README.md, Appendix B) operation for operation in IEEE single precision:
// + - * / and std::sqrt are correctly rounded and -ffp-contract=off forbids fused multiply-adds, so
// every compiler and target gives the same bits.
//
// Common contract: `data` points at `count` elements of `stride` bytes, little-endian, as the bitstream
// decoder (meshopt_decodeVertexBuffer) wrote them; each element is decoded in place. Nothing is
// allocated. A stride the filter does not allow returns false and leaves the data untouched (the caller
// reports the error with its location). Inputs the specification calls unspecified (a third component
// that does not encode 1.0, an exponent outside [-100, 100]) still give a defined, deterministic
// result: each rounded component is clamped to the integer range (NaN becomes 0).
#pragma once

#include <cstddef>
#include <cstdint>

namespace lodkit {

// Filter 1, octahedral (Appendix B, "Filter 1: octahedral"). stride 4: four int8 components; stride 8:
// four int16. Components 0 and 1 are the octahedral X and Y as signed normalized K-bit integers,
// component 2 encodes 1.0 in the same K bits ((1 << (K - 1)) - 1), component 3 passes through. Output:
// the unit vector's X, Y, Z as signed normalized 8- or 16-bit integers (scale 127 or 32767, rounded
// half away from zero), component 3 unchanged. Returns false unless stride is 4 or 8.
bool decodeOctahedralFilter(uint8_t* data, size_t count, size_t stride);

// Filter 2, quaternion (Appendix B, "Filter 2: quaternion"). stride must be 8: four int16 components.
// Components 0..2 are the three smaller quaternion components scaled by sqrt(2), as signed normalized
// K-bit integers; component 3 is 1.0 in K bits whose two lowest bits name the omitted (largest,
// non-negative) component. Output: the four quaternion components as int16 normalized by 32767, in the
// accessor's x, y, z, w order. Returns false unless stride is 8.
bool decodeQuaternionFilter(uint8_t* data, size_t count, size_t stride);

// Filter 3, exponential (Appendix B, "Filter 3: exponential"). stride must be a positive multiple of 4;
// every 32-bit word of every element is decoded: its top 8 bits are a signed exponent e, its low 24
// bits a signed mantissa m, and it becomes the float m * 2^e. For e in the specified range [-100, 100]
// the result is exact (|m| < 2^23 fits a float's mantissa and 2^e scales without rounding). Returns
// false unless stride is a positive multiple of 4.
bool decodeExponentialFilter(uint8_t* data, size_t count, size_t stride);

}  // namespace lodkit
