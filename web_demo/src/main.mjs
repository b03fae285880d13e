// main.mjs — the LODkit browser demo: load a model, simplify it with LODkit (wasm worker) and with
// meshoptimizer (its own worker) at the same triangle count, measure both, show them side by side.
//
// Responsiveness: loading (reading, parsing, decoding images, flattening: model_worker.mjs) and all
// simplification, measuring and closest-point work run in workers, and the viewer renders only on
// demand; the main thread only builds three.js objects from arrays and updates the DOM. Each run (and
// each load and export) is recorded as a "busy window" and every main-thread long task
// (PerformanceObserver 'longtask') is recorded too, so the e2e test can check that none longer than
// 100 ms overlapped a run. Both are exposed on window.lodkitDemo with the current stats.

import * as THREE from 'three';
import { receiveMaterials } from './material_transfer.mjs';
import { CURVE_MATCH, errorAt, renderPlot } from './plot.mjs';
import { renderStats } from './stats_panel.mjs';
import { DualViewer, HEAT_RAMP_CSS, PANES, buildGeometry, describeView, heatColors, makeSurfaceMaterials } from './viewer.mjs';
import { WorkerRpc, forWorker } from './worker_rpc.mjs';
import { activeEntry, screenCoverage } from './lod_chain_view.mjs';

const PLOT_RATIOS = [0.5, 0.25, 0.1, 0.05, 0.02, 0.01];
const MIN_PLOT_TRIANGLES = 8;
// A side that stops more than 5 % above the target has missed it (the threshold of the CLI's warning).
const MISSED_TARGET = 0.05;
const SERIES = { lodkit: { name: 'LODkit', color: '#4fb0ff' }, meshopt: { name: 'meshoptimizer', color: '#ff9f43' } };

// How long the controls must be still before a change re-runs the comparison.
const LIVE_DELAY_MS = 250;

const $ = (id) => document.getElementById(id);
let liveTimer = 0;

const demo = {
  phase: 'starting',
  lodkitAvailable: false,
  lodkitReason: '',
  model: null,
  stats: null,
  plot: { status: 'idle', yLabel: '', series: [] },
  longTasks: [],
  busyWindows: [],
  messages: [],
  timeline: [],
  downloads: [],
  runs: 0,
  // Runs cancelled while in flight: [{ run (its runId), why, calls (side calls the worker stopped) }].
  cancels: [],
  // What the progress bars say (drawProgress).
  progress: { lodkit: null, meshopt: null },
  progressLog: [],
  // One per model loaded: { name, parsedIn (the global scope the model worker's steps ran in), steps:
  // [{ what, ms }] (the model worker's), ms (from the request to the model in place on the page) }.
  loads: [],
  // What each pane draws (viewer.mjs describeView).
  views: {},
  // The LOD chain view (see resetChain).
  chain: { status: 'none', rows: [], hosts: [], mode: 'comparison', active: null },
};
window.lodkitDemo = demo;

if (typeof PerformanceObserver !== 'undefined' && PerformanceObserver.supportedEntryTypes.includes('longtask')) {
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) demo.longTasks.push({ start: entry.startTime, duration: entry.duration });
  }).observe({ type: 'longtask', buffered: true });
}

// A timeline of the main thread's own steps (start and end times), to attribute long tasks.
function mark(what) {
  demo.timeline.push({ what, at: performance.now() });
}

function beginBusy(label) {
  performance.mark(`lodkit-demo:${label}:start`); // visible in DevTools' performance panel
  const busy = { label, start: performance.now(), end: null };
  demo.busyWindows.push(busy);
  return busy;
}

function endBusy(busy) {
  performance.mark(`lodkit-demo:${busy.label}:end`);
  busy.end = performance.now();
}

const viewer = new DualViewer($('viewport'));
viewer.onRender = (started) => {
  demo.timeline.push({ what: 'render', at: started }, { what: 'render done', at: performance.now() });
};
const compareRpc = new WorkerRpc(new URL('./compare_worker.mjs', import.meta.url));
const modelRpc = new WorkerRpc(new URL('./model_worker.mjs', import.meta.url));
let lodkitAvailable = false;
let runId = 0;
let typedTarget = 0; // a triangle count typed by the user; 0 = use ratio^level
const results = { lodkit: null, meshopt: null };

function showMessage(text) {
  const box = $('message');
  box.textContent = text;
  box.hidden = !text;
  if (text) demo.messages.push(text);
}

function showWarnings(list) {
  const box = $('warnings');
  box.textContent = list.join(' · ');
  box.hidden = list.length === 0;
}

function setRunStatus(text) {
  $('run-status').textContent = text;
}

// Empties the plot (curves, caption, demo.plot): a plot only ever shows the current model and options.
function clearPlot(caption) {
  demo.plot = { status: 'pending', yLabel: '', series: [] };
  $('plot').replaceChildren();
  $('plot-caption').textContent = caption;
}

// ----- targets and options -----

function targetTriangles() {
  if (!demo.model) return 0;
  if (typedTarget > 0) return Math.min(typedTarget, demo.model.flat.triangleCount);
  const ratio = Number($('ratio').value);
  const level = Number($('lod-level').value);
  return Math.max(1, Math.round(demo.model.flat.triangleCount * ratio ** level));
}

function syncTargetField() {
  $('ratio-output').textContent = Number($('ratio').value).toFixed(2);
  $('target-triangles').value = targetTriangles();
}

const WEIGHT_KINDS = ['normal', 'texcoord', 'color'];

// The weight fields, checked: each must be a number ≥ 0 (meshoptimizer asserts on a negative weight and
// LODkit refuses one). Marks each field aria-invalid or not; returns { byKind, problems: [text] }.
function readWeights() {
  const byKind = {};
  const problems = [];
  for (const kind of WEIGHT_KINDS) {
    const field = $(`weight-${kind}`);
    const value = Number(field.value);
    let problem = '';
    if (field.validity.badInput || field.value.trim() === '') problem = `the ${kind} weight is empty or not a number`;
    else if (!Number.isFinite(value) || value < 0) problem = `the ${kind} weight is ${field.value}`;
    if (problem) {
      problems.push(problem);
      field.setAttribute('aria-invalid', 'true');
    } else {
      field.removeAttribute('aria-invalid');
      byKind[kind] = value;
    }
  }
  return { byKind, problems };
}

