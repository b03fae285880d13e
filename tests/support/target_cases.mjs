// target_cases.mjs — generated meshes that make reaching a face-count target hard (issue 14): each is a
// glTF document built from arithmetic alone (no randomness, no files), so a test and a benchmark see the
// same bytes.
//
// - flatSphere: a UV sphere drawn flat-shaded — every triangle has three vertices of its own carrying its
//   face normal, as exporters write faceted models; no two faces share a wedge.
// - voxelHill: a height field of unit cubes (only exposed quads), four vertices per quad with the quad's
//   normal and a palette colour by layer, as voxel editors export.
// - atlasSphere: a smooth sphere whose UVs come from a cube projection cut into 6·k² charts, each packed
//   into its own atlas cell: every chart border is a UV seam, the normals stay shared.
// - bowTies: a checkerboard of subdivided squares on a wavy sheet; diagonal squares touch at one vertex
//   only, so every inner grid corner is a non-manifold "bow-tie" vertex.
import { Document } from '@gltf-transform/core';

function documentOf(name, attributes, indices) {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const primitive = doc.createPrimitive();
  for (const [semantic, type, array] of attributes)
    primitive.setAttribute(semantic, doc.createAccessor().setType(type).setArray(array).setBuffer(buffer));
  primitive.setIndices(doc.createAccessor().setType('SCALAR').setArray(indices).setBuffer(buffer));
  primitive.setMaterial(doc.createMaterial(name));
  const mesh = doc.createMesh(name).addPrimitive(primitive);
  doc.createScene().addChild(doc.createNode(name).setMesh(mesh));
  return doc;
}

function sub(a, b) {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

function unitCross(a, b) {
  const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const length = Math.hypot(...c);
  return c.map((x) => x / length);
}

function spherePoint(i, j, segments, rings) {
  if (j === 0 || j === rings) return [0, 0, j === 0 ? 1 : -1];  // one pole vertex (sin π is not 0)
  const theta = (Math.PI * j) / rings, phi = (2 * Math.PI * (i % segments)) / segments;
  return [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)].map(Math.fround);
}

// The triangles of a UV sphere as corner triples of points (the poles' slivers dropped).
function sphereTriangles(segments, rings) {
  const triangles = [];
  for (let j = 0; j < rings; ++j)
    for (let i = 0; i < segments; ++i) {
      const a = spherePoint(i, j, segments, rings), b = spherePoint(i, j + 1, segments, rings);
      const c = spherePoint(i + 1, j + 1, segments, rings), d = spherePoint(i + 1, j, segments, rings);
      if (j > 0) triangles.push([a, b, d]);
      if (j + 1 < rings) triangles.push([d, b, c]);
    }
  return triangles;
}

export function flatSphere(segments = 64, rings = 32) {
  const triangles = sphereTriangles(segments, rings);
  const positions = new Float32Array(9 * triangles.length), normals = new Float32Array(9 * triangles.length);
  triangles.forEach((corners, t) => {
    const normal = unitCross(sub(corners[1], corners[0]), sub(corners[2], corners[0]));
    corners.forEach((p, k) => {
      positions.set(p, 9 * t + 3 * k);
      normals.set(normal, 9 * t + 3 * k);
    });
  });
  const indices = Uint32Array.from({ length: 3 * triangles.length }, (_, k) => k);
  return documentOf('flat_sphere', [['POSITION', 'VEC3', positions], ['NORMAL', 'VEC3', normals]], indices);
}

const kPalette = [[0.25, 0.6, 0.2], [0.45, 0.3, 0.15], [0.5, 0.5, 0.5], [0.95, 0.95, 0.97]];

