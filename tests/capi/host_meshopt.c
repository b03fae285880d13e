/* host_meshopt.c — one meshoptimizer per process (issue 18, item 2). A host program with its own
 * meshoptimizer — "another version": every function LODkit's pipeline uses is defined here as a trap
 * that counts its calls — loads a meshopt-compressed asset through LODkit and builds a chain of each
 * primitive. LODkit must use its private copy: no trap is ever called. Built twice (CMakeLists.txt):
 * against liblodkit.so with the host's symbols exported (-rdynamic, where a library importing meshopt_*
 * would bind to them, as LD_DEBUG=bindings showed before), and against liblodkit.a (where the same
 * names in both would not even link).
 *   usage: host_meshopt <meshopt-compressed .glb> */
#include <stddef.h>
#include <stdio.h>

#include "lodkit.h"

static int trapped = 0;

#define TRAP(name)                                                 \
  int name(void);                                                  \
  int name(void) {                                                 \
    fprintf(stderr, "FAIL: LODkit called the host's " #name "\n"); \
    ++trapped;                                                     \
    return -1;                                                     \
  }

TRAP(meshopt_decodeVertexBuffer)
TRAP(meshopt_decodeIndexBuffer)
TRAP(meshopt_decodeIndexSequence)
TRAP(meshopt_decodeFilterOct)
TRAP(meshopt_decodeFilterQuat)
TRAP(meshopt_decodeFilterExp)
TRAP(meshopt_optimizeVertexCache)
TRAP(meshopt_optimizeVertexCacheFifo)
TRAP(meshopt_optimizeOverdraw)
TRAP(meshopt_optimizeVertexFetchRemap)
TRAP(meshopt_remapIndexBuffer)
TRAP(meshopt_analyzeVertexCache)
TRAP(meshopt_simplifyScale)
TRAP(meshopt_setAllocator)

int main(int argc, char** argv) {
  lodkit_context* context = NULL;
  lodkit_asset* asset = NULL;
  uint32_t mesh, primitive, chains = 0;
  if (argc != 2 || lodkit_context_create(NULL, &context) != LODKIT_OK) return 2;
  if (lodkit_asset_load(context, argv[1], &asset) != LODKIT_OK) {
    fprintf(stderr, "FAIL: %s\n", lodkit_last_error(context));
    return 1;
  }
  for (mesh = 0; mesh < lodkit_asset_mesh_count(asset); ++mesh) {
    lodkit_asset_mesh_info info;
    info.struct_size = sizeof(info);
    if (lodkit_asset_mesh(asset, mesh, &info) != LODKIT_OK) return 1;
    for (primitive = 0; primitive < info.primitive_count; ++primitive) {
      lodkit_mesh_desc desc;
      lodkit_chain* chain = NULL;
      if (lodkit_asset_primitive(asset, mesh, primitive, &desc, NULL) != LODKIT_OK ||
          lodkit_generate_chain(context, &desc, NULL, &chain) != LODKIT_OK ||
          lodkit_chain_level_count(chain) < 2) {
        fprintf(stderr, "FAIL: mesh %u primitive %u: %s\n", mesh, primitive, lodkit_last_error(context));
        return 1;
      }
      lodkit_chain_destroy(chain);
      ++chains;
    }
  }
  lodkit_asset_destroy(asset);
  lodkit_context_destroy(context);
  if (trapped != 0 || chains == 0) return 1;
  printf("ok: %u chains from a meshopt-compressed asset, none of the host's 14 meshopt_* functions called\n",
         chains);
  return 0;
}
