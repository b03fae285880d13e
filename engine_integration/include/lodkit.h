/* lodkit.h — LODkit's C ABI for engines: LOD chains from engine-style meshes, and a drop-in for
 * meshoptimizer's simplifier.
 *
 * C99 and C++ compatible. No C++ type or exception crosses this interface. Every function that can fail
 * returns a lodkit_result; the context-based functions also leave a message naming what and where in
 * lodkit_last_error(context). Independent contexts may be used from different threads at the same time:
 * the library has no mutable global state (the drop-in's thread-local error message aside). One context,
 * and the chains made with it, must be used by one thread at a time.
 *
 * Growth without breaking callers: every struct the caller fills starts with `struct_size`, which the
 * caller sets to sizeof(the struct) as compiled (the *_init functions do it). The library reads only the
 * fields that fit in struct_size and uses defaults for the rest, so a program built against an older
 * header keeps working with a newer library. A struct_size smaller than the first version of the struct
 * is an error (LODKIT_ERROR_INVALID_ARGUMENT).
 *
 * Typical use (an import hook):
 *   lodkit_context* context;  lodkit_context_create(NULL, &context);
 *   lodkit_mesh_desc mesh;    lodkit_mesh_desc_init(&mesh);     ... describe streams and indices ...
 *   lodkit_chain_options options; lodkit_chain_options_init(&options);
 *   lodkit_chain* chain;
 *   if (lodkit_generate_chain(context, &mesh, &options, &chain) != LODKIT_OK)
 *     log(lodkit_last_error(context));
 *   for each level: lodkit_chain_level_info, lodkit_chain_copy_indices, lodkit_chain_copy_stream, ...
 *   lodkit_chain_destroy(chain);  lodkit_context_destroy(context);
 */
#ifndef LODKIT_H
#define LODKIT_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(LODKIT_SHARED_BUILD)
#define LODKIT_API __declspec(dllexport)
#elif defined(__GNUC__)
#define LODKIT_API __attribute__((visibility("default")))
#else
#define LODKIT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Version ----------------------------------------------------------------------------------------
 * LODKIT_VERSION is the header's version as one number: major × 10000 + minor × 100 + patch.
 * lodkit_version() returns the library's, so a caller can check that the library it loaded is at least
 * the version it was compiled against. */
#define LODKIT_VERSION_MAJOR 0
#define LODKIT_VERSION_MINOR 1
#define LODKIT_VERSION_PATCH 7
#define LODKIT_VERSION (LODKIT_VERSION_MAJOR * 10000 + LODKIT_VERSION_MINOR * 100 + LODKIT_VERSION_PATCH)

LODKIT_API uint32_t lodkit_version(void);
/* "major.minor.patch"; a static string. */
LODKIT_API const char* lodkit_version_string(void);

/* ---- Results ---------------------------------------------------------------------------------------- */
typedef enum lodkit_result {
  LODKIT_OK = 0,
  LODKIT_ERROR_INVALID_ARGUMENT = 1,   /* a null pointer where data is required, a value out of range */
  LODKIT_ERROR_SIZE_MISMATCH = 2,      /* counts or strides that disagree (index count not a multiple of 3) */
  LODKIT_ERROR_INDEX_OUT_OF_RANGE = 3, /* an index names a vertex, level or stream that does not exist */
  LODKIT_ERROR_NON_FINITE = 4,         /* NaN or infinity in positions or attributes */
  LODKIT_ERROR_TOO_MANY_ATTRIBUTES = 5, /* more attribute floats than the chosen metric supports */
  LODKIT_ERROR_CANCELLED = 6,           /* the progress callback asked to stop */
  LODKIT_ERROR_EMPTY_MESH = 7,          /* no face with area left to work on */
  LODKIT_ERROR_OUT_OF_MEMORY = 8,       /* the allocator returned NULL */
  LODKIT_ERROR_IO = 9,                  /* a file could not be read or parsed */
  LODKIT_ERROR_UNSUPPORTED = 10         /* valid but not handled (16-bit indices for > 65535 vertices) */
} lodkit_result;

/* A short static name for a result ("invalid argument"); "unknown" for values not listed above. */
LODKIT_API const char* lodkit_result_name(lodkit_result result);

