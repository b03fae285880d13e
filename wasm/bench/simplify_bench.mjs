// The WASM package against npm meshoptimizer's simplifyWithAttributes, and against our own native
// build, on the same meshes in the same run. A benchmark program, not a test: it prints figures.
//
//   node wasm/bench/simplify_bench.mjs [--ratio 0.1] [--runs 3] [--samples 200000] [mesh names...]
//
// Needs wasm/dist (the WASM build), build/native/wasm/lodkit_wasm_reference (the native build; the
// native column is left out without it) and ../shared/data/meshes.
//
// Per mesh, with attributes (OFF meshes: smooth normals + a colour field; pirate.obj: its normals and
// UVs), the same target face count for everybody:
//   ours       lodkit.simplify, the default full scheme (Hoppe 1999 quadric, memoryless, volume)
//   ours/ends  LodkitSimplifier.simplifyWithAttributes: the meshoptimizer-shaped call (endpoints)
//   meshopt    MeshoptSimplifier.simplifyWithAttributes (npm meshoptimizer, its own WASM build)
//   native     the same call as `ours` through the native build of the C layer (g++ -O3)
// Times are the median of --runs runs of the call alone (no file reading). Throughput is input
// triangles per second. Accuracy is our measure (lodkit.measure, both directions, --samples points
// per mesh) of each result against the input: geometric rms relative to the bounding-box diagonal,
// and rms per attribute group. Attribute weights: ours uses the core's default α per kind (as
// report.attributeWeights gives them, repeated for each float of a group). A meshoptimizer weight means
// something else — its attribute quadric grows with the area merged into a vertex, α does not
// (SimplifyOptions.meshoptWeights) — so the weight both meshoptimizer-shaped calls get is α divided by
// the factor the core applies to meshoptimizer weights on this mesh and target, read from the report of
// a call with meshoptWeights and unit weights: all three columns then balance attributes alike.

import * as lodkit from '../js/index.mjs';
import { MeshoptSimplifier } from 'meshoptimizer';
import { referenceHelper, runReference } from '../test/reference.mjs';
import { loadMeshes, median, parseArguments, timed } from './bench_support.mjs';


function perFloatWeights(layout, groupWeights) {
  const weights = [];
  layout.forEach((group, g) => {
    for (let i = 0; i < group.width; ++i) weights.push(groupWeights[g]);
  });
  return weights;
}

function accuracy(original, simplified, samples) {
  const report = lodkit.measure(original, simplified, { samples });
  return { geometric: report.relativeRms, attributes: report.attributes.map((a) => a.rms) };
}

const format = (value, digits = 3) => (Number.isFinite(value) ? value.toPrecision(digits) : '—');

