// model_worker.mjs — loading off the page's thread (module worker; issue 16, bug 8): reads the dropped
// files, checks them and parses them with three's GLTFLoader (model_loader.mjs), decodes images with
// createImageBitmap (GLTFLoader's ImageBitmapLoader, which a worker has), flattens the scene
// (flatten.mjs) and sends the page only what it draws: the flattened arrays (in SharedArrayBuffers when
// the page is cross-origin isolated, so the page and the comparison worker share them without a copy),
// the primitives' ranges and materials (material_transfer.mjs, images transferred). Parsing a PBR helmet
// on the page blocked it for about 3 s; here the page only builds a few three.js objects from arrays.
//
// The worker keeps the loaded scene, GLTFLoader's associations and the file's bytes, for the per-side
// downloads (scene_export.mjs), which put the simplified primitives back into the file's own scene.
//
// Messages in (worker_rpc.mjs protocol):
//   load { files: File[] }  → a loaded model (below); rejects with the loader's message
//   loadDefault {}          → the procedural default model, written as a .glb here and loaded like a file
//   exportSide { modelId, mesh: { indices, positions, attributes, sourceVertex, groups }, layout }
//                           → { glb: Uint8Array }
//   chainEntries { glb }    → { hosts, entries: [{ flat, materials, bytes }] }: the LOD chain's scene as
//                             drawn at each entry (lod_chain_view.mjs), loaded and flattened as a file is
// A loaded model: { modelId, name, isDefault, flat: { indices, positions, attributes, layout,
//   attributeStride, vertexCount, triangleCount, warnings, primitives: [{ vertexStart, vertexCount,
//   indexStart, indexCount, material }] }, materials: { materials, textures } (material_transfer.mjs),
//   sourceBytes, resources, warnings, steps: [{ what, ms }] }.

import { createDefaultModel } from './default_model.mjs';
import { exportGlb } from './export.mjs';
import { flattenScene } from './flatten.mjs';
import { sendMaterials } from './material_transfer.mjs';
import { loadModelFiles } from './model_loader.mjs';
import { exportScene } from './scene_export.mjs';
import { chainHosts, entryBytes, entryCount, jsonAtEntry, parseGlb, writeGlb } from './lod_chain_view.mjs';

let current = null;
let nextModelId = 1;

// A copy of array in a SharedArrayBuffer when this worker is cross-origin isolated, else array itself.
function shared(array) {
  if (!array || !self.crossOriginIsolated) return array;
  const copy = new array.constructor(new SharedArrayBuffer(array.byteLength));
  copy.set(array);
  return copy;
}

// The glTF node, mesh and primitive each flattened primitive came from (GLTFLoader's associations: a
// one-primitive mesh is its node's object, a mesh of several is a group of them under the node's).
function gltfReferences(parser, primitives) {
  return primitives.map(({ object }) => {
    const own = parser.associations.get(object) || {};
    const parent = object.parent ? parser.associations.get(object.parent) || {} : {};
    return { node: own.nodes ?? parent.nodes, mesh: own.meshes, primitive: own.primitives ?? 0 };
  });
}

async function load(files, { name, isDefault = false } = {}) {
  const steps = [];
  const step = async (what, work) => {
    const started = performance.now();
    const value = await work();
    steps.push({ what, ms: performance.now() - started });
    return value;
  };
  const loaded = await step('parse', () => loadModelFiles(files));
  const flat = await step('flatten', () => flattenScene(loaded.scene));
  const references = gltfReferences(loaded.parser, flat.primitives);
  const materials = await step('materials', () => sendMaterials(flat.materials));
  // The export needs the primitives (their three.js meshes and ranges), not the flattened arrays.
  current = { modelId: nextModelId++, ...loaded, flat: { primitives: flat.primitives }, references };
  const message = {
    modelId: current.modelId,
    name: name || loaded.name,
    isDefault,
    flat: flatMessage(flat),
    materials: { materials: materials.materials, textures: materials.textures },
    sourceBytes: loaded.sourceBytes.slice(),
    resources: loaded.resources,
    warnings: loaded.warnings,
    steps,
    parsedIn: self.constructor.name, // 'DedicatedWorkerGlobalScope': where the steps ran
  };
  return { result: message, transfer: [...materials.transfer, message.sourceBytes.buffer] };
}

// The flattened arrays of a model, as load() sends them.
function flatMessage(flat) {
  return {
    indices: shared(flat.indices),
    positions: shared(flat.positions),
    attributes: shared(flat.attributes),
    layout: flat.layout,
    attributeStride: flat.attributeStride,
    vertexCount: flat.vertexCount,
    triangleCount: flat.triangleCount,
    warnings: flat.warnings,
    primitives: flat.primitives.map(({ object, ...range }) => range),
  };
}

// Each entry of the LOD chain drawn as its scene: the chain's JSON with every host on that entry,
// written as a .glb and loaded and flattened like a dropped file, so a level is drawn exactly as the
// original (same nodes, transforms, skins, materials). Each entry's materials are sent with it.
async function chainEntries(glb) {
  const { json, bin } = parseGlb(glb);
  const hosts = chainHosts(json);
  const entries = [];
  const transfer = [];
  for (let entry = 0; entry < entryCount(hosts); entry++) {
    const file = new File([writeGlb(jsonAtEntry(json, entry), bin)], `lod-entry-${entry}.glb`, { type: 'model/gltf-binary' });
    const loaded = await loadModelFiles([file]);
    const flat = flattenScene(loaded.scene);
    const materials = await sendMaterials(flat.materials);
    transfer.push(...materials.transfer);
    entries.push({ flat: flatMessage(flat), materials: { materials: materials.materials, textures: materials.textures }, bytes: entryBytes(json, entry) });
  }
  return { result: { hosts, entries }, transfer };
}

async function handle(message) {
  switch (message.type) {
    case 'load':
      return load(message.files);
    case 'loadDefault': {
      const bytes = await exportGlb(createDefaultModel());
      const file = new File([bytes], 'torus-knot.glb', { type: 'model/gltf-binary' });
      return load([file], { name: 'default torus knot (procedural)', isDefault: true });
    }
    case 'chainEntries':
      return chainEntries(message.glb);
    case 'exportSide': {
      if (!current || current.modelId !== message.modelId) throw new Error('the model was replaced meanwhile');
      const glb = await exportScene(current, message.mesh, message.layout);
      return { result: { glb }, transfer: [glb.buffer] };
    }
    default:
      throw new Error(`unknown message type '${message.type}'`);
  }
}

self.onmessage = async (event) => {
  const { id } = event.data;
  try {
    const { result, transfer = [] } = await handle(event.data);
    self.postMessage({ id, type: 'done', result }, transfer);
  } catch (error) {
    self.postMessage({ id, type: 'error', message: String((error && error.message) || error), name: error && error.name });
  }
};
