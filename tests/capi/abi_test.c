/* abi_test.c — the C ABI exercised from C99 (compiled as C, linked against liblodkit.so).
 *
 * The micro mesh is a flat square grid, GRID × GRID vertices on z = 0, split into two submeshes (left
 * and right half) with their own materials:
 *
 *   y
 *   ^  +---+---+---+        every cell is two triangles; cells with x < (GRID-1)/2 are submesh 0
 *   |  | / | / | / |        (material 7), the others submesh 1 (material 9). The surface is planar,
 *   |  +---+---+---+        so it can be simplified with zero error down to a few triangles, and
 *   |  | / | / | / |        the border between the submeshes stays a seam.
 *   +--------------> x
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lodkit.h"

#define GRID 9
#define VERTICES (GRID * GRID)
#define TRIANGLES (2 * (GRID - 1) * (GRID - 1))

static int failures = 0;

#define CHECK(condition)                                                            \
  do {                                                                              \
    if (!(condition)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #condition); \
      ++failures;                                                                   \
    }                                                                               \
  } while (0)

/* One interleaved engine vertex: float position, float normal, float uv, unorm8 colour, uint8 joints. */
typedef struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  unsigned char color[4];
  unsigned char joints[4];
} Vertex;

typedef struct Grid {
  Vertex vertices[VERTICES];
  unsigned short indices[3 * TRIANGLES];
  lodkit_submesh submeshes[2];
  lodkit_vertex_stream streams[5];
} Grid;

static void buildGrid(Grid* grid) {
  int x, y, s;
  size_t cursor = 0;
  for (y = 0; y < GRID; ++y) {
    for (x = 0; x < GRID; ++x) {
      Vertex* v = &grid->vertices[y * GRID + x];
      v->position[0] = (float)x;
      v->position[1] = (float)y;
      v->position[2] = 0.0f;
      v->normal[0] = 0.0f;
      v->normal[1] = 0.0f;
      v->normal[2] = 1.0f;
      v->uv[0] = (float)x / (GRID - 1);
      v->uv[1] = (float)y / (GRID - 1);
      v->color[0] = 255;
      v->color[1] = 128;
      v->color[2] = 0;
      v->color[3] = 255;
      v->joints[0] = 3;
      v->joints[1] = 1;
      v->joints[2] = 0;
      v->joints[3] = 0;
    }
  }
  /* left half first (submesh 0), then the right half (submesh 1) */
  for (s = 0; s < 2; ++s) {
    grid->submeshes[s].index_offset = cursor;
    for (y = 0; y < GRID - 1; ++y) {
      for (x = 0; x < GRID - 1; ++x) {
        unsigned short a = (unsigned short)(y * GRID + x), b = (unsigned short)(a + 1);
        unsigned short c = (unsigned short)(a + GRID), d = (unsigned short)(c + 1);
        if ((x < (GRID - 1) / 2) != (s == 0)) continue;
        grid->indices[cursor++] = a;
        grid->indices[cursor++] = b;
        grid->indices[cursor++] = d;
        grid->indices[cursor++] = a;
        grid->indices[cursor++] = d;
        grid->indices[cursor++] = c;
      }
    }
    grid->submeshes[s].index_count = cursor - grid->submeshes[s].index_offset;
    grid->submeshes[s].material_id = s == 0 ? 7u : 9u;
  }
  {
    lodkit_vertex_stream streams[5] = {{LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3,
                                        grid->vertices[0].position, sizeof(Vertex), 0.0f, 0},
                                       {LODKIT_SEMANTIC_NORMAL, 0, LODKIT_COMPONENT_FLOAT32, 3,
                                        grid->vertices[0].normal, sizeof(Vertex), 0.0f, 0},
                                       {LODKIT_SEMANTIC_TEXCOORD, 0, LODKIT_COMPONENT_FLOAT32, 2,
                                        grid->vertices[0].uv, sizeof(Vertex), 0.0f, 0},
                                       {LODKIT_SEMANTIC_COLOR, 0, LODKIT_COMPONENT_UNORM8, 4,
                                        grid->vertices[0].color, sizeof(Vertex), 0.0f, 0},
                                       {LODKIT_SEMANTIC_JOINTS, 0, LODKIT_COMPONENT_UINT8, 4,
                                        grid->vertices[0].joints, sizeof(Vertex), 0.0f, 0}};
    memcpy(grid->streams, streams, sizeof(streams));
  }
}

static void describe(Grid* grid, lodkit_mesh_desc* mesh) {
  lodkit_mesh_desc_init(mesh);
  mesh->vertex_count = VERTICES;
  mesh->streams = grid->streams;
  mesh->stream_count = 5;
  mesh->indices = grid->indices;
  mesh->index_count = 3 * TRIANGLES;
  mesh->index_type = LODKIT_INDEX_UINT16;
  mesh->submeshes = grid->submeshes;
  mesh->submesh_count = 2;
}

