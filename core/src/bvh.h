// bvh.h — a bounding-volume hierarchy over triangles for closest-point queries.
// Internal to lodkit_core (used by the error measure, measure.cpp).
//
// Flat arrays, built once: nodes in one vector (the two children of an interior node are adjacent),
// triangle corners copied into leaf order so a leaf's triangles are contiguous in memory. Queries
// traverse iteratively with a fixed stack, nearer child first, pruning every box farther than the best
// triangle found so far. Build and query are deterministic: no hashing, no sort whose order of equal
// elements is unspecified, ties in distance go to the triangle found first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lodkit::detail {

struct BvhNode {
  float boundsMin[3] = {0.0f, 0.0f, 0.0f};
  uint32_t first = 0;  // interior: index of the first child (the second is first + 1); leaf: first slot
  float boundsMax[3] = {0.0f, 0.0f, 0.0f};
  uint32_t count = 0;  // triangles in a leaf; 0 marks an interior node
};

struct TriangleBvh {
  std::vector<BvhNode> nodes;      // nodes[0] is the root
  std::vector<float> slotCorners;  // per slot (leaf order): 9 floats, corners 0, 1, 2 of its face
  std::vector<uint32_t> slotFace;  // per slot: the face index in the input
};

// Builds the hierarchy over faceCount triangles (indices[3f..3f+2] into xyz-packed positions; the
// caller has checked the indices). Splits by the surface-area heuristic over 16 centroid bins along
// the longest centroid axis; leaves hold at most 8 triangles. From a depth of 40 on, or when centroids
// cannot be separated, a node is halved by count instead, which bounds the depth by 40 + 32 (the
// traversal stack, kBvhStackSize in bvh.cpp, holds 80). Memory: 36 + 4 bytes per triangle plus 32
// bytes per node (about 1.2 nodes per triangle on scanned meshes, at most 2), and 40 bytes per
// triangle while building.
void buildTriangleBvh(const float* positions, const uint32_t* indices, size_t faceCount, TriangleBvh* bvh);

struct ClosestPoint {
  double point[3] = {0.0, 0.0, 0.0};
  double barycentric[3] = {0.0, 0.0, 0.0};  // weights of the face's corners 0, 1, 2
  double squaredDistance = 0.0;
  uint32_t face = 0;
  uint32_t slot = 0;  // leaf-order slot of the face; a good hint for a nearby query
  uint32_t tests = 0; // triangles the query tested: its cost
};

// The closest point to `query` on any triangle of the hierarchy. `hintSlot` names a triangle tested
// first so that its distance bounds the traversal from the start (pass the previous result's slot for
// spatially coherent queries, or 0); it changes which of several equidistant triangles is reported,
// never the distance. Precondition: the hierarchy has at least one triangle.
ClosestPoint findClosestPoint(const TriangleBvh& bvh, const double query[3], uint32_t hintSlot);

// Closest point to p on triangle (a, b, c) by Voronoi regions (Ericson, "Real-Time Collision
// Detection", 2005, section 5.1.5): vertex regions, then edge regions, then the face interior, each
// test a sign of a dot product. Degenerate triangles (collinear or coincident corners) fall back to
// the nearest of the three edges. Writes the point and its barycentric weights of a, b, c.
void closestPointOnTriangle(const double p[3], const double a[3], const double b[3], const double c[3],
                            double point[3], double barycentric[3]);

}  // namespace lodkit::detail