// The weight fields are in meshoptimizer's units (its README: about 1 for normals and colours). LODkit
// reads them the same way (meshoptWeights: the core turns each into the α with meshoptimizer's balance
// of attribute against position), so "the same weight for both" compares like with like.
// Tangents take the normal weight (both are directions of the surface frame).
function groupWeights(layout, byKind) {
  return layout.map((group) => byKind[group.kind === 'tangent' ? 'normal' : group.kind] ?? 1);
}

// What every simplification of one run uses (read once, so the plot's runs match the comparison even if
// the controls change meanwhile). meshoptimizer weighs each attribute float; every float of a group gets
// the group's weight.
function runSettings(layout, byKind) {
  const weights = groupWeights(layout, byKind);
  return {
    lodkitOptions: {
      metric: $('metric').value,
      memoryless: $('memoryless').checked,
      preserveVolume: $('preserve-volume').checked,
      lockBorder: $('lock-border').checked,
      weights,
      meshoptWeights: true,
    },
    meshoptWeights: weights.flatMap((weight, g) => new Array(layout[g].width).fill(weight)),
    lockBorder: $('lock-border').checked,
  };
}

// ----- simplify, measure -----

// The model's arrays live in SharedArrayBuffers when the page is cross-origin isolated (serve.mjs sends
// COOP/COEP): posting them to the three workers then shares memory instead of copying megabytes on the
// main thread for every call. Nobody writes to them after flattening.
function shareArray(array) {
  if (!array || !globalThis.crossOriginIsolated || array.buffer instanceof SharedArrayBuffer) return array;
  const shared = new array.constructor(new SharedArrayBuffer(array.byteLength));
  shared.set(array);
  return shared;
}


// Progress of each side, as known: LODkit's core reports the fraction of its collapses done; before its
// first report (building the wedge mesh and quadrics, ranking the collapses) and while measuring, nothing
// is known. meshoptimizer reports nothing at all. So a bar is determinate only while a fraction exists,
// and "indeterminate" (a static striped bar, not the native animation, which would repaint the page every
// frame while the workers run) otherwise; the time left is estimated only from reported fractions:
// the rate since the first report, (1 − f) / rate. demo.progress[side] = { stage, fraction, etaMs,
// elapsedMs, previousMs } mirrors what the bar and its label say.
const progressOf = { lodkit: null, meshopt: null };
let progressTicker = 0;

function formatSeconds(ms) {
  return ms < 10_000 ? `${(ms / 1000).toFixed(1)} s` : `${Math.round(ms / 1000)} s`;
}

// logged: record the state in demo.progressLog (each event of the current comparison, for the tests; not
// the once-a-second ticks).
const PROGRESS_LOG_LIMIT = 400;
function drawProgress(side, logged = false) {
  const state = progressOf[side];
  const bar = $(`progress-${side}`);
  const label = $(`progress-${side}-text`);
  if (!state) {
    bar.classList.remove('indeterminate');
    label.textContent = '';
    demo.progress[side] = null;
    return;
  }
  const now = performance.now();
  const elapsedMs = now - state.started;
  let etaMs = null;
  if (state.fraction !== null && state.firstAt !== null && state.fraction > state.firstFraction && now > state.firstAt) {
    const rate = (state.fraction - state.firstFraction) / (state.lastAt - state.firstAt);
    etaMs = rate > 0 ? (1 - state.fraction) / rate : null;
  }
  const known = state.stage === 'simplify' && state.fraction !== null;
  bar.classList.toggle('indeterminate', !known && state.stage !== 'done');
  bar.value = state.stage === 'done' ? 1 : known ? state.fraction : 0;
  const parts = [];
  if (state.stage === 'simplify') {
    if (known) parts.push(`${Math.round(100 * state.fraction)} %`, etaMs !== null ? `about ${formatSeconds(etaMs)} left` : 'time left: not yet known');
    else parts.push(side === 'meshopt' ? 'simplifying (meshoptimizer reports no progress)' : 'preparing (no progress reported yet)');
  } else if (state.stage === 'measure') parts.push('measuring (no progress reported)');
  else parts.push('done');
  parts.push(`${formatSeconds(elapsedMs)} elapsed`);
  if (state.stage !== 'done' && state.previousMs) parts.push(`last run ${formatSeconds(state.previousMs)}`);
  label.textContent = parts.join(' · ');
  demo.progress[side] = { stage: state.stage, fraction: known ? state.fraction : null, etaMs, elapsedMs, previousMs: state.previousMs };
  if (logged && state.logged && demo.progressLog.length < PROGRESS_LOG_LIMIT) {
    demo.progressLog.push({ side, stage: state.stage, fraction: known ? state.fraction : null, etaMs,
      indeterminate: bar.classList.contains('indeterminate'), text: label.textContent });
  }
}

// The last finished comparison's time per side on the current model, shown as a hint for the next
// (no estimate: another target takes another time, so it is labelled as what it is).
const lastSideMs = { lodkit: 0, meshopt: 0 };

// logged: the comparison's own calls (wantMesh) go to demo.progressLog, the plot's do not.
function startProgress(side, logged) {
  progressOf[side] = { stage: 'simplify', fraction: null, started: performance.now(), firstAt: null, firstFraction: 0, lastAt: null,
    previousMs: lastSideMs[side], logged };
  drawProgress(side, true);
  // The elapsed time, once a second (a text change: no animation).
  if (!progressTicker) progressTicker = setInterval(() => PANES.forEach((side) => drawProgress(side)), 1000);
  return progressOf[side];
}