/* ---- Allocator ---------------------------------------------------------------------------------------
 * Optional. When given to lodkit_context_create, every allocation the ABI makes for its own objects and
 * results (the context, chains, their vertex and index data) goes through it. allocate(user_data, size)
 * must return memory aligned like malloc's (alignof(max_align_t)) or NULL; deallocate(user_data, pointer)
 * is never called with NULL. Both are called from the thread using the context.
 * Not routed: the C++ core's working memory during a call (wedge mesh, quadrics, heap) uses operator new;
 * it is freed before the call returns. If operator new fails the process terminates (the core is built
 * without exceptions). */
typedef struct lodkit_allocator {
  void* (*allocate)(void* user_data, size_t size);
  void (*deallocate)(void* user_data, void* pointer);
  void* user_data;
} lodkit_allocator;

/* ---- Context ---------------------------------------------------------------------------------------- */
typedef struct lodkit_context lodkit_context;

/* Creates a context. allocator may be NULL (malloc/free); when not NULL both function pointers must be
 * set, and the struct is copied. *out_context is set to NULL on failure. */
LODKIT_API lodkit_result lodkit_context_create(const lodkit_allocator* allocator,
                                               lodkit_context** out_context);
/* Destroys a context. Its chains must have been destroyed first. NULL is allowed (no-op). */
LODKIT_API void lodkit_context_destroy(lodkit_context* context);
/* The message of the last failed call made with this context (or a chain of it), "" when the last call
 * succeeded. Valid until the next call with the context. Never NULL; a NULL context gives a static text. */
LODKIT_API const char* lodkit_last_error(const lodkit_context* context);

/* ---- Mesh description, the way engines hold a mesh --------------------------------------------------- */
typedef enum lodkit_semantic {
  LODKIT_SEMANTIC_POSITION = 0, /* required, exactly one: FLOAT32 × 3 */
  LODKIT_SEMANTIC_NORMAL = 1,   /* 3 components; renormalized after placement */
  LODKIT_SEMANTIC_TANGENT = 2,  /* 3 or 4 (w = handedness sign, kept per wedge); xyz renormalized */
  LODKIT_SEMANTIC_TEXCOORD = 3, /* 1..4 components, usually 2 */
  LODKIT_SEMANTIC_COLOR = 4,    /* 3 or 4; clamped to [0, 1] after placement */
  /* 1..8 joint indices; never blended: always carried (see LODKIT_STREAM_CARRY) */
  LODKIT_SEMANTIC_JOINTS = 5,
  /* 1..8 skin weights; in the metric, but output values are carried with the joints */
  LODKIT_SEMANTIC_WEIGHTS = 6,
  LODKIT_SEMANTIC_GENERIC = 7, /* 1..16 components of anything else */
  /* Morph target set_index's displacement of the vertex (glTF targets[n].POSITION / NORMAL / TANGENT):
   * 3 components, in the metric like GENERIC, so every level's targets stay consistent with its base. */
  LODKIT_SEMANTIC_MORPH_POSITION = 8,
  LODKIT_SEMANTIC_MORPH_NORMAL = 9,
  LODKIT_SEMANTIC_MORPH_TANGENT = 10
} lodkit_semantic;

typedef enum lodkit_component_type {
  LODKIT_COMPONENT_FLOAT32 = 0,
  LODKIT_COMPONENT_UNORM8 = 1,  /* uint8 read as value / 255 */
  LODKIT_COMPONENT_UNORM16 = 2, /* uint16 read as value / 65535 */
  LODKIT_COMPONENT_SNORM8 = 3,  /* int8 read as max(value / 127, -1) */
  LODKIT_COMPONENT_SNORM16 = 4, /* int16 read as max(value / 32767, -1) */
  LODKIT_COMPONENT_UINT8 = 5,   /* integer value (joint indices) */
  LODKIT_COMPONENT_UINT16 = 6
} lodkit_component_type;

/* Stream flag LODKIT_STREAM_CARRY: not in the metric; each output vertex copies the values of its source vertex. */
#define LODKIT_STREAM_CARRY 1u

/* One vertex stream: vertex i's components start at (const char*)data + i × stride. Streams may
 * interleave (share a buffer with different offsets). */
typedef struct lodkit_vertex_stream {
  lodkit_semantic semantic;
  uint32_t set_index;                   /* TEXCOORD_n, COLOR_n: n; each (semantic, set_index) appears once */
  lodkit_component_type component_type; /* POSITION must be FLOAT32 */
  uint32_t component_count;
  const void* data;
  size_t stride;  /* bytes; >= component_count × component size */
  float weight;   /* the attribute weight α (Hoppe 1999, section 4); 0 = LODkit's default for the semantic */
  uint32_t flags; /* LODKIT_STREAM_* bits */
} lodkit_vertex_stream;

