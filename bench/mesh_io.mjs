// Small mesh helpers for bench/meshopt_comparison.mjs: OFF/OBJ reading, crease normals, OBJ writing.
// A "mesh" here is { positions: Float32Array (3/vertex), indices: Uint32Array, streams: [{ kind, width,
// values }] } with one value set per vertex; OBJ seams (distinct v/vt/vn corners) are vertex splits,
// exactly as LODkit's own OBJ reader builds them.
import { readFileSync, writeFileSync } from 'node:fs';

export function readOff(path) {
  const tokens = readFileSync(path, 'utf8')
    .split('\n')
    .map((line) => line.replace(/#.*/, ''))
    .join(' ')
    .split(/\s+/)
    .filter(Boolean);
  if (tokens[0] !== 'OFF') throw new Error(`${path}: not an OFF file`);
  const vertexCount = Number(tokens[1]);
  const faceCount = Number(tokens[2]);
  let at = 4;
  const positions = new Float32Array(3 * vertexCount);
  for (let i = 0; i < 3 * vertexCount; ++i) positions[i] = Number(tokens[at++]);
  const indices = [];
  for (let f = 0; f < faceCount; ++f) {
    const n = Number(tokens[at++]);
    const corners = tokens.slice(at, at + n).map(Number);
    at += n;
    for (let k = 2; k < n; ++k) indices.push(corners[0], corners[k - 1], corners[k]);
  }
  return { positions, indices: Uint32Array.from(indices), streams: [] };
}

export function readObj(path) {
  const v = [], vt = [], vn = [], colour = [];
  const cornerIndex = new Map();
  const corners = [];
  const indices = [];
  let anyColour = false;
  for (const raw of readFileSync(path, 'utf8').split('\n')) {
    const parts = raw.trim().split(/\s+/);
    const tag = parts[0];
    if (tag === 'v') {
      v.push(+parts[1], +parts[2], +parts[3]);
      if (parts.length >= 7) anyColour = true;
      colour.push(parts.length >= 7 ? +parts[4] : 1, parts.length >= 7 ? +parts[5] : 1, parts.length >= 7 ? +parts[6] : 1);
    } else if (tag === 'vt') vt.push(+parts[1], +parts[2]);
    else if (tag === 'vn') vn.push(+parts[1], +parts[2], +parts[3]);
    else if (tag === 'f') {
      const polygon = parts.slice(1).map((token) => {
        let index = cornerIndex.get(token);
        if (index === undefined) {
          const [a, b, c] = token.split('/');
          const resolve = (s, n) => (s ? (Number(s) < 0 ? n + Number(s) : Number(s) - 1) : -1);
          corners.push([resolve(a, v.length / 3), resolve(b, vt.length / 2), resolve(c, vn.length / 3)]);
          index = corners.length - 1;
          cornerIndex.set(token, index);
        }
        return index;
      });
      for (let k = 2; k < polygon.length; ++k) indices.push(polygon[0], polygon[k - 1], polygon[k]);
    }
  }
  const n = corners.length;
  const positions = new Float32Array(3 * n);
  const streams = [];
  const normal = vn.length ? { kind: 'normal', width: 3, values: new Float32Array(3 * n) } : null;
  const uv = vt.length ? { kind: 'texcoord', width: 2, values: new Float32Array(2 * n) } : null;
  const color = anyColour ? { kind: 'color', width: 3, values: new Float32Array(3 * n) } : null;
  corners.forEach(([iv, it, iN], i) => {
    for (let k = 0; k < 3; ++k) positions[3 * i + k] = v[3 * iv + k];
    if (normal) for (let k = 0; k < 3; ++k) normal.values[3 * i + k] = vn[3 * iN + k];
    if (uv) for (let k = 0; k < 2; ++k) uv.values[2 * i + k] = vt[2 * it + k];
    if (color) for (let k = 0; k < 3; ++k) color.values[3 * i + k] = colour[3 * iv + k];
  });
  // Same stream order as LODkit's OBJ reader and measure: normal, texcoord, colour.
  for (const stream of [normal, uv, color]) if (stream) streams.push(stream);
  return { positions, indices: Uint32Array.from(indices), streams };
}

// Per-corner normals with a crease angle: a corner's normal averages (area-weighted) the normals of the
// faces around its vertex that are within `creaseDegrees` of the corner's own face. Corners with equal
// normals share an output vertex, so creases become vertex splits.
export function withCreaseNormals(mesh, creaseDegrees) {
  const { positions, indices } = mesh;
  const faceCount = indices.length / 3;
  const faceNormal = new Float64Array(3 * faceCount); // not normalized: length = 2 × area
  const vertexFaces = Array.from({ length: positions.length / 3 }, () => []);
  for (let f = 0; f < faceCount; ++f) {
    const [a, b, c] = [indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]];
    const e1 = [0, 1, 2].map((k) => positions[3 * b + k] - positions[3 * a + k]);
    const e2 = [0, 1, 2].map((k) => positions[3 * c + k] - positions[3 * a + k]);
    faceNormal[3 * f] = e1[1] * e2[2] - e1[2] * e2[1];
    faceNormal[3 * f + 1] = e1[2] * e2[0] - e1[0] * e2[2];
    faceNormal[3 * f + 2] = e1[0] * e2[1] - e1[1] * e2[0];
    for (const v of [a, b, c]) vertexFaces[v].push(f);
  }
  const unit = (f) => {
    const l = Math.hypot(faceNormal[3 * f], faceNormal[3 * f + 1], faceNormal[3 * f + 2]) || 1;
    return [faceNormal[3 * f] / l, faceNormal[3 * f + 1] / l, faceNormal[3 * f + 2] / l];
  };
  const cosLimit = Math.cos((creaseDegrees * Math.PI) / 180);
  const keyToVertex = new Map();
  const outPositions = [], outNormals = [], outIndices = [];
  for (let f = 0; f < faceCount; ++f) {
    const own = unit(f);
    for (let k = 0; k < 3; ++k) {
      const v = indices[3 * f + k];
      const sum = [0, 0, 0];
      for (const g of vertexFaces[v]) {
        const other = unit(g);
        if (own[0] * other[0] + own[1] * other[1] + own[2] * other[2] >= cosLimit)
          for (let j = 0; j < 3; ++j) sum[j] += faceNormal[3 * g + j];
      }
      const l = Math.hypot(...sum) || 1;
      const normal = sum.map((x) => Math.fround(x / l));
      const key = `${v}:${normal.join(',')}`;
      let out = keyToVertex.get(key);
      if (out === undefined) {
        out = outPositions.length / 3;
        keyToVertex.set(key, out);
        outPositions.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        outNormals.push(...normal);
      }
      outIndices.push(out);
    }
  }
  return {
    positions: Float32Array.from(outPositions),
    indices: Uint32Array.from(outIndices),
    streams: [{ kind: 'normal', width: 3, values: Float32Array.from(outNormals) }],
  };
}

// Writes an OBJ with one v/vt/vn index per vertex (vertex colours as `v x y z r g b`); only vertices that
// faces use are written.
export function writeObj(path, mesh, indices = mesh.indices) {
  const used = new Int32Array(mesh.positions.length / 3).fill(-1);
  const order = [];
  for (const i of indices) if (used[i] < 0) (used[i] = order.length), order.push(i);
  const normal = mesh.streams.find((s) => s.kind === 'normal');
  const uv = mesh.streams.find((s) => s.kind === 'texcoord');
  const color = mesh.streams.find((s) => s.kind === 'color');
  const lines = [];
  for (const i of order) {
    const p = mesh.positions;
    let line = `v ${p[3 * i]} ${p[3 * i + 1]} ${p[3 * i + 2]}`;
    if (color) line += ` ${color.values[3 * i]} ${color.values[3 * i + 1]} ${color.values[3 * i + 2]}`;
    lines.push(line);
  }
  if (uv) for (const i of order) lines.push(`vt ${uv.values[2 * i]} ${uv.values[2 * i + 1]}`);
  if (normal) {
    for (const i of order) {
      const [x, y, z] = [0, 1, 2].map((k) => normal.values[3 * i + k]);
      const l = Math.hypot(x, y, z) || 1;
      lines.push(`vn ${x / l} ${y / l} ${z / l}`);
    }
  }
  for (let f = 0; f < indices.length; f += 3) {
    const c = [0, 1, 2].map((k) => {
      const j = used[indices[f + k]] + 1;
      return uv && normal ? `${j}/${j}/${j}` : uv ? `${j}/${j}` : normal ? `${j}//${j}` : `${j}`;
    });
    lines.push(`f ${c.join(' ')}`);
  }
  writeFileSync(path, lines.join('\n') + '\n');
}
