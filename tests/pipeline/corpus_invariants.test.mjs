// Invariants of `lodkit lods` over every test asset and every level of its chain (issue 15): the output's
// validator errors never exceed the input's; on the surface welded by position (so seams are not borders),
// no level has more non-manifold edges, open-border edges, border loops or folded face pairs than level 0
// (the input as read: a crack at a seam would add border edges; a flipped face, a non-manifold edge run
// twice the same way); a rerun, and a run on one thread, give
// the same bytes. (WASM == native on these assets: wasm/test/parity.test.mjs, lods.test.mjs.)
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { validateBytes } from 'gltf-validator';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const lodkit = process.env.LODKIT_CLI ?? join(root, 'build', 'native', 'lodkit');
const data = join(root, 'tests', 'data');
const skip = existsSync(lodkit) ? false : `${lodkit} is not built`;
const work = mkdtempSync(join(tmpdir(), 'lodkit-invariants-'));
after(() => rmSync(work, { recursive: true, force: true }));

// Folded: two faces on one edge folded flat onto each other, normals over ~172° apart (the core's veto).
const FOLDED_COS = -0.99;

function lods(input, output, ...extra) {
  // Few measure samples: the figures do not matter here, the geometry does.
  const result = spawnSync(lodkit, ['lods', input, '-o', output, '--force', '--samples', '2000', ...extra], { encoding: 'utf8' });
  assert.equal(result.status, 0, `lods ${input}: ${result.stderr}`);
  return readFileSync(output);
}

// The JSON chunk of a GLB.
function glbJson(bytes) {
  const length = bytes.readUInt32LE(12);
  return JSON.parse(bytes.subarray(20, 20 + length).toString('utf8'));
}

async function validatorErrors(bytes, uri) {
  const report = await validateBytes(new Uint8Array(bytes), { uri, maxIssues: 10 });
  return report.issues.numErrors;
}

// Triangles of a glTF mesh (every triangle primitive, world transforms ignored: one mesh at a time),
// positions welded by their exact float values.
function weldedTriangles(mesh) {
  const ids = new Map();
  const points = [];
  const triangles = [];
  for (const primitive of mesh.listPrimitives()) {
    if (primitive.getMode() !== 4) continue;
    const position = primitive.getAttribute('POSITION');
    const indices = primitive.getIndices();
    const count = indices ? indices.getCount() : position.getCount();
    const vertexId = (i) => {
      const p = position.getElement(i, []);
      const key = p.join(',');
      if (!ids.has(key)) {
        ids.set(key, points.length);
        points.push(p);
      }
      return ids.get(key);
    };
    for (let k = 0; k + 2 < count; k += 3) {
      const corner = (j) => vertexId(indices ? indices.getScalar(k + j) : k + j);
      const t = [corner(0), corner(1), corner(2)];
      if (t[0] !== t[1] && t[1] !== t[2] && t[0] !== t[2]) triangles.push(t);
    }
  }
  return { points, triangles };
}

function normalOf(points, [a, b, c]) {
  const u = [0, 1, 2].map((i) => points[b][i] - points[a][i]);
  const v = [0, 1, 2].map((i) => points[c][i] - points[a][i]);
  const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const length = Math.hypot(...n);
  return length > 0 ? n.map((x) => x / length) : null;
}

function topology({ points, triangles }) {
  const edges = new Map();  // "a,b" (a < b) → faces
  const forward = new Map();  // "a,b" → faces running a → b (a < b)
  triangles.forEach((t, f) => {
    for (let k = 0; k < 3; ++k) {
      const a = t[k], b = t[(k + 1) % 3];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      if (!edges.has(key)) edges.set(key, []);
      edges.get(key).push(f);
      if (a < b) forward.set(key, (forward.get(key) ?? 0) + 1);
    }
  });
  let nonManifold = 0, border = 0, folded = 0;
  const parent = new Map();
  const find = (x) => {
    while (parent.get(x) !== x) x = parent.get(x);
    return x;
  };
  for (const [key, faces] of edges) {
    // Non-manifold: more than two faces, or two that run the edge the same way (one is flipped).
    if (faces.length > 2 || (faces.length === 2 && (forward.get(key) ?? 0) !== 1)) ++nonManifold;
    else if (faces.length === 2) {
      const [n, m] = faces.map((f) => normalOf(points, triangles[f]));
      if (n && m && n[0] * m[0] + n[1] * m[1] + n[2] * m[2] < FOLDED_COS) ++folded;
    }
    if (faces.length === 1) {
      ++border;
      const [a, b] = key.split(',').map(Number);
      for (const v of [a, b]) if (!parent.has(v)) parent.set(v, v);
      parent.set(find(a), find(b));
    }
  }
  const loops = new Set([...parent.keys()].map(find)).size;
  return { nonManifold, border, loops, folded };
}

const inputs = [
  ...readdirSync(join(data, 'gltf')).map((f) => join(data, 'gltf', f)),
  ...readdirSync(join(data, 'meshes')).filter((f) => /\.(obj|off)$/.test(f)).map((f) => join(data, 'meshes', f)),
];

for (const input of inputs) {
  const name = input.split('/').pop();
  test(`corpus invariants: ${name}`, { skip }, async () => {
    const output = join(work, `${name}.lods.glb`);
    const bytes = lods(input, output);
    assert.deepEqual(lods(input, join(work, `${name}.again.glb`)), bytes, `${name}: a rerun differs`);
    assert.deepEqual(lods(input, join(work, `${name}.one.glb`), '--threads', '1'), bytes, `${name}: one thread differs`);

    const inputErrors = /\.gl(b|tf)$/.test(name) ? await validatorErrors(readFileSync(input), input) : 0;
    assert.ok(await validatorErrors(bytes, output) <= inputErrors, `${name}: more validator errors than the input's ${inputErrors}`);

    // Levels by MSFT_lod: a node's extension lists the nodes of its coarser levels.
    const doc = await new NodeIO().registerExtensions(ALL_EXTENSIONS).readBinary(new Uint8Array(bytes));
    const meshes = doc.getRoot().listMeshes();
    const json = glbJson(bytes);
    let levels = 0;
    for (const node of json.nodes ?? []) {
      const ids = node.extensions?.MSFT_lod?.ids;
      if (!ids || node.mesh === undefined) continue;
      const base = topology(weldedTriangles(meshes[node.mesh]));
      ids.forEach((id, k) => {
        const level = topology(weldedTriangles(meshes[json.nodes[id].mesh]));
        const label = `${name} mesh ${node.mesh} level ${k + 1}: ${JSON.stringify(level)} against level 0's ${JSON.stringify(base)}`;
        assert.ok(level.nonManifold <= base.nonManifold, label);
        assert.ok(level.border <= base.border, label);
        assert.ok(level.loops <= base.loops, label);
        assert.ok(level.folded <= base.folded, label);
        ++levels;
      });
    }
    assert.ok(levels > 0, `${name}: no levels found`);
  });
}