/* An allocator that counts what is outstanding, to prove every result goes through it and comes back. */
typedef struct Counter {
  long outstanding;
  long total;
} Counter;

static void* countingAllocate(void* user, size_t size) {
  Counter* counter = (Counter*)user;
  ++counter->outstanding;
  ++counter->total;
  return malloc(size);
}

static void countingRelease(void* user, void* pointer) {
  Counter* counter = (Counter*)user;
  --counter->outstanding;
  free(pointer);
}

static int cancelAtOnce(void* user, double fraction) {
  (void)fraction;
  ++*(int*)user;
  return 0;
}

static int countProgress(void* user, double fraction) {
  double* last = (double*)user;
  CHECK(fraction >= *last && fraction <= 1.0);
  *last = fraction;
  return 1;
}

static void testVersion(void) {
  char expected[32];
  CHECK(lodkit_version() == LODKIT_VERSION);
  snprintf(expected, sizeof(expected), "%d.%d.%d", LODKIT_VERSION_MAJOR, LODKIT_VERSION_MINOR,
           LODKIT_VERSION_PATCH);
  CHECK(strcmp(lodkit_version_string(), expected) == 0);
  CHECK(strcmp(lodkit_result_name(LODKIT_ERROR_CANCELLED), "cancelled") == 0);
  CHECK(strcmp(lodkit_result_name((lodkit_result)999), "unknown") == 0);
}

/* Levels of the planar grid: every level valid, submesh ranges partition the index buffer, colours and
 * joints come back in the caller's formats, and a planar square reaches 4 triangles with no error
 * (2 per submesh: the seam between them keeps its two end vertices, and nothing else is needed). */
static void testChain(void) {
  static Grid grid;
  lodkit_mesh_desc mesh;
  lodkit_chain_options options;
  lodkit_context* context = NULL;
  lodkit_chain* chain = NULL;
  lodkit_allocator allocator;
  Counter counter = {0, 0};
  double targets[2] = {0.5, 0.0};
  double lastProgress = 0.0;
  uint32_t level;

  buildGrid(&grid);
  describe(&grid, &mesh);
  allocator.allocate = countingAllocate;
  allocator.deallocate = countingRelease;
  allocator.user_data = &counter;
  CHECK(lodkit_context_create(&allocator, &context) == LODKIT_OK);
  CHECK(counter.outstanding == 1);

  lodkit_chain_options_init(&options);
  options.targets = targets;
  options.target_count = 2;
  options.max_error = 1e-6;
  options.progress = countProgress;
  options.progress_user_data = &lastProgress;
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
  CHECK(strcmp(lodkit_last_error(context), "") == 0);
  CHECK(lastProgress == 1.0);
  CHECK(lodkit_chain_level_count(chain) == 3);
  CHECK(counter.outstanding > 1);

  for (level = 0; level < lodkit_chain_level_count(chain); ++level) {
    lodkit_level_info info;
    static unsigned short indices[3 * TRIANGLES];
    /* output vertices are wedges: the seam column x = 4 has two per position (one per material) */
    static float positions[VERTICES + GRID][3];
    static unsigned char colors[VERTICES + GRID][4];
    static unsigned short joints[VERTICES + GRID][4];
    static uint32_t sources[VERTICES + GRID];
    lodkit_submesh submeshes[2];
    lodkit_output_stream position = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, positions, 12};
    lodkit_output_stream color = {LODKIT_SEMANTIC_COLOR, 0, LODKIT_COMPONENT_UNORM8, 4, colors, 4};
    lodkit_output_stream joint = {LODKIT_SEMANTIC_JOINTS, 0, LODKIT_COMPONENT_UINT16, 4, joints, 8};
    size_t i;
    info.struct_size = sizeof(info);
    CHECK(lodkit_chain_level_info(chain, level, &info) == LODKIT_OK);
    CHECK(info.triangle_count * 3 == info.index_count);
    CHECK(info.vertex_count <= VERTICES + GRID);
    CHECK(info.submesh_count == 2);
    CHECK(lodkit_chain_copy_indices(chain, level, LODKIT_INDEX_UINT16, indices, 3 * TRIANGLES) == LODKIT_OK);
    for (i = 0; i < info.index_count; ++i) CHECK(indices[i] < info.vertex_count);
    CHECK(lodkit_chain_copy_submeshes(chain, level, submeshes, 2) == LODKIT_OK);
    CHECK(submeshes[0].index_offset == 0 && submeshes[0].material_id == 7);
    CHECK(submeshes[1].index_offset == submeshes[0].index_count && submeshes[1].material_id == 9);
    CHECK(submeshes[0].index_count + submeshes[1].index_count == info.index_count);
    CHECK(lodkit_chain_copy_stream(chain, level, &position) == LODKIT_OK);
    CHECK(lodkit_chain_copy_stream(chain, level, &color) == LODKIT_OK);
    CHECK(lodkit_chain_copy_stream(chain, level, &joint) == LODKIT_OK);
    CHECK(lodkit_chain_copy_source_vertices(chain, level, sources, VERTICES + GRID) == LODKIT_OK);
    for (i = 0; i < info.vertex_count; ++i) {
      CHECK(fabsf(positions[i][2]) < 1e-5f);
      CHECK(positions[i][0] >= -1e-4f && positions[i][0] <= GRID - 1 + 1e-4f);
      CHECK(colors[i][0] == 255 && colors[i][1] == 128 && colors[i][2] == 0 && colors[i][3] == 255);
      CHECK(joints[i][0] == 3 && joints[i][1] == 1 && joints[i][2] == 0 && joints[i][3] == 0);
      CHECK(sources[i] < VERTICES);
    }
    if (level == 0) {
      CHECK(info.triangle_count == TRIANGLES);
      CHECK(info.vertex_count == VERTICES + GRID);
      CHECK(info.error_absolute == 0.0 && info.screen_size == 1.0);
    } else {
      lodkit_level_info previous;
      previous.struct_size = sizeof(previous);
      CHECK(lodkit_chain_level_info(chain, level - 1, &previous) == LODKIT_OK);
      CHECK(info.triangle_count <= previous.triangle_count);
      CHECK(info.screen_size <= previous.screen_size);
      CHECK(info.error_relative < 1e-4);
    }
    /* a collapse removes one or two triangles, so the first count at or under the target is one of two */
    if (level == 1) CHECK(info.triangle_count == TRIANGLES / 2 || info.triangle_count == TRIANGLES / 2 - 1);
    if (level == 2) CHECK(info.triangle_count == 4);
  }
  {
    lodkit_level_info info;
    info.struct_size = sizeof(info);
    CHECK(lodkit_chain_level_info(chain, 3, &info) == LODKIT_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(strstr(lodkit_last_error(context), "level 3") != NULL);
  }
  {
    /* C may pass any int as an enum argument */
    unsigned short indices[3 * TRIANGLES];
    CHECK(lodkit_chain_copy_indices(chain, 0, (lodkit_index_type)3, indices, 3 * TRIANGLES) ==
          LODKIT_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(lodkit_last_error(context), "index_type = 3") != NULL);
  }
  lodkit_chain_destroy(chain);
  CHECK(counter.outstanding == 1);
  lodkit_context_destroy(context);
  CHECK(counter.outstanding == 0);
  CHECK(counter.total > 5);
}

