// A second build of the WASM module (e.g. build/wasm-simd, LODKIT_WASM_SIMD=ON) behind the package's own
// JS, without touching wasm/dist: the package's js/, test/ and package.json are copied into a temporary
// tree whose dist/ holds the other module (js/instance.mjs imports '../dist/lodkit_wasm.mjs', so the
// copy loads it). The tree mirrors the repository where the copied files look (REPO_ROOT two levels
// above wasm/test, ../shared beside it, node_modules, core/CMakeLists.txt).
//
//   node wasm/bench/variant.mjs test <module.mjs> [test files under wasm/test...]
//
// runs the package's node tests against that module (default: parity, lods, gltf_transform and worker
// tests), comparing it with the native helper of $LODKIT_NATIVE_BUILD (default build/native).

import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** Builds the temporary tree for `moduleFile` (removed when the process exits); returns its wasm/ folder. */
export function variantTree(moduleFile) {
  if (!existsSync(moduleFile)) throw new Error(`${moduleFile} is absent: build it first (wasm/README.md, "SIMD")`);
  const root = mkdtempSync(path.join(tmpdir(), 'lodkit-variant-'));
  process.on('exit', () => rmSync(root, { recursive: true, force: true }));
  const main = path.join(root, 'main');
  const wasm = path.join(main, 'wasm');
  for (const folder of ['js', 'test']) cpSync(path.join(REPO_ROOT, 'wasm', folder), path.join(wasm, folder), { recursive: true });
  cpSync(path.join(REPO_ROOT, 'wasm/package.json'), path.join(wasm, 'package.json'));
  mkdirSync(path.join(wasm, 'dist'));
  cpSync(moduleFile, path.join(wasm, 'dist/lodkit_wasm.mjs'));
  mkdirSync(path.join(main, 'core'));
  cpSync(path.join(REPO_ROOT, 'core/CMakeLists.txt'), path.join(main, 'core/CMakeLists.txt'));
  symlinkSync(path.join(REPO_ROOT, 'node_modules'), path.join(main, 'node_modules'));
  symlinkSync(path.resolve(REPO_ROOT, '../shared'), path.join(root, 'shared'));
  return wasm;
}

/** The package (js/index.mjs) loaded over `moduleFile`, ready. */
export async function loadVariant(moduleFile) {
  const wasm = variantTree(path.resolve(moduleFile));
  const lodkit = await import(pathToFileURL(path.join(wasm, 'js/index.mjs')).href);
  await lodkit.ready;
  return lodkit;
}

function runTests(moduleFile, files) {
  const wasm = variantTree(path.resolve(moduleFile));
  const tests = (files.length ? files : ['parity.test.mjs', 'lods.test.mjs', 'gltf_transform.test.mjs', 'worker.test.mjs'])
    .map((file) => path.join(wasm, 'test', path.basename(file)));
  const env = { ...process.env, LODKIT_NATIVE_BUILD: path.resolve(process.env.LODKIT_NATIVE_BUILD ?? path.join(REPO_ROOT, 'build/native')) };
  console.log(`testing ${moduleFile} in ${wasm} against ${env.LODKIT_NATIVE_BUILD}`);
  const run = spawnSync(process.execPath, ['--test', '--test-concurrency=1', ...tests], { stdio: 'inherit', env });
  process.exitCode = run.status ?? 1;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const [command, moduleFile, ...files] = process.argv.slice(2);
  if (command !== 'test' || !moduleFile) {
    console.error('usage: node wasm/bench/variant.mjs test <module.mjs> [test files...]');
    process.exitCode = 2;
  } else {
    runTests(moduleFile, files);
  }
}
