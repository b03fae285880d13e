// closest_point.test.mjs — the heat map's geometry (web_demo/src/closest_point.mjs) on hand-made cases
// with exact answers, then against brute force on a generated surface.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  boundingDiagonal, buildBvh, createClosestPointQuery, pointTriangleDistanceSquared, vertexHeat,
} from '../src/closest_point.mjs';

//   C (0,1,0)
//   |\
//   | \
//   A--B      A = (0,0,0), B = (1,0,0), in the z = 0 plane
const TRIANGLE = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
const distance2 = (x, y, z) => pointTriangleDistanceSquared(x, y, z, TRIANGLE, 0, 3, 6);

test('point–triangle distance in each Voronoi region', () => {
  assert.equal(distance2(0.25, 0.25, 2), 4); // above the face: the height
  assert.equal(distance2(-1, -1, 0), 2); // vertex region A
  assert.equal(distance2(3, 0, 0), 4); // vertex region B
  assert.equal(distance2(0, 4, 0), 9); // vertex region C
  assert.equal(distance2(0.5, -2, 0), 4); // edge AB
  assert.equal(distance2(-3, 0.5, 0), 9); // edge AC
  assert.equal(distance2(1, 1, 0), 0.5); // edge BC: to (0.5, 0.5, 0)
  assert.equal(distance2(0.25, 0.5, 0), 0); // on the face (dyadic coordinates: exact arithmetic)
});

test('a degenerate (zero-area) triangle gives the distance to its segment, not NaN', () => {
  const sliver = new Float32Array([0, 0, 0, 2, 0, 0, 1, 0, 0]);
  assert.equal(pointTriangleDistanceSquared(1, 3, 0, sliver, 0, 3, 6), 9);
  const point = new Float32Array([1, 1, 1, 1, 1, 1, 1, 1, 1]);
  assert.equal(pointTriangleDistanceSquared(1, 1, 3, point, 0, 3, 6), 4);
});

// A wavy height field z = 0.3 sin(3x) cos(2y) on an n × n grid over [0, 1]², two triangles per cell.
function grid(n) {
  const positions = new Float32Array((n + 1) * (n + 1) * 3);
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const x = i / n, y = j / n;
      positions.set([x, y, 0.3 * Math.sin(3 * x) * Math.cos(2 * y)], 3 * (j * (n + 1) + i));
    }
  }
  const indices = new Uint32Array(n * n * 6);
  let o = 0;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      indices.set([a, b, d, a, d, c], o);
      o += 6;
    }
  }
  return { indices, positions };
}

test('BVH closest point equals brute force on a generated surface', () => {
  const mesh = grid(24);
  const query = createClosestPointQuery(buildBvh(mesh.indices, mesh.positions));
  // Deterministic query points (a fixed LCG, no Math.random) around and above the surface.
  let state = 12345;
  const next = () => ((state = (Math.imul(state, 1103515245) + 12345) >>> 0) / 2 ** 32);
  for (let q = 0; q < 300; q++) {
    const x = next() * 1.6 - 0.3, y = next() * 1.6 - 0.3, z = next() - 0.5;
    let best = Infinity, bestTriangle = -1;
    for (let t = 0; t < mesh.indices.length / 3; t++) {
      const d = pointTriangleDistanceSquared(x, y, z, mesh.positions,
        mesh.indices[3 * t] * 3, mesh.indices[3 * t + 1] * 3, mesh.indices[3 * t + 2] * 3);
      if (d < best) {
        best = d;
        bestTriangle = t;
      }
    }
    assert.equal(query.closest(x, y, z), best, `query ${q} at (${x}, ${y}, ${z})`);
    assert.equal(query.triangle, bestTriangle);
  }
});

test('an empty mesh has no closest point', () => {
  const query = createClosestPointQuery(buildBvh(new Uint32Array(0), new Float32Array(0)));
  assert.equal(query.closest(0, 0, 0), Infinity);
  assert.equal(query.triangle, -1);
});

test('vertex heat: zero for an identical copy, the offset for a shifted copy', () => {
  const mesh = grid(8);
  const bvh = buildBvh(mesh.indices, mesh.positions);
  const same = vertexHeat(bvh, { indices: mesh.indices, positions: mesh.positions.slice() });
  assert.equal(same.max, 0);
  assert.equal(same.rms, 0);
  // A flat square lifted by 0.5 above the flat square z = 0: every distance, both ways, is 0.5.
  const flat = { indices: new Uint32Array([0, 1, 2, 0, 2, 3]), positions: new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]) };
  const lifted = { indices: flat.indices, positions: flat.positions.map((v, i) => (i % 3 === 2 ? 0.5 : v)) };
  const heat = vertexHeat(buildBvh(flat.indices, flat.positions), lifted);
  assert.equal(heat.max, 0.5);
  assert.equal(heat.rms, 0.5);
  assert.deepEqual([...heat.heat], [0.5, 0.5, 0.5, 0.5]);
});

test('vertex heat sees error that lies between the simplified vertices (backward direction)', () => {
  // The original is a tent (apex at z = 1 over x = 0.5); the "simplified" mesh is its flat base, whose
  // vertices all lie on the original: forward distances are 0, the apex's backward distance is 1.
  const tent = {
    indices: new Uint32Array([0, 1, 4, 4, 1, 5, 1, 2, 5, 5, 2, 3]),
    positions: new Float32Array([0, 0, 0, 0.5, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 1, 1]),
  };
  const base = { indices: new Uint32Array([0, 2, 1, 0, 1, 3]), positions: new Float32Array([0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0]) };
  const heat = vertexHeat(buildBvh(tent.indices, tent.positions), base);
  assert.equal(heat.max, 1);
  assert.ok(heat.heat.every((d) => d > 0), `every base vertex touches a triangle the apex lands on: ${[...heat.heat]}`);
});

test('bounding diagonal', () => {
  assert.equal(boundingDiagonal(new Float32Array([0, 0, 0, 3, 4, 12])), 13);
  assert.equal(boundingDiagonal(new Float32Array(0)), 0);
});
