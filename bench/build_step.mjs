// The CLI as a build step (issue 18, item 5): `lodkit lods` over tests/data's meshes and glTF assets
// into a fresh folder with --jobs 1 and with --jobs 0 (every core), rounds interleaved, then the same
// call again with nothing changed (every output up to date). Prints the median wall time of each, the
// speed-up of all cores over one, and the unchanged run's time as a fraction of the build's. Also checks
// that both builds wrote the same bytes. A benchmark, not a test: the figures go to bench/README.md.
//
//   node bench/build_step.mjs [--lodkit build/native/lodkit] [--rounds 5]
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, statSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const argv = process.argv.slice(2);
const option = (name, fallback) => (argv.includes(name) ? argv[argv.indexOf(name) + 1] : fallback);
const lodkit = resolve(option('--lodkit', join(root, 'build', 'native', 'lodkit')));
const rounds = Number(option('--rounds', '5'));
const inputs = [join(root, 'tests', 'data', 'meshes'), join(root, 'tests', 'data', 'gltf')];
const work = mkdtempSync(join(tmpdir(), 'lodkit-build-step-bench-'));

// CPU seconds of the children this process has waited for (/proc/self/stat cutime + cstime, in the
// kernel's 100 Hz ticks): what a run cost whatever else shared the machine.
function childCpuSeconds() {
  const fields = readFileSync('/proc/self/stat', 'utf8').split(') ')[1].split(' ');
  return (Number(fields[13]) + Number(fields[14])) / 100;
}

// One call's wall time and CPU time in seconds, and its JSON report.
function timed(args) {
  const cpuBefore = childCpuSeconds();
  const start = process.hrtime.bigint();
  const stdout = execFileSync(lodkit, [...args, '--json'], { encoding: 'utf8', maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'ignore'] });
  const seconds = Number(process.hrtime.bigint() - start) / 1e9;
  return { seconds, cpu: childCpuSeconds() - cpuBefore, report: JSON.parse(stdout) };
}

function files(folder) {
  return readdirSync(folder, { recursive: true }).filter((f) => statSync(join(folder, f)).isFile()).sort();
}

// The machine is shared: the 1-minute load average before and after says how much others ran meanwhile.
const loadBefore = loadavg()[0];
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const times = { one: [], all: [], unchanged: [] }, cpu = { one: [], all: [] };
let outputs = 0;
for (let round = 0; round < rounds; ++round) {
  const folders = {};
  for (const [name, jobs] of round % 2 ? [['all', '0'], ['one', '1']] : [['one', '1'], ['all', '0']]) {
    folders[name] = join(work, `${name}-${round}`);
    const { seconds, cpu: cpuSeconds, report } = timed(['lods', ...inputs, '-o', folders[name] + '/', '--jobs', jobs]);
    if (report.failed || report.built !== report.files.length) throw new Error(`round ${round} --jobs ${jobs}: ${JSON.stringify(report)}`);
    times[name].push(seconds);
    cpu[name].push(cpuSeconds);
    outputs = report.files.length;
  }
  const again = timed(['lods', ...inputs, '-o', folders.all + '/', '--jobs', '0']);
  if (again.report.upToDate !== again.report.files.length) throw new Error(`round ${round}: not all up to date`);
  times.unchanged.push(again.seconds);
  for (const file of files(folders.one))
    if (!readFileSync(join(folders.one, file)).equals(readFileSync(join(folders.all, file))))
      throw new Error(`${file} differs between --jobs 1 and --jobs 0`);
  rmSync(folders.one, { recursive: true });
  rmSync(folders.all, { recursive: true });
}
rmSync(work, { recursive: true, force: true });

const one = median(times.one), all = median(times.all), unchanged = median(times.unchanged);
console.log(`lodkit lods over tests/data/meshes and tests/data/gltf: ${outputs} files, ${rounds} interleaved rounds, ` +
  `${cpus().length} cores`);
console.log(`--jobs 1           median ${one.toFixed(3)} s  (${times.one.map((t) => t.toFixed(2)).join(', ')})`);
console.log(`--jobs 0 (all)     median ${all.toFixed(3)} s  (${times.all.map((t) => t.toFixed(2)).join(', ')})`);
console.log(`speed-up           ${(one / all).toFixed(2)}x`);
console.log(`CPU time           --jobs 1 median ${median(cpu.one).toFixed(2)} s, --jobs 0 median ${median(cpu.all).toFixed(2)} s ` +
  `(cores kept busy: ${(median(cpu.one) / one).toFixed(2)} and ${(median(cpu.all) / all).toFixed(2)})`);
console.log(`unchanged rerun    median ${unchanged.toFixed(3)} s  = ${(100 * unchanged / all).toFixed(1)} % of the --jobs 0 build`);
console.log('outputs of --jobs 1 and --jobs 0 byte-identical in every round');
console.log(`load average (1 min) ${loadBefore.toFixed(2)} before, ${loadavg()[0].toFixed(2)} after, on ${cpus().length} cores`);
