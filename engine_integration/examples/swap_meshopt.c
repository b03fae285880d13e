/* swap_meshopt.c — an engine that reaches meshoptimizer through function pointers (as Godot's
 * SurfaceTool does) switches to LODkit by assigning one pointer.
 *
 *   usage: lodkit_swap_meshopt <mesh file>
 *
 * The engine's simplify pointer starts at Debian's meshoptimizer 0.18 meshopt_simplify, then is set to
 * lodkit_simplify; the same LOD loop (halve the index count until it stops shrinking, Godot's scheme)
 * runs with each and prints triangles and the reported error per level. The second pointer has the
 * exact type of Godot's simplify_with_attrib_func (meshoptimizer 0.20+'s meshopt_simplifyWithAttributes,
 * which Debian's 0.18 lacks): assigning lodkit_simplifyWithAttributes to it proves the signature. */
#include <meshoptimizer.h>
#include <stdio.h>
#include <stdlib.h>

#include "lodkit.h"

typedef size_t (*SimplifyFunc)(unsigned int* destination, const unsigned int* indices, size_t index_count,
                               const float* vertex_data, size_t vertex_count, size_t vertex_stride,
                               size_t target_index_count, float target_error, unsigned int options,
                               float* result_error);

typedef size_t (*SimplifyWithAttribFunc)(unsigned int* destination, const unsigned int* indices,
                                         size_t index_count, const float* vertex_data, size_t vertex_count,
                                         size_t vertex_stride, const float* attributes,
                                         size_t attribute_stride, const float* attribute_weights,
                                         size_t attribute_count, const unsigned char* vertex_lock,
                                         size_t target_index_count, float target_error, unsigned int options,
                                         float* result_error);

/* The engine's table of mesh-optimization hooks. */
typedef struct EngineHooks {
  const char* name;
  SimplifyFunc simplify;
  SimplifyWithAttribFunc simplify_with_attrib;
} EngineHooks;

/* The engine's LOD loop: each level targets half the previous index count, error bounded by the whole
 * extent; stop when a level no longer shrinks by a quarter. */
static void generateLods(const EngineHooks* hooks, const unsigned int* indices, size_t index_count,
                         const float* positions, size_t vertex_count) {
  unsigned int* current = (unsigned int*)malloc(index_count * sizeof(unsigned int));
  unsigned int* next = (unsigned int*)malloc(index_count * sizeof(unsigned int));
  size_t count = index_count, level = 1, i;
  for (i = 0; i < index_count; ++i) current[i] = indices[i];
  printf("%s:\n  LOD0 %8zu triangles\n", hooks->name, index_count / 3);
  while (count >= 6) {
    float error = 0.0f;
    size_t target = (count / 2) / 3 * 3;
    size_t reached = hooks->simplify(next, current, count, positions, vertex_count, 3 * sizeof(float), target,
                                     1.0f, 0, &error);
    if (reached == 0 || reached > count * 3 / 4) break;
    for (i = 0; i < reached; ++i) {
      if (next[i] >= vertex_count) {
        printf("  LOD%zu: index %u out of range\n", level, next[i]);
        exit(1);
      }
    }
    printf("  LOD%zu %8zu triangles  result_error %.5f\n", level, reached / 3, error);
    {
      unsigned int* swap = current;
      current = next;
      next = swap;
    }
    count = reached;
    ++level;
  }
  free(current);
  free(next);
}

int main(int argc, char** argv) {
  EngineHooks hooks = {"meshoptimizer 0.18 meshopt_simplify", meshopt_simplify, NULL};
  lodkit_context* context = NULL;
  lodkit_asset* asset = NULL;
  lodkit_mesh_desc mesh;
  const unsigned int* indices;
  if (argc < 2) {
    fprintf(stderr, "usage: %s <mesh file>\n", argv[0]);
    return 2;
  }
  /* LODkit's reader gives the engine its arrays; an engine would have its own. */
  if (lodkit_context_create(NULL, &context) != LODKIT_OK ||
      lodkit_asset_load(context, argv[1], &asset) != LODKIT_OK ||
      lodkit_asset_primitive(asset, 0, 0, &mesh, NULL) != LODKIT_OK) {
    fprintf(stderr, "%s\n", lodkit_last_error(context));
    return 1;
  }
  indices = (const unsigned int*)mesh.indices;
  generateLods(&hooks, indices, mesh.index_count, (const float*)mesh.streams[0].data, mesh.vertex_count);

  /* The switch: one pointer each. */
  hooks.name = "LODkit lodkit_simplify";
  hooks.simplify = lodkit_simplify;
  hooks.simplify_with_attrib = lodkit_simplifyWithAttributes;
  generateLods(&hooks, indices, mesh.index_count, (const float*)mesh.streams[0].data, mesh.vertex_count);

  lodkit_asset_destroy(asset);
  lodkit_context_destroy(context);
  return hooks.simplify_with_attrib != NULL ? 0 : 1;
}
