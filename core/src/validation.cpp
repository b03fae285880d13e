#include "validation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "assert.h"

namespace lodkit::detail {

void assertionFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "lodkit: assertion failed: %s (%s:%d)\n", condition, file, line);
  std::abort();
}

namespace {

std::string at(const char* what, size_t index) {
  return std::string(what) + " " + std::to_string(index);
}

std::string checkFacesAndTwins(const SimplifyContext& ctx) {
  const WedgeMesh& mesh = *ctx.mesh;
  const Connectivity& conn = ctx.conn;
  size_t live = 0;
  for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
    if (!conn.faceAlive[f]) continue;
    ++live;
    const uint32_t a = mesh.cornerVertex(3 * f), b = mesh.cornerVertex(3 * f + 1),
                   c = mesh.cornerVertex(3 * f + 2);
    if (a == b || b == c || a == c) return at("live face", f) + " has a repeated vertex";
    for (uint32_t v : {a, b, c})
      if (conn.vertexFlags[v] & kVertexDead) return at("live face", f) + " uses dead " + at("vertex", v);
    for (uint32_t corner = 3 * f; corner < 3 * f + 3; ++corner) {
      const uint32_t twin = conn.opposite[corner];
      if (!isTwin(twin)) continue;
      if (!conn.faceAlive[faceOf(twin)])
        return at("corner", corner) + "'s twin is in dead " + at("face", faceOf(twin));
      if (conn.opposite[twin] != corner) return at("corner", corner) + "'s twin does not point back";
      if (mesh.cornerVertex(twin) != mesh.cornerVertex(nextCorner(corner)) ||
          mesh.cornerVertex(nextCorner(twin)) != mesh.cornerVertex(corner))
        return at("corner", corner) + "'s twin does not run between the same vertices reversed";
    }
  }
  if (live != ctx.liveFaces)
    return "liveFaces is " + std::to_string(ctx.liveFaces) + " but " + std::to_string(live) +
           " faces are alive";
  return {};
}

std::string checkRings(const SimplifyContext& ctx) {
  const WedgeMesh& mesh = *ctx.mesh;
  const Connectivity& conn = ctx.conn;
  std::vector<uint32_t> liveCorners(mesh.vertexCount(), 0);
  for (uint32_t f = 0; f < mesh.faceCount(); ++f)
    if (conn.faceAlive[f])
      for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) ++liveCorners[mesh.cornerVertex(c)];
  const size_t corners = mesh.cornerWedge.size();
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    const uint32_t first = conn.firstCorner[v];
    const bool dead = conn.vertexFlags[v] & kVertexDead;
    if (first == kNone) {
      if (liveCorners[v] != 0) return at("vertex", v) + " has live corners but an empty ring";
      if (!dead) return at("vertex", v) + " has no faces but is not flagged dead";
      continue;
    }
    if (dead) return "dead " + at("vertex", v) + " still has a ring";
    size_t count = 0;
    bool boundary = false;
    uint32_t c = first;
    do {
      if (c >= corners) return at("vertex", v) + "'s ring leaves the corner range";
      if (!conn.faceAlive[faceOf(c)]) return at("vertex", v) + "'s ring holds dead " + at("corner", c);
      if (conn.prevAroundVertex[conn.nextAroundVertex[c]] != c)
        return at("vertex", v) + "'s ring is not linked back at " + at("corner", c);
      if (mesh.cornerVertex(c) != v)
        return at("vertex", v) + "'s ring holds " + at("corner", c) + " of another vertex";
      boundary |= conn.opposite[c] == kBoundary || conn.opposite[prevCorner(c)] == kBoundary;
      if (++count > liveCorners[v]) return at("vertex", v) + "'s ring is longer than its live corners";
      c = conn.nextAroundVertex[c];
    } while (c != first);
    if (count != liveCorners[v]) return at("vertex", v) + "'s ring misses some of its live corners";
    if (count != conn.ringSize[v]) return at("vertex", v) + "'s ring size is stale";
    // A heavy vertex's flags wait for its release (collapse_engine.h, "High valence").
    if (conn.vertexFlags[v] & kVertexHeavy) {
      if (count <= kLightRing) return at("vertex", v) + " is heavy with a light ring";
      continue;
    }
    if (boundary != bool(conn.vertexFlags[v] & kVertexBoundary))
      return at("vertex", v) + "'s boundary flag is stale";
  }
  return {};
}

std::string checkHeap(const SimplifyContext& ctx) {
  const uint32_t corners = uint32_t(ctx.mesh->cornerWedge.size());
  for (uint32_t c = 0; c < corners; ++c) {
    if (!ctx.heap.contains(c)) continue;
    if (!ctx.conn.faceAlive[faceOf(c)]) return "the heap holds " + at("corner", c) + " of a dead face";
    if (canonicalHalfEdge(ctx.conn, c) != c) return "the heap holds non-canonical " + at("half-edge", c);
  }
  return {};
}

}  // namespace

std::string checkConnectivity(const SimplifyContext& ctx) {
  for (auto check : {checkFacesAndTwins, checkRings, checkHeap}) {
    std::string problem = check(ctx);
    if (!problem.empty()) return problem;
  }
  return {};
}

std::string checkQuadrics(SimplifyContext& ctx) {
  const WedgeMesh& mesh = *ctx.mesh;
  const uint32_t size = ctx.setup.quadricSize;
  std::vector<double> stored;
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v) {
    if (ctx.conn.vertexFlags[v] & kVertexDead) continue;
    stored.clear();
    forEachCorner(ctx.conn, v, [&](uint32_t c) {
      const double* q = &ctx.wedgeQuadrics[size_t(mesh.cornerWedge[c]) * size];
      stored.insert(stored.end(), q, q + size);
    });
    for (double value : stored)
      if (!std::isfinite(value)) return at("vertex", v) + " has a non-finite wedge quadric";
    if (!ctx.setup.options.memoryless || (ctx.conn.vertexFlags[v] & kVertexHeavy)) continue;
    refreshWedgeQuadrics(ctx, v);
    size_t offset = 0;
    bool equal = true;
    forEachCorner(ctx.conn, v, [&](uint32_t c) {
      double* q = &ctx.wedgeQuadrics[size_t(mesh.cornerWedge[c]) * size];
      for (uint32_t k = 0; k < size; ++k) equal &= q[k] == stored[offset + k];
      offset += size;
    });
    if (equal) continue;
    offset = 0;  // put the stored values back, so the check changes nothing
    forEachCorner(ctx.conn, v, [&](uint32_t c) {
      double* q = &ctx.wedgeQuadrics[size_t(mesh.cornerWedge[c]) * size];
      for (uint32_t k = 0; k < size; ++k) q[k] = stored[offset + k];
      offset += size;
    });
    return at("vertex", v) + "'s stored wedge quadrics differ from the current faces' (memoryless)";
  }
  return {};
}

}  // namespace lodkit::detail
