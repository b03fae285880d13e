// generateLods: the glTF pipeline in WASM on the shared assets — the same .glb bytes as the native
// build, output that validates, and bad files refused with the native messages.

import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import validator from 'gltf-validator';

import { loadLodkit } from './load.mjs';
import { sharedFile } from './meshes.mjs';
import { NATIVE_VECTORIZES_EIGEN, referenceHelper, runReference } from './reference.mjs';

const { lodkit, skip: moduleMissing } = await loadLodkit();
const helper = referenceHelper();
const pipelineMissing = !moduleMissing && !lodkit.hasPipeline() ? 'this build of the module has no glTF pipeline' : false;
const skip = moduleMissing ?? pipelineMissing;
const skipParity = skip || (helper === null ? 'build/native/wasm/lodkit_wasm_reference is absent: run the native build' : false);

const STATUS_NAMES = ['Ok', 'InvalidArgument', 'SizeMismatch', 'IndexOutOfRange', 'NonFinite', 'TooManyAttributes', 'Cancelled', 'EmptyMesh'];

// The report minus wall-clock times, which differ run to run.
function withoutTimes(report) {
  return {
    ...report,
    meshes: report.meshes.map((mesh) => ({ ...mesh, levels: mesh.levels.map(({ seconds, simplifySeconds, fitSeconds, ...level }) => level) })),
  };
}

function nativeLods(bytes, options, resources = {}) {
  const names = Object.keys(resources).sort();
  const arrays = { bytes };
  names.forEach((name, i) => {
    arrays[`resource${i}`] = resources[name];
  });
  return runReference(helper, 'generateLods', { ...options, resourceNames: names }, arrays);
}

async function validate(glb, name) {
  const report = await validator.validateBytes(glb, { uri: name, maxIssues: 50 });
  const errors = report.issues.messages.filter((issue) => issue.severity === 0).map((issue) => `${issue.code} ${issue.pointer}: ${issue.message}`);
  assert.equal(report.issues.numErrors, 0, `${name}: gltf-validator errors:\n${errors.join('\n')}`);
}

// The pirate's normals are EXT_meshopt_compression octahedral-filtered. The pipeline decodes the filters
// with its own exact scalar code (pipeline/src/meshopt_filters.h), not libmeshoptimizer's, whose native
// SSE path rounds differently from its WASM path: so this is a plain byte-equality test as well.
const ASSETS = [
  { file: 'gltf/BoxTextured.glb', options: { levels: [1, 0.5] }, todo: NATIVE_VECTORIZES_EIGEN },
  { file: 'gltf/pirate-meshopt-compressed.glb', options: { levels: [1, 0.5, 0.25] } },
  { file: 'gltf/2CylinderEngine.glb', options: { levels: [1, 0.25], measureSamples: 20000 }, todo: NATIVE_VECTORIZES_EIGEN },
  { file: 'gltf/2CylinderEngine.glb', options: { errors: [0.002], layout: 'shared-vertices', measureSamples: 20000 }, todo: NATIVE_VECTORIZES_EIGEN },
];

for (const { file, options, todo } of ASSETS) {
  test(`generateLods equals native and validates: ${file} ${JSON.stringify(options)}`, { skip: skipParity, todo }, async (t) => {
    const found = sharedFile(file);
    if (found === null) assert.fail(`tests/data/${file} is missing`);
    await lodkit.ready;
    const bytes = new Uint8Array(readFileSync(found));
    const fullOptions = { ...options, name: path.basename(file) };
    const wasm = lodkit.generateLods(bytes, fullOptions);
    const native = nativeLods(bytes, fullOptions);
    assert.equal(native.status, 0, native.message);
    assert.deepEqual(wasm.glb, native.arrays.bytes, 'the .glb bytes differ');
    assert.deepEqual(withoutTimes(wasm.report), withoutTimes(native.report));
    await validate(wasm.glb, path.basename(file));
    const levels = wasm.report.meshes[0].levels;
    assert.ok(levels.length >= 1);
    for (let i = 1; i < levels.length; ++i) assert.ok(levels[i].triangles <= levels[i - 1].triangles, 'a level grew');
    t.diagnostic(wasm.report.meshes.slice(0, 3).map((mesh) => `${mesh.name}: ${mesh.levels.map((l) => l.triangles).join(' → ')}`).join('; '));
  });
}

