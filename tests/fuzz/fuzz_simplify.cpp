// Fuzz target: simplify() on any mesh — random topology (non-manifold edges and vertices, degenerate and
// duplicate faces, a vertex of huge valence), NaN/Inf and repeated positions, attributes or none — and
// random options. Whatever it is given, the core returns a status, and on success a valid mesh: every
// index in range, positions finite, no more faces than it was given; the attribute fit on it, when the
// input asks, returns a status and on success finite attributes over the same positions and indices.
#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzz_input.h"
#include "lodkit/attribute_fit.h"
#include "lodkit/simplify.h"
#include "lodkit/wedge_mesh.h"

using namespace lodkit;

namespace {

void require(bool condition) {
  if (!condition) __builtin_trap();
}

// The attribute fit on the result (lodkit/attribute_fit.h): a status, and on success only finite
// attributes, positions and indices untouched.
void fitAgainstInput(const IndexedMeshView& view, IndexedMesh* simplified) {
  IndexedMesh input;
  input.schema = view.schema;
  input.positions.assign(view.positions, view.positions + 3 * view.vertexCount);
  if (view.attributes != nullptr)
    input.attributes.assign(view.attributes, view.attributes + view.vertexCount * view.schema.totalWidth());
  input.indices.assign(view.indices, view.indices + view.indexCount);
  const std::vector<float> positions = simplified->positions;
  const std::vector<uint32_t> indices = simplified->indices;
  AttributeFitOptions options;
  options.threads = 1;
  options.minPoints = 0;
  const AttributeFitResult fitted = fitAttributes(input, simplified, options);
  if (!fitted.status.ok()) return;
  require(simplified->positions == positions && simplified->indices == indices);
  for (float value : simplified->attributes) require(std::isfinite(value));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  const uint32_t vertexCount = 1 + in.below(400);
  const uint8_t shape = in.byte();
  AttributeSchema schema;
  if (shape & 1) schema.groups.push_back(makeAttributeGroup(AttributeKind::Normal, 3));
  if (shape & 2) schema.groups.push_back(makeAttributeGroup(AttributeKind::Color, 4));
  if (shape & 4) schema.groups.push_back(makeAttributeGroup(AttributeKind::Texcoord, 2));
  const uint32_t m = schema.totalWidth();
  std::vector<float> positions, attributes;
  for (uint32_t v = 0; v < vertexCount; ++v) {
    for (int k = 0; k < 3; ++k) positions.push_back(in.coordinate());
    for (uint32_t j = 0; j < m; ++j) attributes.push_back(in.coordinate());
  }
  // Faces: indices anywhere in range; with bit 3, every face shares vertex 0 (a fan of huge valence).
  std::vector<uint32_t> indices, materials;
  const uint32_t faceCount = in.below(1500);
  for (uint32_t f = 0; f < faceCount; ++f) {
    indices.push_back((shape & 8) ? 0 : in.below(vertexCount));
    indices.push_back(in.below(vertexCount));
    indices.push_back(in.below(vertexCount));
    materials.push_back(in.byte() & 3);
  }
  std::vector<uint8_t> locked(vertexCount);
  for (uint8_t& l : locked) l = (shape & 16) && in.byte() < 32;

  IndexedMeshView view;
  view.positions = positions.data();
  view.attributes = m > 0 ? attributes.data() : nullptr;
  view.vertexCount = vertexCount;
  view.indices = indices.data();
  view.indexCount = indices.size();
  view.faceMaterials = (shape & 32) ? materials.data() : nullptr;
  view.vertexLocked = locked.data();
  view.schema = schema;
  WedgeMesh mesh;
  if (!buildWedgeMesh(view, {}, &mesh, nullptr).ok()) return 0;

  SimplifyOptions options;
  const uint8_t flags = in.byte();
  options.targetRatio = double(in.byte()) / 255.0;
  options.memoryless = flags & 1;
  options.preserveVolume = flags & 2;
  options.placement = (flags & 4) ? Placement::Endpoints : Placement::Optimal;
  options.metric = (flags & 8) ? Metric::GH97 : (flags & 16) ? Metric::GH98 : Metric::Hoppe99;
  options.lockBorders = flags & 32;
  options.keepStraightBorders = flags & 64;
  options.allowComponentRemoval = flags & 128;
  options.maxNormalRotationDeg = 1.0 + double(in.byte());
  const uint8_t more = in.byte();  // read last: older corpus inputs keep their meaning
  options.permissive = more & 1;
  options.allowSloppy = more & 2;
  options.threads = 1;
  const size_t inputFaces = mesh.faceCount();
  const SimplifyResult result = simplify(&mesh, options);
  if (!result.status.ok()) return 0;

  require(mesh.faceCount() <= inputFaces);
  for (uint32_t w : mesh.cornerWedge) require(w < mesh.wedgeCount());
  for (uint32_t v : mesh.wedgeVertex) require(v < mesh.vertexCount());
  for (double p : mesh.positions) require(std::isfinite(p));
  IndexedMesh out;
  toIndexedMesh(mesh, &out);
  for (uint32_t i : out.indices) require(i < out.vertexCount());
  if ((more & 4) && !out.indices.empty()) fitAgainstInput(view, &out);
  return 0;
}
