// Whole processes on one large file, the way a user runs them: `lodkit simplify` on every core, on one
// thread, and node + npm meshoptimizer (read the .glb, simplifyWithAttributes, drop unused vertices, write
// the .glb). A benchmark program, not a test: it prints figures.
//
//   node bench/whole_process.mjs [--grid N] [--ratio R] [--runs K] [--lodkit build/native/lodkit]
//
// The input is the colour grid of bench/bench_meshes.h (N × N vertices, default 1001: 2,000,000
// triangles, COLOR_0), written once to build/whole_process/. Runs are interleaved (lodkit all cores,
// lodkit one thread, node) K times (default 5); each is timed by /usr/bin/time (wall and peak resident
// memory of the whole process). Printed: medians, and the ratios of medians.
//
// The sides do not do the same work, and the table says so: lodkit also welds, builds wedges, measures the
// result's error (its report) and optimizes the output for the vertex cache and fetch; the node script only
// simplifies (meshoptimizer's defaults, colour weight 1 per channel, no error bound) and compacts.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Document, NodeIO } from '@gltf-transform/core';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

function parse(argv) {
  const options = { grid: 1001, ratio: 0.01, runs: 5, lodkit: join(root, 'build/native/lodkit') };
  for (let i = 0; i < argv.length; ++i) {
    const value = argv[i + 1];
    if (argv[i] === '--grid') options.grid = Number(value);
    else if (argv[i] === '--ratio') options.ratio = Number(value);
    else if (argv[i] === '--runs') options.runs = Number(value);
    else if (argv[i] === '--lodkit') options.lodkit = resolve(value);
    else throw new Error(`whole_process.mjs: unknown option ${argv[i]}`);
    ++i;
  }
  if (!(options.grid >= 3) || !(options.ratio > 0 && options.ratio < 1) || !(options.runs >= 1))
    throw new Error('whole_process.mjs: --grid N >= 3, --ratio in (0, 1), --runs K >= 1');
  return options;
}

// bench_meshes.h's colourGrid, as a .glb.
async function writeGrid(n, path) {
  const positions = new Float32Array(3 * n * n), colours = new Float32Array(3 * n * n);
  for (let j = 0; j < n; ++j)
    for (let i = 0; i < n; ++i) {
      const v = j * n + i, x = Math.fround(i / (n - 1)), y = Math.fround(j / (n - 1));
      positions.set([x, y, 0], 3 * v);
      colours.set([0.5 + 0.5 * Math.sin(9 * x) * Math.cos(7 * y), 0.5 + 0.5 * Math.sin(13 * x * y), x * y], 3 * v);
    }
  const indices = new Uint32Array(6 * (n - 1) * (n - 1));
  let k = 0;
  for (let j = 0; j + 1 < n; ++j)
    for (let i = 0; i + 1 < n; ++i) {
      const a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      indices.set([a, b, d, a, d, c], k);
      k += 6;
    }
  const doc = new Document();
  const buffer = doc.createBuffer();
  const accessor = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const primitive = doc
    .createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', positions))
    .setAttribute('COLOR_0', accessor('VEC3', colours))
    .setIndices(accessor('SCALAR', indices));
  const mesh = doc.createMesh('grid').addPrimitive(primitive);
  doc.createScene().addChild(doc.createNode('grid').setMesh(mesh));
  await new NodeIO().write(path, doc);
}

