// LODkit's CLI next to npm meshoptimizer 1.3.0 on the same inputs at the same face ratios, every result
// measured with LODkit's own measure (`lodkit measure ORIGINAL RESULT --json`). Issue 3, part 4; see
// bench/README.md for the weight conversion and the figures. A benchmark, not a test.
//
// usage: node bench/meshopt_comparison.mjs [--out DIR] [--samples N] [--ratios 0.01,0.05,...]
//          [--inputs grid,bunny,fandisk,pirate,engine] [--weight K=V,...] [--meshopt-weights ours|recommended|both]
//          [--attribute-fit] (ours with the final attribute fit, lodkit --attribute-fit)
//          [--json FILE]
// Needs build/native/lodkit and build/native/bench/paper_tables (for the colour grid) and ../shared/data.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { MeshoptSimplifier } from 'meshoptimizer';
import { NodeIO } from '@gltf-transform/core';
import { readObj, readOff, withCreaseNormals, writeObj } from './mesh_io.mjs';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const data = path.resolve(repo, '../shared/data');
const lodkit = path.join(repo, 'build/native/lodkit');
const paperTables = path.join(repo, 'build/native/bench/paper_tables');

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 && at + 1 < args.length ? args[at + 1] : fallback;
};
const out = path.resolve(repo, option('--out', 'build/meshopt_comparison'));
const samples = Number(option('--samples', '250000'));
const ratios = option('--ratios', '0.01,0.05,0.1,0.25').split(',').map(Number);
const inputNames = option('--inputs', 'grid,bunny,fandisk,pirate,engine').split(',');
const weightOverride = option('--weight', '');
const attributeFit = args.includes('--attribute-fit');
const meshoptWeights = option('--meshopt-weights', 'both');
const jsonOut = option('--json', '');
const creaseDegrees = 30;

// LODkit's CLI defaults (core/src/attributes.cpp, defaultAttributeWeight), overridable by --weight.
const ourWeights = { normal: 0.01, color: 0.03, texcoord: 0.1 };
for (const pair of weightOverride.split(',').filter(Boolean)) {
  const [k, v] = pair.split('=');
  ourWeights[k === 'uv' ? 'texcoord' : k] = Number(v);
}
// meshoptimizer README: "for normalized attributes like normals and vertex colors, a weight around 1.0
// is usually appropriate". It has no advice for UVs; 1.0 per unit of UV is used.
const recommendedWeights = { normal: 1.0, color: 1.0, texcoord: 1.0 };

mkdirSync(out, { recursive: true });

// ---- inputs ---------------------------------------------------------------------------------------
function prepareInputs() {
  const inputs = [];
  for (const name of inputNames) {
    if (name === 'grid') {
      const file = path.join(out, 'grid.obj');
      if (!existsSync(file)) execFileSync(paperTables, ['--data', data, '--write-grid', file], { stdio: 'ignore' });
      inputs.push({ name: 'colour grid 200×200', file, kind: 'obj' });
    } else if (name === 'bunny' || name === 'fandisk') {
      const source = path.join(data, `meshes/${name === 'bunny' ? 'bunny00' : 'fandisk'}.off`);
      if (!existsSync(source)) {
        console.error(`skipped ${name}: ${source} is absent`);
        continue;
      }
      const file = path.join(out, `${name}_crease${creaseDegrees}.obj`);
      if (!existsSync(file)) writeObj(file, withCreaseNormals(readOff(source), creaseDegrees));
      inputs.push({ name: `${name} (crease normals ${creaseDegrees}°)`, file, kind: 'obj' });
    } else if (name === 'pirate') {
      const file = path.join(data, 'meshes/pirate.obj');
      if (existsSync(file)) inputs.push({ name: 'pirate.obj (UV + normals)', file, kind: 'obj' });
      else console.error(`skipped pirate: ${file} is absent`);
    } else if (name === 'engine') {
      const file = path.join(data, 'gltf/2CylinderEngine.glb');
      if (existsSync(file)) inputs.push({ name: '2CylinderEngine.glb', file, kind: 'glb' });
      else console.error(`skipped engine: ${file} is absent`);
    }
  }
  return inputs;
}