static size_t trianglesOf(const lodkit_chain* chain, uint32_t level) {
  lodkit_level_info info;
  info.struct_size = sizeof(info);
  if (lodkit_chain_level_info(chain, level, &info) != LODKIT_OK) return (size_t)-1;
  return info.triangle_count;
}

/* Targets by triangle count (each level at the target or one under it: a collapse removes one or two
 * triangles) and by error (a zero-error bound still takes the planar grid down to its 4 triangles);
 * without measuring, a planar level reports the simplifier's (zero) bound. */
static void testTargetKinds(void) {
  static Grid grid;
  lodkit_mesh_desc mesh;
  lodkit_chain_options options;
  lodkit_context* context = NULL;
  lodkit_chain* chain = NULL;
  double triangles[2] = {100.0, 40.0};
  double errors[1] = {1e-6};
  lodkit_level_info info;
  buildGrid(&grid);
  describe(&grid, &mesh);
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  lodkit_chain_options_init(&options);
  options.target_kind = LODKIT_TARGET_TRIANGLES;
  options.targets = triangles;
  options.target_count = 2;
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
  CHECK(trianglesOf(chain, 1) == 100 || trianglesOf(chain, 1) == 99);
  CHECK(trianglesOf(chain, 2) == 40 || trianglesOf(chain, 2) == 39);
  lodkit_chain_destroy(chain);

  options.target_kind = LODKIT_TARGET_ERROR;
  options.targets = errors;
  options.target_count = 1;
  options.measure_error = 0;
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
  CHECK(trianglesOf(chain, 1) == 4);
  info.struct_size = sizeof(info);
  CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
  /* sqrt(quadric / area) of a planar collapse: rounding of ~1e-16 in the quadric shows as ~1e-8 */
  CHECK(info.error_absolute < 1e-6 && info.screen_size == 1.0);
  lodkit_chain_destroy(chain);
  lodkit_context_destroy(context);
}