typedef enum lodkit_index_type { LODKIT_INDEX_UINT16 = 0, LODKIT_INDEX_UINT32 = 1 } lodkit_index_type;

/* A range of the index buffer drawn with one material. */
typedef struct lodkit_submesh {
  size_t index_offset; /* multiple of 3 */
  size_t index_count;  /* multiple of 3 */
  uint32_t material_id;
} lodkit_submesh;

typedef struct lodkit_mesh_desc {
  size_t struct_size; /* sizeof(lodkit_mesh_desc) */
  size_t vertex_count;
  const lodkit_vertex_stream* streams;
  size_t stream_count;
  const void* indices; /* triangle list; index_count entries of index_type */
  size_t index_count;  /* multiple of 3 */
  lodkit_index_type index_type;
  /* Optional (NULL / 0: one submesh covering every index, material 0). Ranges must not overlap and must
   * cover every triangle. A border between submeshes is kept as a seam. */
  const lodkit_submesh* submeshes;
  size_t submesh_count;
  /* Optional, vertex_count flags: nonzero = this vertex never moves and is never removed. */
  const uint8_t* vertex_lock;
  /* Since 0.1.7: sizeof(lodkit_vertex_stream) and sizeof(lodkit_submesh) as the caller was compiled, the
   * distance between consecutive elements of streams[] and submeshes[], so both element structs can grow
   * in later versions: a newer caller's larger elements are read as far as this library knows them. 0
   * (and any caller whose struct_size does not reach these fields) means the 0.1 layouts. */
  size_t stream_size;
  size_t submesh_size;
} lodkit_mesh_desc;

/* Zeroes *mesh and sets struct_size, stream_size and submesh_size. */
LODKIT_API void lodkit_mesh_desc_init(lodkit_mesh_desc* mesh);

/* ---- LOD chain options ------------------------------------------------------------------------------- */
typedef enum lodkit_target_kind {
  LODKIT_TARGET_RATIO = 0,     /* targets[k]: fraction of the input's triangles */
  LODKIT_TARGET_TRIANGLES = 1, /* targets[k]: triangle count */
  LODKIT_TARGET_ERROR = 2 /* targets[k]: largest collapse error, relative to the input's largest extent */
} lodkit_target_kind;

typedef enum lodkit_metric {
  LODKIT_METRIC_HOPPE99 = 0, /* the new quadric of Hoppe 1999 (default) */
  LODKIT_METRIC_GH97 = 1,    /* Garland–Heckbert 1997, geometry only */
  LODKIT_METRIC_GH98 = 2     /* Garland–Heckbert 1998, dense; at most 16 attribute floats */
} lodkit_metric;

typedef enum lodkit_placement {
  LODKIT_PLACEMENT_OPTIMAL = 0,  /* positions and attributes minimize the quadric (default) */
  LODKIT_PLACEMENT_ENDPOINTS = 1 /* every output vertex is a copy of an input vertex */
} lodkit_placement;

/* Return nonzero to continue, 0 to cancel (the call then fails with LODKIT_ERROR_CANCELLED and creates
 * no chain). fraction runs from 0 to 1 over the whole chain. */
typedef int (*lodkit_progress_fn)(void* user_data, double fraction);

