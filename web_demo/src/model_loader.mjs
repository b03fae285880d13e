// model_loader.mjs — dropped or picked files → a three.js scene, with specific messages for bad files.
// Runs in the model worker (model_worker.mjs): GLTFLoader's images are ImageBitmaps there.
//
// Accepts one .glb, or one .gltf together with the files it references (.bin buffers, textures), matched
// by file name. Before three's GLTFLoader sees the data, the container is checked here so that a broken
// file yields a message naming the file and the defect (GLTFLoader's own errors are often generic):
// GLB header (magic, version, declared length, chunk layout), glTF JSON syntax, asset version, that the
// meshes are not Draco-compressed, and that every external buffer is among the dropped files.

import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

export class ModelLoadError extends Error {}

const GLB_MAGIC = 0x46546c67; // 'glTF'
const DRACO = 'KHR_draco_mesh_compression';
const CHUNK_JSON = 0x4e4f534a; // 'JSON'

// Checks the GLB container (glTF 2.0 spec, section 4.4 "Binary glTF Layout"): a 12-byte header (magic,
// version 2, total length), then chunks of (length, type, data) with 4-byte aligned lengths, the first
// of type JSON. Returns the parsed JSON so the caller can check references.
function checkGlb(name, bytes) {
  if (bytes.byteLength < 20) throw new ModelLoadError(`${name}: too short for a GLB file (${bytes.byteLength} bytes)`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = view.getUint32(0, true);
  if (magic !== GLB_MAGIC) {
    throw new ModelLoadError(`${name}: not a GLB file (the first 4 bytes are not 'glTF')`);
  }
  const version = view.getUint32(4, true);
  if (version !== 2) throw new ModelLoadError(`${name}: GLB version ${version} is not supported (only glTF 2.0)`);
  const declaredLength = view.getUint32(8, true);
  if (declaredLength !== bytes.byteLength) {
    throw new ModelLoadError(
      `${name}: the GLB header declares ${declaredLength} bytes but the file has ${bytes.byteLength} ` +
        `(truncated or corrupt)`,
    );
  }
  let offset = 12;
  let json = null;
  let chunkIndex = 0;
  while (offset < bytes.byteLength) {
    if (offset + 8 > bytes.byteLength) throw new ModelLoadError(`${name}: chunk ${chunkIndex} header is cut off at byte ${offset}`);
    const chunkLength = view.getUint32(offset, true);
    const chunkType = view.getUint32(offset + 4, true);
    const dataStart = offset + 8;
    if (dataStart + chunkLength > bytes.byteLength) {
      throw new ModelLoadError(
        `${name}: chunk ${chunkIndex} declares ${chunkLength} bytes at byte ${dataStart}, past the end of the file`,
      );
    }
    // Unknown chunk types after the first must be ignored (spec), so only the first is inspected.
    if (chunkIndex === 0) {
      if (chunkType !== CHUNK_JSON) throw new ModelLoadError(`${name}: the first GLB chunk is not JSON`);
      json = parseJson(name, new TextDecoder().decode(bytes.subarray(dataStart, dataStart + chunkLength)));
    }
    offset = dataStart + chunkLength;
    chunkIndex++;
  }
  if (!json) throw new ModelLoadError(`${name}: the GLB has no JSON chunk`);
  return json;
}

function parseJson(name, text) {
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new ModelLoadError(`${name}: the glTF JSON is malformed (${error.message})`);
  }
}

function checkJson(name, json) {
  if (typeof json !== 'object' || json === null || Array.isArray(json)) {
    throw new ModelLoadError(`${name}: the glTF JSON is not an object`);
  }
  const version = json.asset && json.asset.version;
  if (typeof version !== 'string') throw new ModelLoadError(`${name}: missing asset.version (not a glTF 2.0 file)`);
  if (Number(version.split('.')[0]) !== 2) {
    throw new ModelLoadError(`${name}: glTF version ${version} is not supported (only 2.x)`);
  }
  if (!Array.isArray(json.meshes) || json.meshes.length === 0) throw new ModelLoadError(`${name}: the file has no meshes`);
  // The demo ships no Draco decoder (three's GLTFLoader would say "No DRACOLoader instance provided").
  // gltf-transform's copy command writes Draco geometry back uncompressed.
  if ([...(json.extensionsUsed || []), ...(json.extensionsRequired || [])].includes(DRACO)) {
    throw new ModelLoadError(
      `${name}: its meshes are Draco-compressed (${DRACO}), and Draco is not supported in this demo. ` +
        `Decompress the file first, e.g. with gltf-transform: ` +
        `npx @gltf-transform/cli copy ${name} ${name.replace(/\.(glb|gltf)$/i, '')}-uncompressed.glb`,
    );
  }
}

