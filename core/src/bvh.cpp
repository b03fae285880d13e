#include "bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace lodkit::detail {

namespace {

// Build parameters. Sixteen bins find splits within a few percent of the full sweep (Wald 2007, "On
// fast construction of SAH-based bounding volume hierarchies"); leaves of up to 8 triangles let the SAH
// keep small clusters together when splitting them would not pay.
constexpr int kBinCount = 16;
constexpr uint32_t kMaxLeafSize = 8;
constexpr uint32_t kAlwaysLeafSize = 2;
constexpr uint32_t kSahDepthLimit = 40;
// Nearest-first traversal pushes at most one node per level: depth ≤ 40 SAH levels + 32 halvings.
constexpr int kBvhStackSize = 80;

struct Box {
  float lo[3] = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                 std::numeric_limits<float>::infinity()};
  float hi[3] = {-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                 -std::numeric_limits<float>::infinity()};

  void grow(const float* low, const float* high) {
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::min(lo[axis], low[axis]);
      hi[axis] = std::max(hi[axis], high[axis]);
    }
  }
  void grow(const Box& other) { grow(other.lo, other.hi); }
  // Half the surface area: the SAH only compares ratios, so the factor 2 cancels.
  double halfArea() const {
    if (!(lo[0] <= hi[0])) return 0.0;
    const double dx = static_cast<double>(hi[0]) - lo[0];
    const double dy = static_cast<double>(hi[1]) - lo[1];
    const double dz = static_cast<double>(hi[2]) - lo[2];
    return dx * dy + dy * dz + dz * dx;
  }
};

struct BuildTask {
  uint32_t node;
  uint32_t begin;
  uint32_t end;
  uint32_t depth;
};

struct Split {
  int axis = -1;
  int bin = 0;  // triangles whose centroid falls in bins < bin go left
  double cost = std::numeric_limits<double>::infinity();
};

// What the build knows of a triangle. Records move with the partition, so every pass over a node reads
// memory front to back instead of chasing face indices.
struct BuildPrimitive {
  float lo[3];
  float hi[3];
  float centroid[3];
  uint32_t face;
};

int binOf(float coordinate, float low, double binScale) {
  const int bin = static_cast<int>((static_cast<double>(coordinate) - low) * binScale);
  return std::min(std::max(bin, 0), kBinCount - 1);
}

// The cheapest SAH split of [begin, end) along the longest axis of the centroid box. Binning one
// axis instead of three costs a few percent of query speed and saves two thirds of the build
// (Wald 2007, section 3.2, makes the same choice).
Split findSahSplit(const std::vector<BuildPrimitive>& primitives, uint32_t begin, uint32_t end,
                   const Box& centroidBox) {
  Split best;
  int axis = 0;
  double extent = -1.0;
  for (int candidate = 0; candidate < 3; ++candidate) {
    const double candidateExtent = static_cast<double>(centroidBox.hi[candidate]) - centroidBox.lo[candidate];
    if (candidateExtent > extent) {
      axis = candidate;
      extent = candidateExtent;
    }
  }
  if (!(extent > 0.0)) return best;
  const float low = centroidBox.lo[axis];
  const double binScale = kBinCount / extent;
  Box binBox[kBinCount];
  uint32_t binCount[kBinCount] = {};
  for (uint32_t i = begin; i < end; ++i) {
    const BuildPrimitive& primitive = primitives[i];
    const int bin = binOf(primitive.centroid[axis], low, binScale);
    binBox[bin].grow(primitive.lo, primitive.hi);
    ++binCount[bin];
  }

  // Sweep from the right to get the cost of every right side, then from the left.
  double rightCost[kBinCount];
  Box right;
  uint32_t rightCount = 0;
  for (int bin = kBinCount - 1; bin > 0; --bin) {
    right.grow(binBox[bin]);
    rightCount += binCount[bin];
    rightCost[bin] = right.halfArea() * rightCount;
  }
  Box left;
  uint32_t leftCount = 0;
  for (int bin = 1; bin < kBinCount; ++bin) {
    left.grow(binBox[bin - 1]);
    leftCount += binCount[bin - 1];
    if (leftCount == 0 || leftCount == end - begin) continue;
    const double cost = left.halfArea() * leftCount + rightCost[bin];
    if (cost < best.cost) {
      best.axis = axis;
      best.bin = bin;
      best.cost = cost;
    }
  }
  return best;
}

