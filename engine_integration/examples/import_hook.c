/* import_hook.c — how an engine's asset importer uses LODkit: load the file through the C ABI, build an
 * LOD chain per mesh (its primitives jointly, one submesh each), copy each level into the engine's own
 * vertex format, and log what it did.
 *
 *   usage: lodkit_import_hook <file.glb|.gltf|.obj|.off> [pixel error] [screen height]
 *
 * The engine here keeps one interleaved vertex (float position, normal, uv) and 16-bit
 * indices when they fit; a real importer would hand the arrays to its mesh resource instead of counting
 * bytes. The log gives, per level: triangles, the measured error (absolute and relative to the object's
 * largest extent) and the screen size at which to switch to it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lodkit.h"

typedef struct EngineVertex {
  float position[3];
  float normal[3];
  float uv[2];
} EngineVertex;

/* The engine's copy of one level: what it would upload. */
typedef struct EngineLevel {
  EngineVertex* vertices;
  void* indices;
  size_t vertex_count;
  size_t index_count;
  int wide_indices;
} EngineLevel;

static int hasStream(const lodkit_mesh_desc* mesh, lodkit_semantic semantic) {
  size_t s;
  for (s = 0; s < mesh->stream_count; ++s) {
    if (mesh->streams[s].semantic == semantic && mesh->streams[s].set_index == 0) return 1;
  }
  return 0;
}

/* Copies one level into the engine's layout; streams the file lacks stay zero. */
static lodkit_result copyLevel(const lodkit_chain* chain, uint32_t level, const lodkit_mesh_desc* mesh,
                               EngineLevel* out) {
  lodkit_level_info info;
  lodkit_result result;
  lodkit_output_stream position = {LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, NULL,
                                   sizeof(EngineVertex)};
  lodkit_output_stream normal = {LODKIT_SEMANTIC_NORMAL, 0, LODKIT_COMPONENT_FLOAT32, 3, NULL,
                                 sizeof(EngineVertex)};
  lodkit_output_stream uv = {LODKIT_SEMANTIC_TEXCOORD, 0, LODKIT_COMPONENT_FLOAT32, 2, NULL,
                             sizeof(EngineVertex)};
  info.struct_size = sizeof(info);
  result = lodkit_chain_level_info(chain, level, &info);
  if (result != LODKIT_OK) return result;
  out->vertex_count = info.vertex_count;
  out->index_count = info.index_count;
  out->wide_indices = info.vertex_count > 65535;
  out->vertices = (EngineVertex*)calloc(info.vertex_count ? info.vertex_count : 1, sizeof(EngineVertex));
  out->indices = malloc((info.index_count ? info.index_count : 1) * (out->wide_indices ? 4 : 2));
  if (out->vertices == NULL || out->indices == NULL) return LODKIT_ERROR_OUT_OF_MEMORY;
  position.data = out->vertices[0].position;
  normal.data = out->vertices[0].normal;
  uv.data = out->vertices[0].uv;
  result = lodkit_chain_copy_stream(chain, level, &position);
  if (result == LODKIT_OK && hasStream(mesh, LODKIT_SEMANTIC_NORMAL))
    result = lodkit_chain_copy_stream(chain, level, &normal);
  if (result == LODKIT_OK && hasStream(mesh, LODKIT_SEMANTIC_TEXCOORD))
    result = lodkit_chain_copy_stream(chain, level, &uv);
  if (result == LODKIT_OK) {
    result =
        lodkit_chain_copy_indices(chain, level, out->wide_indices ? LODKIT_INDEX_UINT32 : LODKIT_INDEX_UINT16,
                                  out->indices, out->index_count);
  }
  return result;
}

static void releaseLevel(EngineLevel* level) {
  free(level->vertices);
  free(level->indices);
  memset(level, 0, sizeof(*level));
}