// ---- meshoptimizer --------------------------------------------------------------------------------
// Packs a mesh's streams into one interleaved attribute buffer plus one weight per float.
// Weights: the runs pass either our α or meshoptimizer's recommended 1 per float. Neither is an exact
// conversion: meshoptimizer's attribute quadric grows with the area merged into a vertex and α does not,
// so α corresponds to a weight of α / √(A₀ / √r) (SimplifyOptions::meshoptWeights; about 0.2–1.6 for our
// defaults on these meshes): the α runs weigh attributes far less than we do, the w = 1 runs about as much.
// The tables take the best run per column, so they cover both.
function packAttributes(streams, weights) {
  const count = streams.length ? streams[0].values.length / streams[0].width : 0;
  const stride = streams.reduce((sum, s) => sum + s.width, 0);
  const packed = new Float32Array(count * stride);
  const perFloat = [];
  let offset = 0;
  for (const s of streams) {
    for (let v = 0; v < count; ++v)
      for (let k = 0; k < s.width; ++k) packed[v * stride + offset + k] = s.values[v * s.width + k];
    for (let k = 0; k < s.width; ++k) perFloat.push(weights[s.kind] ?? 0);
    offset += s.width;
  }
  return { packed, stride, perFloat };
}

function unpackAttributes(streams, packed, stride) {
  let offset = 0;
  for (const s of streams) {
    const count = s.values.length / s.width;
    for (let v = 0; v < count; ++v)
      for (let k = 0; k < s.width; ++k) s.values[v * s.width + k] = packed[v * stride + offset + k];
    offset += s.width;
  }
}

// Simplifies one mesh with a meshopt mode; returns { positions, indices, streams } (may alias copies).
// `ratio` is a fraction of the faces, or { faces } for an exact face target.
function meshoptSimplify(mesh, ratio, mode, weights) {
  const faces = typeof ratio === 'object' ? ratio.faces : Math.floor((mesh.indices.length / 3) * ratio);
  const target = Math.max(3, faces * 3);
  const positions = Float32Array.from(mesh.positions);
  const streams = mesh.streams.map((s) => ({ ...s, values: Float32Array.from(s.values) }));
  const { packed, stride, perFloat } = packAttributes(streams, weights);
  const flt = 3.4e38; // no error bound: the face target decides, as with our --ratio
  if (mode === 'simplifyWithAttributes') {
    const [indices] = MeshoptSimplifier.simplifyWithAttributes(
      Uint32Array.from(mesh.indices), positions, 3, packed, Math.max(stride, 1), perFloat, null, target, flt);
    return { positions, indices, streams };
  }
  const indices = Uint32Array.from(mesh.indices);
  const [count] = MeshoptSimplifier.simplifyWithUpdate(
    indices, positions, 3, packed, Math.max(stride, 1), perFloat, null, target, flt);
  unpackAttributes(streams, packed, stride);
  for (const s of streams) {
    if (s.kind !== 'normal') continue;
    for (let v = 0; v < s.values.length; v += 3) {
      const l = Math.hypot(s.values[v], s.values[v + 1], s.values[v + 2]) || 1;
      for (let k = 0; k < 3; ++k) s.values[v + k] /= l;
    }
  }
  return { positions, indices: indices.slice(0, count), streams };
}

const semanticKind = { NORMAL: 'normal', TEXCOORD_0: 'texcoord', COLOR_0: 'color' };