typedef struct lodkit_chain_options {
  size_t struct_size; /* sizeof(lodkit_chain_options) */
  /* Levels after level 0 (the input): one per target. Each level simplifies the previous one further,
   * so targets should shrink (a target the previous level already meets repeats that level).
   * Default: RATIO with 0.5, 0.25, 0.125, 0.0625 (targets NULL or target_count 0). At most 32 targets. */
  lodkit_target_kind target_kind;
  const double* targets;
  uint32_t target_count;
  double max_error;           /* bound on every level, relative to the input's largest extent; default +inf */
  lodkit_metric metric;       /* default HOPPE99 */
  lodkit_placement placement; /* default OPTIMAL */
  int memoryless;             /* Hoppe 1999 section 6.1; default 1 */
  int preserve_volume;        /* section 6.2; default 1 */
  int lock_borders;           /* open-boundary vertices never move; default 0 */
  double weld_epsilon; /* positions closer than this (input units, per axis) are one vertex; default 0 */
  double max_normal_rotation_degrees; /* fold-over veto; default 60 */
  /* Error reported per level: 1 (default) measures the level against the input (two-sided sampled
   * Hausdorff distance, lodkit/measure.h, measure_samples points per side); 0 reports the simplifier's
   * own collapse-error bound, summed along the chain. */
  int measure_error;
  /* Points per side. 0 (the default since 0.1.6; 100000 before): as `lodkit lods` measures — since 0.1.7
   * one per eight input triangles, 4,000 to 25,000, plus as many vertex probes at most for the max
   * (lodkit/measure.h, defaultMeasureSamples, MeasureOptions::probeVertices). At most 10,000,000. */
  uint32_t measure_samples;
  /* Screen size formula inputs (see lodkit_level_info.screen_size): default 1 pixel on 1080. */
  double pixel_error;
  double screen_height_pixels;
  lodkit_progress_fn progress; /* optional */
  void* progress_user_data;
  /* Since 0.1.1 (read only when struct_size covers it; older callers get the default). Straight open borders
   * keep their line and their corners (curved ones follow the boundary quadric); default 1. */
  int keep_straight_borders;
  int reserved0; /* the 0.1.1 layout's trailing padding, named so later fields lie beyond a 0.1.1 struct_size; ignored */
  /* Since 0.1.2. With PLACEMENT_ENDPOINTS, after each level's last collapse a vertex may move to an input
   * vertex merged into it that fits the input better (SimplifyOptions::refineEndpoints); default 1. */
  int refine_endpoints;
  int reserved1; /* the 0.1.2 layout's trailing padding, named so later fields lie beyond a 0.1.2 struct_size; ignored */
  /* Since 0.1.3. Threads the chain may use: 0 (default) = every core, 1 = the calling thread only. The chain
   * is the same for every value (meshes of 200,000 triangles and more are simplified in regions fixed by the
   * mesh alone; a level's measurement runs beside the next level's simplification). */
  uint32_t threads;
  /* Since 0.1.5. A level that simplification leaves more than 5 % above its target is finished by
   * attribute-aware vertex clustering (SimplifyOptions::allowSloppy; PLACEMENT_OPTIMAL only);
   * lodkit_level_info.clustered says which; default 0. */
  int allow_sloppy;
  /* Since 0.1.6. After each level's last collapse its attributes are re-solved by least squares against
   * the input (lodkit/attribute_fit.h; PLACEMENT_OPTIMAL only; skin weights are kept): 0-21 % lower
   * attribute error (bunny normals 5-8 %) for about a third more time; default 0. */
  int attribute_fit;
  int reserved2; /* the 0.1.6 layout's trailing padding, named so later fields lie beyond a 0.1.6 struct_size; ignored */
} lodkit_chain_options;

/* Sets struct_size and every default above. */
LODKIT_API void lodkit_chain_options_init(lodkit_chain_options* options);

/* ---- LOD chain ------------------------------------------------------------------------------------- */
typedef struct lodkit_chain lodkit_chain;

/* Builds level 0 (the input as welded: exact duplicates merged, zero-area triangles dropped) and one
 * level per target. Everything *mesh points at is read during the call only. On failure *out_chain is
 * NULL and lodkit_last_error(context) says what and where ("indices[417] = 9001 but vertex_count is
 * 9000"). options may be NULL (defaults). The chain is allocated with the context's allocator and must
 * be destroyed before the context. */
LODKIT_API lodkit_result lodkit_generate_chain(lodkit_context* context, const lodkit_mesh_desc* mesh,
                                               const lodkit_chain_options* options, lodkit_chain** out_chain);
/* NULL is allowed (no-op). */
LODKIT_API void lodkit_chain_destroy(lodkit_chain* chain);

/* Levels including level 0; 0 for a NULL chain. */
LODKIT_API uint32_t lodkit_chain_level_count(const lodkit_chain* chain);

/* Why the simplifier stopped making a level. */
typedef enum lodkit_stop_reason {
  LODKIT_STOP_TARGET_REACHED = 0,     /* the triangle target was met (level 0, too) */
  LODKIT_STOP_ERROR_BOUND = 1,        /* every remaining collapse would exceed the level's error bound */
  LODKIT_STOP_NO_VALID_COLLAPSE = 2,  /* every remaining collapse was vetoed (fold-overs, locks, seams) */
  LODKIT_STOP_TOPOLOGY_LIMIT = 3      /* every remaining collapse would change the topology: each part is
                                         as small as edge collapses get it (a closed box: 4 triangles) */
} lodkit_stop_reason;