/* Cancelling from the progress callback fails the call, creates no chain and frees everything. */
static void testCancellation(void) {
  static Grid grid;
  lodkit_mesh_desc mesh;
  lodkit_chain_options options;
  lodkit_context* context = NULL;
  lodkit_chain* chain = (lodkit_chain*)&grid; /* must be reset to NULL */
  lodkit_allocator allocator;
  Counter counter = {0, 0};
  int calls = 0;
  buildGrid(&grid);
  describe(&grid, &mesh);
  allocator.allocate = countingAllocate;
  allocator.deallocate = countingRelease;
  allocator.user_data = &counter;
  CHECK(lodkit_context_create(&allocator, &context) == LODKIT_OK);
  lodkit_chain_options_init(&options);
  options.progress = cancelAtOnce;
  options.progress_user_data = &calls;
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_ERROR_CANCELLED);
  CHECK(chain == NULL);
  CHECK(calls >= 1);
  CHECK(strstr(lodkit_last_error(context), "cancel") != NULL);
  CHECK(counter.outstanding == 1);
  lodkit_context_destroy(context);
  CHECK(counter.outstanding == 0);
}

/* A caller built against a newer header passes a larger struct: accepted, the known part is read.
 * One built against nothing (struct_size 0) is refused with a message. */
static void testStructSize(void) {
  static Grid grid;
  lodkit_mesh_desc mesh;
  struct {
    lodkit_chain_options known;
    double fieldOfAFutureVersion;
  } grown;
  lodkit_context* context = NULL;
  lodkit_chain* chain = NULL;
  double target = 0.25;
  buildGrid(&grid);
  describe(&grid, &mesh);
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  lodkit_chain_options_init(&grown.known);
  grown.known.struct_size = sizeof(grown);
  grown.known.targets = &target;
  grown.known.target_count = 1;
  grown.fieldOfAFutureVersion = 42.0;
  CHECK(lodkit_generate_chain(context, &mesh, &grown.known, &chain) == LODKIT_OK);
  CHECK(lodkit_chain_level_count(chain) == 2);
  lodkit_chain_destroy(chain);
  /* A caller built against the 0.1.0 header: its struct ends before keep_straight_borders, which then keeps
   * its default even if the bytes after the struct say otherwise. */
  grown.known.keep_straight_borders = 0;
  grown.known.struct_size = offsetof(lodkit_chain_options, keep_straight_borders);
  CHECK(lodkit_generate_chain(context, &mesh, &grown.known, &chain) == LODKIT_OK);
  CHECK(lodkit_chain_level_count(chain) == 2);
  lodkit_chain_destroy(chain);
  grown.known.struct_size = 0;
  CHECK(lodkit_generate_chain(context, &mesh, &grown.known, &chain) == LODKIT_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(lodkit_last_error(context), "struct_size") != NULL);
  lodkit_context_destroy(context);
}

/* The input vertices level 1 of a chain to 1/4 with endpoint placement is made of, on the grid bent into
 * a bump (z = 2 sin(x / 2) cos(y / 3)) so that the endpoint refinement has something to choose. Returns
 * the vertex count (at most VERTICES) written to sources. */
static size_t endpointSources(lodkit_context* context, const lodkit_chain_options* options,
                              uint32_t* sources) {
  static Grid grid;
  lodkit_mesh_desc mesh;
  lodkit_chain* chain = NULL;
  lodkit_level_info info;
  int i;
  buildGrid(&grid);
  for (i = 0; i < VERTICES; ++i) {
    float* p = grid.vertices[i].position;
    p[2] = 2.0f * (float)(sin(p[0] / 2.0) * cos(p[1] / 3.0));
  }
  describe(&grid, &mesh);
  memset(&info, 0, sizeof(info));
  info.struct_size = sizeof(info);
  if (lodkit_generate_chain(context, &mesh, options, &chain) != LODKIT_OK) return 0;
  CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
  CHECK(info.vertex_count <= VERTICES);
  CHECK(lodkit_chain_copy_source_vertices(chain, 1, sources, VERTICES) == LODKIT_OK);
  lodkit_chain_destroy(chain);
  return info.vertex_count;
}

/* refine_endpoints (since 0.1.2): on by default, off when asked; a caller built against 0.1.1, whose struct
 * ends before the field, gets the default whatever follows its struct. */
static void testRefineEndpoints(void) {
  lodkit_context* context = NULL;
  lodkit_chain_options options;
  double target = 0.25;
  uint32_t refined[VERTICES], plain[VERTICES], older[VERTICES];
  size_t refinedCount, plainCount, olderCount;
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  lodkit_chain_options_init(&options);
  CHECK(options.refine_endpoints == 1);
  options.placement = LODKIT_PLACEMENT_ENDPOINTS;
  options.targets = &target;
  options.target_count = 1;
  refinedCount = endpointSources(context, &options, refined);
  options.refine_endpoints = 0;
  plainCount = endpointSources(context, &options, plain);
  CHECK(refinedCount > 0 && refinedCount == plainCount);
  CHECK(memcmp(refined, plain, refinedCount * sizeof(uint32_t)) != 0); /* some vertex moved */
  options.struct_size = offsetof(lodkit_chain_options, refine_endpoints);
  olderCount = endpointSources(context, &options, older);
  CHECK(olderCount == refinedCount && memcmp(refined, older, refinedCount * sizeof(uint32_t)) == 0);
  lodkit_context_destroy(context);
}

