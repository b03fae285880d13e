// closest_point.mjs — closest point on a triangle mesh: a bounding-volume hierarchy over the triangles and
// the exact point–triangle distance. Plain JS on typed arrays (no three.js) so it runs in a worker and in
// node's test runner. Used by the demo's error heat map (distance_worker.mjs).

const LEAF_SIZE = 4;
const MAX_SPATIAL_DEPTH = 48;

// Squared distance from point p = (px, py, pz) to triangle (a, b, c), each vertex given as three numbers
// at offsets ia, ib, ic of positions. Ericson, "Real-Time Collision Detection", section 5.1.5: find the
// Voronoi region of the triangle (three vertex regions, three edge regions, the face) that contains p
// from the signs of the barycentric-like dot products d1..d6 and the signed areas va, vb, vc, then
// project onto that feature. Degenerate triangles fall through to an edge or a vertex, never divide by 0
// (the denominators are sums of terms already known to be positive in the region).
export function pointTriangleDistanceSquared(px, py, pz, positions, ia, ib, ic) {
  const ax = positions[ia], ay = positions[ia + 1], az = positions[ia + 2];
  const abx = positions[ib] - ax, aby = positions[ib + 1] - ay, abz = positions[ib + 2] - az;
  const acx = positions[ic] - ax, acy = positions[ic + 1] - ay, acz = positions[ic + 2] - az;
  const apx = px - ax, apy = py - ay, apz = pz - az;
  const d1 = abx * apx + aby * apy + abz * apz;
  const d2 = acx * apx + acy * apy + acz * apz;
  let qx, qy, qz;
  if (d1 <= 0 && d2 <= 0) {
    qx = ax; qy = ay; qz = az; // vertex region A
  } else {
    const bpx = px - positions[ib], bpy = py - positions[ib + 1], bpz = pz - positions[ib + 2];
    const d3 = abx * bpx + aby * bpy + abz * bpz;
    const d4 = acx * bpx + acy * bpy + acz * bpz;
    const cpx = px - positions[ic], cpy = py - positions[ic + 1], cpz = pz - positions[ic + 2];
    const d5 = abx * cpx + aby * cpy + abz * cpz;
    const d6 = acx * cpx + acy * cpy + acz * cpz;
    const vc = d1 * d4 - d3 * d2;
    const vb = d5 * d2 - d1 * d6;
    const va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) {
      qx = positions[ib]; qy = positions[ib + 1]; qz = positions[ib + 2]; // vertex region B
    } else if (d6 >= 0 && d5 <= d6) {
      qx = positions[ic]; qy = positions[ic + 1]; qz = positions[ic + 2]; // vertex region C
    } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
      const v = d1 / (d1 - d3); // edge AB
      qx = ax + v * abx; qy = ay + v * aby; qz = az + v * abz;
    } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
      const w = d2 / (d2 - d6); // edge AC
      qx = ax + w * acx; qy = ay + w * acy; qz = az + w * acz;
    } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
      const w = (d4 - d3) / (d4 - d3 + (d5 - d6)); // edge BC
      qx = positions[ib] + w * (positions[ic] - positions[ib]);
      qy = positions[ib + 1] + w * (positions[ic + 1] - positions[ib + 1]);
      qz = positions[ib + 2] + w * (positions[ic + 2] - positions[ib + 2]);
    } else {
      const denom = 1 / (va + vb + vc); // face interior: barycentric (u, v, w) = (va, vb, vc) / sum
      const v = vb * denom, w = vc * denom;
      qx = ax + abx * v + acx * w; qy = ay + aby * v + acy * w; qz = az + abz * v + acz * w;
    }
  }
  const dx = px - qx, dy = py - qy, dz = pz - qz;
  return dx * dx + dy * dy + dz * dz;
}

