// lodkit_meshopt as a drop-in by symbol (issue 18, item 1): Debian's gltfpack 0.18, built from its
// source package twice by tests/capi/CMakeLists.txt — stock, and with meshoptimizer's
// src/simplifier.cpp left out and liblodkit_meshopt_0_18.a linked instead — simplifies the repository's
// assets with `-si 0.1` (meshopt_simplify) and `-si 0.1 -sa` (meshopt_simplify, then
// meshopt_simplifySloppy where it stops short; gltfpack 0.18 has no `-se`). Every output validates; the
// drop-in reaches gltfpack's own triangle count within 5 % (or the target itself); its geometric rms
// distance to the input (`lodkit measure`, the paper's section 7) is no worse than stock gltfpack's.
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { validateBytes } from 'gltf-validator';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const build = join(root, 'build', 'native');
const lodkit = join(build, 'lodkit');
const gltfpack = { stock: join(build, 'gltfpack', 'gltfpack_stock'), lodkit: join(build, 'gltfpack', 'gltfpack_lodkit') };
const data = join(root, 'tests', 'data');
const built = existsSync(lodkit) && existsSync(gltfpack.stock) && existsSync(gltfpack.lodkit);
const skip = built ? false : 'gltfpack is not built (no meshoptimizer source: see tests/capi/CMakeLists.txt)';
const work = mkdtempSync(join(tmpdir(), 'lodkit-gltfpack-'));
after(() => rmSync(work, { recursive: true, force: true }));

function run(binary, args) {
  const result = spawnSync(binary, args, { encoding: 'utf8' });
  assert.equal(result.status, 0, `${binary} ${args.join(' ')}:\n${result.stderr}${result.stdout}`);
  return result.stdout;
}

// Triangles over every triangle-list primitive of a .glb (gltfpack writes indexed lists).
function triangleCount(path) {
  const bytes = readFileSync(path);
  const jsonLength = bytes.readUInt32LE(12);
  const gltf = JSON.parse(bytes.subarray(20, 20 + jsonLength).toString('utf8'));
  let triangles = 0;
  for (const mesh of gltf.meshes ?? []) {
    for (const primitive of mesh.primitives) {
      if ((primitive.mode ?? 4) !== 4) continue;
      const count = primitive.indices !== undefined ? gltf.accessors[primitive.indices].count
                                                    : gltf.accessors[primitive.attributes.POSITION].count;
      triangles += count / 3;
    }
  }
  return triangles;
}

async function validatorErrors(path) {
  const report = await validateBytes(new Uint8Array(readFileSync(path)), { uri: path, maxIssues: 20 });
  return report.issues.messages.filter((m) => m.severity === 0).map((m) => `${m.code} ${m.pointer ?? ''}`);
}

function rmsDistance(original, simplified) {
  const report = JSON.parse(run(lodkit, ['measure', original, simplified, '--samples', '50000', '--json']));
  return report.relativeRmsDistance;
}

// Inputs gltfpack 0.18 reads: the repository's glTF assets (not the meshopt-compressed one, which it
// cannot decode) and OBJ meshes; bunny00 is converted from OFF with `lodkit simplify --ratio 1`.
function inputs() {
  const list = ['2CylinderEngine.glb', 'BoxTextured.glb', 'ShapeCollection.glb'].map((f) => join(data, 'gltf', f));
  list.push(join(data, 'meshes', 'pirate.obj'));
  const bunny = join(work, 'bunny00.obj');
  run(lodkit, ['simplify', join(data, 'meshes', 'bunny00.off'), '-o', bunny, '--ratio', '1']);
  list.push(bunny);
  return list;
}

test('gltfpack linked with lodkit_meshopt instead of its simplifier: valid, on target, no worse', { skip }, async () => {
  const rows = [];
  for (const input of inputs()) {
    const name = input.split('/').pop().replace(/\.\w+$/, '');
    // What gltfpack simplifies (after its own merging of meshes and instances): its output without -si.
    const unsimplified = join(work, `${name}.full.glb`);
    run(gltfpack.stock, ['-i', input, '-o', unsimplified, '-noq']);
    const target = Math.ceil(0.1 * triangleCount(unsimplified));
    for (const mode of [['-si', '0.1'], ['-si', '0.1', '-sa']]) {
      const outputs = {};
      for (const variant of ['stock', 'lodkit']) {
        outputs[variant] = join(work, `${name}${mode.join('')}.${variant}.glb`);
        run(gltfpack[variant], ['-i', input, '-o', outputs[variant], '-noq', ...mode]);
        assert.deepEqual(await validatorErrors(outputs[variant]), [], `${variant} ${name} ${mode.join(' ')}`);
      }
      const stockTriangles = triangleCount(outputs.stock), ourTriangles = triangleCount(outputs.lodkit);
      const label = `${name} ${mode.join(' ')}: ${ourTriangles} triangles, stock ${stockTriangles}`;
      // Reaching the target is reaching it, even where gltfpack's own undershoots it by more than 5 %.
      assert.ok(ourTriangles <= Math.max(stockTriangles * 1.05, target),
                `${label}, target ${target}: more than 5 % above gltfpack's own`);
      const stockRms = rmsDistance(input, outputs.stock), ourRms = rmsDistance(input, outputs.lodkit);
      rows.push(`${label}; rms ${ourRms.toExponential(3)} vs ${stockRms.toExponential(3)}`);
      assert.ok(ourRms <= stockRms, `${label}: rms ${ourRms} worse than stock's ${stockRms}`);
    }
  }
  console.log(rows.join('\n'));
});
