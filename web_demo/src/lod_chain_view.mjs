// lod_chain_view.mjs — the LOD chain as a runtime uses it (issue 16, "the LOD chain as it will be used"):
// reads the .glb the demo downloads (the wasm package's generateLods, layout msft_lod), lists each host
// node's levels and thresholds, writes the scene as it is drawn at one entry of the chain, and picks the
// entry a runtime shows at a screen coverage. Pure functions on glTF JSON and bytes (no three.js): the
// model worker uses them to load each entry, the page to switch.
//
// The chain in the file (pipeline/src/gltf_writer.cpp): a host node keeps level 0 (the original mesh)
// and lists the other levels' nodes, outside the scene, in extensions.MSFT_lod.ids; its
// extras.MSFT_screencoverage has one threshold per entry (level 0 first), the last 0. Levels equal to the
// previous one are not written, so the entries of a host may skip level numbers; a level node is named
// "<host>_LOD<level>".
//
// Which entry is shown (pipeline/README.md, "Screen coverage"; pipeline/src/lod_chain.cpp): with c the
// fraction of the screen height the mesh's bounding sphere covers, entry i is good enough while
// c ≤ a_i, and its threshold t_i is the next entry's a (thresholds non-increasing, the last 0). Entry i is
// shown for c in (t_i, t_{i−1}]: the first entry whose threshold c exceeds (MSFT_lod: a LOD is selected
// while the coverage is above its value). Moving away lowers c, so the entry shown only ever gets coarser.

const GLB_MAGIC = 0x46546c67;
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

// { json, bin } of a GLB (bin: Uint8Array or null). The chain is the package's own output, so only the
// layout is checked.
export function parseGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== GLB_MAGIC) throw new Error('the LOD chain is not a GLB');
  let json = null;
  let bin = null;
  for (let offset = 12; offset + 8 <= bytes.byteLength;) {
    const length = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const data = bytes.subarray(offset + 8, offset + 8 + length);
    if (type === CHUNK_JSON) json = JSON.parse(new TextDecoder().decode(data));
    else if (type === CHUNK_BIN && !bin) bin = data;
    offset += 8 + length;
  }
  if (!json) throw new Error('the LOD chain has no JSON chunk');
  return { json, bin };
}

// A GLB of json and bin (chunks padded to 4 bytes: JSON with spaces, BIN with zeros; glTF 2.0 § 4.4).
export function writeGlb(json, bin) {
  const text = new TextEncoder().encode(JSON.stringify(json));
  const jsonLength = (text.length + 3) & ~3;
  const binLength = bin ? (bin.byteLength + 3) & ~3 : 0;
  const total = 12 + 8 + jsonLength + (bin ? 8 + binLength : 0);
  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, CHUNK_JSON, true);
  bytes.fill(0x20, 20, 20 + jsonLength);
  bytes.set(text, 20);
  if (bin) {
    const at = 20 + jsonLength;
    view.setUint32(at, binLength, true);
    view.setUint32(at + 4, CHUNK_BIN, true);
    bytes.set(bin, at + 8);
  }
  return bytes;
}

// The hosts of the chain: [{ node, name, mesh (level 0's glTF mesh), entries: [{ level, node, mesh,
// threshold }] }], entry 0 being the host itself.
export function chainHosts(json) {
  const nodes = json.nodes || [];
  const hosts = [];
  nodes.forEach((node, index) => {
    const ids = node.extensions?.MSFT_lod?.ids;
    if (!Array.isArray(ids) || node.mesh === undefined) return;
    const thresholds = node.extras?.MSFT_screencoverage || [];
    const entries = [{ level: 0, node: index, mesh: node.mesh, threshold: thresholds[0] ?? 0 }];
    ids.forEach((id, k) => {
      const match = /_LOD(\d+)$/.exec(nodes[id].name || '');
      entries.push({ level: match ? Number(match[1]) : k + 1, node: id, mesh: nodes[id].mesh, threshold: thresholds[k + 1] ?? 0 });
    });
    hosts.push({ node: index, name: node.name || `node ${index}`, mesh: node.mesh, entries });
  });
  return hosts;
}

// The number of entries of the longest chain (the viewer's steps; a shorter chain stays at its last).
export function entryCount(hosts) {
  return Math.max(1, ...hosts.map((host) => host.entries.length));
}

// A copy of json in which every host draws its entry `entry` (its last when it has fewer) and no node
// refers to MSFT_lod any more, so that any glTF loader draws that entry as the scene.
export function jsonAtEntry(json, entry) {
  const copy = structuredClone(json);
  for (const host of chainHosts(json)) {
    const chosen = host.entries[Math.min(entry, host.entries.length - 1)];
    copy.nodes[host.node].mesh = chosen.mesh;
    delete copy.nodes[host.node].extensions.MSFT_lod;
  }
  for (const list of ['extensionsUsed', 'extensionsRequired']) {
    if (copy[list]) copy[list] = copy[list].filter((name) => name !== 'MSFT_lod');
    if (copy[list] && copy[list].length === 0) delete copy[list];
  }
  return copy;
}

const COMPONENT_BYTES = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const TYPE_WIDTH = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

// The bytes of geometry drawn at entry `entry`: every accessor (indices, attributes, morph targets) of the
// meshes the scene's nodes draw there, each counted once (textures, shared by all levels, are not).
export function entryBytes(json, entry) {
  const drawn = jsonAtEntry(json, entry);
  const meshes = new Set();
  const visit = (index) => {
    const node = drawn.nodes[index];
    if (node.mesh !== undefined) meshes.add(node.mesh);
    for (const child of node.children || []) visit(child);
  };
  for (const index of drawn.scenes?.[drawn.scene ?? 0]?.nodes || []) visit(index);
  const accessors = new Set();
  for (const mesh of meshes) {
    for (const primitive of drawn.meshes[mesh].primitives) {
      if (primitive.indices !== undefined) accessors.add(primitive.indices);
      for (const id of Object.values(primitive.attributes)) accessors.add(id);
      for (const target of primitive.targets || []) for (const id of Object.values(target)) accessors.add(id);
    }
  }
  let bytes = 0;
  for (const id of accessors) {
    const accessor = drawn.accessors[id];
    bytes += accessor.count * TYPE_WIDTH[accessor.type] * COMPONENT_BYTES[accessor.componentType];
  }
  return bytes;
}

// The fraction of the screen height a sphere of `radius` at `distance` from a perspective camera with
// vertical field of view fovY (radians) covers: its silhouette's half-angle is asin(r / d), so its
// projection spans 2 tan(asin(r / d)) = 2 r / √(d² − r²) against 2 tan(fovY / 2) for the screen.
// Infinity from inside the sphere. Not clamped: above 1 the sphere is larger than the screen.
export function screenCoverage(radius, distance, fovY) {
  if (distance <= radius) return Infinity;
  return radius / Math.sqrt(distance * distance - radius * radius) / Math.tan(fovY / 2);
}

// The entry a runtime shows at coverage c: the first whose threshold c exceeds (see the top); the last
// entry (threshold 0) when none is — at c = 0.
export function activeEntry(thresholds, coverage) {
  for (let i = 0; i < thresholds.length; i++) if (coverage > thresholds[i]) return i;
  return thresholds.length - 1;
}