// state: startProgress's; events of a call that was superseded are ignored.
function updateProgress(side, state, fraction, stage) {
  if (progressOf[side] !== state) return;
  state.stage = stage;
  if (stage === 'simplify' && fraction !== null && fraction !== undefined) {
    const now = performance.now();
    if (state.firstAt === null) {
      state.firstAt = now;
      state.firstFraction = fraction;
    }
    state.fraction = fraction;
    state.lastAt = now;
  }
  drawProgress(side, true);
}

function stopProgress(side, state, finished) {
  if (!state || progressOf[side] !== state) return;
  if (finished) {
    state.stage = 'done';
    drawProgress(side, true);
  } else {
    progressOf[side] = null;
    drawProgress(side);
    $(`progress-${side}`).value = 0;
  }
  if (PANES.every((pane) => !progressOf[pane] || progressOf[pane].stage === 'done')) {
    clearInterval(progressTicker);
    progressTicker = 0;
  }
}

// One side of the comparison, simplified and measured in the comparison worker. wantHeat: also the heat
// map; wantMesh: send the mesh back (for the views), not just its statistics (for the plot).
async function runSide(side, target, settings, wantHeat, wantMesh) {
  mark(`${side}: simplify ${target}`);
  const state = startProgress(side, wantMesh);
  try {
    const result = await compareRpc.call('side', {
      side,
      target,
      ...settings,
      wantHeat,
      wantMesh,
    }, [], (fraction, stage) => updateProgress(side, state, fraction, stage));
    // The comparison's own time is the hint for the next comparison (the plot's runs are at other counts).
    if (wantMesh) lastSideMs[side] = performance.now() - state.started;
    stopProgress(side, state, true);
    mark(`${side}: measured`);
    return result;
  } catch (error) {
    stopProgress(side, state, false);
    throw error;
  }
}

// Cancels whatever comparison (or plot) is in flight: the page drops its results (runId moves on) and
// the comparison worker stops its calls. why: 'new run', 'cancel button' or 'new model'; each cancel that
// found work in flight is recorded in demo.cancels as { run, why, calls }.
function cancelInFlight(why) {
  const run = runId;
  const wasBusy = demo.phase === 'simplifying' || demo.plot.status === 'running';
  runId++;
  const answer = compareRpc.call('cancel', {});
  if (!wasBusy) return answer;
  PANES.forEach((side) => stopProgress(side, progressOf[side], false));
  if (demo.plot.status === 'running') demo.plot.status = 'cancelled';
  return answer.then(({ cancelled }) => {
    demo.cancels.push({ run, why, calls: cancelled });
  });
}

// Builds both panes' geometry and swaps it in, each step its own task so that none blocks the page for long.
async function showResults(model) {
  const scale = Math.max(...PANES.map((pane) => (results[pane] ? results[pane].stats.heat.max : 0)));
  $('heat-max').textContent = scale > 0 ? `${((100 * scale) / model.diagonal).toPrecision(3)} % of diagonal` : '—';
  for (const pane of PANES) {
    const result = results[pane];
    if (!result) continue;
    await new Promise((resolve) => setTimeout(resolve, 0));
    const geometry = buildGeometry(result.mesh, model.flat.layout, result.mesh.groups);
    await new Promise((resolve) => setTimeout(resolve, 0));
    showPane(pane, geometry, heatColors(result.stats.heat.heat, scale));
    $(`overlay-${pane}`).textContent = `${result.stats.triangles.toLocaleString('en-US')} triangles` +
      (demo.stats[pane].missedTarget ? ` · target ${demo.stats.targetTriangles.toLocaleString('en-US')} missed` : '');
  }
}

// The comparison at equal triangle counts, when the two sides reached counts more than CURVE_MATCH
// apart (one missed the target): at the larger count — a simplifier cannot be asked for more triangles
// than it stopped at — with the side that reached fewer run there too by the plot. Null otherwise.
function equalCountPlan() {
  const reached = PANES.map((side) => (results[side] ? results[side].stats.triangles : 0));
  if (!reached.every((triangles) => triangles > 0)) return null;
  const triangles = Math.max(...reached);
  const fewer = reached[0] < reached[1] ? 0 : 1;
  if (reached[fewer] >= (1 - CURVE_MATCH) * triangles) return null;
  return { triangles, runSide: PANES[fewer], pending: true };
}

// Both sides' errors at the planned count, read off their curves (plot.mjs errorAt).
function finishEqualCount(series) {
  const plan = demo.stats.equalCount;
  if (!plan) return;
  const errors = Object.fromEntries(PANES.map((side, k) => [side, errorAt(series[k].points, plan.triangles)]));
  demo.stats.equalCount = { triangles: plan.triangles, ...errors };
  demo.publicStats.equalCount = { triangles: plan.triangles, lodkit: errors.lodkit?.error ?? null, meshopt: errors.meshopt?.error ?? null };
  updateStats();
}

function updateStats() {
  renderStats($('stats-body'), demo.stats, demo.model.flat.layout);
}

function publicStats(stats) {
  if (!stats || stats.unavailable || stats.failed) return stats;
  const { heat, ...rest } = stats;
  return { ...rest, heat: heat ? { max: heat.max, rms: heat.rms, diagonal: heat.diagonal, timeMs: heat.timeMs } : null };
}