/* Collapses the simplifier refused while making a level, by reason (a candidate counts each time it
 * reached the front of the queue and was refused). */
typedef struct lodkit_rejection_counts {
  size_t link_condition;    /* would pinch the surface into a non-manifold one */
  size_t fold_over;         /* a surviving triangle would turn by more than max_normal_rotation_deg */
  size_t degenerate_face;   /* a surviving triangle would lose its area */
  size_t tetrahedron;       /* would collapse a tetrahedron into duplicate triangles */
  size_t component_removal; /* would delete a component's last triangles */
  size_t locked;            /* both ends locked (lock_borders, locked vertices) */
  size_t non_manifold;      /* touches a non-manifold edge or vertex of the input */
  size_t seam;              /* endpoint placement: a seam's other side has no vertex to keep */
  size_t high_valence;      /* an end has more than 128 triangles (waits until it has 64) */
  size_t non_finite;        /* the cost overflowed (values near the end of the float range) */
} lodkit_rejection_counts;

typedef struct lodkit_level_info {
  size_t struct_size; /* set by the caller; the library fills the fields that fit */
  size_t vertex_count;
  size_t index_count;
  size_t triangle_count;
  size_t submesh_count; /* always the input's submesh count (a range may become empty) */
  /* Deviation from the input, absolute (input units) and relative to the input's largest bounding-box
   * extent (meshopt's result_error units). 0 for level 0. See lodkit_chain_options.measure_error. */
  double error_absolute;
  double error_relative;
  /* Suggested switch point: show this level while the object's bounding sphere covers at most this
   * fraction of the screen height (Unity's LODGroup transition height; Unreal's screen size). From
   * pixels = e × H × s / (2R) for an error e seen at screen size s by a viewport H pixels high (R the
   * bounding-sphere radius, half the input's bounding-box diagonal), the level's error stays under
   * pixel_error p while s <= 2Rp / (eH). Clamped to [0, 1], 1 for level 0, non-increasing along the chain. */
  double screen_size;
  /* Since 0.1.4 (filled when struct_size covers them). The triangle target the level was given (0 for
   * level 0 and ERROR targets), why its simplification stopped, and what it refused on the way: a level
   * more than 5 % above its target says here why. */
  size_t target_triangle_count;
  lodkit_stop_reason stop_reason;
  lodkit_rejection_counts rejected;
  /* Since 0.1.5: 1 when vertex clustering finished the level (lodkit_chain_options.allow_sloppy). */
  int clustered;
} lodkit_level_info;

LODKIT_API lodkit_result lodkit_chain_level_info(const lodkit_chain* chain, uint32_t level,
                                                 lodkit_level_info* info);

/* Copies the level's index buffer (level_info.index_count entries, submeshes in input order) into
 * destination, which holds capacity entries of index_type. UINT16 fails with LODKIT_ERROR_UNSUPPORTED
 * when the level has more than 65535 vertices. */
LODKIT_API lodkit_result lodkit_chain_copy_indices(const lodkit_chain* chain, uint32_t level,
                                                   lodkit_index_type index_type, void* destination,
                                                   size_t capacity);

/* Copies the level's submesh ranges (submesh_count entries, in input order) into destination. */
LODKIT_API lodkit_result lodkit_chain_copy_submeshes(const lodkit_chain* chain, uint32_t level,
                                                     lodkit_submesh* destination, size_t capacity);

/* Where lodkit_chain_copy_stream writes one stream of a level. */
typedef struct lodkit_output_stream {
  lodkit_semantic semantic;
  uint32_t set_index;
  lodkit_component_type component_type; /* any; values are converted (rounded, clamped to the type's range) */
  uint32_t component_count;             /* 1 .. the input stream's count */
  void* data;                           /* vertex_count × stride bytes */
  size_t stride;
} lodkit_output_stream;

/* Writes the level's values of the input stream named by (semantic, set_index) for every vertex of the
 * level (level_info.vertex_count). The caller owns destination->data. */
LODKIT_API lodkit_result lodkit_chain_copy_stream(const lodkit_chain* chain, uint32_t level,
                                                  const lodkit_output_stream* destination);