// Moves the triangles of the split's left side to the front of [begin, end); returns the boundary.
uint32_t partitionBySplit(std::vector<BuildPrimitive>* primitives, uint32_t begin, uint32_t end,
                          const Box& centroidBox, const Split& split) {
  const float low = centroidBox.lo[split.axis];
  const double binScale = kBinCount / (static_cast<double>(centroidBox.hi[split.axis]) - low);
  uint32_t i = begin;
  uint32_t j = end;
  while (i < j) {
    if (binOf((*primitives)[i].centroid[split.axis], low, binScale) < split.bin) {
      ++i;
    } else {
      std::swap((*primitives)[i], (*primitives)[--j]);
    }
  }
  return i;
}

double squaredDistanceToBox(const BvhNode& node, const double query[3]) {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double below = static_cast<double>(node.boundsMin[axis]) - query[axis];
    const double above = query[axis] - static_cast<double>(node.boundsMax[axis]);
    const double gap = std::max(std::max(below, above), 0.0);
    sum += gap * gap;
  }
  return sum;
}

double dot(const double* u, const double* v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

void subtract(const double* u, const double* v, double* out) {
  for (int axis = 0; axis < 3; ++axis) out[axis] = u[axis] - v[axis];
}

// Parameter in [0, 1] of the closest point to p on segment from + t·(to − from); 0 for a point segment.
double closestParameterOnSegment(const double p[3], const double from[3], const double to[3]) {
  double direction[3], offset[3];
  subtract(to, from, direction);
  subtract(p, from, offset);
  const double length2 = dot(direction, direction);
  if (!(length2 > 0.0)) return 0.0;
  return std::min(std::max(dot(offset, direction) / length2, 0.0), 1.0);
}

void closestPointOnDegenerateTriangle(const double p[3], const double a[3], const double b[3],
                                      const double c[3], double point[3], double barycentric[3]) {
  const double* corners[3] = {a, b, c};
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int edge = 0; edge < 3; ++edge) {
    const int from = edge;
    const int to = (edge + 1) % 3;
    const double t = closestParameterOnSegment(p, corners[from], corners[to]);
    double candidate[3], offset[3];
    for (int axis = 0; axis < 3; ++axis)
      candidate[axis] = corners[from][axis] + t * (corners[to][axis] - corners[from][axis]);
    subtract(p, candidate, offset);
    const double distance = dot(offset, offset);
    if (distance < bestDistance) {
      bestDistance = distance;
      for (int axis = 0; axis < 3; ++axis) point[axis] = candidate[axis];
      barycentric[0] = barycentric[1] = barycentric[2] = 0.0;
      barycentric[from] = 1.0 - t;
      barycentric[to] = t;
    }
  }
}

void setPoint(const double a[3], const double ab[3], const double ac[3], double v, double w, double point[3],
              double barycentric[3]) {
  for (int axis = 0; axis < 3; ++axis) point[axis] = a[axis] + v * ab[axis] + w * ac[axis];
  barycentric[0] = 1.0 - v - w;
  barycentric[1] = v;
  barycentric[2] = w;
}

void setCorner(const double corner[3], int which, double point[3], double barycentric[3]) {
  for (int axis = 0; axis < 3; ++axis) point[axis] = corner[axis];
  barycentric[0] = barycentric[1] = barycentric[2] = 0.0;
  barycentric[which] = 1.0;
}

}  // namespace