async function runSimplification() {
  const model = demo.model;
  if (!model) return;
  const { byKind, problems } = readWeights();
  if (problems.length > 0) {
    demo.phase = 'refused';
    setRunStatus('not run: see the message above');
    showMessage(`Not simplified: ${problems.join('; ')}. A weight must be a number ≥ 0 (0 leaves the attribute out).`);
    return;
  }
  showMessage('');
  const settings = runSettings(model.flat.layout, byKind);
  cancelInFlight('new run');
  // The comparison's results replace the chain view in the panes.
  if (demo.chain.mode !== 'comparison') {
    demo.chain.mode = 'comparison';
    $('chain-mode').value = 'comparison';
    demo.chain.active = null;
    viewer.setFarFactor(1);
    setViewTitles(VIEW_TITLES);
  }
  const run = runId;
  const target = targetTriangles();
  demo.phase = 'simplifying';
  clearPlot('Error against triangle count: runs after the simplification.');
  demo.runs++;
  demo.progressLog = [];
  demo.stats = { originalTriangles: model.flat.triangleCount, targetTriangles: target, lodkit: null, meshopt: null };
  updateStats();
  setRunStatus(`simplifying to ${target.toLocaleString('en-US')} triangles…`);
  const busy = beginBusy('simplify');
  const sides = PANES.map((side) => {
    if (side === 'lodkit' && !lodkitAvailable) return Promise.resolve({ unavailable: 'LODkit wasm not available (see the banner above)' });
    return runSide(side, target, settings, true, true);
  });
  // The sides' calls are posted: a listener may cancel or restart this run from here (the tests do).
  window.dispatchEvent(new CustomEvent('lodkit-demo:run-started', { detail: { run: demo.runs } }));
  const settled = await Promise.allSettled(sides);
  if (run !== runId) {
    endBusy(busy);
    return;
  }
  PANES.forEach((side, i) => {
    const outcome = settled[i];
    if (outcome.status === 'rejected') {
      results[side] = null;
      demo.stats[side] = { failed: String(outcome.reason.message || outcome.reason), unavailable: `failed: ${outcome.reason.message || outcome.reason}` };
      showMessage(`${side === 'lodkit' ? 'LODkit' : 'meshoptimizer'} failed: ${outcome.reason.message || outcome.reason}`);
    } else if (outcome.value.unavailable) {
      results[side] = null;
      demo.stats[side] = { unavailable: outcome.value.unavailable };
    } else {
      results[side] = outcome.value;
      demo.stats[side] = { ...outcome.value.stats, missedTarget: outcome.value.stats.triangles > (1 + MISSED_TARGET) * target };
    }
  });
  demo.stats.equalCount = equalCountPlan();
  mark('showResults');
  viewer.pauseRendering();
  await showResults(model);
  mark('showResults done');
  endBusy(busy);
  viewer.resumeRendering();
  if (run !== runId) return;
  updateStats();
  demo.publicStats = {
    originalTriangles: demo.stats.originalTriangles,
    targetTriangles: target,
    lodkit: publicStats(demo.stats.lodkit),
    meshopt: publicStats(demo.stats.meshopt),
  };
  $('download-lodkit').disabled = !results.lodkit;
  $('download-meshopt').disabled = !results.meshopt;
  demo.phase = 'done';
  setRunStatus(`done · ${target.toLocaleString('en-US')} triangles targeted`);
  // Let the new meshes render before the plot's runs start, so rendering and simplifying stay apart.
  await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  if (run === runId) await runPlot(model, run, target, settings);
}

// Error against triangle count for both simplifiers on the loaded model. y: geometric RMS of our
// measure when the wasm package is there, else the heat map's RMS vertex distance (labelled as such).
// Each curve starts with the comparison's own result (at `target`); the side an equal-count comparison
// needs at another count (equalCountPlan) is also run there.
async function runPlot(model, run, target, settings) {
  const useMeasure = lodkitAvailable;
  const yLabel = useMeasure ? 'geometric RMS / diagonal' : 'heat-map RMS / diagonal';
  const errorOf = (stats) => (useMeasure ? stats.measure.geometricRms / stats.measure.diagonal : stats.heat.rms / stats.heat.diagonal);
  const targets = PLOT_RATIOS.map((ratio) => Math.round(model.flat.triangleCount * ratio)).filter((t) => t >= MIN_PLOT_TRIANGLES);
  const series = PANES.map((side) => ({ ...SERIES[side], points: [] }));
  const ownResults = PANES.map((side) => ({
    points: results[side] ? [{ triangles: results[side].stats.triangles, error: errorOf(results[side].stats) }] : [],
  }));
  if (targets.length === 0) {
    demo.plot = { status: 'skipped', yLabel, series };
    $('plot-caption').textContent = `No plot: at ${model.flat.triangleCount.toLocaleString('en-US')} triangles every ` +
      `plot target (${PLOT_RATIOS.join(', ')} × the input) is below ${MIN_PLOT_TRIANGLES} triangles.`;
    finishEqualCount(ownResults);
    return;
  }
  PANES.forEach((side, k) => series[k].points.push(...ownResults[k].points));
  const plotted = lodkitAvailable ? PANES : ['meshopt'];
  const jobs = targets.map((triangles) => ({ triangles, sides: plotted }));
  const plan = demo.stats.equalCount;
  if (plan) jobs.push({ triangles: plan.triangles, sides: [plan.runSide] });
  jobs.sort((a, b) => b.triangles - a.triangles);
  demo.plot = { status: 'running', yLabel, series };
  const busy = beginBusy('plot');
  const draw = () => renderPlot($('plot'), series.filter((s, k) => plotted.includes(PANES[k])), { yLabel, marker: target });
  draw();
  try {
    for (const [i, job] of jobs.entries()) {
      $('plot-caption').textContent = `Error against triangle count: computing ${i + 1} / ${jobs.length}…`;
      const sides = await Promise.all(job.sides.map((side) => runSide(side, job.triangles, settings, false, false)));
      if (run !== runId) return;
      sides.forEach((side, k) => {
        series[PANES.indexOf(job.sides[k])].points.push({ triangles: side.stats.triangles, error: errorOf(side.stats) });
      });
      draw();
    }
    finishEqualCount(series);
    demo.plot.status = 'done';
    const source = useMeasure ? 'our measure' : 'vertex distances of the heat map';
    $('plot-caption').textContent = `${yLabel} (${source}) against the triangles reached, for targets of ` +
      `${PLOT_RATIOS.join(', ')} × the input` + (lodkitAvailable ? '.' : ' (meshoptimizer only: LODkit wasm not built).') +
      (plan ? ` ${SERIES[plan.runSide].name} also ran at ${plan.triangles.toLocaleString('en-US')} triangles, the other's count, ` +
        'for the comparison at equal triangle counts.' : '');
  } catch (error) {
    if (run !== runId) return;
    finishEqualCount(series);
    demo.plot.status = 'failed';
    $('plot-caption').textContent = `plot stopped: ${error.message || error}`;
  } finally {
    endBusy(busy);
  }
}