// glTF: every triangle primitive simplified on its own (as gltf-transform's simplify() does).
async function meshoptGlb(input, ratio, mode, weights, file) {
  const io = new NodeIO();
  const document = await io.read(input);
  for (const gltfMesh of document.getRoot().listMeshes()) {
    for (const primitive of gltfMesh.listPrimitives()) {
      if (primitive.getMode() !== 4) continue;
      const position = primitive.getAttribute('POSITION');
      const streams = [];
      for (const semantic of primitive.listSemantics()) {
        if (!semanticKind[semantic]) continue;
        const accessor = primitive.getAttribute(semantic);
        streams.push({ kind: semanticKind[semantic], width: accessor.getElementSize(), values: Float32Array.from(accessor.getArray()), semantic });
      }
      const indexAccessor = primitive.getIndices();
      const indices = indexAccessor
        ? Uint32Array.from(indexAccessor.getArray())
        : Uint32Array.from({ length: position.getCount() }, (_, i) => i);
      const result = meshoptSimplify({ positions: Float32Array.from(position.getArray()), indices, streams }, ratio, mode, weights);
      if (result.indices.length === 0) {
        // Simplified away entirely: a primitive with no triangles is not valid glTF, so it goes.
        primitive.dispose();
        continue;
      }
      position.setArray(result.positions);
      for (const s of result.streams) primitive.getAttribute(s.semantic).setArray(s.values);
      if (indexAccessor) indexAccessor.setArray(result.indices);
      else primitive.setIndices(document.createAccessor().setType('SCALAR').setArray(result.indices).setBuffer(position.getBuffer()));
    }
    if (gltfMesh.listPrimitives().length === 0) gltfMesh.dispose();
  }
  await io.write(file, document);
}

// ---- measuring ------------------------------------------------------------------------------------
function measure(original, result) {
  const report = JSON.parse(
    execFileSync(lodkit, ['measure', original, result, '--json', '--samples', String(samples)], { encoding: 'utf8' }));
  const attributes = {};
  for (const a of report.attributes) attributes[a.kind] = a.rms;
  return { geometry: report.relativeRmsDistance, attributes };
}

function faceCount(file) {
  const info = JSON.parse(execFileSync(lodkit, ['info', file, '--json'], { encoding: 'utf8' }));
  return info.meshes.reduce((sum, m) => sum + m.triangles, 0);
}

function ours(input, ratio, file, faces = 0) {
  const weightArg = Object.entries(ourWeights).map(([k, v]) => `${k === 'texcoord' ? 'uv' : k}=${v}`).join(',');
  execFileSync(lodkit, ['simplify', input.file, '-o', file, ...(faces ? ['--faces', String(faces)] : ['--ratio', String(ratio)]), '--weight', weightArg, ...(attributeFit ? ['--attribute-fit'] : []), '--force', '--samples', '10000'], { stdio: 'ignore' });
}

// meshopt at the face count LODkit reached (equal face counts). OBJ: one mesh, that exact target. glTF:
// per-primitive targets share one ratio, found by bisection so the total is as close to `faces` as it
// gets without exceeding it (small primitives stop early at their borders, so the ratio ends up lower
// than LODkit's).
async function theirs(input, faces, mode, weights, file) {
  if (input.kind !== 'glb') {
    const result = meshoptSimplify(readObj(input.file), { faces }, mode, weights);
    writeObj(file, result, result.indices);
    return;
  }
  let lo = 0, hi = 1, best = 0;
  for (let step = 0; step < 8; ++step) {
    const mid = (lo + hi) / 2;
    await meshoptGlb(input.file, mid, mode, weights, file);
    if (faceCount(file) <= faces) (best = mid), (lo = mid);
    else hi = mid;
  }
  await meshoptGlb(input.file, best, mode, weights, file);
}

// ---- main -----------------------------------------------------------------------------------------
await MeshoptSimplifier.ready;
const modes = [];
for (const set of meshoptWeights === 'both' ? ['ours', 'recommended'] : [meshoptWeights])
  for (const mode of ['simplifyWithAttributes', 'simplifyWithUpdate'])
    modes.push({ mode, set, weights: set === 'ours' ? ourWeights : recommendedWeights, label: `${mode === 'simplifyWithUpdate' ? 'update' : 'attributes'}/${set === 'ours' ? 'α' : 'w=1'}` });

