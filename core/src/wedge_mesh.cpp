// Building the wedge mesh from an indexed triangle list, and converting back.
//
// Stages: validate → weld positions into vertices → merge identical corners into wedges → drop
// degenerate faces → number vertices and wedges by first use. Every grouping step sorts keys (radix
// sort, linear whatever the input) or indexes arrays by them rather than hashing them, so the numbering
// never depends on addresses or hash seeds (determinism, issue 2 item 8) and no crafted input makes it
// quadratic.
#include "lodkit/wedge_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>

#include "radix_sort.h"

namespace lodkit {
namespace {

constexpr uint32_t kUnused = 0xffffffffu;

// Bit pattern of a float with -0 folded onto +0, so the two weld together.
uint32_t canonicalBits(float value) {
  if (value == 0.0f) value = 0.0f;
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

Status validate(const IndexedMeshView& in) {
  const uint32_t m = in.schema.totalWidth();
  for (size_t g = 0; g < in.schema.groups.size(); ++g) {
    const uint32_t width = in.schema.groups[g].width;
    if (width == 0 || width > 16)
      return Status::failure(
          StatusCode::InvalidArgument,
          "schema.groups[" + std::to_string(g) + "].width = " + std::to_string(width) + " (must be 1..16)");
  }
  if (in.indexCount % 3 != 0)
    return Status::failure(StatusCode::SizeMismatch,
                           "indexCount = " + std::to_string(in.indexCount) + " is not a multiple of 3");
  if (in.vertexCount > 0 && !in.positions)
    return Status::failure(StatusCode::InvalidArgument, "positions is null but vertexCount > 0");
  if (in.indexCount > 0 && !in.indices)
    return Status::failure(StatusCode::InvalidArgument, "indices is null but indexCount > 0");
  if (m > 0 && in.vertexCount > 0 && !in.attributes)
    return Status::failure(StatusCode::InvalidArgument, "attributes is null but the schema has " +
                                                            std::to_string(m) + " floats per vertex");
  if (in.vertexCount >= kUnused)
    return Status::failure(StatusCode::InvalidArgument, "more than 2^32 - 2 vertices");
  for (size_t i = 0; i < in.indexCount; ++i) {
    if (in.indices[i] >= in.vertexCount)
      return Status::failure(StatusCode::IndexOutOfRange,
                             "indices[" + std::to_string(i) + "] = " + std::to_string(in.indices[i]) +
                                 " but there are " + std::to_string(in.vertexCount) + " vertices");
  }
  for (size_t i = 0; i < in.vertexCount * 3; ++i) {
    if (!std::isfinite(in.positions[i]))
      return Status::failure(StatusCode::NonFinite,
                             "positions[" + std::to_string(i / 3) + "]." + "xyz"[i % 3] + " is not finite");
  }
  for (size_t i = 0; i < in.vertexCount * m; ++i) {
    if (!std::isfinite(in.attributes[i]))
      return Status::failure(StatusCode::NonFinite, "attributes of vertex " + std::to_string(i / m) +
                                                        ", float " + std::to_string(i % m) +
                                                        " is not finite");
  }
  return Status::success();
}

// Welded vertex id per input vertex (ids are cluster representatives: the lowest input index).
std::vector<uint32_t> weldPositions(const IndexedMeshView& in, double epsilon) {
  const size_t n = in.vertexCount;
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::vector<uint32_t> representative(n);
  if (epsilon <= 0.0) {
    auto key = [&](uint32_t v, uint32_t axis) { return canonicalBits(in.positions[3 * size_t(v) + axis]); };
    detail::radixSort(order, 3, key);
    for (size_t i = 0; i < n;) {
      size_t j = i + 1;
      while (j < n && key(order[i], 0) == key(order[j], 0) && key(order[i], 1) == key(order[j], 1) &&
             key(order[i], 2) == key(order[j], 2))
        ++j;
      for (size_t k = i; k < j; ++k) representative[order[k]] = order[i];  // order[i] is the lowest index
      i = j;
    }
    return representative;
  }
  // Epsilon welding: cells of size epsilon; a vertex joins the lowest-indexed earlier representative
  // within epsilon (per axis) found in its own or a neighbouring cell, else founds a cluster.
  auto cellOf = [&](uint32_t v, int axis) {
    return static_cast<int64_t>(std::floor(static_cast<double>(in.positions[3 * v + axis]) / epsilon));
  };
  struct CellEntry {
    int64_t x, y, z;
    uint32_t vertex;
  };
  std::vector<CellEntry> cells(n);
  for (uint32_t v = 0; v < n; ++v) cells[v] = {cellOf(v, 0), cellOf(v, 1), cellOf(v, 2), v};
  auto less = [](const CellEntry& a, const CellEntry& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    if (a.z != b.z) return a.z < b.z;
    return a.vertex < b.vertex;
  };
  std::sort(cells.begin(), cells.end(), less);
  for (uint32_t v = 0; v < n; ++v) {
    representative[v] = v;
    const int64_t cx = cellOf(v, 0), cy = cellOf(v, 1), cz = cellOf(v, 2);
    uint32_t best = v;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          CellEntry probe{cx + dx, cy + dy, cz + dz, 0};
          for (auto it = std::lower_bound(cells.begin(), cells.end(), probe, less);
               it != cells.end() && it->x == probe.x && it->y == probe.y && it->z == probe.z &&
               it->vertex < v;
               ++it) {
            const uint32_t u = it->vertex;
            if (representative[u] != u) continue;
            bool close = true;
            for (int axis = 0; axis < 3; ++axis)
              close = close && std::fabs(static_cast<double>(in.positions[3 * u + axis]) -
                                         in.positions[3 * v + axis]) <= epsilon;
            if (close && u < best) best = u;
          }
        }
    representative[v] = best;
  }
  return representative;
}

// Attribute class per input vertex: input vertices of one welded vertex with bitwise-equal attributes
// share a class, named by its lowest input index.
std::vector<uint32_t> classifyAttributes(const IndexedMeshView& in, const std::vector<uint32_t>& welded) {
  const uint32_t m = in.schema.totalWidth();
  const size_t n = in.vertexCount;
  if (m == 0) return welded;  // one class per welded vertex, named by its representative (its lowest)
  // An input vertex alone at its position is its own class: only the members of larger welds are sorted.
  std::vector<uint32_t> weldSize(n, 0), cls(n), order;
  for (size_t v = 0; v < n; ++v) ++weldSize[welded[v]];
  for (uint32_t v = 0; v < n; ++v) {
    cls[v] = v;
    if (weldSize[welded[v]] > 1) order.push_back(v);
  }
  auto compare = [&](uint32_t a, uint32_t b) {
    if (welded[a] != welded[b]) return welded[a] < welded[b] ? -1 : 1;
    for (uint32_t j = 0; j < m; ++j) {
      const uint32_t ka = canonicalBits(in.attributes[size_t(a) * m + j]);
      const uint32_t kb = canonicalBits(in.attributes[size_t(b) * m + j]);
      if (ka != kb) return ka < kb ? -1 : 1;
    }
    return 0;
  };
  detail::radixSort(order, 1 + m, [&](uint32_t v, uint32_t k) {
    return k == 0 ? welded[v] : canonicalBits(in.attributes[size_t(v) * m + k - 1]);
  });
  for (size_t i = 0; i < order.size();) {
    size_t j = i + 1;
    while (j < order.size() && compare(order[i], order[j]) == 0) ++j;
    for (size_t k = i; k < j; ++k) cls[order[k]] = order[i];
    i = j;
  }
  return cls;
}

bool hasZeroArea(const float* positions, uint32_t a, uint32_t b, uint32_t c) {
  double e1[3], e2[3];
  for (int k = 0; k < 3; ++k) {
    e1[k] = double(positions[3 * b + k]) - positions[3 * a + k];
    e2[k] = double(positions[3 * c + k]) - positions[3 * a + k];
  }
  const double nx = e1[1] * e2[2] - e1[2] * e2[1];
  const double ny = e1[2] * e2[0] - e1[0] * e2[2];
  const double nz = e1[0] * e2[1] - e1[1] * e2[0];
  return nx == 0.0 && ny == 0.0 && nz == 0.0;
}

}  // namespace

Status buildWedgeMesh(const IndexedMeshView& in, const WeldOptions& weld, WedgeMesh* mesh,
                      BuildReport* report) {
  if (!mesh) return Status::failure(StatusCode::InvalidArgument, "mesh (the output) is null");
  *mesh = WedgeMesh{};
  Status status = validate(in);
  if (!status.ok()) return status;

  const uint32_t m = in.schema.totalWidth();
  const std::vector<uint32_t> welded = weldPositions(in, weld.epsilon);
  const std::vector<uint32_t> attributeClass = classifyAttributes(in, welded);

  // Keep faces whose three corners lie on three distinct welded vertices and span a non-zero area.
  const size_t inputFaces = in.indexCount / 3;
  std::vector<uint32_t> keptFaces;
  keptFaces.reserve(inputFaces);
  for (size_t f = 0; f < inputFaces; ++f) {
    const uint32_t* tri = in.indices + 3 * f;
    const uint32_t a = welded[tri[0]], b = welded[tri[1]], c = welded[tri[2]];
    if (a == b || b == c || a == c) continue;
    if (hasZeroArea(in.positions, a, b, c)) continue;
    keptFaces.push_back(uint32_t(f));
  }

  // A wedge is a distinct (attribute class, material) pair among the kept corners. Sort the pairs, then
  // number wedges and vertices by first use so the layout follows the face order.
  const size_t corners = keptFaces.size() * 3;
  std::vector<uint32_t> cornerClass(corners), cornerMaterial(corners), cornerInput(corners);
  for (size_t i = 0; i < keptFaces.size(); ++i) {
    const uint32_t f = keptFaces[i];
    for (uint32_t k = 0; k < 3; ++k) {
      cornerInput[3 * i + k] = in.indices[3 * size_t(f) + k];
      cornerClass[3 * i + k] = attributeClass[cornerInput[3 * i + k]];
      cornerMaterial[3 * i + k] = in.faceMaterials ? in.faceMaterials[f] : 0u;
    }
  }
  const bool oneMaterial = !in.faceMaterials || std::all_of(keptFaces.begin(), keptFaces.end(), [&](uint32_t f) {
    return in.faceMaterials[f] == in.faceMaterials[keptFaces[0]];
  });
  std::vector<uint32_t> cornerGroup(corners);
  std::vector<uint32_t> groupSource;  // per group: the lowest input vertex its corners use
  if (oneMaterial) {  // a group is an attribute class, named by it: nothing to sort
    groupSource.assign(in.vertexCount, kUnused);
    for (size_t c = 0; c < corners; ++c) {
      cornerGroup[c] = cornerClass[c];
      groupSource[cornerClass[c]] = std::min(groupSource[cornerClass[c]], cornerInput[c]);
    }
  } else {
    std::vector<uint32_t> order(corners);
    std::iota(order.begin(), order.end(), 0u);
    detail::radixSort(order, 2,
                      [&](uint32_t c, uint32_t k) { return k == 0 ? cornerClass[c] : cornerMaterial[c]; });
    for (size_t i = 0; i < corners; ++i) {
      const uint32_t c = order[i], inputVertex = cornerInput[c];
      if (i == 0 || cornerClass[c] != cornerClass[order[i - 1]] || cornerMaterial[c] != cornerMaterial[order[i - 1]])
        groupSource.push_back(inputVertex);
      groupSource.back() = std::min(groupSource.back(), inputVertex);
      cornerGroup[c] = uint32_t(groupSource.size() - 1);
    }
  }

  std::vector<uint32_t> groupWedge(groupSource.size(), kUnused);
  std::vector<uint32_t> vertexId(in.vertexCount, kUnused);
  mesh->schema = in.schema;
  // At most one wedge (and vertex) per input vertex: room for them up front, no regrowing.
  const size_t most = std::min(in.vertexCount, corners);
  mesh->positions.reserve(3 * most);
  mesh->vertexLocked.reserve(most);
  mesh->wedgeVertex.reserve(most);
  mesh->wedgeSource.reserve(most);
  mesh->wedgeAttributes.reserve(most * m);
  mesh->cornerWedge.resize(corners);
  mesh->faceMaterial.resize(keptFaces.size());
  for (size_t corner = 0; corner < corners; ++corner) {
    const uint32_t group = cornerGroup[corner];
    if (groupWedge[group] == kUnused) {
      const uint32_t source = groupSource[group];
      const uint32_t weldedVertex = welded[source];
      if (vertexId[weldedVertex] == kUnused) {
        vertexId[weldedVertex] = uint32_t(mesh->vertexLocked.size());
        for (int k = 0; k < 3; ++k) mesh->positions.push_back(in.positions[3 * size_t(weldedVertex) + k]);
        mesh->vertexLocked.push_back(0);
      }
      groupWedge[group] = uint32_t(mesh->wedgeVertex.size());
      mesh->wedgeVertex.push_back(vertexId[weldedVertex]);
      mesh->wedgeSource.push_back(source);
      for (uint32_t j = 0; j < m; ++j) mesh->wedgeAttributes.push_back(in.attributes[size_t(source) * m + j]);
    }
    mesh->cornerWedge[corner] = groupWedge[group];
  }
  for (size_t i = 0; i < keptFaces.size(); ++i)
    mesh->faceMaterial[i] = in.faceMaterials ? in.faceMaterials[keptFaces[i]] : 0u;
  if (in.vertexLocked) {
    for (size_t v = 0; v < in.vertexCount; ++v)
      if (in.vertexLocked[v] && vertexId[welded[v]] != kUnused) mesh->vertexLocked[vertexId[welded[v]]] = 1;
  }

  if (report) {
    report->inputVertices = in.vertexCount;
    report->vertices = mesh->vertexCount();
    report->wedges = mesh->wedgeCount();
    report->faces = mesh->faceCount();
    report->degenerateFaces = inputFaces - keptFaces.size();
  }
  return Status::success();
}

IndexedMeshView viewOf(const IndexedMesh& mesh) {
  IndexedMeshView view;
  view.positions = mesh.positions.data();
  view.attributes = mesh.attributes.empty() ? nullptr : mesh.attributes.data();
  view.vertexCount = mesh.vertexCount();
  view.indices = mesh.indices.data();
  view.indexCount = mesh.indices.size();
  view.faceMaterials = mesh.faceMaterials.empty() ? nullptr : mesh.faceMaterials.data();
  view.schema = mesh.schema;
  return view;
}

void toIndexedMesh(const WedgeMesh& mesh, IndexedMesh* out) {
  const uint32_t m = mesh.attributeWidth();
  *out = IndexedMesh{};
  out->schema = mesh.schema;
  std::vector<uint32_t> outputVertex(mesh.wedgeCount(), kUnused);
  out->indices.reserve(mesh.cornerWedge.size());
  for (size_t corner = 0; corner < mesh.cornerWedge.size(); ++corner) {
    // A flipped face's last two corners go back to the input's order.
    const size_t k = corner % 3, face = corner / 3;
    const bool flipped = !mesh.faceFlipped.empty() && mesh.faceFlipped[face] && k > 0;
    const uint32_t wedge = mesh.cornerWedge[flipped ? 3 * face + 3 - k : corner];
    if (outputVertex[wedge] == kUnused) {
      outputVertex[wedge] = uint32_t(out->sourceVertex.size());
      const uint32_t v = mesh.wedgeVertex[wedge];
      for (int k = 0; k < 3; ++k) out->positions.push_back(float(mesh.positions[3 * size_t(v) + k]));
      for (uint32_t j = 0; j < m; ++j) out->attributes.push_back(mesh.wedgeAttributes[size_t(wedge) * m + j]);
      out->sourceVertex.push_back(mesh.wedgeSource[wedge]);
    }
    out->indices.push_back(outputVertex[wedge]);
  }
  out->faceMaterials = mesh.faceMaterial;
}

}  // namespace lodkit