// ----- models -----

function boundsOf(positions) {
  const box = new THREE.Box3();
  box.setFromArray(positions);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  return { center: sphere.center, radius: sphere.radius || 1, diagonal: box.min.distanceTo(box.max),
    box: { min: box.min.toArray(), max: box.max.toArray() } };
}

// A pane shows geometry with the model's own materials (one per primitive: geometry groups).
function showPane(pane, geometry, heat) {
  const materials = makeSurfaceMaterials(demo.model.flat.materials, demo.model.flat.layout);
  viewer.setPane(pane, geometry, materials, heat);
  demo.views[pane] = describeView(geometry, materials);
}

// Both panes show the model as loaded (before its first result, or after the chain view without one).
async function showOriginal(flat) {
  const groups = flat.primitives.map((p) => ({ start: p.indexStart, count: p.indexCount, material: p.material }));
  for (const pane of PANES) {
    // Each pane's de-interleaving its own task (on a 1 M-triangle model about 50 ms each).
    await new Promise((resolve) => setTimeout(resolve, 0));
    showPane(pane, buildGeometry(flat, flat.layout, groups), null);
    $(`overlay-${pane}`).textContent = `original · ${flat.triangleCount.toLocaleString('en-US')} triangles`;
  }
}

// Puts a model from the model worker in place (see model_worker.mjs for its fields): materials built
// again from their values, the views, the comparison worker's copy; then simplifies it.
async function setModel(loaded, requested) {
  const { flat } = loaded;
  flat.materials = receiveMaterials(loaded.materials);
  flat.indices = shareArray(flat.indices);
  flat.positions = shareArray(flat.positions);
  flat.attributes = shareArray(flat.attributes);
  const { center, radius, diagonal, box } = boundsOf(flat.positions);
  cancelInFlight('new model');
  lastSideMs.lodkit = lastSideMs.meshopt = 0;
  clearPlot('Error against triangle count: runs after the simplification of the new model.');
  const { modelId, name, sourceBytes, resources, isDefault } = loaded;
  demo.model = { modelId, name, flat, sourceBytes, resources, isDefault, diagonal, box };
  demo.stats = null;
  $('stats-body').replaceChildren();
  const groups = flat.primitives.map((p) => ({ start: p.indexStart, count: p.indexCount, material: p.material }));
  viewer.pauseRendering(); // one render once both panes are in place
  for (const pane of PANES) results[pane] = null;
  resetChain();
  await showOriginal(flat);
  viewer.frame(center, radius);
  viewer.resumeRendering();
  $('model-name').textContent = `${name} · ${flat.triangleCount.toLocaleString('en-US')} triangles · ` +
    `${flat.primitives.length} primitive${flat.primitives.length === 1 ? '' : 's'} · ` +
    `${flat.layout.map((g) => g.name || g.kind).join(', ') || 'positions only'}`;
  showWarnings([...loaded.warnings, ...flat.warnings]);
  $('download-lods').disabled = !lodkitAvailable;
  $('build-chain').disabled = !lodkitAvailable;
  $('download-lodkit').disabled = true;
  $('download-meshopt').disabled = true;
  typedTarget = 0;
  syncTargetField();
  const transfer = [];
  await compareRpc.call('setModel', {
    indices: forWorker(flat.indices, transfer),
    positions: forWorker(flat.positions, transfer),
    attributes: forWorker(flat.attributes, transfer),
    layout: flat.layout,
    attributeStride: flat.attributeStride,
    primitives: flat.primitives,
  }, transfer);
  demo.loads.push({ name, parsedIn: loaded.parsedIn, steps: loaded.steps, ms: performance.now() - requested });
  // Let the new model render first, so that drawing it does not fall into the simplification.
  await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  runSimplification();
}

// Loads through the model worker (`request`: its call) and puts the model in place, inside a 'load'
// busy window (the benchmark reads the long tasks in it).
async function loadThrough(request) {
  const requested = performance.now();
  const busy = beginBusy('load');
  try {
    const loaded = await request();
    await setModel(loaded, requested);
  } finally {
    endBusy(busy);
  }
}

async function loadDefault() {
  await loadThrough(() => modelRpc.call('loadDefault', {}));
}

async function loadFiles(files) {
  if (!files || files.length === 0) return;
  const previousPhase = demo.phase;
  demo.phase = 'loading';
  setRunStatus(`loading ${[...files].map((f) => f.name).join(', ')}…`);
  try {
    // The previous message goes once the model is loaded, before its run can show one of its own.
    await loadThrough(() => modelRpc.call('load', { files: [...files] }).then((loaded) => {
      showMessage('');
      return loaded;
    }));
  } catch (error) {
    demo.phase = previousPhase === 'loading' ? 'done' : previousPhase;
    setRunStatus('load failed; the previous model is still loaded');
    showMessage(`Could not load the model: ${error.message || error}`);
  }
}

// ----- downloads -----

function baseName() {
  return (demo.model.isDefault ? 'torus-knot' : demo.model.name.replace(/\.(glb|gltf)$/i, '')).replace(/[^\w.-]+/g, '_');
}