export function voxelHill(size = 24) {
  const height = (x, y) => 2 + Math.round(3 + 2.5 * Math.sin(x / 3.1) * Math.cos(y / 4.3) + (x + y) / 12);
  const filled = (x, y, z) => x >= 0 && y >= 0 && x < size && y < size && z >= 0 && z < height(x, y);
  const positions = [], normals = [], colours = [], indices = [];
  // A unit cube's six faces: the outward normal and the quad's corners as offsets from the voxel's origin.
  const faces = [
    [[1, 0, 0], [[1, 0, 0], [1, 1, 0], [1, 1, 1], [1, 0, 1]]],
    [[-1, 0, 0], [[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 1, 0]]],
    [[0, 1, 0], [[0, 1, 0], [0, 1, 1], [1, 1, 1], [1, 1, 0]]],
    [[0, -1, 0], [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]]],
    [[0, 0, 1], [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]],
    [[0, 0, -1], [[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]]],
  ];
  for (let x = 0; x < size; ++x)
    for (let y = 0; y < size; ++y)
      for (let z = 0; z < height(x, y); ++z)
        for (const [n, quad] of faces) {
          if (filled(x + n[0], y + n[1], z + n[2])) continue;
          const colour = kPalette[z >= 7 ? 3 : z >= 5 ? 2 : z + 1 === height(x, y) ? 0 : 1];
          const base = positions.length / 3;
          for (const q of quad) {
            positions.push(x + q[0], y + q[1], z + q[2]);
            normals.push(...n);
            colours.push(...colour);
          }
          indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
        }
  return documentOf('voxel_hill', [['POSITION', 'VEC3', new Float32Array(positions)],
    ['NORMAL', 'VEC3', new Float32Array(normals)], ['COLOR_0', 'VEC3', new Float32Array(colours)]],
  new Uint32Array(indices));
}

// The UVs of point p on chart (axis, sign, cell) of a cube projection split k × k per cube face, packed
// into a (6k) × k atlas grid of cells with a margin.
function atlasUv(p, k) {
  const axis = [0, 1, 2].reduce((best, a) => (Math.abs(p[a]) > Math.abs(p[best]) ? a : best), 0);
  const sign = p[axis] >= 0 ? 1 : 0;
  const [u, v] = [0, 1, 2].filter((a) => a !== axis).map((a) => (p[a] / Math.abs(p[axis]) + 1) / 2);
  return { chart: [axis, sign, Math.min(k - 1, Math.floor(u * k)), Math.min(k - 1, Math.floor(v * k))], u, v };
}

export function atlasSphere(segments = 96, rings = 48, k = 3) {
  // Points get one index per (grid point, chart); a face belongs to the chart of its centroid.
  const keys = new Map(), positions = [], normals = [], uvs = [], indices = [];
  const cells = 6 * k;
  for (const corners of sphereTriangles(segments, rings)) {
    const centroid = [0, 1, 2].map((a) => (corners[0][a] + corners[1][a] + corners[2][a]) / 3);
    const { chart } = atlasUv(centroid, k);
    const [axis, sign, cu, cv] = chart;
    const cell = (axis * 2 + sign) * k + cu;
    for (const p of corners) {
      const key = `${p.join(',')}|${chart.join(',')}`;
      if (!keys.has(key)) {
        // Projected on the chart's own cube face (the centroid's), so a corner beyond it stays continuous.
        const [u, v] = [0, 1, 2].filter((a) => a !== axis).map((a) => (p[a] / Math.abs(p[axis]) + 1) / 2);
        const localU = Math.min(1, Math.max(0, u * k - cu)), localV = Math.min(1, Math.max(0, v * k - cv));
        keys.set(key, positions.length / 3);
        positions.push(...p);
        normals.push(...p);
        uvs.push((cell + 0.05 + 0.9 * localU) / cells, (0.05 + 0.9 * localV + cv) / k);
      }
      indices.push(keys.get(key));
    }
  }
  return documentOf('atlas_sphere', [['POSITION', 'VEC3', new Float32Array(positions)],
    ['NORMAL', 'VEC3', new Float32Array(normals)], ['TEXCOORD_0', 'VEC2', new Float32Array(uvs)]],
  new Uint32Array(indices));
}

export function bowTies(squares = 6, subdivisions = 8) {
  const n = squares * subdivisions + 1;
  const at = (i, j) => j * n + i;
  const positions = [], normals = [], indices = [];
  for (let j = 0; j < n; ++j)
    for (let i = 0; i < n; ++i) {
      const x = i / (n - 1), y = j / (n - 1);
      positions.push(x, y, 0.08 * Math.sin(5 * x) * Math.cos(4 * y));
      normals.push(0, 0, 1);
    }
  for (let j = 0; j + 1 < n; ++j)
    for (let i = 0; i + 1 < n; ++i) {
      const square = Math.floor(i / subdivisions) + Math.floor(j / subdivisions);
      if (square % 2) continue;
      const a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
      indices.push(a, b, d, a, d, c);
    }
  return documentOf('bow_ties', [['POSITION', 'VEC3', new Float32Array(positions)],
    ['NORMAL', 'VEC3', new Float32Array(normals)]], new Uint32Array(indices));
}

export const targetCases = { flatSphere, voxelHill, atlasSphere, bowTies };