/* The drop-in on the same grid: indices into the caller's 81 vertices. With the triangles in row-major
 * order the planar square goes down to the 2 triangles spanning its corners with zero error; in the
 * two-submesh order of the grid above the greedy order differs and the simplifier stops at 4 triangles
 * (all remaining vertices on the border, still zero error). */
static void testDropIn(void) {
  static Grid grid;
  static unsigned int indices[3 * TRIANGLES];
  static unsigned int destination[3 * TRIANGLES];
  float positions[VERTICES][3];
  float error = -1.0f;
  size_t count, i;
  int x, y;
  buildGrid(&grid);
  for (i = 0; i < VERTICES; ++i) memcpy(positions[i], grid.vertices[i].position, sizeof(positions[i]));
  count = 0;
  for (y = 0; y < GRID - 1; ++y) {
    for (x = 0; x < GRID - 1; ++x) {
      unsigned int a = (unsigned int)(y * GRID + x), b = a + 1, c = a + GRID, d = c + 1;
      unsigned int quad[6];
      quad[0] = a, quad[1] = b, quad[2] = d, quad[3] = a, quad[4] = d, quad[5] = c;
      memcpy(&indices[count], quad, sizeof(quad));
      count += 6;
    }
  }
  count = lodkit_simplify(destination, indices, 3 * TRIANGLES, &positions[0][0], VERTICES,
                          sizeof(positions[0]), 6, 0.001f, 0, &error);
  CHECK(count == 6);
  CHECK(error >= 0.0f && error < 1e-5f);
  CHECK(strcmp(lodkit_simplify_last_error(), "") == 0);
  /* the four corners are the only vertices left */
  for (i = 0; i < count; ++i) {
    unsigned int v = destination[i];
    CHECK(v == 0 || v == GRID - 1 || v == VERTICES - GRID || v == VERTICES - 1);
  }
  for (i = 0; i < 3 * TRIANGLES; ++i) indices[i] = grid.indices[i];
  count = lodkit_simplify(destination, indices, 3 * TRIANGLES, &positions[0][0], VERTICES,
                          sizeof(positions[0]), 6, 0.001f, 0, &error);
  CHECK(count == 12);
  CHECK(error >= 0.0f && error < 1e-5f);
  for (i = 0; i < count; ++i) {
    unsigned int v = destination[i], vx = v % GRID, vy = v / GRID;
    CHECK(vx == 0 || vx == GRID - 1 || vy == 0 || vy == GRID - 1);
  }
  /* interleaved attributes, in place (destination == indices) */
  count = lodkit_simplifyWithAttributes(indices, indices, 3 * TRIANGLES, grid.vertices[0].position, VERTICES,
                                        sizeof(Vertex), grid.vertices[0].normal, sizeof(Vertex),
                                        (const float[]){1.0f, 1.0f, 1.0f}, 3, NULL, 0, 0.001f,
                                        lodkit_SimplifyLockBorder, &error);
  CHECK(count > 0 && count % 3 == 0 && count < 3 * TRIANGLES);
  for (i = 0; i < count; ++i) CHECK(indices[i] < VERTICES);
  /* with the border locked, every border vertex survives */
  {
    int seen[VERTICES] = {0};
    int x;
    for (i = 0; i < count; ++i) seen[indices[i]] = 1;
    for (x = 0; x < GRID; ++x) {
      CHECK(seen[x] && seen[VERTICES - GRID + x] && seen[x * GRID] && seen[x * GRID + GRID - 1]);
    }
  }
}

#ifndef LODKIT_SHARED_DATA
#define LODKIT_SHARED_DATA ""
#endif