test('a .gltf whose .bin is not among options.resources is refused, naming the file', { skip }, async (t) => {
  const folder = sharedFile('bad/MissingBin');
  if (folder === null) assert.fail('tests/data/bad/MissingBin is missing');
  await lodkit.ready;
  const gltf = new Uint8Array(readFileSync(path.join(folder, 'BoxTextured.gltf')));
  assert.throws(() => lodkit.generateLods(gltf, { name: 'BoxTextured.gltf', resources: { 'other.bin': new Uint8Array(4) } }),
    (error) => error instanceof lodkit.LodkitError && /BoxTextured0\.bin/.test(error.message));
});

const BAD_FILES = ['bad/BoxWithInfinites.glb', 'bad/NoScene.gltf', 'bad/BoxBadNormals.glb', 'bad/MissingBin', 'bad/IndexOutOfRange'];

for (const relative of BAD_FILES) {
  test(`a bad file gets the native outcome: ${relative}`, { skip: skipParity }, async (t) => {
    const found = sharedFile(relative);
    if (found === null) assert.fail(`tests/data/${relative} is missing`);
    await lodkit.ready;
    const files = relative.endsWith('.glb') || relative.endsWith('.gltf')
      ? [found]
      : readdirSync(found).filter((name) => name.endsWith('.gltf') || name.endsWith('.glb')).map((name) => path.join(found, name));
    for (const file of files) {
      const name = path.basename(file);
      const bytes = new Uint8Array(readFileSync(file));
      // Side files in the asset's own folder travel in options.resources, as a browser would hand them over.
      const resources = {};
      if (file !== found) {
        for (const side of readdirSync(found)) {
          if (!side.endsWith('.gltf') && !side.endsWith('.glb')) resources[side] = new Uint8Array(readFileSync(path.join(found, side)));
        }
      }
      const options = { name, levels: [1, 0.5], measureSamples: 5000 };
      const native = nativeLods(bytes, options, resources);
      let wasm = null;
      let thrown = null;
      try {
        wasm = lodkit.generateLods(bytes, { ...options, resources });
      } catch (error) {
        thrown = error;
      }
      if (native.status === 0) {
        assert.equal(thrown, null, `${name}: native accepted it but WASM threw ${thrown?.message}`);
        assert.deepEqual(wasm.glb, native.arrays.bytes, `${name}: the .glb bytes differ`);
        await validate(wasm.glb, name);
        t.diagnostic(`${name}: loaded with warnings: ${wasm.report.warnings.join('; ') || 'none'}`);
      } else {
        assert.ok(thrown instanceof lodkit.LodkitError, `${name}: native refused it (${native.message}) but WASM did not`);
        assert.equal(thrown.code, STATUS_NAMES[native.status]);
        assert.equal(thrown.message, native.message);
        t.diagnostic(`${name}: ${thrown.message}`);
      }
    }
  });
}

test('generateLods refuses bad options and garbage bytes with a clear message', { skip }, async () => {
  await lodkit.ready;
  assert.throws(() => lodkit.generateLods(new Uint8Array([1, 2, 3, 4]), { name: 'garbage.glb' }), (error) => error instanceof lodkit.LodkitError && /garbage\.glb/.test(error.message));
  assert.throws(() => lodkit.generateLods(new Uint8Array(16), { layout: 'pyramid' }), { code: 'InvalidArgument', message: /options\.layout/ });
  assert.throws(() => lodkit.generateLods(new Uint8Array(16), { levels: [2] }), { code: 'InvalidArgument', message: /options\.levels\[0\]/ });
  assert.throws(() => lodkit.generateLods('not bytes'), { code: 'InvalidArgument' });
});

// lockBorder reaches generateLods as it reaches `lodkit lods --lock-borders` (one option table row):
// the open border's vertices stay, so a level keeps more of them, and native agrees bit for bit.
test('generateLods honours lockBorder, as the native pipeline does', { skip: skipParity }, async () => {
  const found = sharedFile('meshes/mesh_with_border.off');
  if (found === null) assert.fail('tests/data/meshes/mesh_with_border.off is missing');
  await lodkit.ready;
  const bytes = new Uint8Array(readFileSync(found));
  const options = { name: 'mesh_with_border.off', levels: [1, 0.1], measureSamples: 20000 };
  const free = lodkit.generateLods(bytes, options).report.meshes[0].levels[1];
  const locked = lodkit.generateLods(bytes, { ...options, lockBorder: true });
  assert.ok(locked.report.meshes[0].levels[1].vertices > free.vertices, 'the border was not kept');
  const native = nativeLods(bytes, { ...options, lockBorder: true });
  assert.equal(native.status, 0, native.message);
  assert.deepEqual(locked.glb, native.arrays.bytes);
});
