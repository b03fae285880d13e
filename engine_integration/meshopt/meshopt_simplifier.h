/* meshopt_simplifier.h — the simplifier API of meshoptimizer, as liblodkit_meshopt defines it.
 *
 * A program replaces meshoptimizer's src/simplifier.cpp with liblodkit_meshopt and keeps everything
 * else (its own meshoptimizer.h, vertex cache, codecs): these are the functions that file defines, by
 * meshoptimizer's names, with its signatures and option bits, so callers compile unchanged. Two
 * signature sets exist, because two functions changed between releases:
 *   LODKIT_MESHOPT_ABI 1000 (default; liblodkit_meshopt): meshoptimizer 1.x —
 *     meshopt_simplifySloppy takes vertex_lock, meshopt_simplifyPoints takes colours;
 *   LODKIT_MESHOPT_ABI 180 (liblodkit_meshopt_0_18): meshoptimizer 0.18, as Debian 12 ships it and its
 *     gltfpack calls it. The functions 0.18 does not have are defined too (nothing calls them there).
 * Every other function has one signature in both. tests/capi/meshopt_abi_check.cpp compiles this
 * header against Debian's meshoptimizer.h 0.18, so a signature that differs fails the build.
 *
 * Behaviour (engine_integration/README.md, "lodkit_meshopt", lists what differs from meshoptimizer):
 * option bits are meshopt_Simplify* (the same values as lodkit.h's lodkit_Simplify*); errors are
 * relative to meshopt_simplifyScale unless ErrorAbsolute; output indices name the caller's vertices.
 * Where meshoptimizer asserts (bad strides, indices out of range, NaN positions), these functions write
 * nothing, return 0 and leave a message in lodkit_simplify_last_error(). */
#ifndef LODKIT_MESHOPT_SIMPLIFIER_H
#define LODKIT_MESHOPT_SIMPLIFIER_H

#include <stddef.h>

#ifndef LODKIT_MESHOPT_ABI
#define LODKIT_MESHOPT_ABI 1000
#endif
#if LODKIT_MESHOPT_ABI != 1000 && LODKIT_MESHOPT_ABI != 180
#error "LODKIT_MESHOPT_ABI must be 1000 (meshoptimizer 1.x) or 180 (meshoptimizer 0.18)"
#endif

/* Exported from liblodkit_meshopt.so whatever the build's default visibility. */
#if defined(__GNUC__)
#define LODKIT_MESHOPT_API __attribute__((visibility("default")))
#else
#define LODKIT_MESHOPT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Edge collapses under LODkit's quadric metric, endpoint placement: output vertices are input vertices. */
LODKIT_MESHOPT_API size_t meshopt_simplify(unsigned int* destination, const unsigned int* indices,
                                           size_t index_count, const float* vertex_positions,
                                           size_t vertex_count, size_t vertex_positions_stride,
                                           size_t target_index_count, float target_error,
                                           unsigned int options, float* result_error);

/* The same with attribute_count (≤ 32) weighted attributes per vertex; vertex_lock may be NULL. */
LODKIT_MESHOPT_API size_t meshopt_simplifyWithAttributes(
    unsigned int* destination, const unsigned int* indices, size_t index_count, const float* vertex_positions,
    size_t vertex_count, size_t vertex_positions_stride, const float* vertex_attributes,
    size_t vertex_attributes_stride, const float* attribute_weights, size_t attribute_count,
    const unsigned char* vertex_lock, size_t target_index_count, float target_error, unsigned int options,
    float* result_error);

/* In place: indices are replaced by the simplified ones, and each kept vertex's position and attributes
 * are replaced by the optimal ones (the paper's placement); vertices no index uses are left as they were. */
LODKIT_MESHOPT_API size_t meshopt_simplifyWithUpdate(
    unsigned int* indices, size_t index_count, float* vertex_positions, size_t vertex_count,
    size_t vertex_positions_stride, float* vertex_attributes, size_t vertex_attributes_stride,
    const float* attribute_weights, size_t attribute_count, const unsigned char* vertex_lock,
    size_t target_index_count, float target_error, unsigned int options, float* result_error);

/* Vertex clustering on a uniform grid: the finest grid whose output has at most target_index_count
 * indices, never coarser than cells of side target_error (relative); each cell keeps the member vertex
 * nearest its faces' planes. Ignores topology and attribute seams. */
#if LODKIT_MESHOPT_ABI >= 1000
LODKIT_MESHOPT_API size_t meshopt_simplifySloppy(unsigned int* destination, const unsigned int* indices,
                                                 size_t index_count, const float* vertex_positions,
                                                 size_t vertex_count, size_t vertex_positions_stride,
                                                 const unsigned char* vertex_lock, size_t target_index_count,
                                                 float target_error, float* result_error);
#else
LODKIT_MESHOPT_API size_t meshopt_simplifySloppy(unsigned int* destination, const unsigned int* indices,
                                                 size_t index_count, const float* vertex_positions,
                                                 size_t vertex_count, size_t vertex_positions_stride,
                                                 size_t target_index_count, float target_error,
                                                 float* result_error);
#endif

/* Removes the connected components (vertices joined by faces or by equal positions) whose bounding
 * sphere's radius is below target_error (relative); returns the indices kept, in input order. */
LODKIT_MESHOPT_API size_t meshopt_simplifyPrune(unsigned int* destination, const unsigned int* indices,
                                                size_t index_count, const float* vertex_positions,
                                                size_t vertex_count, size_t vertex_positions_stride,
                                                float target_error);

/* A point cloud down to at most target_vertex_count points: grid cells, each keeping the member nearest
 * the cell's mean (positions, and with 1.x colours weighted by color_weight). destination gets the
 * kept vertices' indices; returns their count. */
#if LODKIT_MESHOPT_ABI >= 1000
LODKIT_MESHOPT_API size_t meshopt_simplifyPoints(unsigned int* destination, const float* vertex_positions,
                                                 size_t vertex_count, size_t vertex_positions_stride,
                                                 const float* vertex_colors, size_t vertex_colors_stride,
                                                 float color_weight, size_t target_vertex_count);
#else
LODKIT_MESHOPT_API size_t meshopt_simplifyPoints(unsigned int* destination, const float* vertex_positions,
                                                 size_t vertex_count, size_t vertex_positions_stride,
                                                 size_t target_vertex_count);
#endif

/* The largest side of the bounding box of all vertex_count vertices: relative errors × this = absolute. */
LODKIT_MESHOPT_API float meshopt_simplifyScale(const float* vertex_positions, size_t vertex_count,
                                               size_t vertex_positions_stride);

/* Why the calling thread's last call returned 0 on input meshoptimizer would assert on; "" otherwise. */
LODKIT_MESHOPT_API const char* lodkit_simplify_last_error(void);

#ifdef __cplusplus
}
#endif

#endif /* LODKIT_MESHOPT_SIMPLIFIER_H */