// Offers bytes to the user as a file download named fileName.
function downloadBytes(bytes, fileName, mimeType = 'model/gltf-binary') {
  const url = URL.createObjectURL(new Blob([bytes], { type: mimeType }));
  const anchor = document.createElement('a');
  anchor.href = url;
  anchor.download = fileName;
  document.body.append(anchor);
  anchor.click();
  anchor.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

function recordDownload(name, bytes, report) {
  demo.downloads.push({ name, size: bytes.byteLength, report: report || null });
  downloadBytes(bytes, name);
}

// A side's simplified mesh in the model's own scene (the model worker's scene_export.mjs: nodes,
// materials, skins and animations kept, each primitive with the attributes it had).
async function downloadMesh(pane) {
  const result = results[pane];
  if (!result) return;
  const { indices, positions, attributes, sourceVertex, groups } = result.mesh;
  const transfer = [];
  const mesh = {
    indices: forWorker(indices, transfer), positions: forWorker(positions, transfer),
    attributes: forWorker(attributes, transfer), sourceVertex: forWorker(sourceVertex, transfer), groups,
  };
  const busy = beginBusy('export');
  try {
    const { glb } = await modelRpc.call('exportSide', { modelId: demo.model.modelId, mesh, layout: demo.model.flat.layout }, transfer);
    recordDownload(`${baseName()}-${pane}-${result.stats.triangles}.glb`, glb);
  } catch (error) {
    showMessage(`Export failed: ${error.message || error}`);
  } finally {
    endBusy(busy);
  }
}

// The LOD chain by the wasm package's glTF pipeline: level 0 the original, levels 1..5 at ratio^level
// of the input (the same targets as the LOD level control). Built once per model and settings, kept
// (chain.glb) for the download and the chain view.
function chainOptions() {
  const ratio = Number($('ratio').value);
  return {
    levels: [0, 1, 2, 3, 4, 5].map((level) => ratio ** level),
    metric: $('metric').value,
    memoryless: $('memoryless').checked,
    preserveVolume: $('preserve-volume').checked,
    lockBorder: $('lock-border').checked,
    // A chain has one α per kind for all its levels: the α of the last comparison (the weights fields
    // read as meshoptimizer's at that target), else the core's defaults.
    weights: demo.stats?.lodkit?.alphaByKind,
  };
}

// What the page knows of the chain: null, or { key (the options it was built with), modelId, glb,
// report, hosts, entries (model_worker.mjs chainEntries, with materials built), rows, thresholds,
// sphere }. demo.chain mirrors it for the tests: { status, rows, mode, active }.
let chain = null;
let chainBuilding = null;

// The chain for the current model and options, built (and its entries loaded) if it is not there yet.
async function ensureChain() {
  const model = demo.model;
  const options = chainOptions();
  const key = JSON.stringify(options);
  if (chain && chain.modelId === model.modelId && chain.key === key) return chain;
  if (chainBuilding && chainBuilding.modelId === model.modelId && chainBuilding.key === key) return chainBuilding.promise;
  const promise = buildChain(model, options, key);
  chainBuilding = { modelId: model.modelId, key, promise };
  try {
    return await promise;
  } finally {
    if (chainBuilding && chainBuilding.promise === promise) chainBuilding = null;
  }
}

async function buildChain(model, options, key) {
  demo.chain.status = 'building';
  $('chain-caption').textContent = 'LOD chain: generating…';
  const busy = beginBusy('generateLods');
  try {
    const bytes = model.sourceBytes.slice();
    const { glb, report } = await compareRpc.call('generateLods', { bytes, options: { ...options, resources: model.resources || {} } },
      [bytes.buffer], (fraction) => ($('progress-lodkit').value = fraction));
    $('chain-caption').textContent = 'LOD chain: loading its levels…';
    const { hosts, entries } = await modelRpc.call('chainEntries', { glb: glb.slice() });
    for (const entry of entries) entry.flat.materials = receiveMaterials(entry.materials);
    if (demo.model !== model) throw new Error('the model was replaced meanwhile');
    chain = { key, modelId: model.modelId, glb, report, hosts, entries, ...chainTable(model, report, hosts, entries) };
    showChainTable();
    demo.chain.status = 'built';
    return chain;
  } catch (error) {
    demo.chain.status = 'failed';
    $('chain-caption').textContent = `LOD chain failed: ${error.message || error}`;
    throw error;
  } finally {
    endBusy(busy);
  }
}

// The table's rows, one per entry of the chain (the longest host's; a shorter one stays at its last):
// triangles and vertices of the scene as drawn at that entry (what the viewer shows), the measured error
// (the pipeline's maxError, Hausdorff, relative to each mesh's diagonal, the largest over the meshes),
// the screen-coverage threshold and the bytes of geometry drawn. Thresholds and the bounding sphere of
// the distance mode are the primary host's: the one with the most triangles at level 0 (with several
// hosts a runtime switches each by its own; the caption says so).
function chainTable(model, report, hosts, entries) {
  const levelReport = (mesh, level) => {
    const meshReport = report.meshes.find((m) => m.mesh === mesh);
    const levelOf = meshReport && meshReport.levels.find((l) => l.level === level);
    return levelOf ? { ...levelOf, diagonal: meshReport.diagonal } : null;
  };
  const primary = hosts.reduce((best, host) => {
    const triangles = levelReport(host.mesh, 0)?.triangles ?? 0;
    return !best || triangles > best.triangles ? { host, triangles } : best;
  }, null)?.host;
  const rows = entries.map((entry, i) => {
    let error = 0;
    for (const host of hosts) {
      const level = host.entries[Math.min(i, host.entries.length - 1)].level;
      const measured = levelReport(host.mesh, level);
      if (measured && measured.diagonal > 0) error = Math.max(error, measured.maxError / measured.diagonal);
    }
    const own = primary ? primary.entries[Math.min(i, primary.entries.length - 1)] : { level: 0, threshold: 0 };
    return {
      entry: i,
      level: own.level,
      triangles: entry.flat.triangleCount,
      vertices: entry.flat.vertexCount,
      relativeMaxError: error,
      threshold: primary && i < primary.entries.length ? own.threshold : 0,
      bytes: entry.bytes,
    };
  });
  // The bounding sphere as the pipeline takes it (lod_chain.cpp boundsOf: the box's centre, the largest
  // distance of a vertex from it), of level 0 as drawn.
  const positions = entries[0].flat.positions;
  const { box } = boundsOf(positions);
  const center = new THREE.Vector3().fromArray(box.min).add(new THREE.Vector3().fromArray(box.max)).multiplyScalar(0.5);
  let radius2 = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const dx = positions[i] - center.x;
    const dy = positions[i + 1] - center.y;
    const dz = positions[i + 2] - center.z;
    radius2 = Math.max(radius2, dx * dx + dy * dy + dz * dz);
  }
  return { rows, thresholds: rows.map((row) => row.threshold), sphere: { center, radius: Math.sqrt(radius2) || 1 },
    primaryName: primary ? primary.name : '' };
}