/* lodkit_asset_load on a real glTF, when the shared data is there. */
static void testAsset(void) {
  char path[1024];
  FILE* probe;
  lodkit_context* context = NULL;
  lodkit_asset* asset = NULL;
  lodkit_asset_mesh_info meshInfo;
  lodkit_asset_primitive_info primitiveInfo;
  lodkit_mesh_desc mesh;
  lodkit_chain* chain = NULL;
  snprintf(path, sizeof(path), "%s/gltf/BoxTextured.glb", LODKIT_SHARED_DATA);
  probe = fopen(path, "rb");
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  CHECK(lodkit_asset_load(context, "/nonexistent/file.glb", &asset) == LODKIT_ERROR_IO);
  CHECK(asset == NULL && strlen(lodkit_last_error(context)) > 0);
  if (probe == NULL) {
    printf("skipped: %s is absent\n", path);
    lodkit_context_destroy(context);
    return;
  }
  fclose(probe);
  CHECK(lodkit_asset_load(context, path, &asset) == LODKIT_OK);
  CHECK(lodkit_asset_mesh_count(asset) == 1);
  meshInfo.struct_size = sizeof(meshInfo);
  CHECK(lodkit_asset_mesh(asset, 0, &meshInfo) == LODKIT_OK);
  CHECK(meshInfo.primitive_count == 1 && meshInfo.triangle_count == 12);
  primitiveInfo.struct_size = sizeof(primitiveInfo);
  CHECK(lodkit_asset_primitive(asset, 0, 0, &mesh, &primitiveInfo) == LODKIT_OK);
  CHECK(primitiveInfo.vertex_count == 24 && primitiveInfo.triangle_count == 12);
  CHECK(mesh.stream_count == 3); /* POSITION, NORMAL, TEXCOORD_0 */
  CHECK(lodkit_asset_primitive(asset, 0, 1, &mesh, NULL) == LODKIT_ERROR_INDEX_OUT_OF_RANGE);
  CHECK(lodkit_asset_primitive(asset, 0, 0, &mesh, NULL) == LODKIT_OK);
  CHECK(lodkit_generate_chain(context, &mesh, NULL, &chain) == LODKIT_OK);
  CHECK(lodkit_chain_level_count(chain) == 5);
  lodkit_chain_destroy(chain);
  lodkit_asset_destroy(asset);
  lodkit_context_destroy(context);
}

/* threads (since 0.1.3): 0 by default; a chain of a mesh big enough for the region path (a bumpy 330 × 330
 * grid of 217,800 triangles) is the same on one thread and on two, index for index and position for
 * position. (A caller built against 0.1.2 cannot tell: every thread count gives the same chain.) */
static void testThreads(void) {
  enum { N = 331, LARGE_VERTICES = N * N, LARGE_TRIANGLES = 2 * (N - 1) * (N - 1) };
  static float positions[LARGE_VERTICES][3];
  static uint32_t indices[3 * LARGE_TRIANGLES];
  static uint32_t levelIndices[2][3 * LARGE_TRIANGLES];
  static float levelPositions[2][3 * LARGE_VERTICES];
  size_t counts[2] = {0, 0}, vertexCounts[2] = {0, 0};
  lodkit_context* context = NULL;
  lodkit_mesh_desc mesh;
  lodkit_vertex_stream position;
  lodkit_chain_options options;
  double target = 0.02;
  int x, y, run;
  size_t cursor = 0;
  for (y = 0; y < N; ++y)
    for (x = 0; x < N; ++x) {
      positions[y * N + x][0] = (float)x / (N - 1);
      positions[y * N + x][1] = (float)y / (N - 1);
      positions[y * N + x][2] = 0.05f * (float)(sin(6.0 * x / N) * cos(5.0 * y / N));
    }
  for (y = 0; y + 1 < N; ++y)
    for (x = 0; x + 1 < N; ++x) {
      uint32_t a = (uint32_t)(y * N + x), b = a + 1, c = a + N, d = c + 1;
      uint32_t quad[6] = {a, b, d, a, d, c};
      memcpy(&indices[cursor], quad, sizeof(quad));
      cursor += 6;
    }
  memset(&position, 0, sizeof(position));
  position.semantic = LODKIT_SEMANTIC_POSITION;
  position.component_type = LODKIT_COMPONENT_FLOAT32;
  position.component_count = 3;
  position.data = positions;
  position.stride = sizeof(positions[0]);
  lodkit_mesh_desc_init(&mesh);
  mesh.vertex_count = LARGE_VERTICES;
  mesh.streams = &position;
  mesh.stream_count = 1;
  mesh.indices = indices;
  mesh.index_count = 3 * LARGE_TRIANGLES;
  mesh.index_type = LODKIT_INDEX_UINT32;
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  lodkit_chain_options_init(&options);
  CHECK(options.threads == 0);
  options.targets = &target;
  options.target_count = 1;
  options.measure_error = 0;
  for (run = 0; run < 2; ++run) {
    lodkit_chain* chain = NULL;
    lodkit_level_info info;
    lodkit_output_stream out;
    options.threads = (uint32_t)(run + 1);
    CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
    if (chain == NULL) continue;
    info.struct_size = sizeof(info);
    CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
    counts[run] = info.index_count;
    vertexCounts[run] = info.vertex_count;
    CHECK(lodkit_chain_copy_indices(chain, 1, LODKIT_INDEX_UINT32, levelIndices[run], 3 * LARGE_TRIANGLES) ==
          LODKIT_OK);
    memset(&out, 0, sizeof(out));
    out.semantic = LODKIT_SEMANTIC_POSITION;
    out.component_type = LODKIT_COMPONENT_FLOAT32;
    out.component_count = 3;
    out.data = levelPositions[run];
    out.stride = 3 * sizeof(float);
    CHECK(lodkit_chain_copy_stream(chain, 1, &out) == LODKIT_OK);
    lodkit_chain_destroy(chain);
  }
  CHECK(counts[0] > 0 && counts[0] <= (size_t)(3 * target * LARGE_TRIANGLES) + 3);
  CHECK(counts[0] == counts[1] && vertexCounts[0] == vertexCounts[1]);
  CHECK(memcmp(levelIndices[0], levelIndices[1], counts[0] * sizeof(uint32_t)) == 0);
  CHECK(memcmp(levelPositions[0], levelPositions[1], vertexCounts[0] * 3 * sizeof(float)) == 0);
  lodkit_context_destroy(context);
}

