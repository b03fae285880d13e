// drop_in_attributes.test.mjs — lodkit_simplifyWithAttributes against npm meshoptimizer 1.x's
// simplifyWithAttributes on the same call (same indices, positions, normals as attributes, weights,
// target index count, target error, no flags), on the shared meshes. Node cannot load liblodkit, so the
// native side runs as a program (capi_drop_in_tool, built with the C++ tests); both index buffers are
// measured by the same native measure (lodkit/measure.h: two-sided sampled distance, normal deviation).
// Asserted: our index buffer is valid, reaches the target like meshoptimizer (within 5 % of its
// triangles, or the target itself), and both its normal deviation and its geometric distance (rms) are
// no worse: the weight means what it means to meshoptimizer (drop_in.cpp, meshoptWeightScale), so neither
// is bought with the other.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { MeshoptSimplifier } from 'meshoptimizer';
import { NodeIO } from '@gltf-transform/core';
import { targetCases } from '../support/target_cases.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const tool = join(process.env.LODKIT_NATIVE_BUILD ?? join(root, 'build/native'), 'tests/capi/capi_drop_in_tool');
const meshes = join(root, 'tests/data/meshes');
const normalWeight = 1.0; // meshoptimizer's README guidance for normals, as Godot uses it
const targetError = 1.0; // the whole extent: only the target count stops either simplifier

