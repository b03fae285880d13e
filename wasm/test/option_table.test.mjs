// The typings against the module's option table (lodkitWasmOptionTable: pipeline/src/option_table.cpp
// and wasm/src/options_json.h): every row a call reads is in its options interface in index.d.ts with the
// row's doc and default word for word, every key of the interface is one the module reads (or one that
// index.mjs handles itself), and index.mjs passes every such key through to the module.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from './meshes.mjs';
import { loadLodkit } from './load.mjs';

const { lodkit, skip } = await loadLodkit();
const { loadInstance } = await import('../js/instance.mjs');

// Keys index.mjs reads itself and never hands to the module.
const JS_ONLY = { SimplifyOptions: ['vertexLock', 'onProgress'], GenerateLodsOptions: ['resources', 'onProgress'], MeasureOptions: [] };
const FRONTS = [
  { interfaceName: 'SimplifyOptions', use: 'jsSimplify', keys: 'simplify' },
  { interfaceName: 'GenerateLodsOptions', use: 'jsLods', keys: 'lods' },
  { interfaceName: 'MeasureOptions', use: null, keys: 'measure' },
];

async function moduleOptions() {
  const instance = await loadInstance();
  return JSON.parse(instance.module.UTF8ToString(instance.module._lodkitWasmOptionTable()));
}

// {key: doc comment text (whitespace collapsed)} of one `export interface` block of index.d.ts.
function interfaceDocs(typings, name) {
  const start = typings.indexOf(`export interface ${name} {`);
  assert.ok(start >= 0, `index.d.ts has no interface ${name}`);
  const body = typings.slice(start, typings.indexOf('\n}', start));
  const docs = {};
  const member = /(?:\/\*\*((?:[^*]|\*(?!\/))*)\*\/\s*)?\n\s*(\w+)\?:/g;
  for (const match of body.matchAll(member)) {
    const text = (match[1] ?? '').split('\n').map((line) => line.replace(/^\s*\*?\s?/, '')).join(' ');
    docs[match[2]] = text.replace(/\s+/g, ' ').trim();
  }
  return docs;
}

test('every row of the option table is in index.d.ts with its doc and default', { skip }, async () => {
  const options = await moduleOptions();
  const typings = readFileSync(path.join(REPO_ROOT, 'wasm/js/index.d.ts'), 'utf8');
  for (const { interfaceName, use } of FRONTS.filter((front) => front.use !== null)) {
    const docs = interfaceDocs(typings, interfaceName);
    for (const row of options.table.filter((r) => r.uses.includes(use))) {
      assert.ok(row.key in docs, `${interfaceName}.${row.key} is missing from index.d.ts`);
      const expected = `${row.doc} Default ${row.default}.`.replace(/\s+/g, ' ');
      assert.ok(docs[row.key].includes(expected),
        `${interfaceName}.${row.key}: index.d.ts says\n  ${docs[row.key]}\nthe table (pipeline/src/option_table.cpp) says\n  ${expected}`);
    }
  }
});

test('every option in index.d.ts is one the module reads, or one index.mjs keeps', { skip }, async () => {
  const options = await moduleOptions();
  const typings = readFileSync(path.join(REPO_ROOT, 'wasm/js/index.d.ts'), 'utf8');
  for (const { interfaceName, keys } of FRONTS) {
    const typed = Object.keys(interfaceDocs(typings, interfaceName));
    const known = new Set([...options[keys], ...JS_ONLY[interfaceName]]);
    for (const key of typed) assert.ok(known.has(key), `${interfaceName}.${key} is typed but no call reads it`);
    for (const key of options[keys]) assert.ok(typed.includes(key), `the module reads ${key} but ${interfaceName} has no ${key}`);
  }
});

test('index.mjs hands every key the module reads to it: a bad value of each comes back refused', { skip }, async () => {
  const options = await moduleOptions();
  const indices = new Uint32Array([0, 1, 2, 0, 2, 3]);
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
  for (const row of options.table) {
    const bad = row.kind === 'flag' ? 'yes' : row.kind === 'choice' ? 'nope' : 'not a value';
    const refused = { code: 'InvalidArgument', message: new RegExp(`options\\.${row.key} must be `) };
    if (row.uses.includes('jsSimplify')) {
      assert.throws(() => lodkit.simplify(indices, positions, null, { [row.key]: bad }), refused, `simplify ${row.key}`);
    }
    if (row.uses.includes('jsLods') && lodkit.hasPipeline()) {
      assert.throws(() => lodkit.generateLods(new Uint8Array(16), { [row.key]: bad }), refused, `generateLods ${row.key}`);
    }
  }
});

test('index.mjs hands measure its options: a bad value of each comes back refused', { skip }, async () => {
  const options = await moduleOptions();
  const mesh = { indices: new Uint32Array([0, 1, 2]), positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]) };
  for (const key of options.measure) {
    assert.throws(() => lodkit.measure(mesh, mesh, { [key]: -1 }), { code: 'InvalidArgument', message: new RegExp(`options\\.${key}\\b`) }, key);
  }
});