function showChainTable() {
  const body = $('chain-body');
  body.replaceChildren(...chain.rows.map((row) => {
    const tr = document.createElement('tr');
    tr.dataset.entry = row.entry;
    const cells = [String(row.level), row.triangles.toLocaleString('en-US'), row.vertices.toLocaleString('en-US'),
      `${(100 * row.relativeMaxError).toPrecision(3)} %`, row.threshold.toPrecision(3), row.bytes.toLocaleString('en-US')];
    tr.replaceChildren(...cells.map((text) => Object.assign(document.createElement('td'), { textContent: text })));
    return tr;
  }));
  const hostNote = chain.hosts.length > 1
    ? ` ${chain.hosts.length} nodes have chains, each with its own thresholds; the coverage column and the distance mode use ` +
      `${chain.primaryName}'s (the most triangles), the other columns count the whole scene with every chain at that level.`
    : '';
  $('chain-caption').textContent = `LOD chain of the download: ${chain.rows.length} levels written ` +
    `(a level equal to the one before is not written), ${chain.glb.byteLength.toLocaleString('en-US')} bytes.${hostNote}`;
  demo.chain.rows = chain.rows;
  demo.chain.hosts = chain.hosts.map((host) => ({ name: host.name, levels: host.entries.map((e) => e.level), thresholds: host.entries.map((e) => e.threshold) }));
  const entry = $('chain-entry');
  entry.max = String(chain.rows.length - 1);
  entry.value = String(Math.min(Number(entry.value), chain.rows.length - 1));
  $('chain-entry-output').textContent = entry.value;
  $('chain-mode').disabled = false;
  entry.disabled = false;
}

// Forgets the chain (a new model).
function resetChain() {
  chain = null;
  chainBuilding = null;
  demo.chain = { status: 'none', rows: [], hosts: [], mode: 'comparison', active: null };
  $('chain-body').replaceChildren();
  $('chain-caption').textContent = 'LOD chain: not built yet (Build the LOD chain, or download it).';
  $('chain-mode').value = 'comparison';
  // Choosing a chain view builds the chain; without the wasm package there is none.
  $('chain-mode').disabled = !lodkitAvailable;
  $('chain-entry').disabled = !lodkitAvailable;
  $('chain-entry').max = '5';
  $('chain-active').textContent = '';
  viewer.setFarFactor(1);
  setViewTitles(VIEW_TITLES);
}

// Shows entry i of the chain in the left pane (level 0 in the right one stays), marks its row and says
// which level is active and how many triangles it draws.
function showChainEntry(wanted, coverage = null) {
  const i = Math.min(wanted, chain.rows.length - 1);
  const entry = chain.entries[i];
  const row = chain.rows[i];
  const changed = !demo.chain.active || demo.chain.active.entry !== i;
  if (changed) {
    const groups = entry.flat.primitives.map((p) => ({ start: p.indexStart, count: p.indexCount, material: p.material }));
    const geometry = buildGeometry(entry.flat, entry.flat.layout, groups);
    const materials = makeSurfaceMaterials(entry.flat.materials, entry.flat.layout);
    viewer.setPane('lodkit', geometry, materials, null);
    demo.views.lodkit = describeView(geometry, materials);
    $('overlay-lodkit').textContent = `LOD chain level ${row.level} · ${row.triangles.toLocaleString('en-US')} triangles`;
    for (const tr of $('chain-body').children) tr.classList.toggle('active', Number(tr.dataset.entry) === i);
  }
  demo.chain.active = { entry: i, level: row.level, triangles: row.triangles, coverage };
  $('chain-entry').value = String(i); // in distance mode the slider follows
  $('chain-entry-output').textContent = String(row.level); // the level number (entries may skip one)
  $('chain-active').textContent = `active: level ${row.level} · ${row.triangles.toLocaleString('en-US')} triangles` +
    (coverage === null ? '' : ` · screen coverage ${Number.isFinite(coverage) ? coverage.toPrecision(3) : '> 1 (inside the sphere)'}`);
}

// Distance mode: the entry a runtime shows at the camera's distance (lod_chain_view.mjs activeEntry).
function showChainByDistance() {
  const { center, radius } = chain.sphere;
  const coverage = screenCoverage(radius, viewer.camera.position.distanceTo(center), THREE.MathUtils.degToRad(viewer.camera.fov));
  showChainEntry(activeEntry(chain.thresholds, coverage), coverage);
}

const VIEW_TITLES = ['LODkit', 'meshoptimizer simplifyWithAttributes'];
function setViewTitles(titles) {
  PANES.forEach((pane, k) => ($(`title-${pane}`).textContent = titles[k]));
}

// 'comparison' (both simplifiers), 'step' (the level of the slider) or 'distance'.
async function setChainMode(mode) {
  $('chain-mode').value = mode;
  demo.chain.mode = mode;
  if (mode === 'comparison') {
    demo.chain.active = null;
    $('chain-active').textContent = '';
    for (const tr of $('chain-body').children) tr.classList.remove('active');
    viewer.setFarFactor(1);
    setViewTitles(VIEW_TITLES);
    if (!demo.model) return;
    if (results.lodkit || results.meshopt) await showResults(demo.model);
    else showOriginal(demo.model.flat);
    return;
  }
  try {
    await ensureChain();
  } catch (error) {
    showMessage(`Generating the LOD chain failed: ${error.message || error}`);
    return;
  }
  if (demo.chain.mode !== mode) return;
  const original = chain.entries[0];
  const groups = original.flat.primitives.map((p) => ({ start: p.indexStart, count: p.indexCount, material: p.material }));
  const geometry = buildGeometry(original.flat, original.flat.layout, groups);
  const materials = makeSurfaceMaterials(original.flat.materials, original.flat.layout);
  viewer.setPane('meshopt', geometry, materials, null);
  demo.views.meshopt = describeView(geometry, materials);
  setViewTitles(['LOD chain (the download)', 'level 0 (the original, as written in the chain)']);
  $('overlay-meshopt').textContent = `level 0 of the chain · ${chain.rows[0].triangles.toLocaleString('en-US')} triangles`;
  demo.chain.active = null;
  // Far enough to move the model down to a few pixels.
  viewer.setFarFactor(mode === 'distance' ? 1000 : 1);
  if (mode === 'distance') showChainByDistance();
  else showChainEntry(Number($('chain-entry').value));
}

