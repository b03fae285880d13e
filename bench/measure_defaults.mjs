// node bench/measure_defaults.mjs [--lodkit path] [--truth-samples N] — how far the chain's default
// error measure (lodkit lods without --samples) is from a dense one, per level: |max / max_true − 1| and
// |rms / rms_true − 1| over the default chains of the repository's meshes, the truth being the same
// chain measured with --truth-samples (400,000) samples per direction. Vertex probes are on in both
// (MeasureOptions::probeVertices); before them (commit 77eac82) the default gave max mean 0.122 /
// worst 0.497, rms mean 0.007 / worst 0.038 on these 40 levels.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname, basename } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const option = (name, fallback) => (args.includes(name) ? args[args.indexOf(name) + 1] : fallback);
const lodkit = option('--lodkit', join(root, 'build', 'native', 'lodkit'));
const truthSamples = option('--truth-samples', '400000');
const inputs = ['gltf/ShapeCollection.glb', 'meshes/cow.off', 'meshes/fandisk.off', 'meshes/pirate.obj', 'meshes/bunny00.off'];
const work = mkdtempSync(join(tmpdir(), 'lodkit-measure-defaults-'));

function chain(input, extra) {
  const result = spawnSync(lodkit, ['lods', input, '-o', join(work, 'out.glb'), '--force', '--json', ...extra], { encoding: 'utf8' });
  if (result.status !== 0) throw new Error(`${input}: ${result.stderr}`);
  return JSON.parse(result.stdout).files[0].meshes;
}

const rows = [];
for (const input of inputs.map((f) => join(root, 'tests', 'data', f))) {
  const truth = chain(input, ['--samples', truthSamples]);
  const measured = chain(input, []);
  measured.forEach((mesh, m) => mesh.levels.forEach((level, k) => {
    const exact = truth[m].levels[k];
    if (k === 0 || !(exact.maxError > 0)) return;
    rows.push({ input: basename(input), max: Math.abs(level.maxError / exact.maxError - 1), rms: Math.abs(level.rmsError / exact.rmsError - 1) });
  }));
}
rmSync(work, { recursive: true, force: true });
const stat = (key) => ({ mean: rows.reduce((s, r) => s + r[key], 0) / rows.length, worst: Math.max(...rows.map((r) => r[key])) });
const max = stat('max'), rms = stat('rms');
console.log(`levels ${rows.length}: max mean ${max.mean.toFixed(3)} worst ${max.worst.toFixed(3)}; rms mean ${rms.mean.toFixed(3)} worst ${rms.worst.toFixed(3)}`);