/* Writes, for every vertex of the level, the input vertex it came from (the lowest-index input vertex of
 * its wedge). With PLACEMENT_ENDPOINTS the output vertex equals that input vertex. */
LODKIT_API lodkit_result lodkit_chain_copy_source_vertices(const lodkit_chain* chain, uint32_t level,
                                                           uint32_t* destination, size_t capacity);

/* ---- Loading an asset (glTF 2.0 .gltf/.glb, OBJ, OFF) ------------------------------------------------
 * For import hooks and tools that let LODkit read the file: every triangle primitive becomes a
 * ready-made lodkit_mesh_desc whose streams point into the asset. glTF vertex data arrives decoded to
 * FLOAT32 (dequantized, meshopt-decompressed, sparse applied, strips and fans as lists); JOINTS_n as
 * UINT16 × 4; morph target n's POSITION / NORMAL / TANGENT deltas as MORPH_* streams with set_index n
 * (since 0.1.7; other deltas as GENERIC). Points and lines are not listed. Side files (.bin) are read from the file's own folder
 * only. The asset's data is allocated with the context's allocator (but for the reader's own model, kept
 * for lodkit_asset_write); destroy the asset before the context. */
typedef struct lodkit_asset lodkit_asset;

/* Reads the file at path (UTF-8). Failures (missing file, malformed glTF, indices out of range, missing
 * .bin, ...) return LODKIT_ERROR_IO with the reader's message ("file: /meshes/0/primitives/1/...: what"). */
LODKIT_API lodkit_result lodkit_asset_load(lodkit_context* context, const char* path,
                                           lodkit_asset** out_asset);
/* NULL is allowed (no-op). */
LODKIT_API void lodkit_asset_destroy(lodkit_asset* asset);

LODKIT_API uint32_t lodkit_asset_mesh_count(const lodkit_asset* asset);

typedef struct lodkit_asset_mesh_info {
  size_t struct_size;
  const char* name;         /* owned by the asset; "" when the file names none */
  uint32_t primitive_count; /* triangle primitives */
  size_t triangle_count;
} lodkit_asset_mesh_info;

LODKIT_API lodkit_result lodkit_asset_mesh(const lodkit_asset* asset, uint32_t mesh,
                                           lodkit_asset_mesh_info* info);

typedef struct lodkit_asset_primitive_info {
  size_t struct_size;
  int32_t material;          /* the file's material index, -1 for none */
  const char* material_name; /* owned by the asset; "" for none */
  size_t vertex_count;
  size_t triangle_count;
} lodkit_asset_primitive_info;

/* Fills *mesh_desc (vertex streams, 32-bit indices, no submeshes, no locks) with pointers into the asset,
 * valid until lodkit_asset_destroy. info may be NULL. */
LODKIT_API lodkit_result lodkit_asset_primitive(const lodkit_asset* asset, uint32_t mesh, uint32_t primitive,
                                                lodkit_mesh_desc* mesh_desc,
                                                lodkit_asset_primitive_info* info);

/* Since 0.1.7. Fills *mesh_desc with all the mesh's triangle primitives as one description, for a chain
 * that simplifies them jointly, as the lodkit CLI does (the borders between primitives stay closed,
 * where separate chains would open cracks): primitive 0's vertices, then primitive 1's, ...; every
 * stream any primitive has (at the widest component count among them; where a primitive lacks it, the
 * neutral value: normal +z, tangent +x with w = 1, colour opaque white, weight 1 on the first joint, 0
 * otherwise, morph deltas 0); 32-bit indices; one submesh per primitive with material_id = its index in
 * the mesh, so each level's submesh ranges give every primitive's triangles back. Pointers into the
 * asset, valid until lodkit_asset_destroy (a mesh of several primitives holds a merged copy of them).
 * LODKIT_ERROR_EMPTY_MESH for a mesh without triangles. */
LODKIT_API lodkit_result lodkit_asset_mesh_desc(const lodkit_asset* asset, uint32_t mesh,
                                                lodkit_mesh_desc* mesh_desc);

/* What a recoverable load dropped or repaired, one line each (owned by the asset). */
LODKIT_API uint32_t lodkit_asset_warning_count(const lodkit_asset* asset);
LODKIT_API const char* lodkit_asset_warning(const lodkit_asset* asset, uint32_t warning);

