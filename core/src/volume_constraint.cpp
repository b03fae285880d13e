// The volume constraint of section 6.2 from per-vertex sums, so an evaluation reads two vertices' sums
// instead of walking both rings (it was a third of an evaluation's work).
//
// With N_f = (area_f/3)·n_f = (b − a) × (d − a)/6, the volume between the current faces around the edge
// (each once) and the cones from the new position x over them is Σ_f N_fᵀ(x − q_f) for any point q_f of
// f's plane. Take q_f = p1 for the faces around v1 and q_f = p2 for the other faces around v2; with
// S_v = Σ_{f∋v} N_f over v's current faces (f1 and f2 hold both v1 and v2):
//   volume(x) = S_v1ᵀ(x − p1) + (S_v2 − N_f1 − N_f2)ᵀ(x − p2).
// In the frame of the edge midpoint, x = origin + y and δ = origin − p1 = p2 − origin:
//   g_VOL = S_v1 + S_v2 − N_f1 − N_f2,   d_VOL = (S_v1 − S_v2)ᵀδ,
// since N_f1ᵀδ = N_f2ᵀδ = 0 (δ lies in both faces' planes). Every term is local — a ring's area times half
// an edge — so no large coordinates cancel, and coplanar rings give d_VOL = 0 as the direct sum does.
// N_f is cached per face (computed when the face changes) and S_v per vertex (re-summed for the new
// vertex and its neighbours after each collapse: ~6 face terms and ~7 ring sums).
#include <algorithm>

#include "assert.h"
#include "collapse_engine.h"

namespace lodkit::detail {

void refreshFaceVolume(SimplifyContext& ctx, uint32_t f) {
  const Vec3 a = positionOf(ctx, ctx.mesh->cornerVertex(3 * f));
  const Vec3 b = positionOf(ctx, ctx.mesh->cornerVertex(3 * f + 1));
  const Vec3 d = positionOf(ctx, ctx.mesh->cornerVertex(3 * f + 2));
  const Vec3 normal = (b - a).cross(d - a) / 6.0;
  std::copy_n(normal.data(), 3, &ctx.faceVolume[3 * size_t(f)]);
}

void refreshVertexVolume(SimplifyContext& ctx, uint32_t vertex) {
  double sum[3] = {0.0, 0.0, 0.0};
  forEachCorner(ctx.conn, vertex, [&](uint32_t c) {
    const double* normal = &ctx.faceVolume[3 * size_t(faceOf(c))];
    for (int k = 0; k < 3; ++k) sum[k] += normal[k];
  });
  std::copy_n(sum, 3, &ctx.vertexVolume[3 * size_t(vertex)]);
}

VolumeConstraint volumeConstraint(const SimplifyContext& ctx, const Evaluation& e) {
  LODKIT_ASSERT(ctx.vertexVolume.size() == 3 * ctx.mesh->vertexCount());
  const Vec3 s1(&ctx.vertexVolume[3 * size_t(e.v1)]), s2(&ctx.vertexVolume[3 * size_t(e.v2)]);
  VolumeConstraint volume;
  volume.active = true;
  volume.gradient = s1 + s2;
  for (uint32_t f : {e.f1, e.f2})
    if (f != kNone) volume.gradient -= Vec3(&ctx.faceVolume[3 * size_t(f)]);
  volume.offset = (s1 - s2).dot(e.origin - positionOf(ctx, e.v1));
  return volume;
}

}  // namespace lodkit::detail
