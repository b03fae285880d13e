// Every level reaches its target (issue 14): the default chain and `--layout shared-vertices` on the
// generated hard cases of tests/support/target_cases.mjs — a flat-shaded sphere, a voxel hill, a
// UV-atlased sphere, a checkerboard of bow-tie vertices — end within 5 % of each level's target unless
// the level says it stopped at a topology limit; and the closed ones stay closed: welded by position,
// no level of the output has an open edge (a seam that opened would have some).
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { NodeIO } from '@gltf-transform/core';
import { targetCases } from '../support/target_cases.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const lodkit = process.env.LODKIT_CLI ?? join(root, 'build', 'native', 'lodkit');
const skip = existsSync(lodkit) ? false : `skipped: ${lodkit} is not built`;
const work = mkdtempSync(join(tmpdir(), 'lodkit-targets-'));
after(() => rmSync(work, { recursive: true, force: true }));
const io = new NodeIO();
const closed = new Set(['flatSphere', 'voxelHill', 'atlasSphere']);

// Open edges of a primitive once its vertices are welded by exact position.
function openEdges(primitive) {
  const positions = primitive.getAttribute('POSITION').getArray();
  const indices = primitive.getIndices().getArray();
  const ids = new Map();
  const weld = (v) => {
    const key = `${positions[3 * v]},${positions[3 * v + 1]},${positions[3 * v + 2]}`;
    if (!ids.has(key)) ids.set(key, ids.size);
    return ids.get(key);
  };
  const edges = new Map();
  for (let f = 0; f < indices.length; f += 3)
    for (let k = 0; k < 3; ++k) {
      const a = weld(indices[f + k]), b = weld(indices[f + ((k + 1) % 3)]);
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  return [...edges.values()].filter((faces) => faces === 1).length;
}

for (const [name, make] of Object.entries(targetCases)) {
  for (const layout of ['msft_lod', 'shared-vertices']) {
    test(`${name}, ${layout}: every level reaches its target or a topology limit`, { skip }, async () => {
      const input = join(work, `${name}.glb`), output = join(work, `${name}.${layout}.glb`);
      if (!existsSync(input)) await io.write(input, make());
      const result = spawnSync(lodkit, ['lods', input, '-o', output, '--force', '--json', '--samples', '2000',
        '--layout', layout], { encoding: 'utf8' });
      assert.equal(result.status, 0, result.stderr);
      const levels = JSON.parse(result.stdout).files[0].levels.filter((level) => level.targetTriangles > 0);
      assert.equal(levels.length, 4);
      for (const level of levels) {
        const reached = level.triangles <= 1.05 * level.targetTriangles;
        assert.ok(reached || level.stopReason === 'topologyLimit', JSON.stringify(level));
      }
      if (!closed.has(name)) return;
      const meshes = (await io.read(output)).getRoot().listMeshes();
      assert.ok(meshes.length >= (layout === 'msft_lod' ? 5 : 1));
      for (const mesh of meshes)
        for (const primitive of mesh.listPrimitives())
          assert.equal(openEdges(primitive), 0, `${mesh.getName()}: open edges`);
    });
  }
}

// The opt-in last resort: 2CylinderEngine's small CAD parts stop short at 1/16 on fold-overs and link
// conditions (levels 3–4, noValidCollapse); with --allow-sloppy vertex clustering finishes them, the table
// and --json say which levels, and the output stays valid glTF.
const engine = join(root, 'tests', 'data', 'gltf', '2CylinderEngine.glb');
test('--allow-sloppy: 2CylinderEngine reaches every level, clustered levels reported', {
  skip: skip || (existsSync(engine) ? false : `${engine} is missing`),
}, async () => {
  const output = join(work, 'engine.sloppy.glb');
  const args = ['lods', engine, '-o', output, '--force', '--samples', '2000'];
  const plain = JSON.parse(spawnSync(lodkit, [...args, '--json'], { encoding: 'utf8' }).stdout).files[0];
  assert.ok(plain.levels[4].triangles > 1.05 * plain.levels[4].targetTriangles, 'no longer a hard case');
  assert.ok(plain.levels.every((level) => level.clustered === false));
  const result = spawnSync(lodkit, [...args, '--json', '--allow-sloppy'], { encoding: 'utf8' });
  assert.equal(result.status, 0, result.stderr);
  const report = JSON.parse(result.stdout).files[0];
  for (const level of report.levels.slice(1))
    assert.ok(level.triangles <= 1.05 * level.targetTriangles, JSON.stringify(level));
  assert.equal(report.levels[4].clustered, true);
  assert.equal(report.levels[1].clustered, false);
  assert.ok(report.warnings.some((w) => /level 4: collapses stopped at [\d,]+ faces .*; vertex clustering finished at/.test(w)),
    report.warnings.join('\n'));
  const table = spawnSync(lodkit, [...args, '--allow-sloppy'], { encoding: 'utf8' });
  assert.match(table.stdout, /^\s+4\s.*\+clustered$/m);
  const { validateBytes } = await import('gltf-validator');
  const validation = await validateBytes(new Uint8Array(readFileSync(output)), { uri: output, maxIssues: 20 });
  assert.equal(validation.issues.numErrors, 0, JSON.stringify(validation.issues.messages.slice(0, 5)));
});