async function main() {
  const options = parseArguments(process.argv.slice(2), { ratio: 0.1, runs: 3, samples: 200000 });
  await lodkit.ready;
  await MeshoptSimplifier.ready;
  const helper = referenceHelper();
  const rows = [];
  for (const { name, mesh } of loadMeshes(options.meshes)) {
    const faces = mesh.indices.length / 3;
    const targetFaces = Math.floor(faces * options.ratio);
    const m = mesh.attributes.length / (mesh.positions.length / 3);
    const original = { indices: mesh.indices, positions: mesh.positions, attributes: mesh.attributes, attributeLayout: mesh.attributeLayout };
    const withOriginalVertices = (indices) => ({ ...original, indices });

    const ourOptions = { targetFaces, attributeLayout: mesh.attributeLayout };
    const ours = timed(options.runs, () => lodkit.simplify(mesh.indices, mesh.positions, mesh.attributes, ourOptions));
    const alphas = ours.result.report.attributeWeights;
    const probe = lodkit.simplify(mesh.indices, mesh.positions, mesh.attributes,
      { ...ourOptions, weights: alphas.map(() => 1), meshoptWeights: true });
    const weights = perFloatWeights(mesh.attributeLayout, alphas.map((alpha, g) => alpha / probe.report.attributeWeights[g]));
    const ends = timed(options.runs, () =>
      lodkit.LodkitSimplifier.simplifyWithAttributes(mesh.indices, mesh.positions, 3, mesh.attributes, m, weights, null, targetFaces * 3, 1, []));
    const theirs = timed(options.runs, () =>
      MeshoptSimplifier.simplifyWithAttributes(mesh.indices, mesh.positions, 3, mesh.attributes, m, weights, null, targetFaces * 3, 1, []));
    let nativeSeconds = NaN;
    if (helper !== null) {
      const runs = [];
      for (let run = 0; run < options.runs; ++run) {
        runs.push(runReference(helper, 'simplify', ourOptions, { indices: mesh.indices, positions: mesh.positions, attributes: mesh.attributes }).seconds);
      }
      nativeSeconds = median(runs);
    }

    const oursAccuracy = accuracy(original, {
      indices: ours.result.indices, positions: ours.result.positions, attributes: ours.result.attributes, attributeLayout: mesh.attributeLayout,
    }, options.samples);
    const endsAccuracy = accuracy(original, withOriginalVertices(ends.result[0]), options.samples);
    const theirsAccuracy = accuracy(original, withOriginalVertices(theirs.result[0]), options.samples);
    console.log(`${name}: done (α per group ${alphas.map((w) => format(w, 2)).join(' ')}; meshoptimizer weight per float ${weights.map((w) => format(w, 2)).join(' ')})`);
    rows.push({ name, faces, targetFaces, ours, ends, theirs, nativeSeconds, oursAccuracy, endsAccuracy, theirsAccuracy, layout: mesh.attributeLayout });
  }

  console.log(`\nratio ${options.ratio}, median of ${options.runs} runs, ${options.samples} measure samples per direction\n`);
  console.log('mesh            faces   target | faces out: ours ends meshopt | Mtri/s: wasm native meshopt | wasm/native wasm/meshopt');
  for (const row of rows) {
    const throughput = (seconds) => row.faces / seconds / 1e6;
    console.log(
      `${row.name.padEnd(14)} ${String(row.faces).padStart(6)} ${String(row.targetFaces).padStart(8)} | ` +
        `${row.ours.result.indices.length / 3} ${row.ends.result[0].length / 3} ${row.theirs.result[0].length / 3} | ` +
        `${format(throughput(row.ours.seconds))} ${format(throughput(row.nativeSeconds))} ${format(throughput(row.theirs.seconds))} | ` +
        `${format(row.nativeSeconds / row.ours.seconds)} ${format(row.theirs.seconds / row.ours.seconds)}`,
    );
  }
  console.log('\naccuracy (our measure): relative geometric rms, and rms per attribute group; ratio = ours / meshopt (< 1: ours better)');
  for (const row of rows) {
    const groups = row.layout.map((group) => group.kind);
    const describe = (acc) => `geo ${format(acc.geometric)} ` + groups.map((kind, i) => `${kind} ${format(acc.attributes[i])}`).join(' ');
    const ratio = (acc) => `geo ${format(acc.geometric / row.theirsAccuracy.geometric)} ` +
      groups.map((kind, i) => `${kind} ${format(acc.attributes[i] / row.theirsAccuracy.attributes[i])}`).join(' ');
    console.log(`${row.name}`);
    console.log(`  meshopt    ${describe(row.theirsAccuracy)}`);
    console.log(`  ours       ${describe(row.oursAccuracy)}   ratio ${ratio(row.oursAccuracy)}`);
    console.log(`  ours/ends  ${describe(row.endsAccuracy)}   ratio ${ratio(row.endsAccuracy)}`);
    console.log(`  ours/ends time ${format(row.ends.seconds * 1000)} ms, ${format(row.faces / row.ends.seconds / 1e6)} Mtri/s`);
  }
}

await main();