void closestPointOnTriangle(const double p[3], const double a[3], const double b[3], const double c[3],
                            double point[3], double barycentric[3]) {
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  subtract(b, a, ab);
  subtract(c, a, ac);
  subtract(p, a, ap);
  // Every denominator below is a squared edge length or |ab × ac|² in exact arithmetic; if rounding
  // (or a degenerate triangle) makes one non-positive, the edges give the answer instead.
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return setCorner(a, 0, point, barycentric);

  subtract(p, b, bp);
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return setCorner(b, 1, point, barycentric);

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    if (!(d1 - d3 > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c, point, barycentric);
    return setPoint(a, ab, ac, d1 / (d1 - d3), 0.0, point, barycentric);
  }

  subtract(p, c, cp);
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return setCorner(c, 2, point, barycentric);

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    if (!(d2 - d6 > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c, point, barycentric);
    return setPoint(a, ab, ac, 0.0, d2 / (d2 - d6), point, barycentric);
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double denominator = (d4 - d3) + (d5 - d6);
    if (!(denominator > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c, point, barycentric);
    const double w = (d4 - d3) / denominator;
    for (int axis = 0; axis < 3; ++axis) point[axis] = b[axis] + w * (c[axis] - b[axis]);
    barycentric[0] = 0.0;
    barycentric[1] = 1.0 - w;
    barycentric[2] = w;
    return;
  }

  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c, point, barycentric);
  setPoint(a, ab, ac, vb / sum, vc / sum, point, barycentric);
}

void buildTriangleBvh(const float* positions, const uint32_t* indices, size_t faceCount, TriangleBvh* bvh) {
  bvh->nodes.clear();
  bvh->slotCorners.clear();
  bvh->slotFace.clear();
  if (faceCount == 0) return;

  std::vector<BuildPrimitive> primitives(faceCount);
  for (size_t face = 0; face < faceCount; ++face) {
    BuildPrimitive& primitive = primitives[face];
    primitive.face = static_cast<uint32_t>(face);
    for (int axis = 0; axis < 3; ++axis) {
      const float x = positions[3 * static_cast<size_t>(indices[3 * face]) + axis];
      const float y = positions[3 * static_cast<size_t>(indices[3 * face + 1]) + axis];
      const float z = positions[3 * static_cast<size_t>(indices[3 * face + 2]) + axis];
      primitive.lo[axis] = std::min(x, std::min(y, z));
      primitive.hi[axis] = std::max(x, std::max(y, z));
      primitive.centroid[axis] = static_cast<float>((static_cast<double>(x) + y + z) / 3.0);
    }
  }

  // Leaves hold two or more triangles unless a split leaves one, so about faceCount nodes suffice; the
  // worst case (single-triangle leaves, 2·faceCount − 1 nodes) grows the vector once.
  bvh->nodes.reserve(faceCount);
  bvh->nodes.emplace_back();
  std::vector<BuildTask> tasks;
  tasks.push_back({0, 0, static_cast<uint32_t>(faceCount), 0});
  while (!tasks.empty()) {
    const BuildTask task = tasks.back();
    tasks.pop_back();

    Box bounds, centroidBox;
    for (uint32_t i = task.begin; i < task.end; ++i) {
      bounds.grow(primitives[i].lo, primitives[i].hi);
      centroidBox.grow(primitives[i].centroid, primitives[i].centroid);
    }
    BvhNode& node = bvh->nodes[task.node];
    for (int axis = 0; axis < 3; ++axis) {
      node.boundsMin[axis] = bounds.lo[axis];
      node.boundsMax[axis] = bounds.hi[axis];
    }

    const uint32_t count = task.end - task.begin;
    uint32_t middle = task.begin;
    if (count > kAlwaysLeafSize && task.depth < kSahDepthLimit && bounds.halfArea() > 0.0) {
      const Split split = findSahSplit(primitives, task.begin, task.end, centroidBox);
      // SAH with unit traversal and intersection costs: splitting costs 1 + Σ area_side/area × count_side.
      const double splitCost =
          split.axis < 0 ? std::numeric_limits<double>::infinity() : 1.0 + split.cost / bounds.halfArea();
      if (count <= kMaxLeafSize && splitCost >= count) {
        middle = task.begin;
      } else if (split.axis >= 0) {
        middle = partitionBySplit(&primitives, task.begin, task.end, centroidBox, split);
      } else {
        middle = task.begin + count / 2;
      }
    } else if (count > kMaxLeafSize) {
      middle = task.begin + count / 2;
    }

    if (middle == task.begin) {
      node.first = task.begin;
      node.count = count;
      continue;
    }
    const uint32_t firstChild = static_cast<uint32_t>(bvh->nodes.size());
    node.first = firstChild;
    node.count = 0;
    bvh->nodes.emplace_back();
    bvh->nodes.emplace_back();
    tasks.push_back({firstChild + 1, middle, task.end, task.depth + 1});
    tasks.push_back({firstChild, task.begin, middle, task.depth + 1});
  }

  // The build records go before the corners come: the two never coexist (peak memory).
  bvh->slotFace.resize(faceCount);
  for (size_t slot = 0; slot < faceCount; ++slot) bvh->slotFace[slot] = primitives[slot].face;
  std::vector<BuildPrimitive>().swap(primitives);
  bvh->slotCorners.resize(9 * faceCount);
  for (size_t slot = 0; slot < faceCount; ++slot) {
    const uint32_t face = bvh->slotFace[slot];
    for (int corner = 0; corner < 3; ++corner)
      for (int axis = 0; axis < 3; ++axis)
        bvh->slotCorners[9 * slot + 3 * corner + axis] =
            positions[3 * static_cast<size_t>(indices[3 * static_cast<size_t>(face) + corner]) + axis];
  }
}

