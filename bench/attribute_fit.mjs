// What the final attribute fit (core/include/lodkit/attribute_fit.h, `lodkit --attribute-fit`) buys and
// costs: each input simplified to each ratio with and without it, both measured with `lodkit measure
// --samples N` (the error measure's own seed, not the fit's points), and the fit's time against the
// simplification's from the --json level report. Issue 17. A benchmark, not a test.
//
// usage: node bench/attribute_fit.mjs [--ratios 0.5,0.25,0.125,0.0625,0.01] [--samples 100000]
//          [--runs 3] [--out DIR]
// Inputs from tests/data (so it runs on a fresh clone): bunny00 with 30° crease normals, pirate.obj
// (UV + normals), fandisk with crease normals, and the colour grid (needs build/native/bench/paper_tables).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readOff, withCreaseNormals, writeObj } from './mesh_io.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const lodkit = path.join(repo, 'build/native/lodkit');
const paperTables = path.join(repo, 'build/native/bench/paper_tables');
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 && at + 1 < args.length ? args[at + 1] : fallback;
};
const ratios = option('--ratios', '0.5,0.25,0.125,0.0625,0.01').split(',').map(Number);
const samples = option('--samples', '100000');
const runs = Number(option('--runs', '3'));
const out = path.resolve(repo, option('--out', 'build/attribute_fit'));
mkdirSync(out, { recursive: true });

function inputs() {
  const list = [];
  for (const name of ['bunny00', 'fandisk']) {
    const file = path.join(out, `${name}_crease30.obj`);
    if (!existsSync(file)) writeObj(file, withCreaseNormals(readOff(path.join(repo, `tests/data/meshes/${name}.off`)), 30));
    list.push({ name: `${name} (crease normals 30°)`, file });
  }
  list.push({ name: 'pirate.obj (UV + normals)', file: path.join(repo, 'tests/data/meshes/pirate.obj') });
  const grid = path.join(out, 'grid.obj');
  if (!existsSync(grid) && existsSync(paperTables)) execFileSync(paperTables, ['--data', path.join(repo, 'tests/data'), '--write-grid', grid], { stdio: 'ignore' });
  if (existsSync(grid)) list.push({ name: 'colour grid 200×200', file: grid });
  return list;
}

function simplify(input, ratio, fit) {
  const file = path.join(out, `${path.basename(input.file, '.obj')}_${ratio}${fit ? '_fit' : ''}.obj`);
  const report = JSON.parse(execFileSync(lodkit, ['simplify', input.file, '-o', file, '--ratio', String(ratio), '--threads', '1',
    '--samples', '10000', '--force', '--json', ...(fit ? ['--attribute-fit'] : [])], { encoding: 'utf8' }));
  const level = report.files[0].levels[0];
  return { file, simplifySeconds: level.simplifySeconds, fitSeconds: level.fitSeconds, faces: level.triangles };
}

function measure(original, result) {
  const report = JSON.parse(execFileSync(lodkit, ['measure', original, result, '--json', '--samples', samples], { encoding: 'utf8' }));
  return report.attributes.map((a) => ({ kind: a.kind, rms: a.rms }));
}

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

console.log(`| input | ratio | faces | attribute | rms, collapses' values | rms, fitted | fitted / placed | fit time / simplify time (median of ${runs}, one thread) |`);
console.log('|---|---|---|---|---|---|---|---|');
for (const input of inputs()) {
  for (const ratio of ratios) {
    const shares = [];
    let placed, fitted;
    for (let run = 0; run < runs; ++run) {  // interleaved: one without, one with the fit
      placed = simplify(input, ratio, false);
      fitted = simplify(input, ratio, true);
      shares.push(fitted.fitSeconds / fitted.simplifySeconds);
    }
    const before = measure(input.file, placed.file);
    const after = measure(input.file, fitted.file);
    before.forEach((attribute, i) => {
      const first = i === 0;
      console.log(`| ${first ? input.name : ''} | ${first ? `${ratio * 100} %` : ''} | ${first ? fitted.faces : ''} | ${attribute.kind} | ` +
        `${attribute.rms.toPrecision(4)} | ${after[i].rms.toPrecision(4)} | ${(after[i].rms / attribute.rms).toFixed(3)} | ` +
        `${first ? `${(100 * median(shares)).toFixed(0)} %` : ''} |`);
    });
  }
}
