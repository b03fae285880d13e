#include "connectivity.h"

#include <algorithm>
#include <utility>
#include <vector>


namespace lodkit::detail {
namespace {

// Twins from the edge partners: a partner running the other way is the twin, one running the same way
// (a face wound against its neighbour) or a third face makes the edge non-manifold.
void linkTwins(const WedgeMesh& mesh, Connectivity* conn) {
  conn->opposite = edgePartners(mesh);
  conn->sameDirectionEdges = 0;
  for (uint32_t c = 0; c < conn->opposite.size(); ++c) {
    const uint32_t partner = conn->opposite[c];
    if (!isTwin(partner) || mesh.cornerVertex(c) != mesh.cornerVertex(partner)) continue;
    conn->opposite[c] = kNonManifold;  // both halves run from the same vertex (each is met once)
    conn->sameDirectionEdges += c < partner;
  }
}

// A manifold vertex has one fan: walking around it through twins from any corner reaches every corner.
bool isSingleFan(const Connectivity& conn, uint32_t first, size_t ringSize) {
  size_t reached = 1;
  // Forward: across the outgoing half-edge, into the twin's face, where our vertex is next(twin).
  uint32_t c = first;
  for (;;) {
    const uint32_t twin = conn.opposite[c];
    if (!isTwin(twin)) break;
    c = nextCorner(twin);
    if (c == first) return reached == ringSize;
    ++reached;
  }
  // Backward from the start: across the incoming half-edge prev(c); our vertex is the twin's own corner.
  c = first;
  for (;;) {
    const uint32_t twin = conn.opposite[prevCorner(c)];
    if (!isTwin(twin)) break;
    c = twin;
    ++reached;
  }
  return reached == ringSize;
}

}  // namespace

std::vector<uint32_t> edgePartners(const WedgeMesh& mesh) {
  const uint32_t corners = uint32_t(mesh.cornerWedge.size());
  const size_t vertices = mesh.vertexCount();
  // Each half-edge's lower and upper vertex, face by face.
  std::vector<uint32_t> low(corners), high(corners);
  for (uint32_t f = 0; 3 * f < corners; ++f) {
    const uint32_t v[3] = {mesh.cornerVertex(3 * f), mesh.cornerVertex(3 * f + 1), mesh.cornerVertex(3 * f + 2)};
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t a = v[k], b = v[k == 2 ? 0 : k + 1];
      low[3 * f + k] = std::min(a, b);
      high[3 * f + k] = std::max(a, b);
    }
  }
  // The half-edges bucketed by their lower vertex (a counting sort): after the scatter, bucket v is
  // [end[v − 1], end[v]).
  std::vector<uint32_t> end(vertices + 1, 0), bucketed(corners);
  for (uint32_t c = 0; c < corners; ++c) ++end[low[c] + 1];
  for (size_t v = 1; v <= vertices; ++v) end[v] += end[v - 1];
  for (uint32_t c = 0; c < corners; ++c) bucketed[end[low[c]]++] = c;
  std::vector<uint32_t> partner(corners, kBoundary);
  // A run of half-edges on one vertex pair: two are partners, three or more are non-manifold.
  auto settle = [&](const uint32_t* run, size_t count) {
    if (count == 2) {
      partner[run[0]] = run[1];
      partner[run[1]] = run[0];
    } else if (count > 2) {
      for (size_t k = 0; k < count; ++k) partner[run[k]] = kNonManifold;
    }
  };
  // A bucket holds about twice its vertex's valence: small ones are matched pairwise, large ones (a fan
  // of thousands, crafted or not) sorted by their upper vertex, so no input makes this quadratic.
  constexpr size_t kPairwise = 32;
  std::vector<uint32_t> run;
  std::vector<std::pair<uint32_t, uint32_t>> sorted;
  for (size_t v = 0; v < vertices; ++v) {
    const uint32_t* bucket = bucketed.data() + (v ? end[v - 1] : 0);
    const size_t size = end[v] - (v ? end[v - 1] : 0);
    if (size <= kPairwise) {
      uint32_t members[kPairwise];
      for (size_t i = 0; i < size; ++i) {
        if (partner[bucket[i]] != kBoundary) continue;  // already in an earlier one's run
        const uint32_t upper = high[bucket[i]];
        size_t count = 0;
        members[count++] = bucket[i];
        for (size_t j = i + 1; j < size; ++j)
          if (high[bucket[j]] == upper) members[count++] = bucket[j];
        settle(members, count);
      }
      continue;
    }
    sorted.clear();
    for (size_t i = 0; i < size; ++i) sorted.push_back({high[bucket[i]], bucket[i]});
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < size;) {
      size_t j = i;
      run.clear();
      while (j < size && sorted[j].first == sorted[i].first) run.push_back(sorted[j++].second);
      settle(run.data(), run.size());
      i = j;
    }
  }
  return partner;
}

