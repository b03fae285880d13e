// serve.test.mjs — the demo's static server: MIME types, isolation headers, read-only, confined to the
// repository.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { request } from 'node:http';
import { applyImportMap, startServer } from '../serve.mjs';

// A raw HTTP request (fetch would normalize '..' in the path before sending it).
function get(port, rawPath, method = 'GET', headers = {}) {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path: rawPath, method, headers }, (response) => {
      const chunks = [];
      response.on('data', (chunk) => chunks.push(chunk));
      response.on('end', () => resolve({ status: response.statusCode, headers: response.headers, body: Buffer.concat(chunks) }));
    });
    req.on('error', reject);
    req.end();
  });
}

test('static server', async (t) => {
  const { server, port, url } = await startServer({ port: 0 });
  t.after(() => server.close());
  assert.equal(url, `http://127.0.0.1:${port}/web_demo/`);

  await t.test('serves the page with COOP/COEP and the right MIME types', async () => {
    const page = await get(port, '/web_demo/');
    assert.equal(page.status, 200);
    assert.equal(page.headers['content-type'], 'text/html; charset=utf-8');
    assert.equal(page.headers['cross-origin-opener-policy'], 'same-origin');
    assert.equal(page.headers['cross-origin-embedder-policy'], 'require-corp');
    assert.match(page.body.toString(), /importmap/);
    const module = await get(port, '/web_demo/src/main.mjs');
    assert.equal(module.headers['content-type'], 'text/javascript; charset=utf-8');
    const three = await get(port, '/node_modules/three/build/three.module.js', 'HEAD');
    assert.equal(three.status, 200);
    assert.equal(three.headers['content-type'], 'text/javascript; charset=utf-8');
    assert.equal(three.body.length, 0);
  });

  await t.test('redirects / to the demo', async () => {
    const root = await get(port, '/');
    assert.equal(root.status, 302);
    assert.equal(root.headers.location, '/web_demo/');
  });

  await t.test('refuses paths outside the repository, dot-files and writes', async () => {
    assert.equal((await get(port, '/../../etc/passwd')).status, 404);
    assert.equal((await get(port, '/%2e%2e/%2e%2e/etc/passwd')).status, 404);
    assert.equal((await get(port, '/web_demo/..%2f..%2fetc%2fpasswd')).status, 404);
    assert.equal((await get(port, '/.git/config')).status, 404);
    assert.equal((await get(port, '/web_demo/missing.html')).status, 404);
    assert.equal((await get(port, '/web_demo/index.html', 'PUT')).status, 405);
    assert.equal((await get(port, '/web_demo/index.html', 'DELETE')).status, 405);
  });

  await t.test('serves the demo, the package and its two npm imports only', async () => {
    assert.equal((await get(port, '/wasm/js/worker-client.mjs', 'HEAD')).status, 200);
    assert.equal((await get(port, '/node_modules/meshoptimizer/meshopt_simplifier.js', 'HEAD')).status, 200);
    for (const other of ['/README.md', '/core/src/simplifier.cpp', '/package.json', '/tests/data/README.md',
      '/wasm/src/wasm_api.h', '/node_modules/playwright-core/package.json', '/wasm/README.md']) {
      assert.equal((await get(port, other, 'HEAD')).status, 404, other);
    }
  });

  await t.test('serves three.js and gltf-transform, also through a symlinked node_modules', async () => {
    for (const file of ['/node_modules/three/build/three.module.js', '/node_modules/@gltf-transform/core/dist/index.js',
      '/node_modules/property-graph/dist/index.mjs', '/node_modules/ktx-parse/dist/ktx-parse.modern.js']) {
      assert.equal((await get(port, file, 'HEAD')).status, 200, file);
    }
  });

  await t.test('JavaScript comes with the page\'s import map applied, for module workers, which have none', async () => {
    const loader = (await get(port, '/node_modules/three/examples/jsm/loaders/GLTFLoader.js')).body.toString();
    assert.match(loader, /\} from '\/node_modules\/three\/build\/three\.module\.js';/);
    assert.doesNotMatch(loader, /from 'three';/);
    assert.match(loader, /from '\.\.\/utils\/BufferGeometryUtils\.js'/, 'relative imports are left alone');
    assert.equal(applyImportMap(`import{a}from"property-graph";import 'three/addons/x.js'; const s = 'three';`),
      `import{a}from"/node_modules/property-graph/dist/index.mjs";import '/node_modules/three/examples/jsm/x.js'; const s = 'three';`);
    const head = await get(port, '/node_modules/three/examples/jsm/loaders/GLTFLoader.js', 'HEAD');
    assert.equal(Number(head.headers['content-length']), Buffer.byteLength(loader));
  });

  await t.test('a request the URL parser refuses gets 400, and the server keeps answering (issue 15, defect 4)', async () => {
    assert.equal((await get(port, '//[')).status, 400);
    assert.equal((await get(port, '/web_demo/', 'HEAD')).status, 200);
  });

  await t.test('a Host that is not this machine is refused (DNS rebinding)', async () => {
    assert.equal((await get(port, '/web_demo/', 'GET', { Host: 'attacker.example:8080' })).status, 421);
    assert.equal((await get(port, '/web_demo/', 'GET', { Host: `localhost:${port}` })).status, 200);
    assert.equal((await get(port, '/web_demo/', 'GET', { Host: `[::1]:${port}` })).status, 200);
  });
});