/* Since 0.1.4 each level says why its simplification stopped. A tetrahedron cannot go below its four
 * triangles: asked for one, it stops there with every collapse vetoed; the grid reaches half its
 * triangles. A caller built against 0.1.3 (struct_size ending before the new fields) gets the old
 * fields and nothing beyond. */
static void testStopReason(void) {
  static const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  static const uint32_t faces[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  lodkit_vertex_stream position = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, corners,
                                   3 * sizeof(float), 0.0f, 0};
  lodkit_mesh_desc mesh;
  lodkit_chain_options options;
  lodkit_context* context = NULL;
  lodkit_chain* chain = NULL;
  lodkit_level_info info;
  double quarter = 0.25, half = 0.5;
  static Grid grid;
  size_t vetoes;
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  lodkit_mesh_desc_init(&mesh);
  mesh.vertex_count = 4;
  mesh.streams = &position;
  mesh.stream_count = 1;
  mesh.indices = faces;
  mesh.index_count = 12;
  mesh.index_type = LODKIT_INDEX_UINT32;
  lodkit_chain_options_init(&options);
  options.targets = &quarter;
  options.target_count = 1;
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
  info.struct_size = sizeof(info);
  CHECK(lodkit_chain_level_info(chain, 0, &info) == LODKIT_OK);
  CHECK(info.target_triangle_count == 0 && info.stop_reason == LODKIT_STOP_TARGET_REACHED);
  CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
  CHECK(info.triangle_count == 4 && info.target_triangle_count == 1);
  CHECK(info.stop_reason == LODKIT_STOP_TOPOLOGY_LIMIT);
  /* each of the six edges reached the front once and was refused: it would leave duplicate triangles */
  CHECK(info.rejected.tetrahedron == 6);
  vetoes = info.rejected.link_condition + info.rejected.fold_over + info.rejected.degenerate_face +
           info.rejected.component_removal + info.rejected.locked + info.rejected.non_manifold +
           info.rejected.seam + info.rejected.high_valence + info.rejected.non_finite;
  CHECK(vetoes == 0);
  /* the 0.1.3 layout: the new fields stay as the caller left them */
  memset(&info, 0xab, sizeof(info));
  info.struct_size = offsetof(lodkit_level_info, target_triangle_count);
  CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
  CHECK(info.triangle_count == 4 && info.target_triangle_count == (size_t)0xabababababababab);
  lodkit_chain_destroy(chain);

  buildGrid(&grid);
  describe(&grid, &mesh);
  options.targets = &half;
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
  info.struct_size = sizeof(info);
  CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
  CHECK(info.target_triangle_count == TRIANGLES / 2 && info.stop_reason == LODKIT_STOP_TARGET_REACHED);
  CHECK(info.clustered == 0);
  lodkit_chain_destroy(chain);
  lodkit_context_destroy(context);
}

/* Since 0.1.5 allow_sloppy finishes a level that collapses leave short by vertex clustering: the grid with
 * its borders locked keeps its whole border ring under collapses alone, far above 1/20. */
static void testAllowSloppy(void) {
  lodkit_mesh_desc mesh;
  lodkit_chain_options options;
  lodkit_context* context = NULL;
  lodkit_chain* chain = NULL;
  lodkit_level_info info;
  double twentieth = 0.05;
  size_t greedy;
  static Grid grid;
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  buildGrid(&grid);
  describe(&grid, &mesh);
  lodkit_chain_options_init(&options);
  CHECK(options.allow_sloppy == 0);
  options.targets = &twentieth;
  options.target_count = 1;
  options.lock_borders = 1;
  info.struct_size = sizeof(info);
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
  CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
  CHECK(info.clustered == 0 && info.stop_reason == LODKIT_STOP_NO_VALID_COLLAPSE);
  greedy = info.triangle_count;
  CHECK(greedy > info.target_triangle_count + info.target_triangle_count / 20);
  lodkit_chain_destroy(chain);
  options.allow_sloppy = 1;
  CHECK(lodkit_generate_chain(context, &mesh, &options, &chain) == LODKIT_OK);
  CHECK(lodkit_chain_level_info(chain, 1, &info) == LODKIT_OK);
  CHECK(info.clustered == 1 && info.stop_reason == LODKIT_STOP_NO_VALID_COLLAPSE);
  CHECK(info.triangle_count < greedy && info.triangle_count > 0);
  lodkit_chain_destroy(chain);
  lodkit_context_destroy(context);
}