// Builds a BVH over the triangles of (indices, positions). Splits each node at the spatial midpoint of its
// triangle centroids along the longest axis (O(n log n), deterministic: in-place partition, no sorting by
// address or hash); when every centroid lands on one side the range is halved instead, which bounds the
// depth. Returns { nodeBounds: Float32Array(6 per node: min xyz, max xyz), nodeStart, nodeCount
// (Uint32Array: leaves hold triangles order[start .. start+count), inner nodes have count 0 and children
// start and start+1), order: Uint32Array of triangle ids, indices, positions }. The arrays are borrowed,
// not copied: do not modify them while the BVH is in use.
export function buildBvh(indices, positions) {
  const triangleCount = (indices.length / 3) | 0;
  const order = new Uint32Array(triangleCount);
  const centroids = new Float32Array(triangleCount * 3);
  for (let t = 0; t < triangleCount; t++) {
    order[t] = t;
    const a = indices[3 * t] * 3, b = indices[3 * t + 1] * 3, c = indices[3 * t + 2] * 3;
    for (let k = 0; k < 3; k++) centroids[3 * t + k] = (positions[a + k] + positions[b + k] + positions[c + k]) / 3;
  }
  let nodeBounds = new Float32Array(6 * 1024);
  let nodeStart = new Uint32Array(nodeBounds.length / 6);
  let nodeCount = new Uint32Array(nodeBounds.length / 6);
  let nodes = 0;
  const allocateNode = () => {
    if (nodes === nodeStart.length) {
      const grownBounds = new Float32Array(nodeBounds.length * 2);
      grownBounds.set(nodeBounds);
      nodeBounds = grownBounds;
      const grownStart = new Uint32Array(nodeStart.length * 2);
      grownStart.set(nodeStart);
      nodeStart = grownStart;
      const grownCount = new Uint32Array(nodeCount.length * 2);
      grownCount.set(nodeCount);
      nodeCount = grownCount;
    }
    return nodes++;
  };

  // Work list of (node, first, count, depth) instead of recursion: a degenerate model must not overflow
  // the stack. Past MAX_SPATIAL_DEPTH (clustered data, where midpoints keep splitting off a few triangles)
  // the range is halved, so the depth stays below MAX_SPATIAL_DEPTH + log2(n) < the query stack / 2.
  const work = [[allocateNode(), 0, triangleCount, 0]];
  while (work.length > 0) {
    const [node, first, count, depth] = work.pop();
    let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
    let cminX = Infinity, cminY = Infinity, cminZ = Infinity, cmaxX = -Infinity, cmaxY = -Infinity, cmaxZ = -Infinity;
    for (let i = first; i < first + count; i++) {
      const t = order[i];
      for (let corner = 0; corner < 3; corner++) {
        const v = indices[3 * t + corner] * 3;
        const x = positions[v], y = positions[v + 1], z = positions[v + 2];
        if (x < minX) minX = x; if (x > maxX) maxX = x;
        if (y < minY) minY = y; if (y > maxY) maxY = y;
        if (z < minZ) minZ = z; if (z > maxZ) maxZ = z;
      }
      const cx = centroids[3 * t], cy = centroids[3 * t + 1], cz = centroids[3 * t + 2];
      if (cx < cminX) cminX = cx; if (cx > cmaxX) cmaxX = cx;
      if (cy < cminY) cminY = cy; if (cy > cmaxY) cmaxY = cy;
      if (cz < cminZ) cminZ = cz; if (cz > cmaxZ) cmaxZ = cz;
    }
    nodeBounds.set([minX, minY, minZ, maxX, maxY, maxZ], 6 * node);
    if (count <= LEAF_SIZE) {
      nodeStart[node] = first;
      nodeCount[node] = count;
      continue;
    }
    const extents = [cmaxX - cminX, cmaxY - cminY, cmaxZ - cminZ];
    const axis = extents[0] >= extents[1] && extents[0] >= extents[2] ? 0 : extents[1] >= extents[2] ? 1 : 2;
    const split = ([cminX, cminY, cminZ][axis] + [cmaxX, cmaxY, cmaxZ][axis]) / 2;
    let left = first;
    let right = first + count - 1;
    while (left <= right) {
      if (centroids[3 * order[left] + axis] < split) {
        left++;
      } else {
        const swap = order[left];
        order[left] = order[right];
        order[right] = swap;
        right--;
      }
    }
    let leftCount = left - first;
    if (leftCount === 0 || leftCount === count || depth >= MAX_SPATIAL_DEPTH) leftCount = count >> 1;
    const leftChild = allocateNode();
    const rightChild = allocateNode();
    nodeStart[node] = leftChild;
    nodeCount[node] = 0;
    work.push([rightChild, first + leftCount, count - leftCount, depth + 1]);
    work.push([leftChild, first, leftCount, depth + 1]);
  }
  return {
    nodeBounds: nodeBounds.subarray(0, 6 * nodes),
    nodeStart: nodeStart.subarray(0, nodes),
    nodeCount: nodeCount.subarray(0, nodes),
    order,
    indices,
    positions,
    triangleCount,
  };
}

function boxDistanceSquared(bounds, node, px, py, pz) {
  const o = 6 * node;
  const dx = Math.max(bounds[o] - px, 0, px - bounds[o + 3]);
  const dy = Math.max(bounds[o + 1] - py, 0, py - bounds[o + 4]);
  const dz = Math.max(bounds[o + 2] - pz, 0, pz - bounds[o + 5]);
  return dx * dx + dy * dy + dz * dz;
}