namespace {

void testSlot(const TriangleBvh& bvh, const double query[3], uint32_t slot, ClosestPoint* best) {
  const float* corners = &bvh.slotCorners[9 * static_cast<size_t>(slot)];
  double a[3], b[3], c[3];
  for (int axis = 0; axis < 3; ++axis) {
    a[axis] = corners[axis];
    b[axis] = corners[3 + axis];
    c[axis] = corners[6 + axis];
  }
  double point[3], barycentric[3], offset[3];
  closestPointOnTriangle(query, a, b, c, point, barycentric);
  ++best->tests;
  subtract(query, point, offset);
  const double distance = dot(offset, offset);
  if (distance < best->squaredDistance) {
    best->squaredDistance = distance;
    for (int axis = 0; axis < 3; ++axis) {
      best->point[axis] = point[axis];
      best->barycentric[axis] = barycentric[axis];
    }
    best->slot = slot;
    best->face = bvh.slotFace[slot];
  }
}

}  // namespace

ClosestPoint findClosestPoint(const TriangleBvh& bvh, const double query[3], uint32_t hintSlot) {
  ClosestPoint best;
  best.squaredDistance = std::numeric_limits<double>::infinity();
  testSlot(bvh, query, hintSlot < bvh.slotFace.size() ? hintSlot : 0, &best);

  struct Pending {
    uint32_t node;
    double squaredDistance;
  };
  Pending stack[kBvhStackSize];
  int stackSize = 0;
  uint32_t current = 0;
  if (!(squaredDistanceToBox(bvh.nodes[0], query) < best.squaredDistance)) return best;
  for (;;) {
    const BvhNode& node = bvh.nodes[current];
    if (node.count > 0) {
      for (uint32_t slot = node.first; slot < node.first + node.count; ++slot)
        testSlot(bvh, query, slot, &best);
    } else {
      uint32_t nearChild = node.first;
      uint32_t farChild = node.first + 1;
      double nearDistance = squaredDistanceToBox(bvh.nodes[nearChild], query);
      double farDistance = squaredDistanceToBox(bvh.nodes[farChild], query);
      if (farDistance < nearDistance) {
        std::swap(nearChild, farChild);
        std::swap(nearDistance, farDistance);
      }
      if (nearDistance < best.squaredDistance) {
        if (farDistance < best.squaredDistance) stack[stackSize++] = {farChild, farDistance};
        current = nearChild;
        continue;
      }
    }
    // Resume at the most recently postponed node that can still hold something closer.
    bool resumed = false;
    while (stackSize > 0) {
      const Pending pending = stack[--stackSize];
      if (pending.squaredDistance < best.squaredDistance) {
        current = pending.node;
        resumed = true;
        break;
      }
    }
    if (!resumed) return best;
  }
}

}  // namespace lodkit::detail