/* Since 0.1.6 attribute_fit re-solves each level's attributes against the input: a grid whose UV is
 * (x², y²) (which a coarser linear interpolation cannot follow exactly) keeps its triangles, positions,
 * unit normals and carried joints, and only its UVs change. */
static void testAttributeFit(void) {
  enum { MAX_VERTICES = VERTICES };
  lodkit_mesh_desc mesh;
  lodkit_chain_options options;
  lodkit_context* context = NULL;
  lodkit_chain* chain[2] = {NULL, NULL};
  lodkit_level_info info[2];
  double quarter = 0.25;
  static Grid grid;
  static float positions[2][MAX_VERTICES][3], uvs[2][MAX_VERTICES][2], normals[MAX_VERTICES][3];
  static unsigned char joints[MAX_VERTICES][4];
  int run, v;
  size_t i;
  CHECK(lodkit_context_create(NULL, &context) == LODKIT_OK);
  buildGrid(&grid);
  for (v = 0; v < VERTICES; ++v) {
    grid.vertices[v].uv[0] *= grid.vertices[v].uv[0];
    grid.vertices[v].uv[1] *= grid.vertices[v].uv[1];
  }
  describe(&grid, &mesh);
  lodkit_chain_options_init(&options);
  CHECK(options.attribute_fit == 0);
  CHECK(options.measure_samples == 0); /* since 0.1.6: one per four input triangles, 10,000 to 50,000 */
  options.targets = &quarter;
  options.target_count = 1;
  for (run = 0; run < 2; ++run) {
    lodkit_output_stream position = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, positions[run],
                                     sizeof(positions[run][0])};
    lodkit_output_stream uv = {LODKIT_SEMANTIC_TEXCOORD, 0, LODKIT_COMPONENT_FLOAT32, 2, uvs[run],
                               sizeof(uvs[run][0])};
    lodkit_output_stream normal = {LODKIT_SEMANTIC_NORMAL, 0, LODKIT_COMPONENT_FLOAT32, 3, normals,
                                   sizeof(normals[0])};
    lodkit_output_stream joint = {LODKIT_SEMANTIC_JOINTS, 0, LODKIT_COMPONENT_UINT8, 4, joints, sizeof(joints[0])};
    options.attribute_fit = run;
    CHECK(lodkit_generate_chain(context, &mesh, &options, &chain[run]) == LODKIT_OK);
    info[run].struct_size = sizeof(info[run]);
    CHECK(lodkit_chain_level_info(chain[run], 1, &info[run]) == LODKIT_OK);
    CHECK(info[run].vertex_count <= MAX_VERTICES);
    CHECK(lodkit_chain_copy_stream(chain[run], 1, &position) == LODKIT_OK);
    CHECK(lodkit_chain_copy_stream(chain[run], 1, &uv) == LODKIT_OK);
    CHECK(lodkit_chain_copy_stream(chain[run], 1, &normal) == LODKIT_OK);
    CHECK(lodkit_chain_copy_stream(chain[run], 1, &joint) == LODKIT_OK);
    for (i = 0; i < info[run].vertex_count; ++i) {
      CHECK(fabs(normals[i][2] - 1.0) < 1e-6);
      CHECK(joints[i][0] == 3 && joints[i][1] == 1);
    }
    lodkit_chain_destroy(chain[run]);
  }
  CHECK(info[0].triangle_count == info[1].triangle_count && info[0].vertex_count == info[1].vertex_count);
  CHECK(memcmp(positions[0], positions[1], info[0].vertex_count * sizeof(positions[0][0])) == 0);
  CHECK(memcmp(uvs[0], uvs[1], info[0].vertex_count * sizeof(uvs[0][0])) != 0);
  lodkit_context_destroy(context);
}

int main(void) {
  testVersion();
  testChain();
  testTargetKinds();
  testCancellation();
  testStructSize();
  testStopReason();
  testAllowSloppy();
  testAttributeFit();
  testRefineEndpoints();
  testThreads();
  testDropIn();
  testAsset();
  if (failures > 0) {
    fprintf(stderr, "%d check(s) failed\n", failures);
    return 1;
  }
  printf("all C ABI checks passed\n");
  return 0;
}
