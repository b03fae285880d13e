// `lodkit lods` as a build step (issue 18, item 5): folders in and mirrored out, --jobs that changes
// nothing but the time, incremental rebuilds from the sidecar record (input, side files, options), --force,
// one JSON document per call on every outcome, a hermetic depfile, and --pixel-error / --screen-height
// reaching MSFT_screencoverage.
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { appendFileSync, copyFileSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync,
  writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const lodkit = process.env.LODKIT_CLI ?? join(root, 'build', 'native', 'lodkit');
const data = join(root, 'tests', 'data');
const skip = existsSync(lodkit) ? false : `skipped: ${lodkit} is not built`;
const work = mkdtempSync(join(tmpdir(), 'lodkit-build-step-'));
after(() => rmSync(work, { recursive: true, force: true }));

// Few levels and measure samples: these tests are about which files are built, not about their quality.
const fast = ['--levels', '1,0.5,0.25', '--samples', '2000'];

function run(args, cwd = work) {
  const result = spawnSync(lodkit, args, { encoding: 'utf8', cwd });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

function runJson(args, cwd = work) {
  const result = run([...args, '--json'], cwd);
  assert.doesNotThrow(() => JSON.parse(result.stdout), `${args.join(' ')}: stdout is one JSON document:\n${result.stdout}`);
  return { ...result, report: JSON.parse(result.stdout) };
}

// assets/: two meshes, a glTF with its .bin in a subfolder, a GLB two folders down, and what a folder
// walk must skip (a hidden folder, a text file).
function makeAssets(name) {
  const assets = join(work, name);
  mkdirSync(join(assets, 'props', 'deep'), { recursive: true });
  mkdirSync(join(assets, '.cache'), { recursive: true });
  copyFileSync(join(data, 'meshes', 'cow.off'), join(assets, 'cow.off'));
  copyFileSync(join(data, 'meshes', 'mesh_with_border.off'), join(assets, 'props', 'border.off'));
  for (const file of ['IndexOutOfRange.gltf', 'IndexOutOfRange.bin'])
    copyFileSync(join(data, 'bad', 'IndexOutOfRange', file), join(assets, 'props', file));
  copyFileSync(join(data, 'gltf', 'BoxTextured.glb'), join(assets, 'props', 'deep', 'box.glb'));
  copyFileSync(join(data, 'meshes', 'cow.off'), join(assets, '.cache', 'stale.off'));
  writeFileSync(join(assets, 'props', 'notes.txt'), 'not a mesh');
  return assets;
}

function listFiles(folder) {
  return readdirSync(folder, { recursive: true }).filter((f) => statSync(join(folder, f)).isFile()).sort();
}

const statuses = (report) => Object.fromEntries(report.files.map((f) => [relative(work, f.output), f.status]));

test('a folder input builds every mesh file in it, recursively and sorted, mirrored below the output folder', { skip }, () => {
  const assets = makeAssets('mirror');
  const { code, stderr, report } = runJson(['lods', assets, '-o', join(work, 'mirror-out') + '/', ...fast]);
  assert.equal(code, 0, stderr);
  assert.deepEqual(report.files.map((f) => relative(assets, f.input)),
    ['cow.off', 'props/IndexOutOfRange.gltf', 'props/border.off', 'props/deep/box.glb']);
  assert.deepEqual(report.files.map((f) => f.status), ['built', 'built', 'built', 'built']);
  assert.deepEqual(listFiles(join(work, 'mirror-out')), [
    'cow.glb', 'cow.glb.lodkit', 'props/IndexOutOfRange.glb', 'props/IndexOutOfRange.glb.lodkit',
    'props/border.glb', 'props/border.glb.lodkit', 'props/deep/box.glb', 'props/deep/box.glb.lodkit']);
  assert.deepEqual([report.built, report.upToDate, report.failed, report.exitCode], [4, 0, 0, 0]);
  // --out-dir and --format: the same mirror, in another format; a file named directly keeps its name.
  const other = runJson(['lods', join(assets, 'props'), join(data, 'meshes', 'fandisk.off'), '--out-dir',
    join(work, 'mirror-obj'), '--format', 'obj', ...fast]);
  assert.equal(other.code, 0, other.stderr);
  assert.deepEqual(listFiles(join(work, 'mirror-obj')).filter((f) => !f.endsWith('.lodkit')),
    ['IndexOutOfRange.obj', 'border.obj', 'deep/box.obj', 'fandisk.obj']);
  // An output folder inside the input folder is never read back as input.
  const inside = runJson(['lods', assets, '-o', join(assets, 'lods') + '/', ...fast]);
  assert.equal(inside.code, 0, inside.stderr);
  assert.equal(runJson(['lods', assets, '-o', join(assets, 'lods') + '/', ...fast]).report.files.length, 4);
});

test('several inputs without an output folder, or two inputs onto one output, are usage errors', { skip }, () => {
  const assets = makeAssets('usage');
  let result = runJson(['lods', assets, '-o', join(work, 'usage.glb')]);
  assert.equal(result.code, 1);
  assert.match(result.report.error, /need an output folder/);
  writeFileSync(join(assets, 'cow.obj'), readFileSync(join(data, 'meshes', 'pirate.obj')));
  result = runJson(['lods', assets, '-o', join(work, 'usage-out') + '/']);
  assert.equal(result.code, 1);
  assert.equal(result.report.error, `${join(assets, 'cow.obj')} and ${join(assets, 'cow.off')} would both be written to ${join(work, 'usage-out', 'cow.glb')}`);
  assert.equal(existsSync(join(work, 'usage-out')), false);
});

test('--jobs 1 and --jobs 2 write the same bytes, records included, wherever the tree is', { skip }, () => {
  const a = makeAssets('jobs-a'), b = makeAssets('jobs-b');
  assert.equal(run(['lods', a, '-o', join(work, 'jobs1') + '/', '--jobs', '1', ...fast]).code, 0);
  assert.equal(run(['lods', b, '-o', join(work, 'jobs2') + '/', '--jobs', '2', ...fast]).code, 0);
  const files = listFiles(join(work, 'jobs1'));
  assert.equal(files.length, 8);
  assert.deepEqual(listFiles(join(work, 'jobs2')), files);
  for (const file of files)
    assert.ok(readFileSync(join(work, 'jobs1', file)).equals(readFileSync(join(work, 'jobs2', file))), file);
});

test('incremental: a second run is up to date; an input, a side file or an option change rebuilds; --force rebuilds all', { skip }, () => {
  const assets = makeAssets('incremental');
  const out = join(work, 'incremental-out');
  const args = ['lods', assets, '-o', out + '/', ...fast];
  assert.equal(runJson(args).code, 0);
  const cow = join(out, 'cow.glb');
  const written = statSync(cow).mtimeMs;
  let { code, report, stdout } = runJson(args);
  assert.equal(code, 0);
  assert.deepEqual(report.files.map((f) => f.status), ['upToDate', 'upToDate', 'upToDate', 'upToDate']);
  assert.equal(report.files[0].levels, undefined, 'nothing simplified');
  assert.equal(statSync(cow).mtimeMs, written, 'not rewritten');
  assert.match(run(args).stdout, /cow\.off -> .*cow\.glb: up to date\n/);

  appendFileSync(join(assets, 'cow.off'), '\n');  // same mesh, other bytes
  const bin = readFileSync(join(assets, 'props', 'IndexOutOfRange.bin'));
  bin[bin.length - 1] ^= 1;  // a side file only the .gltf names
  writeFileSync(join(assets, 'props', 'IndexOutOfRange.bin'), bin);
  ({ report } = runJson(args));
  assert.deepEqual(statuses(report), {
    'incremental-out/cow.glb': 'built', 'incremental-out/props/IndexOutOfRange.glb': 'built',
    'incremental-out/props/border.glb': 'upToDate', 'incremental-out/props/deep/box.glb': 'upToDate' });

  ({ report } = runJson(['lods', assets, '-o', out + '/', '--levels', '1,0.5', '--samples', '2000']));
  assert.deepEqual(report.files.map((f) => f.status), ['built', 'built', 'built', 'built'], 'options changed');
  ({ report } = runJson(['lods', assets, '-o', out + '/', '--samples', '2000', '--levels', '1,0.5', '--jobs', '1', '--threads', '2']));
  assert.deepEqual(report.files.map((f) => f.status), ['upToDate', 'upToDate', 'upToDate', 'upToDate'],
    'jobs and threads do not change an output');
  ({ report } = runJson(['lods', assets, '-o', out + '/', '--samples', '2000', '--levels', '1,0.5', '--force']));
  assert.deepEqual(report.files.map((f) => f.status), ['built', 'built', 'built', 'built']);

  // A changed output is rebuilt from its input; a missing record with an output there is not lodkit's.
  writeFileSync(cow, 'edited by hand');
  rmSync(join(out, 'props', 'border.glb.lodkit'));
  ({ code, report, stdout } = runJson(['lods', assets, '-o', out + '/', '--samples', '2000', '--levels', '1,0.5']));
  assert.equal(code, 4);
  assert.deepEqual(report.files.map((f) => f.status), ['built', 'upToDate', 'failed', 'upToDate']);
  assert.equal(report.files[2].exitCode, 4);
  assert.match(report.files[2].error, /border\.glb: exists and has no lodkit record .*use --force/);
  assert.ok(statSync(cow).size > 1000);
});

test('--json: one document on stdout for success, up to date and every kind of error', { skip }, () => {
  const single = join(work, 'json-cow.glb');
  let result = runJson(['lods', join(data, 'meshes', 'cow.off'), '-o', single, ...fast]);
  assert.equal(result.code, 0);
  assert.equal(result.report.command, 'lods');
  assert.deepEqual(Object.keys(result.report.files[0]).sort(),
    ['input', 'levels', 'meshes', 'output', 'outputBytes', 'seconds', 'status', 'warnings']);
  assert.equal(result.report.files[0].outputBytes, statSync(single).size);
  result = runJson(['lods', join(data, 'meshes', 'cow.off'), '-o', single, ...fast]);
  assert.deepEqual([result.code, result.report.files[0].status, result.report.upToDate], [0, 'upToDate', 1]);

  // An existing file lodkit did not write: exit 4, the file kept, and the reason on stdout too.
  const foreign = join(work, 'json-foreign.glb');
  writeFileSync(foreign, 'keep me');
  result = runJson(['simplify', join(data, 'meshes', 'cow.off'), '-o', foreign]);
  assert.equal(result.code, 4);
  assert.equal(result.report.files[0].status, 'failed');
  assert.match(result.report.files[0].error, /exists and has no lodkit record/);
  assert.equal(readFileSync(foreign, 'utf8'), 'keep me');

  // A bad input among good ones: the others are built, the call fails with the input's exit code.
  const mixed = join(work, 'json-mixed');
  mkdirSync(mixed);
  copyFileSync(join(data, 'meshes', 'cow.off'), join(mixed, 'a.off'));
  copyFileSync(join(data, 'bad', 'BoxWithInfinites.glb'), join(mixed, 'b.glb'));
  result = runJson(['lods', mixed, '-o', join(work, 'json-mixed-out') + '/', ...fast]);
  assert.equal(result.code, 2);
  assert.deepEqual(result.report.files.map((f) => [f.status, f.exitCode]), [['built', undefined], ['failed', 2]]);
  assert.equal(result.report.files[1].error,
    `${join(mixed, 'b.glb')}: /accessors/2: element 0 component 0 is -infinity (used by /meshes/0/primitives/0/attributes/POSITION)`);
  assert.equal(existsSync(join(work, 'json-mixed-out', 'b.glb')), false);
  assert.equal(result.stderr.trim(), `lodkit: ${result.report.files[1].error}`);

  // Bad command lines: exit 1, nothing built, the error in the document.
  for (const [args, message] of [
    [['lods', mixed, '-o', join(work, 'never') + '/', '--no-volum'], "unknown option --no-volum for 'lods' (see lodkit lods --help)"],
    [['lods', mixed, '-o', join(work, 'never') + '/', '--jobs', '-1'], '--jobs must be a whole number >= 0 (0: every core)'],
    [['simplify', mixed, '-o', join(work, 'never') + '/', '--pixel-error', '0'], '--pixel-error must be a number of pixels > 0'],
    [['lods', '-o', join(work, 'never') + '/'], 'expected inputs and -o OUT or --out-dir DIR (see lodkit lods --help)'],
    [['lods', join(work, 'missing-folder') + '/', '--out-dir', join(work, 'never')], null],
  ]) {
    result = runJson(args);
    if (message === null) {  // a missing input is an input error of that file, not a usage error
      assert.equal(result.code, 2);
      assert.match(result.report.files[0].error, /cannot open/);
      continue;
    }
    assert.equal(result.code, 1, args.join(' '));
    assert.deepEqual([result.report.error, result.report.exitCode, result.report.files], [message, 1, []]);
  }
  assert.equal(existsSync(join(work, 'never')), false);
  result = runJson(['info', join(work, 'no-such.glb')]);
  assert.equal(result.code, 2);
  assert.match(result.report.error, /no-such\.glb/);
});

test('--depfile: the outputs depend on every file read and folder listed, all by relative path', { skip }, () => {
  const assets = makeAssets('dep assets');  // a space, escaped in the rule
  const depfile = join(work, 'deps.d');
  // Absolute inputs and outputs on the command line; the rule still names them relative to the working folder.
  const result = run(['lods', assets, '-o', join(work, 'dep-out') + '/', '--depfile', depfile, ...fast]);
  assert.equal(result.code, 0, result.stderr);
  const text = readFileSync(depfile, 'utf8');
  assert.equal(text,
    'dep-out/cow.glb dep-out/props/IndexOutOfRange.glb dep-out/props/border.glb dep-out/props/deep/box.glb: \\\n' +
    ['dep\\ assets/cow.off', 'dep\\ assets/props/IndexOutOfRange.gltf', 'dep\\ assets/props/IndexOutOfRange.bin',
      'dep\\ assets/props/border.off', 'dep\\ assets/props/deep/box.glb', 'dep\\ assets', 'dep\\ assets/props',
      'dep\\ assets/props/deep'].map((path) => '  ' + path).join(' \\\n') + '\n');
  assert.ok(!text.includes(work), 'no absolute path');
  // Up to date: the same rule, side files taken from the record.
  assert.equal(run(['lods', assets, '-o', join(work, 'dep-out') + '/', '--depfile', depfile, ...fast]).code, 0);
  assert.equal(readFileSync(depfile, 'utf8'), text);
  // The record beside each output names no path either.
  assert.ok(!readFileSync(join(work, 'dep-out', 'props', 'IndexOutOfRange.glb.lodkit'), 'utf8').includes('/'));
});

test('--pixel-error and --screen-height set the levels\' screen coverage', { skip }, () => {
  const input = join(data, 'meshes', 'cow.off');
  const coverage = (...extra) => {
    const output = join(work, `coverage${extra.join('')}.glb`);
    const result = runJson(['lods', input, '-o', output, '--levels', '1,0.1,0.02', '--samples', '2000', ...extra]);
    assert.equal(result.code, 0, result.stderr);
    return result.report.files[0].meshes[0].levels.map((level) => level.screenCoverage);
  };
  // Coverage = 2 r p / (e H) below 1 (pipeline/src/lod_chain.cpp): twice the pixels or half the screen
  // doubles it.
  const base = coverage(), twoPixels = coverage('--pixel-error', '2'), halfScreen = coverage('--screen-height', '540');
  assert.ok(base[0] > 0 && base[0] < 0.5 && base[1] > 0 && base[1] < 0.5, `${base}`);
  for (const level of [0, 1]) {
    assert.ok(Math.abs(twoPixels[level] / base[level] - 2) < 1e-9, `${twoPixels} vs ${base}`);
    assert.ok(Math.abs(halfScreen[level] / base[level] - 2) < 1e-9, `${halfScreen} vs ${base}`);
  }
  // The coverage is written into the file as MSFT_screencoverage.
  const glb = readFileSync(join(work, 'coverage--pixel-error2.glb'));
  const json = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString('utf8'));
  const host = json.nodes.find((node) => node.extensions?.MSFT_lod);
  assert.ok(Math.abs(host.extras.MSFT_screencoverage[0] - twoPixels[0]) < 1e-6, JSON.stringify(host.extras));
});

// util-linux's script(1) gives the command a terminal; its output is what the terminal showed.
const haveScript = spawnSync('script', ['--version'], { encoding: 'utf8' }).status === 0;

test('on a terminal: one progress line for the call, counting files, meshes and levels, never back, never above 100 %', {
  skip: skip || (haveScript ? false : 'script(1) is not installed'),
}, () => {
  const assets = makeAssets('progress');
  const command = [lodkit, 'lods', assets, '-o', join(work, 'progress-out') + '/', '--jobs', '2', ...fast]
    .map((word) => `'${word}'`).join(' ');
  const result = spawnSync('script', ['-qec', command, '/dev/null'], { encoding: 'utf8' });
  assert.equal(result.status, 0, result.stdout);
  const frames = result.stdout.split('\r').map((frame) => frame.replace(/\x1b\[K/g, '')).filter((frame) => frame.startsWith('['));
  assert.ok(frames.length >= 2, result.stdout);
  const percents = frames.map((frame) => Number(/\]\s+(\d+) %/.exec(frame)[1]));
  for (let i = 1; i < percents.length; ++i) assert.ok(percents[i] >= percents[i - 1], `${percents}`);
  assert.ok(percents.every((p) => p <= 100), `${percents}`);
  assert.match(frames.at(-1), /100 %  files 4\/4  meshes 4\/4  levels 12\/12/);
  // script's terminal is 80 columns: a line that wrapped could not be redrawn in place.
  assert.ok(frames.every((frame) => frame.length < 80), frames.join('\n'));
  assert.match(result.stdout, /4 built, 0 up to date, 0 failed/);
});

test('no progress display when stderr is not a terminal', { skip }, () => {
  const result = run(['lods', join(data, 'meshes', 'cow.off'), '-o', join(work, 'quiet.glb'), ...fast]);
  assert.equal(result.code, 0);
  assert.equal(result.stderr, '');
  assert.ok(!result.stdout.includes('\r'));
});