/* Since 0.1.7. Writes the asset with an LOD chain for every mesh, as `lodkit lods` does: each mesh's
 * primitives simplified jointly, each level measured against the original, the levels linked by MSFT_lod
 * with MSFT_screencoverage from options->pixel_error and screen_height_pixels; nodes, materials,
 * textures, skins, morph targets and animations kept (pipeline/README.md). Levels: options' RATIO
 * targets (of each mesh's triangles) or ERROR bounds; TRIANGLES is refused (an asset's meshes differ in
 * size). Attribute weights are LODkit's defaults per semantic; measure_error is ignored (screen coverage
 * needs the measure). The format follows path's extension: .glb (images embedded), .gltf (buffers
 * embedded, the input's external images copied beside it) or .obj. Each file is replaced atomically, so
 * a failure leaves no half-written output. Messages go to the asset's context. */
LODKIT_API lodkit_result lodkit_asset_write(const lodkit_asset* asset, const lodkit_chain_options* options,
                                            const char* path);

/* Since 0.1.7. What the context's last lodkit_asset_write warned about — an image converted to PNG, kept as
 * a side file, or left out with the textures that used it — one line each, naming the image; 0 after a
 * write without warnings. Owned by the context, valid until its next lodkit_asset_write. */
LODKIT_API uint32_t lodkit_write_warning_count(const lodkit_context* context);
LODKIT_API const char* lodkit_write_warning(const lodkit_context* context, uint32_t warning);

/* ---- Drop-in for meshoptimizer's simplifier ---------------------------------------------------------
 * Same signatures, option bits and units as meshoptimizer 1.x's meshopt_simplify and
 * meshopt_simplifyWithAttributes, so an engine switches by changing one function pointer. Output indices
 * refer to the caller's vertices; destination needs room for index_count indices and may equal indices.
 * Differences in behaviour are listed in engine_integration/README.md. On invalid input the functions
 * write nothing, return 0, set *result_error to 0 and leave a message in lodkit_simplify_last_error(). */
enum {
  lodkit_SimplifyLockBorder = 1 << 0,      /* open-boundary vertices never move */
  lodkit_SimplifySparse = 1 << 1,          /* error relative to the extent of the vertices the indices use */
  lodkit_SimplifyErrorAbsolute = 1 << 2,   /* target_error and result_error in input units */
  lodkit_SimplifyPrune = 1 << 3,           /* disconnected parts may disappear */
  lodkit_SimplifyRegularize = 1 << 4,      /* accepted, no effect */
  lodkit_SimplifyPermissive = 1 << 5,      /* a vertex may collapse across its attribute seams onto
                                              another's wedges (faceted, voxel meshes); without it only
                                              where every attribute is in the cost — here, never */
  lodkit_SimplifyRegularizeLight = 1 << 6, /* accepted, no effect */
  lodkit_SimplifyPreserveFolds = 1 << 7,   /* accepted, no effect */
  lodkit_SimplifyErrorClamped = 1 << 8     /* accepted, no effect */
};

/* vertex_lock values (meshoptimizer's meshopt_SimplifyVertex_*): bit 0 locks the vertex; other bits
 * (Protect, Priority) are accepted and ignored. */
#define lodkit_SimplifyVertex_Lock 1u

LODKIT_API size_t lodkit_simplify(unsigned int* destination, const unsigned int* indices, size_t index_count,
                                  const float* vertex_positions, size_t vertex_count,
                                  size_t vertex_positions_stride, size_t target_index_count,
                                  float target_error, unsigned int options, float* result_error);

/* attribute_count <= 32; attribute_weights has attribute_count entries >= 0; vertex_attributes has
 * attribute_count floats per vertex at vertex_attributes_stride bytes apart; vertex_lock may be NULL. */
LODKIT_API size_t lodkit_simplifyWithAttributes(
    unsigned int* destination, const unsigned int* indices, size_t index_count, const float* vertex_positions,
    size_t vertex_count, size_t vertex_positions_stride, const float* vertex_attributes,
    size_t vertex_attributes_stride, const float* attribute_weights, size_t attribute_count,
    const unsigned char* vertex_lock, size_t target_index_count, float target_error, unsigned int options,
    float* result_error);

/* The message of the calling thread's last failed drop-in call, "" after a successful one. */
LODKIT_API const char* lodkit_simplify_last_error(void);

#ifdef __cplusplus
}
#endif

#endif /* LODKIT_H */