async function downloadLodChain() {
  if (!lodkitAvailable || !demo.model) return;
  const button = $('download-lods');
  button.disabled = true;
  setRunStatus('generating the LOD chain…');
  try {
    const built = await ensureChain();
    recordDownload(`${baseName()}-lods.glb`, built.glb.slice(), built.report);
    setRunStatus(`LOD chain: ${built.glb.byteLength.toLocaleString('en-US')} bytes`);
  } catch (error) {
    showMessage(`Generating the LOD chain failed: ${error.message || error}`);
  } finally {
    button.disabled = false;
  }
}

// ----- wiring -----

function wireControls() {
  $('file-input').addEventListener('change', (event) => {
    loadFiles(event.target.files);
    event.target.value = '';
  });
  $('load-default').addEventListener('click', () => loadDefault());
  const useRatio = () => {
    typedTarget = 0;
    syncTargetField();
  };
  $('ratio').addEventListener('input', useRatio);
  $('lod-level').addEventListener('change', useRatio);
  $('target-triangles').addEventListener('change', () => {
    if (!demo.model) return;
    typedTarget = Math.max(1, Math.min(demo.model.flat.triangleCount, Math.round(Number($('target-triangles').value)) || 1));
    $('target-triangles').value = typedTarget;
  });
  $('simplify').addEventListener('click', () => {
    clearTimeout(liveTimer);
    runSimplification();
  });
  $('cancel').addEventListener('click', () => {
    clearTimeout(liveTimer);
    const busy = demo.phase === 'simplifying' || demo.plot.status === 'running';
    cancelInFlight('cancel button');
    if (!busy) return;
    if (demo.phase === 'simplifying') {
      demo.phase = 'cancelled';
      setRunStatus('cancelled · the views show the previous result');
    } else {
      setRunStatus('plot cancelled');
    }
    $('plot-caption').textContent = 'Error against triangle count: cancelled.';
  });
  // Live: a change of the target, a weight or an option re-runs the comparison once the controls have
  // been still for LIVE_DELAY_MS, cancelling the run in flight (runSimplification).
  const live = () => {
    clearTimeout(liveTimer);
    liveTimer = setTimeout(() => runSimplification(), LIVE_DELAY_MS);
  };
  $('ratio').addEventListener('input', live);
  $('lod-level').addEventListener('change', live);
  $('target-triangles').addEventListener('change', live);
  for (const kind of WEIGHT_KINDS) $(`weight-${kind}`).addEventListener('input', live);
  for (const id of ['metric', 'memoryless', 'preserve-volume', 'lock-border']) $(id).addEventListener('change', live);
  const modes = () => viewer.setModes({ wireframe: $('wireframe').checked, heatmap: $('heatmap').checked });
  $('wireframe').addEventListener('change', modes);
  $('heatmap').addEventListener('change', () => {
    $('heat-legend').hidden = !$('heatmap').checked;
    modes();
  });
  document.querySelector('.heat-ramp').style.background = HEAT_RAMP_CSS;
  $('download-lods').addEventListener('click', downloadLodChain);
  $('build-chain').addEventListener('click', () => ensureChain().catch((error) => showMessage(`Generating the LOD chain failed: ${error.message || error}`)));
  $('chain-mode').addEventListener('change', () => setChainMode($('chain-mode').value));
  $('chain-entry').addEventListener('input', () => {
    $('chain-entry-output').textContent = $('chain-entry').value;
    if (demo.chain.mode !== 'step') setChainMode('step');
    else if (chain) showChainEntry(Number($('chain-entry').value));
  });
  viewer.onCameraChange = () => {
    if (chain && demo.chain.mode === 'distance') showChainByDistance();
  };
  // For the tests: puts the camera `radii` bounding-sphere radii from the model's centre, on its current
  // line of sight (as the wheel does), and answers what the chain view shows then.
  demo.viewFrom = (radii) => {
    viewer.placeCamera(radii);
    if (chain && demo.chain.mode === 'distance') showChainByDistance();
    return demo.chain.active;
  };
  $('download-lodkit').addEventListener('click', () => downloadMesh('lodkit'));
  $('download-meshopt').addEventListener('click', () => downloadMesh('meshopt'));

  let dragDepth = 0;
  window.addEventListener('dragenter', (event) => {
    event.preventDefault();
    dragDepth++;
    $('drop-hint').hidden = false;
  });
  window.addEventListener('dragleave', () => {
    dragDepth = Math.max(0, dragDepth - 1);
    if (dragDepth === 0) $('drop-hint').hidden = true;
  });
  window.addEventListener('dragover', (event) => event.preventDefault());
  window.addEventListener('drop', (event) => {
    event.preventDefault();
    dragDepth = 0;
    $('drop-hint').hidden = true;
    loadFiles(event.dataTransfer.files);
  });
}

async function start() {
  wireControls();
  const connection = await compareRpc.call('connect', {});
  lodkitAvailable = connection.available;
  demo.lodkitAvailable = lodkitAvailable;
  demo.lodkitReason = connection.reason;
  const status = $('engine-status');
  status.textContent = lodkitAvailable ? 'LODkit WebAssembly: ready' : `LODkit WebAssembly ${connection.reason}`;
  status.className = `engine-status ${lodkitAvailable ? 'ok' : 'missing'}`;
  await loadDefault();
}

start().catch((error) => {
  demo.phase = 'error';
  showMessage(`The demo failed to start: ${error.message || error}`);
});
