/* A consumer of the installed package: a bumpy 6 × 6 height field, simplified through
 * the LOD chain and through the meshoptimizer-compatible drop-in. Exits 0 when both work. */
#include <lodkit.h>
#include <stdio.h>
#include <string.h>

#define SIDE 6

int main(void) {
  float positions[SIDE * SIDE][3];
  unsigned int indices[6 * (SIDE - 1) * (SIDE - 1)];
  unsigned int simplified[6 * (SIDE - 1) * (SIDE - 1)];
  size_t count = 0, result;
  int x, y;
  lodkit_context* context = NULL;
  lodkit_chain* chain = NULL;
  lodkit_vertex_stream position = {
      LODKIT_SEMANTIC_POSITION, 0, LODKIT_COMPONENT_FLOAT32, 3, positions, 12, 0.0f, 0};
  lodkit_mesh_desc mesh;
  lodkit_level_info info;
  float error = 0.0f;

  if (lodkit_version() / 100 != LODKIT_VERSION / 100) {
    fprintf(stderr, "library %s does not match header %d.%d\n", lodkit_version_string(), LODKIT_VERSION_MAJOR,
            LODKIT_VERSION_MINOR);
    return 1;
  }
  for (y = 0; y < SIDE; ++y) {
    for (x = 0; x < SIDE; ++x) {
      positions[y * SIDE + x][0] = (float)x;
      positions[y * SIDE + x][1] = (float)y;
      positions[y * SIDE + x][2] = (float)((x * 7 + y * 3) % 5) * 0.1f;
    }
  }
  for (y = 0; y + 1 < SIDE; ++y) {
    for (x = 0; x + 1 < SIDE; ++x) {
      unsigned int a = (unsigned int)(y * SIDE + x), b = a + 1, c = a + SIDE, d = c + 1;
      unsigned int quad[6] = {a, b, d, a, d, c};
      memcpy(&indices[count], quad, sizeof(quad));
      count += 6;
    }
  }
  lodkit_mesh_desc_init(&mesh);
  mesh.vertex_count = SIDE * SIDE;
  mesh.streams = &position;
  mesh.stream_count = 1;
  mesh.indices = indices;
  mesh.index_count = count;
  if (lodkit_context_create(NULL, &context) != LODKIT_OK) return 1;
  if (lodkit_generate_chain(context, &mesh, NULL, &chain) != LODKIT_OK) {
    fprintf(stderr, "lodkit_generate_chain: %s\n", lodkit_last_error(context));
    return 1;
  }
  info.struct_size = sizeof(info);
  if (lodkit_chain_level_info(chain, lodkit_chain_level_count(chain) - 1, &info) != LODKIT_OK) return 1;
  printf("lodkit %s: %u levels, last %zu triangles, error %.4g, screen size %.3f\n", lodkit_version_string(),
         lodkit_chain_level_count(chain), info.triangle_count, info.error_relative, info.screen_size);
  lodkit_chain_destroy(chain);
  lodkit_context_destroy(context);

  result = lodkit_simplify(simplified, indices, count, &positions[0][0], SIDE * SIDE, 12, count / 2, 1.0f, 0,
                           &error);
  printf("lodkit_simplify: %zu -> %zu indices, error %.4g\n", count, result, error);
  return result > 0 && result < count ? 0 : 1;
}
