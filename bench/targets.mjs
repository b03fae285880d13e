// Faces reached against target (issue 14): every level of the default chain and of
// `--layout shared-vertices`, per asset, with each level's stop reason. A benchmark program, not a test:
// it prints a table.
//
//   node bench/targets.mjs [--lodkit build/native/lodkit] [--only NAME,...]
//
// The assets: the generated cases of tests/support/target_cases.mjs (a flat-shaded sphere, a voxel hill
// of unit cubes, a UV-atlased sphere, a checkerboard of bow-tie vertices) and the repository's test
// assets (tests/data). A level "misses" when it ends more than 5 % above its target (missedTarget in
// lodkit/simplify.h); "why" is its stop reason (over every mesh of the asset: the first that is not
// targetReached), and the CLI's warnings on stderr name each mesh and its vetoes.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { NodeIO } from '@gltf-transform/core';
import { targetCases } from '../tests/support/target_cases.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const data = join(root, 'tests/data');
const sharedAssets = ['gltf/2CylinderEngine.glb', 'gltf/ShapeCollection.glb', 'gltf/BoxTextured.glb',
  'meshes/pirate.obj', 'meshes/fandisk.off', 'meshes/mesh_with_border.off', 'meshes/cow.off'];

function parse(argv) {
  const options = { lodkit: join(root, 'build/native/lodkit'), only: null };
  for (let i = 0; i < argv.length; i += 2) {
    if (argv[i] === '--lodkit') options.lodkit = resolve(argv[i + 1]);
    else if (argv[i] === '--only') options.only = argv[i + 1].split(',');
    else throw new Error(`targets.mjs: unknown option ${argv[i]}`);
  }
  return options;
}

// The chain's levels as the CLI reports them (--json), one row per level below the original.
function runChain(lodkit, input, output, layout) {
  const args = ['lods', input, '-o', output, '--force', '--json', '--samples', '2000', '--layout', layout];
  const report = JSON.parse(execFileSync(lodkit, args, { encoding: 'utf8', maxBuffer: 1 << 26 }));
  return report.files[0].levels.filter((level) => level.targetTriangles > 0);
}

const options = parse(process.argv.slice(2));
const dir = mkdtempSync(join(tmpdir(), 'lodkit-targets-'));
try {
  const assets = [];
  const io = new NodeIO();
  for (const [name, make] of Object.entries(targetCases)) {
    const path = join(dir, `${name}.glb`);
    await io.write(path, make());
    assets.push([name, path]);
  }
  for (const file of sharedAssets)
    if (existsSync(join(data, file))) assets.push([file.split('/').pop(), join(data, file)]);
  console.log('| asset | layout | faces | targets (level 1–4) | reached | missed | why |');
  console.log('|---|---|---|---|---|---|---|');
  let misses = 0;
  for (const [name, path] of assets) {
    if (options.only && !options.only.includes(name)) continue;
    for (const layout of ['msft_lod', 'shared-vertices']) {
      const levels = runChain(options.lodkit, path, join(dir, 'out.glb'), layout);
      const missed = levels.filter((level) => level.triangles > 1.05 * level.targetTriangles);
      misses += missed.length;
      const faces = Math.round(levels[0].targetTriangles / levels[0].targetRatio);
      const notes = missed.map((level) => `level ${level.level}: ${level.stopReason}`);
      console.log(`| ${name} | ${layout} | ${faces} | ${levels.map((l) => l.targetTriangles).join(' / ')} | ` +
        `${levels.map((l) => l.triangles).join(' / ')} | ${missed.length} | ${notes.join('; ')} |`);
    }
  }
  console.log(`\nlevels missing their target by > 5 %: ${misses}`);
} finally {
  rmSync(dir, { recursive: true, force: true });
}