// What the node side runs, as its own process (so /usr/bin/time sees only it).
const meshoptScript = `
import { NodeIO } from '@gltf-transform/core';
import { MeshoptSimplifier } from 'meshoptimizer';
const [input, output, ratio] = process.argv.slice(2);
const io = new NodeIO();
const doc = await io.read(input);
await MeshoptSimplifier.ready;
for (const mesh of doc.getRoot().listMeshes())
  for (const prim of mesh.listPrimitives()) {
    const position = prim.getAttribute('POSITION'), colour = prim.getAttribute('COLOR_0');
    const indices = prim.getIndices().getArray();
    const target = Math.floor((indices.length * Number(ratio)) / 3) * 3;
    const [result] = MeshoptSimplifier.simplifyWithAttributes(new Uint32Array(indices), position.getArray(), 3,
      colour.getArray(), 3, [1, 1, 1], null, target, 1.0, []);
    const remap = new Int32Array(position.getCount()).fill(-1);
    let used = 0;
    for (let i = 0; i < result.length; ++i) if (remap[result[i]] < 0) remap[result[i]] = used++;
    for (const accessor of [position, colour]) {
      const from = accessor.getArray(), size = accessor.getElementSize(), to = new Float32Array(used * size);
      for (let v = 0; v < remap.length; ++v) if (remap[v] >= 0) to.set(from.subarray(v * size, v * size + size), remap[v] * size);
      accessor.setArray(to);
    }
    prim.getIndices().setArray(Uint32Array.from(result, (v) => remap[v]));
  }
await io.write(output, doc);
`;

function timed(command, args) {
  const run = spawnSync('/usr/bin/time', ['-f', '%e %M', command, ...args], { cwd: root, encoding: 'utf8' });
  if (run.status !== 0) throw new Error(`${command} ${args.join(' ')} failed:\n${run.stderr}`);
  const [wall, kilobytes] = run.stderr.trim().split('\n').pop().split(' ').map(Number);
  return { wall, peakMB: kilobytes / 1024 };
}

const median = (values) => {
  const s = [...values].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : 0.5 * (s[s.length / 2 - 1] + s[s.length / 2]);
};

const options = parse(process.argv.slice(2));
if (!existsSync(options.lodkit)) throw new Error(`no ${options.lodkit}: build first (bash tools/build.sh)`);
const out = join(root, 'build/whole_process');
mkdirSync(out, { recursive: true });
const input = join(out, `grid_${options.grid}.glb`);
if (!existsSync(input)) await writeGrid(options.grid, input);
const script = join(out, 'meshopt_simplify.mjs');
writeFileSync(script, meshoptScript);

const sides = {
  'lodkit simplify, every core': () =>
    timed(options.lodkit, ['simplify', input, '-o', join(out, 'lodkit.glb'), '--ratio', String(options.ratio), '--force']),
  'lodkit simplify --threads 1': () =>
    timed(options.lodkit, ['simplify', input, '-o', join(out, 'lodkit_1.glb'), '--ratio', String(options.ratio),
      '--threads', '1', '--force']),
  'node + npm meshoptimizer': () => timed(process.execPath, [script, input, join(out, 'meshopt.glb'), String(options.ratio)]),
};
// The script resolves its imports from its own directory, which has no node_modules: link the repository's.
if (!existsSync(join(out, 'node_modules'))) execFileSync('ln', ['-s', join(root, 'node_modules'), join(out, 'node_modules')]);

const results = Object.fromEntries(Object.keys(sides).map((name) => [name, []]));
for (let run = 0; run < options.runs; ++run)
  for (const [name, side] of Object.entries(sides)) results[name].push(side());

const faces = 2 * (options.grid - 1) ** 2;
console.log(`colour grid ${options.grid}x${options.grid} (${faces.toLocaleString('en-US')} triangles) to ${options.ratio}, ` +
  `medians of ${options.runs} interleaved runs\n`);
console.log('| process | wall s | peak MB | wall / node+meshopt | peak / node+meshopt |');
console.log('|---|---|---|---|---|');
const reference = results['node + npm meshoptimizer'];
const refWall = median(reference.map((r) => r.wall)), refPeak = median(reference.map((r) => r.peakMB));
for (const [name, runs] of Object.entries(results)) {
  const wall = median(runs.map((r) => r.wall)), peak = median(runs.map((r) => r.peakMB));
  console.log(`| ${name} | ${wall.toFixed(2)} | ${peak.toFixed(0)} | ${(wall / refWall).toFixed(2)} | ${(peak / refPeak).toFixed(2)} |`);
}
const all = median(results['lodkit simplify, every core'].map((r) => r.wall));
const one = median(results['lodkit simplify --threads 1'].map((r) => r.wall));
console.log(`\nlodkit every core vs one thread: ${(one / all).toFixed(2)}x`);