int main(int argc, char** argv) {
  lodkit_context* context = NULL;
  lodkit_asset* asset = NULL;
  lodkit_chain_options options;
  uint32_t mesh, primitive, level, warning;
  size_t totalIn = 0, totalOut = 0, uploadedBytes = 0;
  int failures = 0;

  if (argc < 2) {
    fprintf(stderr, "usage: %s <file.glb|.gltf|.obj|.off> [pixel error] [screen height]\n", argv[0]);
    return 2;
  }
  if (lodkit_version() < LODKIT_VERSION) {
    fprintf(stderr, "liblodkit %s is older than the header (%d)\n", lodkit_version_string(), LODKIT_VERSION);
    return 1;
  }
  if (lodkit_context_create(NULL, &context) != LODKIT_OK) return 1;
  if (lodkit_asset_load(context, argv[1], &asset) != LODKIT_OK) {
    fprintf(stderr, "import failed: %s\n", lodkit_last_error(context));
    lodkit_context_destroy(context);
    return 1;
  }
  lodkit_chain_options_init(&options);
  if (argc > 2) options.pixel_error = atof(argv[2]);
  if (argc > 3) options.screen_height_pixels = atof(argv[3]);

  printf(
      "lodkit %s import: %s, %u meshes (LODs by ratio 1/2, 1/4, 1/8, 1/16; switch at %.3g px error on %.0f "
      "px)\n",
      lodkit_version_string(), argv[1], lodkit_asset_mesh_count(asset), options.pixel_error,
      options.screen_height_pixels);
  for (warning = 0; warning < lodkit_asset_warning_count(asset); ++warning) {
    printf("  warning: %s\n", lodkit_asset_warning(asset, warning));
  }
  for (mesh = 0; mesh < lodkit_asset_mesh_count(asset); ++mesh) {
    lodkit_asset_mesh_info meshInfo;
    lodkit_mesh_desc desc;
    lodkit_chain* chain = NULL;
    meshInfo.struct_size = sizeof(meshInfo);
    lodkit_asset_mesh(asset, mesh, &meshInfo);
    printf("mesh %u \"%s\": %zu triangles in %u primitives (one chain: their borders stay closed)\n", mesh,
           meshInfo.name, meshInfo.triangle_count, meshInfo.primitive_count);
    for (primitive = 0; primitive < meshInfo.primitive_count; ++primitive) {
      lodkit_asset_primitive_info primitiveInfo;
      primitiveInfo.struct_size = sizeof(primitiveInfo);
      lodkit_asset_primitive(asset, mesh, primitive, &desc, &primitiveInfo);
      printf("  primitive %u: material \"%s\", %zu vertices, %zu triangles\n", primitive,
             primitiveInfo.material_name, primitiveInfo.vertex_count, primitiveInfo.triangle_count);
    }
    /* The mesh's primitives as one description, a submesh each: simplified jointly. */
    if (lodkit_asset_mesh_desc(asset, mesh, &desc) != LODKIT_OK ||
        lodkit_generate_chain(context, &desc, &options, &chain) != LODKIT_OK) {
      printf("  skipped: %s\n", lodkit_last_error(context));
      ++failures;
      continue;
    }
    totalIn += meshInfo.triangle_count;
    for (level = 0; level < lodkit_chain_level_count(chain); ++level) {
      lodkit_level_info info;
      lodkit_submesh ranges[64];
      EngineLevel copy;
      size_t range;
      memset(&copy, 0, sizeof(copy));
      info.struct_size = sizeof(info);
      lodkit_chain_level_info(chain, level, &info);
      if (copyLevel(chain, level, &desc, &copy) != LODKIT_OK) {
        printf("  LOD%u: copy failed: %s\n", level, lodkit_last_error(context));
        ++failures;
      }
      uploadedBytes +=
          copy.vertex_count * sizeof(EngineVertex) + copy.index_count * (copy.wide_indices ? 4 : 2);
      printf(
          "  LOD%u %7zu triangles %7zu vertices  error %.4g (%.3f %% of extent)  screen size %.4f  per "
          "primitive:",
          level, info.triangle_count, info.vertex_count, info.error_absolute, 100.0 * info.error_relative,
          info.screen_size);
      /* Each primitive's triangles are the level's submesh range of its index (material_id). */
      if (info.submesh_count <= 64 && lodkit_chain_copy_submeshes(chain, level, ranges, 64) == LODKIT_OK) {
        for (range = 0; range < info.submesh_count; ++range) printf(" %zu", ranges[range].index_count / 3);
      }
      printf("\n");
      if (level + 1 == lodkit_chain_level_count(chain)) totalOut += info.triangle_count;
      releaseLevel(&copy);
    }
    lodkit_chain_destroy(chain);
  }
  printf(
      "imported: %zu triangles in, %zu in the last LODs, %zu bytes of engine vertex and index data, %d "
      "failures\n",
      totalIn, totalOut, uploadedBytes, failures);
  lodkit_asset_destroy(asset);
  lodkit_context_destroy(context);
  return failures == 0 ? 0 : 1;
}