void buildConnectivity(const WedgeMesh& mesh, bool lockBorders, const uint8_t* frozen, Connectivity* conn,
                       uint32_t heavyRing) {
  const uint32_t corners = uint32_t(mesh.cornerWedge.size());
  const size_t vertices = mesh.vertexCount();
  linkTwins(mesh, conn);

  conn->faceAlive.assign(mesh.faceCount(), 1);
  conn->firstCorner.assign(vertices, kNone);
  conn->nextAroundVertex.assign(corners, kNone);
  conn->prevAroundVertex.assign(corners, kNone);
  conn->ringSize.assign(vertices, 0);
  std::vector<uint32_t> lastCorner(vertices, kNone);
  for (uint32_t c = 0; c < corners; ++c) {
    const uint32_t v = mesh.cornerVertex(c);
    if (conn->firstCorner[v] == kNone) {
      conn->firstCorner[v] = c;
    } else {
      conn->nextAroundVertex[lastCorner[v]] = c;
      conn->prevAroundVertex[c] = lastCorner[v];
    }
    lastCorner[v] = c;
    ++conn->ringSize[v];
  }
  for (size_t v = 0; v < vertices; ++v)
    if (lastCorner[v] != kNone) {
      conn->nextAroundVertex[lastCorner[v]] = conn->firstCorner[v];
      conn->prevAroundVertex[conn->firstCorner[v]] = lastCorner[v];
    }

  conn->vertexFlags.assign(vertices, 0);
  for (uint32_t c = 0; c < corners; ++c) {
    const uint32_t a = mesh.cornerVertex(c), b = mesh.cornerVertex(nextCorner(c));
    if (conn->opposite[c] == kBoundary) {
      conn->vertexFlags[a] |= kVertexBoundary;
      conn->vertexFlags[b] |= kVertexBoundary;
    } else if (conn->opposite[c] == kNonManifold) {
      conn->vertexFlags[a] |= kVertexComplex;
      conn->vertexFlags[b] |= kVertexComplex;
    }
  }
  for (size_t v = 0; v < vertices; ++v) {
    uint8_t& flags = conn->vertexFlags[v];
    if (conn->firstCorner[v] == kNone)
      flags |= kVertexDead;
    else if (!(flags & kVertexComplex) && !isSingleFan(*conn, conn->firstCorner[v], conn->ringSize[v]))
      flags |= kVertexComplex;
    if (conn->ringSize[v] > heavyRing) flags |= kVertexHeavy;
    if (mesh.vertexLocked[v] || (lockBorders && (flags & kVertexBoundary))) flags |= kVertexLocked;
    if (frozen && frozen[v]) flags |= kVertexFrozen | kVertexLocked;
    if (!(flags & (kVertexDead | kVertexComplex))) refreshVertexFlags(mesh, *conn, uint32_t(v));
  }
}

void refreshVertexFlags(const WedgeMesh& mesh, Connectivity& conn, uint32_t vertex) {
  uint8_t& flags = conn.vertexFlags[vertex];
  const uint32_t first = conn.firstCorner[vertex];
  if (first == kNone) {
    flags = uint8_t((flags & ~(kVertexBoundary | kVertexSmooth)) | kVertexDead);
    return;
  }
  bool boundary = false, oneWedge = true;
  const uint32_t wedge = mesh.cornerWedge[first];
  uint32_t c = first;
  do {
    boundary |= conn.opposite[c] == kBoundary || conn.opposite[prevCorner(c)] == kBoundary;
    oneWedge &= mesh.cornerWedge[c] == wedge;
    c = conn.nextAroundVertex[c];
  } while (c != first);
  flags = uint8_t(flags & ~(kVertexBoundary | kVertexSmooth));
  if (boundary)
    flags |= kVertexBoundary;
  else if (oneWedge && !(flags & kVertexComplex))
    flags |= kVertexSmooth;
}

void unlinkCorner(Connectivity& conn, uint32_t vertex, uint32_t c) {
  const uint32_t next = conn.nextAroundVertex[c], prev = conn.prevAroundVertex[c];
  --conn.ringSize[vertex];
  if (next == c) {
    conn.firstCorner[vertex] = kNone;
    return;
  }
  conn.nextAroundVertex[prev] = next;
  conn.prevAroundVertex[next] = prev;
  if (conn.firstCorner[vertex] == c) conn.firstCorner[vertex] = next;
}

void spliceRings(Connectivity& conn, uint32_t into, uint32_t from) {
  // a → a' and b → b' become a → b' … b → a': b's ring after a.
  const uint32_t a = conn.firstCorner[into], b = conn.firstCorner[from];
  const uint32_t aNext = conn.nextAroundVertex[a], bNext = conn.nextAroundVertex[b];
  conn.nextAroundVertex[a] = bNext;
  conn.prevAroundVertex[bNext] = a;
  conn.nextAroundVertex[b] = aNext;
  conn.prevAroundVertex[aNext] = b;
  conn.ringSize[into] += conn.ringSize[from];
  conn.ringSize[from] = 0;
  conn.firstCorner[from] = kNone;
}

}  // namespace lodkit::detail