// A reusable query: closest(px, py, pz) returns the squared distance to the nearest triangle and sets
// .triangle to its id (the lowest id among exact ties, so results do not depend on traversal details).
// Allocates its traversal stack once; an empty mesh gives Infinity and triangle -1.
export function createClosestPointQuery(bvh) {
  const stack = new Uint32Array(256);
  const query = {
    triangle: -1,
    closest(px, py, pz) {
      query.triangle = -1;
      if (bvh.triangleCount === 0) return Infinity;
      const { nodeBounds, nodeStart, nodeCount, order, indices, positions } = bvh;
      let best = Infinity;
      let bestTriangle = -1;
      let top = 0;
      stack[top++] = 0;
      while (top > 0) {
        const node = stack[--top];
        if (boxDistanceSquared(nodeBounds, node, px, py, pz) > best) continue;
        const count = nodeCount[node];
        if (count > 0) {
          for (let i = nodeStart[node]; i < nodeStart[node] + count; i++) {
            const t = order[i];
            const d = pointTriangleDistanceSquared(
              px, py, pz, positions, indices[3 * t] * 3, indices[3 * t + 1] * 3, indices[3 * t + 2] * 3);
            if (d < best || (d === best && t < bestTriangle)) {
              best = d;
              bestTriangle = t;
            }
          }
        } else {
          // Visit the nearer child first (pushed last) so the bound tightens early.
          const left = nodeStart[node];
          const right = left + 1;
          const leftDistance = boxDistanceSquared(nodeBounds, left, px, py, pz);
          const rightDistance = boxDistanceSquared(nodeBounds, right, px, py, pz);
          if (top + 2 > stack.length) throw new Error('closest_point: BVH deeper than the traversal stack');
          if (leftDistance <= rightDistance) {
            stack[top++] = right;
            stack[top++] = left;
          } else {
            stack[top++] = left;
            stack[top++] = right;
          }
        }
      }
      query.triangle = bestTriangle;
      return best;
    },
  };
  return query;
}

// Length of the diagonal of the axis-aligned bounding box of positions (xyz triples).
export function boundingDiagonal(positions) {
  let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i + 2 < positions.length; i += 3) {
    const x = positions[i], y = positions[i + 1], z = positions[i + 2];
    if (x < minX) minX = x; if (x > maxX) maxX = x;
    if (y < minY) minY = y; if (y > maxY) maxY = y;
    if (z < minZ) minZ = z; if (z > maxZ) maxZ = z;
  }
  if (!(maxX >= minX)) return 0;
  return Math.hypot(maxX - minX, maxY - minY, maxZ - minZ);
}

// The demo's heat map, computed on vertices in both directions so that it sees error whichever way it
// lies (a simplifier that keeps input vertices, like meshoptimizer, has zero error at its own vertices):
//   forward:  each simplified vertex → its distance to the original surface;
//   backward: each original vertex → its distance to the simplified surface, credited to the three
//             vertices of the simplified triangle it lands on.
// heat[v] = the largest distance seen at simplified vertex v. max = the largest of all (a vertex-sampled
// two-sided Hausdorff distance), rms = root mean square over all samples of both directions.
// originalBvh must be built over the original mesh. onProgress(fraction) is called now and then.
export function vertexHeat(originalBvh, simplified, onProgress) {
  const heat = new Float32Array(simplified.positions.length / 3);
  let sumSquares = 0;
  let max = 0;
  const forward = createClosestPointQuery(originalBvh);
  const simplifiedPositions = simplified.positions;
  for (let v = 0; v < heat.length; v++) {
    const d2 = forward.closest(simplifiedPositions[3 * v], simplifiedPositions[3 * v + 1], simplifiedPositions[3 * v + 2]);
    const d = Math.sqrt(d2);
    heat[v] = d;
    sumSquares += d2;
    if (d > max) max = d;
  }
  const backward = createClosestPointQuery(buildBvh(simplified.indices, simplifiedPositions));
  const originalPositions = originalBvh.positions;
  const originalVertexCount = originalPositions.length / 3;
  const simplifiedIndices = simplified.indices;
  const progressStride = 1 << 15;
  for (let v = 0; v < originalVertexCount; v++) {
    const d2 = backward.closest(originalPositions[3 * v], originalPositions[3 * v + 1], originalPositions[3 * v + 2]);
    if (backward.triangle < 0) continue;
    const d = Math.sqrt(d2);
    sumSquares += d2;
    if (d > max) max = d;
    for (let corner = 0; corner < 3; corner++) {
      const w = simplifiedIndices[3 * backward.triangle + corner];
      if (d > heat[w]) heat[w] = d;
    }
    if (onProgress && v % progressStride === 0) onProgress(v / originalVertexCount);
  }
  const samples = heat.length + originalVertexCount;
  return { heat, max, rms: samples > 0 ? Math.sqrt(sumSquares / samples) : 0 };
}
