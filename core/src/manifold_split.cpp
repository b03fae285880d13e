#include "manifold_split.h"

#include <algorithm>
#include <array>
#include <utility>

#include "connectivity.h"

namespace lodkit::detail {

size_t splitNonManifoldVertices(WedgeMesh* mesh, const std::vector<uint32_t>& partner, const uint8_t* frozen) {
  const uint32_t corners = uint32_t(mesh->cornerWedge.size());
  const size_t vertices = mesh->vertexCount();
  // Fans: corners at one vertex joined across every edge of exactly two faces (either edge of the corner).
  std::vector<uint32_t> parent(corners);
  for (uint32_t c = 0; c < corners; ++c) parent[c] = c;
  auto unite = [&](uint32_t a, uint32_t b) {
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a != b) parent[a < b ? b : a] = a < b ? a : b;  // the lower corner roots its fan
  };
  for (uint32_t c = 0; c < corners; ++c) {
    const uint32_t v = mesh->cornerVertex(c);
    if (isTwin(partner[c])) unite(c, cornerAt(*mesh, partner[c], v));
    if (isTwin(partner[prevCorner(c)])) unite(c, cornerAt(*mesh, partner[prevCorner(c)], v));
  }
  // Corners by vertex, in corner order.
  std::vector<uint32_t> start(vertices + 1, 0), byVertex(corners);
  for (uint32_t c = 0; c < corners; ++c) ++start[mesh->cornerVertex(c) + 1];
  for (size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t c = 0; c < corners; ++c) byVertex[fill[mesh->cornerVertex(c)]++] = c;
  }

  const uint32_t m = mesh->attributeWidth();
  std::vector<uint32_t> fanOf(corners, kNone);  // per fan root, while its vertex is split: its fan number
  std::vector<uint32_t> roots;                   // this vertex's fan roots
  struct Copy {
    uint32_t fan, wedge, copy;
  };
  std::vector<Copy> copies;  // this vertex's wedges copied to its new vertices; few, searched linearly
  size_t added = 0;
  for (uint32_t v = 0; v < vertices; ++v) {
    if (frozen && frozen[v]) continue;
    roots.clear();
    for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const uint32_t root = findRoot(parent, byVertex[i]);
      if (fanOf[root] == kNone) {
        fanOf[root] = uint32_t(roots.size());
        roots.push_back(root);
      }
    }
    if (roots.size() > 1) {
      mesh->vertexLocked[v] = 1;
      const uint32_t firstNew = uint32_t(mesh->vertexCount());
      for (size_t fan = 1; fan < roots.size(); ++fan) {
        for (int k = 0; k < 3; ++k) mesh->positions.push_back(mesh->positions[3 * size_t(v) + k]);
        mesh->vertexLocked.push_back(1);
      }
      copies.clear();
      for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
        const uint32_t c = byVertex[i], fan = fanOf[findRoot(parent, c)];
        if (fan == 0) continue;
        const uint32_t w = mesh->cornerWedge[c];
        uint32_t copy = kNone;
        for (const Copy& made : copies)
          if (made.fan == fan && made.wedge == w) copy = made.copy;
        if (copy == kNone) {
          copy = uint32_t(mesh->wedgeCount());
          mesh->wedgeVertex.push_back(firstNew + fan - 1);
          mesh->wedgeSource.push_back(mesh->wedgeSource[w]);
          mesh->wedgeAttributes.resize(mesh->wedgeAttributes.size() + m);
          for (uint32_t k = 0; k < m; ++k)
            mesh->wedgeAttributes[size_t(copy) * m + k] = mesh->wedgeAttributes[size_t(w) * m + k];
          copies.push_back({fan, w, copy});
        }
        mesh->cornerWedge[c] = copy;
      }
      added += roots.size() - 1;
    }
    for (uint32_t root : roots) fanOf[root] = kNone;
  }
  return added;
}

std::vector<uint32_t> weldedCopies(const WedgeMesh& mesh) {
  std::vector<uint32_t> locked;
  for (uint32_t v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.vertexLocked[v]) locked.push_back(v);
  auto at = [&](uint32_t v) {
    return std::array<double, 3>{mesh.positions[3 * size_t(v)], mesh.positions[3 * size_t(v) + 1],
                                 mesh.positions[3 * size_t(v) + 2]};
  };
  std::sort(locked.begin(), locked.end(), [&](uint32_t a, uint32_t b) { return std::make_pair(at(a), a) < std::make_pair(at(b), b); });
  std::vector<uint32_t> next;
  for (size_t i = 1; i < locked.size(); ++i) {
    if (at(locked[i]) != at(locked[i - 1])) continue;
    if (next.empty()) {
      next.resize(mesh.vertexCount());
      for (uint32_t v = 0; v < next.size(); ++v) next[v] = v;
    }
    std::swap(next[locked[i]], next[locked[i - 1]]);  // splice locked[i] into its predecessor's cycle
  }
  return next;
}

}  // namespace lodkit::detail
