// Test and benchmark inputs: the real meshes and assets of tests/data (tests/data/README.md) read into
// typed arrays, and small meshes built here.

import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const SHARED_DATA = path.resolve(REPO_ROOT, 'tests/data');

/** Absolute path of a file under tests/data, or null when it is absent. */
export function sharedFile(relative) {
  const file = path.join(SHARED_DATA, relative);
  return existsSync(file) ? file : null;
}

/** An OFF file (triangles; polygons are fanned) as {indices, positions}. */
export function readOff(file) {
  const words = readFileSync(file, 'utf8').replace(/#[^\n]*/g, ' ').split(/\s+/).filter((word) => word.length > 0);
  let at = words[0].endsWith('OFF') ? 1 : 0;
  const vertexCount = Number(words[at++]);
  const faceCount = Number(words[at++]);
  at++; // edge count
  const positions = new Float32Array(vertexCount * 3);
  for (let i = 0; i < vertexCount * 3; ++i) positions[i] = Number(words[at++]);
  const indices = [];
  for (let face = 0; face < faceCount; ++face) {
    const corners = Number(words[at++]);
    const polygon = words.slice(at, at + corners).map(Number);
    at += corners;
    for (let k = 1; k + 1 < corners; ++k) indices.push(polygon[0], polygon[k], polygon[k + 1]);
  }
  return { indices: new Uint32Array(indices), positions };
}

/**
 * An OBJ file with per-corner vt/vn as {indices, positions, attributes, attributeLayout}: one vertex
 * per distinct (v, vt, vn) triple, attributes = normal (3) then texcoord (2). Polygons are fanned.
 */
export function readObj(file) {
  const v = [];
  const vt = [];
  const vn = [];
  const vertexOf = new Map();
  const positions = [];
  const attributes = [];
  const indices = [];
  const corner = (token) => {
    const known = vertexOf.get(token);
    if (known !== undefined) return known;
    const [p, t, n] = token.split('/').map((part) => (part ? Number(part) - 1 : -1));
    const id = positions.length / 3;
    positions.push(...v[p]);
    attributes.push(...(n >= 0 ? vn[n] : [0, 0, 1]), ...(t >= 0 ? vt[t] : [0, 0]));
    vertexOf.set(token, id);
    return id;
  };
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    const parts = line.trim().split(/\s+/);
    if (parts[0] === 'v') v.push(parts.slice(1, 4).map(Number));
    else if (parts[0] === 'vt') vt.push(parts.slice(1, 3).map(Number));
    else if (parts[0] === 'vn') vn.push(parts.slice(1, 4).map(Number));
    else if (parts[0] === 'f') {
      const ids = parts.slice(1).map(corner);
      for (let k = 1; k + 1 < ids.length; ++k) indices.push(ids[0], ids[k], ids[k + 1]);
    }
  }
  return {
    indices: new Uint32Array(indices),
    positions: new Float32Array(positions),
    attributes: new Float32Array(attributes),
    attributeLayout: [{ kind: 'normal', width: 3 }, { kind: 'texcoord', width: 2 }],
  };
}

/**
 * Adds smooth per-vertex normals (area-weighted face normals) and a colour that varies smoothly with
 * position, so a mesh without attributes exercises the attribute quadrics: layout normal(3), color(3).
 */
export function withNormalsAndColors(mesh) {
  const { indices, positions } = mesh;
  const vertexCount = positions.length / 3;
  const normals = new Float64Array(vertexCount * 3);
  for (let i = 0; i < indices.length; i += 3) {
    const [a, b, c] = [indices[i], indices[i + 1], indices[i + 2]];
    const e1 = [0, 1, 2].map((k) => positions[b * 3 + k] - positions[a * 3 + k]);
    const e2 = [0, 1, 2].map((k) => positions[c * 3 + k] - positions[a * 3 + k]);
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    for (const vertex of [a, b, c]) for (let k = 0; k < 3; ++k) normals[vertex * 3 + k] += n[k];
  }
  let lower = [Infinity, Infinity, Infinity];
  let upper = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < vertexCount; ++i) {
    for (let k = 0; k < 3; ++k) {
      lower[k] = Math.min(lower[k], positions[i * 3 + k]);
      upper[k] = Math.max(upper[k], positions[i * 3 + k]);
    }
  }
  const attributes = new Float32Array(vertexCount * 6);
  for (let i = 0; i < vertexCount; ++i) {
    const length = Math.hypot(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2]) || 1;
    for (let k = 0; k < 3; ++k) {
      attributes[i * 6 + k] = normals[i * 3 + k] / length;
      const t = (positions[i * 3 + k] - lower[k]) / (upper[k] - lower[k] || 1);
      attributes[i * 6 + 3 + k] = 0.5 + 0.5 * Math.sin(6 * t + k);
    }
  }
  return {
    indices,
    positions,
    attributes,
    attributeLayout: [{ kind: 'normal', width: 3 }, { kind: 'color', width: 3 }],
  };
}

/**
 * A regular n × n grid of squares over the unit square, two triangles each (2n² faces): flat (z = 0),
 * or with bumps of the given height (z = height · sin(6x) · cos(5y)).
 */
export function grid(n, height = 0) {
  const positions = new Float32Array((n + 1) * (n + 1) * 3);
  for (let y = 0; y <= n; ++y) {
    for (let x = 0; x <= n; ++x) {
      const z = height * Math.sin((6 * x) / n) * Math.cos((5 * y) / n);
      positions.set([x / n, y / n, z], (y * (n + 1) + x) * 3);
    }
  }
  const indices = new Uint32Array(n * n * 6);
  let at = 0;
  for (let y = 0; y < n; ++y) {
    for (let x = 0; x < n; ++x) {
      const v = y * (n + 1) + x;
      indices.set([v, v + 1, v + n + 2, v, v + n + 2, v + n + 1], at);
      at += 6;
    }
  }
  return { indices, positions };
}
