// page_figures.mjs — a benchmark program (not a test): drives the demo in headless Chromium on a large
// generated model and prints what the page measured — load time, the main-thread long tasks while
// loading (issue 16, bug 8), each simplifier's worker time, the measured errors and every main-thread
// long task during the simplification windows.
//
//   node web_demo/bench/page_figures.mjs [--triangles 1048576] [--file model.glb] [--load-only]
//
// Loading is from setting the file to the start of the simplification window; a long task in it is
// counted as rendering when it overlaps a render of the viewer (the page's timeline), else as loading.
// --load-only stops there (no simplification figures).
//
// Without --file it writes a torus knot of about --triangles triangles (normals, UVs) to a temporary
// .glb with @gltf-transform/core. Software WebGL (SwiftShader) makes rendering slow here; the figures
// that matter are the worker times and the long tasks inside the windows. Polls every 500 ms (not every
// animation frame) so that the driver does not make the page draw.

import { existsSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { Document, NodeIO } from '@gltf-transform/core';
import { chromium } from 'playwright-core';
import * as THREE from 'three';
import { startServer } from '../serve.mjs';

function argument(name, fallback) {
  const i = process.argv.indexOf(name);
  return i >= 0 ? process.argv[i + 1] : fallback;
}

// A TorusKnotGeometry with radial = 32 × ⌈√(triangles / 2048)⌉ segments around the tube and tubular
// chosen so that tubular × radial × 2 ≈ triangles.
async function writeKnot(triangles) {
  const radial = 32 * Math.max(1, Math.ceil(Math.sqrt(triangles / 2048) / 4));
  const tubular = Math.max(3, Math.round(triangles / (2 * radial)));
  const geometry = new THREE.TorusKnotGeometry(1, 0.3, tubular, radial, 2, 3);
  const document = new Document();
  const buffer = document.createBuffer();
  const accessor = (array, type) => document.createAccessor().setArray(array).setType(type).setBuffer(buffer);
  const primitive = document.createPrimitive()
    .setAttribute('POSITION', accessor(geometry.getAttribute('position').array, 'VEC3'))
    .setAttribute('NORMAL', accessor(geometry.getAttribute('normal').array, 'VEC3'))
    .setAttribute('TEXCOORD_0', accessor(geometry.getAttribute('uv').array, 'VEC2'))
    .setIndices(accessor(new Uint32Array(geometry.index.array), 'SCALAR'));
  const mesh = document.createMesh('knot').addPrimitive(primitive);
  document.createScene('scene').addChild(document.createNode('knot').setMesh(mesh));
  const file = path.join(tmpdir(), `lodkit-knot-${tubular * radial * 2}.glb`);
  writeFileSync(file, await new NodeIO().writeBinary(document));
  return file;
}

const file = argument('--file', null) || (await writeKnot(Number(argument('--triangles', 1 << 20))));
if (!existsSync(file)) throw new Error(`no such file: ${file}`);
const { server, url } = await startServer({ port: 0 });
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
    '--no-first-run', '--use-gl=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(url);
  const settled = (runs) => page.waitForFunction((r) => {
    const demo = window.lodkitDemo;
    return demo && (demo.phase === 'error' || (demo.runs > r && demo.phase === 'done' && demo.plot.status !== 'pending' && demo.plot.status !== 'running'));
  }, runs, { timeout: 0, polling: 500 });
  await settled(0);
  const loadStart = Date.now();
  const pageStart = await page.evaluate(() => performance.now());
  await page.setInputFiles('#file-input', file);
  await page.waitForFunction(() => window.lodkitDemo.phase === 'simplifying' || window.lodkitDemo.messages.length > 0, null, { timeout: 0, polling: 500 });
  const loadSeconds = (Date.now() - loadStart) / 1000;
  // A little later, so that long tasks ending at the window's start are reported.
  await page.waitForTimeout(300);
  const loading = await page.evaluate((start) => {
    const demo = window.lodkitDemo;
    const simplify = demo.busyWindows.find((w) => w.label === 'simplify' && w.start > start);
    const end = simplify ? simplify.start : performance.now();
    const renders = [];
    demo.timeline.forEach((entry, i) => {
      if (entry.what === 'render' && demo.timeline[i + 1]) renders.push([entry.at, demo.timeline[i + 1].at]);
    });
    const tasks = demo.longTasks.filter((task) => task.start + task.duration > start && task.start < end).map((task) => ({
      ...task, rendering: renders.some(([a, b]) => task.start < b && task.start + task.duration > a),
    }));
    return { ms: end - start, tasks, load: demo.loads ? demo.loads.at(-1) : null };
  }, pageStart);
  const describeTasks = (tasks) => (tasks.length === 0 ? 'none' : tasks.map((task) => `${task.duration.toFixed(0)} ms`).join(', '));
  console.log(`loading on the page: ${loading.ms.toFixed(0)} ms until the simplification started`);
  console.log(`  long tasks from loading: ${describeTasks(loading.tasks.filter((task) => !task.rendering))}`);
  console.log(`  long tasks overlapping a render: ${describeTasks(loading.tasks.filter((task) => task.rendering))}`);
  if (loading.load) console.log(`  model worker (${loading.load.parsedIn}): ${loading.load.steps.map((s) => `${s.what} ${s.ms.toFixed(0)} ms`).join(', ')}`);
  if (!process.argv.includes('--load-only')) {
    await settled(1);
    const figures = await page.evaluate((start) => {
      const demo = window.lodkitDemo;
      const windows = demo.busyWindows.filter((w) => ['simplify', 'plot'].includes(w.label) && w.start > start);
      const inside = demo.longTasks.filter((task) => windows.some((w) => task.start < w.end && task.start + task.duration > w.start));
      return { stats: demo.publicStats, windows, inside, messages: demo.messages, lodkit: demo.lodkitAvailable, reason: demo.lodkitReason };
    }, pageStart);
    const { stats } = figures;
    console.log(`model: ${path.basename(file)}, ${stats.originalTriangles} triangles → target ${stats.targetTriangles}`);
    console.log(`load + flatten + first render until the run started: ${loadSeconds.toFixed(1)} s`);
    for (const side of ['lodkit', 'meshopt']) {
      const s = stats[side];
      if (!s || s.unavailable) {
        console.log(`${side}: unavailable (${s ? s.unavailable : 'no result'})`);
        continue;
      }
      const rms = s.measure ? `${((100 * s.measure.geometricRms) / s.measure.diagonal).toPrecision(3)} % diag` : 'n/a';
      console.log(`${side}: ${s.triangles} triangles in ${s.timeMs.toFixed(0)} ms (worker), geometric RMS ${rms}, ` +
        `heat max ${((100 * s.heat.max) / s.heat.diagonal).toPrecision(3)} % diag (heat map ${s.heat.timeMs.toFixed(0)} ms)`);
    }
    for (const w of figures.windows) console.log(`window ${w.label}: ${(w.end - w.start).toFixed(0)} ms`);
    const longest = figures.inside.reduce((m, t) => Math.max(m, t.duration), 0);
    console.log(`main-thread long tasks inside the windows: ${figures.inside.length}, longest ${longest.toFixed(0)} ms`);
    if (figures.messages.length > 0) console.log(`page messages: ${figures.messages.join(' | ')}`);
  }
} finally {
  await browser.close();
  server.close();
}