const rows = [];
for (const input of prepareInputs()) {
  const extension = input.kind === 'glb' ? '.glb' : '.obj';
  const base = path.basename(input.file).replace(/\.[^.]+$/, '');
  for (const ratio of ratios) {
    const tag = `${base}_${ratio}`;
    const ourFile = path.join(out, `${tag}_lodkit${extension}`);
    ours(input, ratio, ourFile);
    const row = { input: input.name, ratio, ours: { faces: faceCount(ourFile), ...measure(input.file, ourFile) }, meshopt: [] };
    for (const m of modes) {
      const file = path.join(out, `${tag}_${m.mode}_${m.set}${extension}`);
      await theirs(input, row.ours.faces, m.mode, m.weights, file);
      row.meshopt.push({ label: m.label, faces: faceCount(file), ...measure(input.file, file) });
    }
    rows.push(row);
    // When meshopt cannot get down to our face count (glTF: borders of small primitives), compare at its
    // count too: ours rerun with --faces at the fewest faces any meshopt run reached.
    const fewest = Math.min(...row.meshopt.map((m) => m.faces));
    if (fewest > 1.05 * row.ours.faces) {
      const again = path.join(out, `${tag}_lodkit_at_meshopt_faces${extension}`);
      ours(input, ratio, again, fewest);
      rows.push({ ...row, input: `${input.name} (ours at meshopt's count)`, ours: { faces: faceCount(again), ...measure(input.file, again) } });
    }
    process.stderr.write(`${input.name} ${ratio}: done\n`);
  }
}

// The comparison is against meshoptimizer's better mode per figure: the lowest geometric rms and, per
// attribute kind, the lowest attribute rms among all the meshopt runs of that row.
const kinds = ['color', 'normal', 'texcoord'];
const quotient = (a, b) => (b < 1e-12 ? 'n/a (theirs exact)' : (a / b).toFixed(2));
const format = (x) => (x === undefined ? '–' : x < 0.001 ? x.toExponential(2) : x.toPrecision(3));
console.log(`samples ${samples} per direction; our weights ${JSON.stringify(ourWeights)}${attributeFit ? " with the attribute fit" : ""}; meshopt runs: ${modes.map((m) => m.label).join(', ')}`);
console.log('| input | ratio | ours faces | ours geom rms | best meshopt geom rms (run) | geom ratio | attribute | ours rms | best meshopt rms (run) | attr ratio |');
console.log('|---|---|---|---|---|---|---|---|---|---|');
for (const row of rows) {
  const bestGeom = row.meshopt.reduce((a, b) => (b.geometry < a.geometry ? b : a));
  const present = kinds.filter((k) => row.ours.attributes[k] !== undefined);
  const lines = present.length ? present : [null];
  lines.forEach((kind, i) => {
    const geometry = i === 0
      ? `${row.ours.faces} | ${format(row.ours.geometry)} | ${format(bestGeom.geometry)} (${bestGeom.label}, ${bestGeom.faces} f) | ${quotient(row.ours.geometry, bestGeom.geometry)}`
      : ' | | | ';
    let attribute = '– | – | – | –';
    if (kind) {
      const best = row.meshopt.reduce((a, b) => (b.attributes[kind] < a.attributes[kind] ? b : a));
      attribute = `${kind} | ${format(row.ours.attributes[kind])} | ${format(best.attributes[kind])} (${best.label}) | ${quotient(row.ours.attributes[kind], best.attributes[kind])}`;
    }
    console.log(`| ${i === 0 ? row.input : ''} | ${i === 0 ? `${ratio100(row.ratio)} %` : ''} | ${geometry} | ${attribute} |`);
  });
}
function ratio100(r) {
  return +(r * 100).toFixed(2);
}
if (jsonOut) writeFileSync(path.resolve(repo, jsonOut), JSON.stringify({ samples, ourWeights, rows }, null, 1));