function runTool(...args) {
  return execFileSync(tool, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
}

function readArray(path, Type) {
  const bytes = readFileSync(path);
  return new Type(bytes.buffer, bytes.byteOffset, bytes.byteLength / Type.BYTES_PER_ELEMENT);
}

for (const name of ['cow.off', 'fandisk.off', 'bunny00.off', 'armadillo.off', 'mesh_with_border.off']) {
  test(`drop-in with normals vs meshoptimizer ${name}`, async (t) => {
    const file = join(meshes, name);
    if (!existsSync(tool)) return t.skip(`${tool} is absent (build the C++ tests first)`);
    if (!existsSync(file)) return t.skip(`${file} is absent`);
    await MeshoptSimplifier.ready;
    const dir = mkdtempSync(join(tmpdir(), 'lodkit-dropin-'));
    try {
      runTool('export', file, dir);
      const positions = readArray(join(dir, 'positions.f32'), Float32Array);
      const normals = readArray(join(dir, 'normals.f32'), Float32Array);
      const indices = readArray(join(dir, 'indices.u32'), Uint32Array);
      const problems = [];
      const scaleProblems = [];
      for (const ratio of [0.5, 0.1, 0.02]) {
        const target = Math.floor((indices.length / 3) * ratio) * 3;
        const [theirs, theirError] = MeshoptSimplifier.simplifyWithAttributes(indices, positions, 3, normals, 3,
          [normalWeight, normalWeight, normalWeight], null, target, targetError, []);
        writeFileSync(join(dir, 'meshopt.u32'), Buffer.from(theirs.buffer, theirs.byteOffset, theirs.byteLength));
        const call = JSON.parse(runTool('simplify', file, String(target), String(targetError), String(normalWeight),
          join(dir, 'lodkit.u32')));
        const reference = JSON.parse(runTool('measure', file, join(dir, 'meshopt.u32'), '200000'));
        const ours = JSON.parse(runTool('measure', file, join(dir, 'lodkit.u32'), '200000'));
        t.diagnostic(`${name} ratio ${ratio}: lodkit ${ours.indices / 3} tris, normal rms ${ours.normalRms?.toFixed(5)}` +
          ` (${ours.normalMeanAngleDegrees?.toFixed(2)}°), distance rms ${ours.rmsDistance?.toExponential(3)},` +
          ` result_error ${call.resultError.toFixed(5)};` +
          ` meshopt ${reference.indices / 3} tris, normal rms ${reference.normalRms.toFixed(5)}` +
          ` (${reference.normalMeanAngleDegrees.toFixed(2)}°), distance rms ${reference.rmsDistance.toExponential(3)},` +
          ` result_error ${theirError.toFixed(5)}`);
        if (!ours.valid) problems.push(`ratio ${ratio}: lodkit's index buffer is invalid`);
        if (!(ours.indices / 3 <= Math.max(target / 3, 1.05 * (reference.indices / 3)))) {
          problems.push(`ratio ${ratio}: ${ours.indices / 3} triangles, meshopt ${reference.indices / 3}`);
        }
        if (!(ours.normalRms <= reference.normalRms)) {
          problems.push(`ratio ${ratio}: normal rms ${ours.normalRms} > meshopt's ${reference.normalRms}`);
        }
        if (!(ours.rmsDistance <= reference.rmsDistance)) {
          problems.push(`ratio ${ratio}: distance rms ${ours.rmsDistance} > meshopt's ${reference.rmsDistance}`);
        }
        const scale = call.resultError / theirError;
        if (!(scale >= 0.25 && scale <= 4)) {
          scaleProblems.push(`ratio ${ratio}: result_error ${call.resultError} vs meshopt's ${theirError}`);
        }
      }
      await t.test('valid, on target, normal and distance rms no worse', () => {
        assert.deepEqual(problems, [], `${name}: ${problems.join('; ')}`);
      });
      // result_error on meshoptimizer's scale (an engine derives switch distances from it): within a
      // factor of 4 either way on the same call. With α = weight it was 0.385 vs 0.008 on cow at 1/2.
      await t.test('result_error on meshoptimizer\'s scale', () => {
        assert.deepEqual(scaleProblems, [], `${name}: ${scaleProblems.join('; ')}`);
      });
      // Driven by target_error alone (target index count 0), as meshoptimizer's contract has it: the
      // reported error does not exceed the target (to float rounding), and something was simplified.
      await t.test('target_error bounds result_error', () => {
        for (const targetError of [0.001, 0.005, 0.02]) {
          const call = JSON.parse(runTool('simplify', file, '0', String(targetError), String(normalWeight),
            join(dir, 'lodkit.u32')));
          t.diagnostic(`${name} target_error ${targetError}: ${call.indices / 3} of ${indices.length / 3} tris,` +
            ` result_error ${call.resultError.toFixed(6)}`);
          assert.ok(call.resultError <= targetError * (1 + 1e-6), `${name}: ${call.resultError} > ${targetError}`);
          assert.ok(call.indices < indices.length, `${name}: nothing simplified at target_error ${targetError}`);
        }
      });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
}

// The generated hard cases (tests/support/target_cases.mjs) at 1/10, normals at weight 1. Without flags a
// faceted or voxel mesh (every vertex a corner of seams) does not simplify, as with meshoptimizer; with
// meshopt_SimplifyPermissive it reaches the target with every index valid. The smooth ones reach it either
// way. Both sides' rms are printed (not asserted: on these spheres the drop-in's normals come out 4–10 %
// better than meshoptimizer's with the same flag and its distance 30–40 % worse — issue 14's notes).
const kPermissive = 1 << 5;
for (const [name, make] of Object.entries(targetCases)) {
  test(`drop-in at 1/10 on the generated ${name}`, async (t) => {
    if (!existsSync(tool)) return t.skip(`${tool} is absent (build the C++ tests first)`);
    await MeshoptSimplifier.ready;
    const dir = mkdtempSync(join(tmpdir(), 'lodkit-dropin-'));
    try {
      const file = join(dir, `${name}.glb`);
      await new NodeIO().write(file, make());
      runTool('export', file, dir);
      const positions = readArray(join(dir, 'positions.f32'), Float32Array);
      const normals = readArray(join(dir, 'normals.f32'), Float32Array);
      const indices = readArray(join(dir, 'indices.u32'), Uint32Array);
      const target = Math.floor((indices.length / 3) * 0.1) * 3;
      const faceted = name === 'flatSphere' || name === 'voxelHill';
      const plain = JSON.parse(runTool('simplify', file, String(target), String(targetError), '1', join(dir, 'o.u32')));
      const [theirs] = MeshoptSimplifier.simplifyWithAttributes(indices, positions, 3, normals, 3, [1, 1, 1], null,
        target, targetError, ['Permissive']);
      const call = JSON.parse(runTool('simplify', file, String(target), String(targetError), '1', join(dir, 'o.u32'),
        String(kPermissive)));
      t.diagnostic(`${name}: target ${target / 3}; lodkit ${plain.indices / 3} without flags, ${call.indices / 3} ` +
        `Permissive; meshopt Permissive ${theirs.length / 3}`);
      if (faceted) assert.equal(plain.indices, indices.length);
      else assert.ok(plain.indices <= 1.05 * target);
      assert.ok(call.indices <= 1.05 * target, `${call.indices / 3} triangles for ${target / 3}`);
      const ours = JSON.parse(runTool('measure', file, join(dir, 'o.u32'), '100000'));
      assert.ok(ours.valid);
      if (theirs.length <= 1.05 * target) {
        writeFileSync(join(dir, 'meshopt.u32'), Buffer.from(theirs.buffer, theirs.byteOffset, theirs.byteLength));
        const reference = JSON.parse(runTool('measure', file, join(dir, 'meshopt.u32'), '100000'));
        t.diagnostic(`${name}: distance rms ${ours.rmsDistance.toExponential(3)} vs meshopt ` +
          `${reference.rmsDistance.toExponential(3)}, normal rms ${ours.normalRms.toFixed(4)} vs ${reference.normalRms.toFixed(4)}`);
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
}