function isExternal(uri) {
  return typeof uri === 'string' && !uri.startsWith('data:');
}

// The dropped file's name a URI refers to (decoded, without folders).
export function resourceKey(uri) {
  let decoded = uri;
  try {
    decoded = decodeURIComponent(uri);
  } catch {
    // keep the raw URI: a bad escape simply will not match any dropped file
  }
  return decoded.replace(/^\.\//, '').split('/').pop();
}

async function readBytes(file) {
  return new Uint8Array(await file.arrayBuffer());
}

// files: an array of File (or Blob with .name). Resolves to { scene, parser, name, sourceBytes, resources,
// warnings } where parser is GLTFLoader's (its associations map each three.js object to its glTF
// node, mesh and primitive), and sourceBytes is the .glb/.gltf file content and resources maps each referenced file
// name to its bytes (what the wasm package's generateLods takes). Rejects with ModelLoadError.
export async function loadModelFiles(files) {
  const list = [...files];
  const main = list.find((file) => /\.(glb|gltf)$/i.test(file.name));
  if (!main) {
    const names = list.map((file) => `'${file.name}'`).join(', ');
    throw new ModelLoadError(`no .glb or .gltf file among ${names || 'the dropped files'}`);
  }
  const warnings = [];
  const sourceBytes = await readBytes(main);
  const resources = {};
  const blobUrls = new Map();
  let json;
  if (/\.glb$/i.test(main.name)) {
    json = checkGlb(main.name, sourceBytes);
  } else {
    json = parseJson(main.name, new TextDecoder().decode(sourceBytes));
  }
  checkJson(main.name, json);

  const byName = new Map(list.map((file) => [file.name, file]));
  for (const [index, buffer] of (json.buffers || []).entries()) {
    if (!isExternal(buffer.uri)) continue;
    const file = byName.get(resourceKey(buffer.uri));
    if (!file) {
      throw new ModelLoadError(
        `${main.name}: buffer ${index} refers to '${buffer.uri}', which was not among the dropped files ` +
          `(drop the .gltf together with its .bin and textures)`,
      );
    }
  }
  for (const [index, image] of (json.images || []).entries()) {
    if (isExternal(image.uri) && !byName.has(resourceKey(image.uri))) {
      warnings.push(`image ${index} ('${image.uri}') was not dropped; the model is shown without it`);
    }
  }
  for (const file of list) {
    if (file === main) continue;
    resources[file.name] = await readBytes(file);
    blobUrls.set(file.name, URL.createObjectURL(file));
  }

  const loader = new GLTFLoader();
  loader.setMeshoptDecoder(MeshoptDecoder);
  // Relative URIs resolve to the dropped files; anything else (absolute or missing) to an invalid URL,
  // so the loader never fetches from the network.
  loader.manager.setURLModifier((url) => {
    if (url.startsWith('data:') || url.startsWith('blob:')) return url;
    return blobUrls.get(resourceKey(url)) || 'data:,missing';
  });
  try {
    const payload = /\.glb$/i.test(main.name) ? sourceBytes.slice().buffer : new TextDecoder().decode(sourceBytes);
    const gltf = await loader.parseAsync(payload, '');
    if (!gltf.scene) throw new ModelLoadError(`${main.name}: the file has no scene to display`);
    return { scene: gltf.scene, parser: gltf.parser, name: main.name, sourceBytes, resources, warnings };
  } catch (error) {
    if (error instanceof ModelLoadError) throw error;
    const reason = String(error && error.message ? error.message : error).replace(/^THREE\.GLTFLoader: /, '');
    throw new ModelLoadError(`${main.name}: ${reason}`);
  } finally {
    for (const url of blobUrls.values()) URL.revokeObjectURL(url);
  }
}
