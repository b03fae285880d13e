// The `lodkit` CLI end to end: every shared asset's output validates with 0 errors (Khronos
// gltf-validator), bad files have their documented outcomes (exit code, one-line error naming file and
// JSON pointer, no output file), generated hostile inputs are refused, a skinned and morphed asset keeps
// valid weights and targets, and outputs never overwrite inputs.
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync, copyFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { validateBytes } from 'gltf-validator';
import { Document, NodeIO } from '@gltf-transform/core';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
// LODKIT_CLI picks another build of the binary (e.g. build/<yours>/lodkit while experimenting).
const lodkit = process.env.LODKIT_CLI ?? join(root, 'build', 'native', 'lodkit');
const shared = join(root, 'tests', 'data');
const haveBinary = existsSync(lodkit);
const haveShared = existsSync(shared);
const work = mkdtempSync(join(tmpdir(), 'lodkit-cli-'));
after(() => rmSync(work, { recursive: true, force: true }));

function run(...args) {
  const result = spawnSync(lodkit, args, { encoding: 'utf8' });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

async function validate(path) {
  const bytes = new Uint8Array(readFileSync(path));
  const report = await validateBytes(bytes, { uri: path, maxIssues: 50 });
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  return { errors: report.issues.numErrors, detail: errors.map((m) => `${m.code} ${m.pointer ?? ''} ${m.message}`).join('\n') };
}

const skipBinary = haveBinary ? false : `skipped: ${lodkit} is not built`;
const skipShared = !haveBinary ? skipBinary : haveShared ? false : `${shared} is missing`;

test('every shared glTF asset and mesh gives validator-clean outputs', { skip: skipShared }, async () => {
  const inputs = [
    ...readdirSync(join(shared, 'gltf')).map((f) => join(shared, 'gltf', f)),
    ...readdirSync(join(shared, 'meshes')).map((f) => join(shared, 'meshes', f)),
  ];
  for (const input of inputs) {
    const name = input.split('/').pop().replace(/\.\w+$/, '');
    for (const output of [join(work, `${name}.lods.glb`), join(work, `${name}.simplified.gltf`)]) {
      const command = output.endsWith('.glb') ? ['lods', input, '-o', output] : ['simplify', input, '-o', output, '--ratio', '0.25'];
      // Fewer measure samples than the default: the error figures do not matter here, validity does.
      const result = run(...command, '--json', '--samples', '20000');
      assert.equal(result.code, 0, `${command.join(' ')}: ${result.stderr}`);
      const report = JSON.parse(result.stdout).files[0];
      assert.equal(report.output, output);
      assert.ok(report.levels.length >= 1);
      const { errors, detail } = await validate(output);
      assert.equal(errors, 0, `${output}:\n${detail}`);
    }
  }
});

test('the nodes and shared-vertices layouts validate too', { skip: skipShared }, async () => {
  const input = join(shared, 'meshes', 'pirate.obj');
  for (const layout of ['nodes', 'shared-vertices']) {
    const output = join(work, `pirate.${layout}.glb`);
    const result = run('lods', input, '-o', output, '--layout', layout, '--levels', '1,0.5,0.2');
    assert.equal(result.code, 0, result.stderr);
    const { errors, detail } = await validate(output);
    assert.equal(errors, 0, detail);
  }
});

test('shared bad files: documented outcomes', { skip: skipShared }, () => {
  const bad = join(shared, 'bad');
  // [file, exit code, expected stderr fragment, output written?]
  const outcomes = [
    ['BoxBadNormals.glb', 0, 'warning: ' + join(bad, 'BoxBadNormals.glb') + ': /meshes/0/primitives/0/attributes/NORMAL: zero-length normals replaced', true],
    ['BoxWithInfinites.glb', 2, join(bad, 'BoxWithInfinites.glb') + ': /accessors/2: element 0 component 0 is -infinity', false],
    ['IndexOutOfRange/IndexOutOfRange.gltf', 0, '/meshes/0/primitives/0/indices: dropped 1 of 12 triangles', true],
    ['IndexOutOfRange/AllIndicesOutOfRange.gltf', 2, '/meshes/0/primitives/0/indices: all 12 triangles', false],
    ['MissingBin/BoxTextured.gltf', 2, '/buffers/0/uri: cannot open', false],
    ['NoScene.gltf', 3, 'no triangle meshes to simplify', false],
  ];
  for (const [file, code, fragment, written] of outcomes) {
    const output = join(work, 'bad-' + file.replace(/\//g, '_') + '.glb');
    const result = run('lods', join(bad, file), '-o', output);
    assert.equal(result.code, code, `${file}: ${result.stderr}`);
    assert.ok(result.stderr.includes(fragment), `${file}: ${result.stderr}`);
    assert.equal(existsSync(output), written, file);
    if (code !== 0) assert.equal(result.stderr.trim().split('\n').length, 1, `one line: ${result.stderr}`);
  }
});

test('generated hostile inputs are refused with one line and no output', { skip: skipBinary }, () => {
  const square = { asset: { version: '2.0' }, buffers: [{ byteLength: 36, uri: '../../etc/passwd' }] };
  const cases = [
    ['traversal.gltf', JSON.stringify(square), "/buffers/0/uri: refused URI '../../etc/passwd'"],
    ['fileuri.gltf', JSON.stringify({ ...square, buffers: [{ byteLength: 36, uri: 'file:///etc/passwd' }] }), 'URI scheme'],
    ['deep.gltf', '{"asset":{"version":"2.0"},"extras":' + '['.repeat(100000) + ']'.repeat(100000) + '}', 'JSON nests deeper than 128 levels'],
    ['truncated.glb', Buffer.concat([Buffer.from('glTF'), Buffer.from([2, 0, 0, 0, 0, 1, 0, 0])]), 'GLB header: truncated'],
  ];
  for (const [name, content, fragment] of cases) {
    const input = join(work, name);
    writeFileSync(input, content);
    const output = join(work, name + '.out.glb');
    const result = run('simplify', input, '-o', output);
    assert.equal(result.code, 2, `${name}: ${result.stderr}`);
    assert.ok(result.stderr.includes(`${input}: `) && result.stderr.includes(fragment), `${name}: ${result.stderr}`);
    assert.equal(existsSync(output), false);
  }
});

test('outputs never overwrite the input or an existing file without --force', { skip: skipShared }, () => {
  const input = join(work, 'box-input.glb');
  copyFileSync(join(shared, 'gltf', 'BoxTextured.glb'), input);
  const before = readFileSync(input);
  let result = run('simplify', input, '-o', input);
  assert.equal(result.code, 4);
  assert.match(result.stderr, /is the input \(use --force to overwrite it\)/);
  assert.deepEqual(readFileSync(input), before);
  const output = join(work, 'box-existing.glb');
  writeFileSync(output, 'keep me');
  result = run('simplify', input, '-o', output);
  assert.equal(result.code, 4);
  assert.equal(readFileSync(output, 'utf8'), 'keep me');
  result = run('simplify', input, '-o', output, '--force');
  assert.equal(result.code, 0, result.stderr);
  assert.ok(statSync(output).size > 100);
  assert.equal(readdirSync(work).filter((f) => f.includes('.tmp-')).length, 0, 'no temporary files left');
});

test('every command answers --help; bad usage exits 1', { skip: skipBinary }, () => {
  for (const command of ['simplify', 'lods', 'measure', 'info']) {
    const result = run(command, '--help');
    assert.equal(result.code, 0);
    assert.match(result.stdout, new RegExp(`usage: lodkit ${command}`));
  }
  assert.equal(run('--help').code, 0);
  assert.equal(run('frobnicate').code, 1);
  assert.equal(run('simplify', 'a.glb').code, 1);
  assert.equal(run('lods', 'a.glb', '-o', 'b.fbx').code, 1);
});

test('--lock-borders keeps every open-border vertex of mesh_with_border where it was', { skip: skipShared }, () => {
  const input = join(shared, 'meshes', 'mesh_with_border.off');
  const words = readFileSync(input, 'utf8').split(/\s+/).filter((word) => word.length > 0);
  const [vertexCount, faceCount] = [Number(words[1]), Number(words[2])];
  const position = (v) => words.slice(4 + 3 * v, 7 + 3 * v).map((x) => Math.fround(Number(x))).join(' ');
  const edges = new Map();
  let at = 4 + 3 * vertexCount;
  for (let f = 0; f < faceCount; ++f) {
    const corners = words.slice(at + 1, at + 1 + Number(words[at])).map(Number);
    at += 1 + corners.length;
    corners.forEach((a, k) => {
      const b = corners[(k + 1) % corners.length];
      const key = Math.min(a, b) + ',' + Math.max(a, b);
      edges.set(key, (edges.get(key) ?? 0) + 1);
    });
  }
  const border = new Set();
  for (const [key, count] of edges) if (count === 1) for (const v of key.split(',')) border.add(position(Number(v)));
  const kept = (extra) => {
    const output = join(work, `locked${extra.length}.obj`);
    const result = run('simplify', input, '-o', output, '--ratio', '0.1', '--force', ...extra);
    assert.equal(result.code, 0, result.stderr);
    const vertices = new Set(readFileSync(output, 'utf8').split('\n').filter((line) => line.startsWith('v '))
      .map((line) => line.split(/\s+/).slice(1, 4).map((x) => Math.fround(Number(x))).join(' ')));
    return [...border].filter((p) => vertices.has(p)).length;
  };
  assert.ok(border.size > 50, `${border.size} border vertices`);
  assert.equal(kept(['--lock-borders']), border.size);
  assert.ok(kept([]) < border.size, 'without the lock some border vertices go');
});

test('an option the command does not read is refused, naming it, before anything is read or written', { skip: skipBinary }, () => {
  const output = join(work, 'never-written.glb');
  const cases = [
    [['simplify', 'in.glb', '-o', output, '--no-volum'], "unknown option --no-volum for 'simplify'"],
    [['simplify', 'in.glb', '-o', output, '--lock-border'], "unknown option --lock-border for 'simplify'"],
    [['simplify', 'in.glb', '-o', output, '--levels', '1,0.5'], "unknown option --levels for 'simplify'"],
    [['lods', 'in.glb', '-o', output, '--ratio', '0.5'], "unknown option --ratio for 'lods'"],
    [['measure', 'a.glb', 'b.glb', '--weight', 'normal=1'], "unknown option --weight for 'measure'"],
    [['info', 'in.glb', '--samples', '10'], "unknown option --samples for 'info'"],
  ];
  for (const [args, message] of cases) {
    const result = run(...args);
    assert.equal(result.code, 1, `${args.join(' ')}: ${result.stderr}`);
    assert.ok(result.stderr.includes(message), `${args.join(' ')}: ${result.stderr}`);
    assert.equal(existsSync(output), false);
  }
});

test('measure: identical files are 0 apart; a simplified file is measurably apart', { skip: skipShared }, () => {
  const input = join(shared, 'meshes', 'fandisk.off');
  let result = run('measure', input, input, '--samples', '20000', '--json');
  assert.equal(result.code, 0, result.stderr);
  let report = JSON.parse(result.stdout);
  // Closest-point arithmetic leaves round-off far below any real deviation.
  assert.ok(report.rmsDistance < 1e-9 * report.diagonal, `rms ${report.rmsDistance}`);
  assert.ok(report.maxDistance < 1e-9 * report.diagonal, `max ${report.maxDistance}`);
  const output = join(work, 'fandisk.simplified.obj');
  assert.equal(run('simplify', input, '-o', output, '--ratio', '0.1').code, 0);
  result = run('measure', input, output, '--samples', '20000', '--json');
  report = JSON.parse(result.stdout);
  assert.ok(report.rmsDistance > 0 && report.rmsDistance < 0.01 * report.diagonal, JSON.stringify(report));
  assert.ok(report.hausdorffDistance >= report.rmsDistance);
});

test('a skinned and morphed asset keeps weights summing to 1, its joints and its targets', { skip: skipBinary }, async () => {
  // A 9×9 grid skinned to three joints (left half on joints 0/1, right half on 1/2) with one morph target.
  const document = new Document();
  const buffer = document.createBuffer();
  const n = 9;
  const positions = [], normals = [], joints = [], weights = [], lift = [], indices = [];
  for (let half = 0; half < 2; half++) {
    const base = positions.length / 3;
    for (let i = 0; i < 5; i++) {
      for (let j = 0; j < n; j++) {
        const x = (half * 4 + i) / (n - 1), y = j / (n - 1);
        positions.push(x, y, 0);
        normals.push(0, 0, 1);
        const w = half ? (x - 0.5) * 2 : x * 2;
        weights.push(1 - w, w, 0, 0);
        joints.push(half, half + 1, 0, 0);
        lift.push(0, 0, x);
      }
    }
    for (let i = 0; i < 4; i++) {
      for (let j = 0; j + 1 < n; j++) {
        const a = base + i * n + j, b = a + n;
        indices.push(a, b, b + 1, a, b + 1, a + 1);
      }
    }
  }
  const accessor = (type, array) => document.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const target = document.createPrimitiveTarget().setAttribute('POSITION', accessor('VEC3', new Float32Array(lift)));
  const primitive = document.createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', new Float32Array(positions)))
    .setAttribute('NORMAL', accessor('VEC3', new Float32Array(normals)))
    .setAttribute('JOINTS_0', accessor('VEC4', new Uint16Array(joints)))
    .setAttribute('WEIGHTS_0', accessor('VEC4', new Float32Array(weights)))
    .setIndices(accessor('SCALAR', new Uint16Array(indices)))
    .addTarget(target);
  const mesh = document.createMesh('skinned').addPrimitive(primitive).setWeights([0]);
  const jointNodes = [0, 1, 2].map((k) => document.createNode(`joint${k}`).setTranslation([0.5 * k, 0, 0]));
  const skin = document.createSkin();
  for (const joint of jointNodes) skin.addJoint(joint);
  skin.setInverseBindMatrices(accessor('MAT4', new Float32Array([0, 1, 2].flatMap((k) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -0.5 * k, 0, 0, 1]))));
  const body = document.createNode('body').setMesh(mesh).setSkin(skin);
  jointNodes[0].addChild(jointNodes[1]);
  jointNodes[1].addChild(jointNodes[2]);
  document.createScene().addChild(body).addChild(jointNodes[0]);
  const io = new NodeIO();
  const input = join(work, 'skinned.glb');
  writeFileSync(input, await io.writeBinary(document));

  const output = join(work, 'skinned.lods.glb');
  const result = run('lods', input, '-o', output, '--levels', '1,0.5,0.25,0.1');
  assert.equal(result.code, 0, result.stderr);
  const { errors, detail } = await validate(output);
  assert.equal(errors, 0, detail);
  const written = await io.readBinary(new Uint8Array(readFileSync(output)));
  const meshes = written.getRoot().listMeshes();
  assert.equal(meshes.length, 4);
  for (const level of meshes) {
    for (const prim of level.listPrimitives()) {
      const w = prim.getAttribute('WEIGHTS_0').getArray();
      const j = prim.getAttribute('JOINTS_0').getArray();
      for (let v = 0; v < w.length / 4; v++) {
        const sum = w[4 * v] + w[4 * v + 1] + w[4 * v + 2] + w[4 * v + 3];
        assert.ok(Math.abs(sum - 1) < 1e-6, `weights sum ${sum}`);
        for (let k = 0; k < 4; k++) assert.ok(j[4 * v + k] <= 2);
      }
      assert.equal(prim.listTargets().length, 1);
      assert.equal(prim.listTargets()[0].getAttribute('POSITION').getCount(), prim.getAttribute('POSITION').getCount());
    }
  }
  assert.equal(written.getRoot().listSkins().length, 1);
});

test('info lists meshes, primitives, attributes, triangles and wedges per vertex', { skip: skipShared }, () => {
  const result = run('info', join(shared, 'gltf', 'BoxTextured.glb'), '--json');
  assert.equal(result.code, 0, result.stderr);
  const report = JSON.parse(result.stdout);
  assert.equal(report.meshes.length, 1);
  const [mesh] = report.meshes;
  // A cube with per-face normals and UVs: 8 corners, each with 3 wedges (one per adjacent face).
  assert.equal(mesh.triangles, 12);
  assert.equal(mesh.vertices, 8);
  assert.equal(mesh.wedges, 24);
  assert.equal(mesh.wedgesPerVertex, 3);
  assert.deepEqual(mesh.primitives[0].attributes, ['POSITION', 'NORMAL', 'TEXCOORD_0']);
});

test('--faces and --errors drive the targets', { skip: skipShared }, () => {
  const input = join(shared, 'meshes', 'bunny00.off');
  let result = run('simplify', input, '-o', join(work, 'bunny1000.glb'), '--faces', '1000', '--json', '--samples', '10000');
  assert.equal(result.code, 0, result.stderr);
  assert.equal(JSON.parse(result.stdout).files[0].levels[0].triangles, 1000);
  result = run('lods', input, '-o', join(work, 'bunny-errors.glb'), '--errors', '0.0005,0.002,0.01', '--json', '--samples', '10000');
  assert.equal(result.code, 0, result.stderr);
  const levels = JSON.parse(result.stdout).files[0].levels;
  assert.equal(levels.length, 4);
  for (let i = 1; i < levels.length; i++) {
    assert.ok(levels[i].triangles < levels[i - 1].triangles, JSON.stringify(levels));
    assert.ok(levels[i].simplifierError <= [0.0005, 0.002, 0.01][i - 1]);
  }
});

test('every level says why it stopped; one that misses its target by more than 5 % warns', { skip: skipShared }, () => {
  // pirate.obj at 1/100 stops at about twice its 50 faces: the last collapses fold faces over or would
  // pinch the surface.
  const pirate = run('lods', join(shared, 'meshes', 'pirate.obj'), '-o', join(work, 'pirate.stop.glb'),
    '--levels', '1,0.1,0.01', '--json', '--samples', '2000');
  assert.equal(pirate.code, 0, pirate.stderr);
  const report = JSON.parse(pirate.stdout).files[0];
  const [level0, level1, level2] = report.meshes[0].levels;
  assert.equal(level0.targetTriangles, 0);
  assert.equal(level0.stopReason, 'targetReached');
  assert.equal(level1.targetTriangles, 501);
  assert.equal(level1.stopReason, 'targetReached');
  assert.equal(level1.stopNote, '');
  assert.equal(level2.targetTriangles, 50);
  assert.equal(level2.stopReason, 'noValidCollapse');
  assert.ok(level2.triangles > 1.05 * 50);
  assert.ok(level2.rejected.foldOver > 0 && level2.rejected.linkCondition > 0, JSON.stringify(level2.rejected));
  assert.match(level2.stopNote, /^stopped at [\d,]+ faces for a target of 50: every remaining collapse was vetoed \(.*link condition.*fold-over/);
  const warning = `mesh 0 'mesh' level 2: ${level2.stopNote}`;
  assert.deepEqual(report.warnings, [warning]);
  assert.ok(pirate.stderr.includes(`lodkit: warning: ${join(shared, 'meshes', 'pirate.obj')}: ${warning}`), pirate.stderr);
  assert.equal(report.levels[2].stopReason, 'noValidCollapse');
  assert.equal(report.levels[2].targetTriangles, 50);
  // The table shows the target and the reason.
  const table = run('lods', join(shared, 'meshes', 'pirate.obj'), '-o', join(work, 'pirate.stop.glb'),
    '--levels', '1,0.1,0.01', '--samples', '2000', '--force');
  assert.match(table.stdout, /^\s+2\s+\d+\s+50\s.*noValidCollapse$/m);

  const cow = run('lods', join(shared, 'meshes', 'cow.off'), '-o', join(work, 'cow.stop.glb'), '--json', '--samples', '2000');
  assert.equal(cow.code, 0, cow.stderr);
  const chain = JSON.parse(cow.stdout).files[0];
  assert.deepEqual(chain.warnings, []);
  for (const level of chain.meshes[0].levels) assert.equal(level.stopReason, 'targetReached');
  assert.equal(cow.stderr, '');
});

test('a closed box stops at a topology limit; levels that repeat the last one written say so', { skip: skipShared }, async () => {
  // BoxTextured: 12 triangles, default chain 6 / 3 / 2 / 1: a closed surface keeps at least 4.
  const output = join(work, 'box.repeats.glb');
  const box = run('lods', join(shared, 'gltf', 'BoxTextured.glb'), '-o', output, '--json', '--samples', '2000');
  assert.equal(box.code, 0, box.stderr);
  const report = JSON.parse(box.stdout).files[0];
  const levels = report.meshes[0].levels;
  assert.deepEqual(levels.map((level) => level.triangles), [12, 6, 4, 4, 4]);
  assert.deepEqual(levels.slice(2).map((level) => level.stopReason), ['topologyLimit', 'topologyLimit', 'topologyLimit']);
  const name = report.meshes[0].name;
  assert.deepEqual(report.warnings, [
    `mesh 0 '${name}' level 2: stopped at 4 faces for a target of 3: every remaining collapse would change the surface's topology (6 tetrahedron)`,
    `mesh 0 '${name}' level 3: stopped at 4 faces for a target of 2: every remaining collapse would change the surface's topology (6 tetrahedron); repeats level 2 (4 triangles), not written as a level of its own`,
    `mesh 0 '${name}' level 4: stopped at 4 faces for a target of 1: every remaining collapse would change the surface's topology (6 tetrahedron); repeats level 2 (4 triangles), not written as a level of its own`,
  ]);
  // The file has the three distinct levels: the node's MSFT_lod names two more.
  const json = JSON.parse(readFileSync(output).subarray(20, 20 + readFileSync(output).readUInt32LE(12)).toString('utf8'));
  const lodNode = json.nodes.find((node) => node.extensions?.MSFT_lod);
  assert.equal(lodNode.extensions.MSFT_lod.ids.length, 2);
});
