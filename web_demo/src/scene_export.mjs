// scene_export.mjs — a side's simplified mesh written back into the loaded file's own scene (issue 16,
// bug 4; in the model worker, with gltf-transform). The file is read again as it was dropped, and only
// the geometry of its triangle primitives is replaced: nodes, hierarchy, cameras, materials, textures
// (their bytes untouched), skins, animations, morph-target weights and extensions stay as they were.
// (three's GLTFExporter on one merged mesh, as before, dropped the skin, the animation, tangents and
// TEXCOORD_1, and wrote the scene's world transforms into the vertices.)
//
// The simplifiers ran on the flattened scene (flatten.mjs): world space, skins applied. Each output
// vertex came from an input vertex (sourceVertex: LODkit's own, meshoptimizer's are input vertices),
// which names its primitive and that primitive's transform; the vertex goes back through the inverse of
// it — for a skinned primitive the blend of its source's joints, as the CLI copies joints and weights
// from a vertex's source (pipeline/src/core_convert.h). Per attribute:
//   POSITION          M⁻¹ · p
//   NORMAL            Mᵀ · n, made unit (flatten applied the normal matrix M⁻ᵀ)
//   TANGENT           M⁻¹ · t (xyz), made unit; w the sign of the simplified w (±1)
//   TEXCOORD_0/1      as simplified;  COLOR_0  as simplified, clamped to 0…1
//   anything else     the source vertex's values (JOINTS_n, WEIGHTS_n, other texture coordinates and
//                     colours, custom attributes, morph-target deltas)
// Each primitive keeps exactly the attributes it had. A mesh drawn by several nodes was simplified once
// per instance (each is its own part of the flattened scene), so each node gets a mesh of its own.

import { WebIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import * as THREE from 'three';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import { skinTransform } from './flatten.mjs';
import { resourceKey } from './model_loader.mjs';
import { primitiveOf } from './primitive_ranges.mjs';

const SEMANTIC_OF = { normal: 'NORMAL', tangent: 'TANGENT', uv: 'TEXCOORD_0', uv1: 'TEXCOORD_1', color: 'COLOR_0' };

async function readSource(model) {
  await MeshoptDecoder.ready;
  const io = new WebIO().registerExtensions(ALL_EXTENSIONS).registerDependencies({ 'meshopt.decoder': MeshoptDecoder });
  if (/\.glb$/i.test(model.name)) return { io, document: await io.readBinary(model.sourceBytes) };
  const json = JSON.parse(new TextDecoder().decode(model.sourceBytes));
  const resources = {};
  for (const item of [...(json.buffers || []), ...(json.images || [])]) {
    if (typeof item.uri !== 'string' || item.uri.startsWith('data:')) continue;
    const bytes = model.resources[resourceKey(item.uri)];
    if (bytes) resources[item.uri] = bytes;
  }
  const document = await io.readJSON({ json, resources });
  // An image that was not dropped (the page warned and showed the model without it) is left out, with
  // its texture, rather than written as an image with no data.
  for (const texture of document.getRoot().listTextures()) {
    const image = texture.getImage();
    if (!image || image.byteLength === 0) texture.dispose();
  }
  return { io, document };
}

// The matrices taking vertex `local` of a flattened primitive back from world space: { inverse (4×4),
// normal (Mᵀ, 3×3), tangent (M⁻¹, 3×3) }. One per primitive without a skin, one per vertex with.
function undoTransforms(primitive) {
  const skin = skinTransform(primitive.object);
  const build = (matrix) => {
    const inverse = matrix.clone().invert();
    return { inverse, normal: new THREE.Matrix3().setFromMatrix4(matrix).transpose(), tangent: new THREE.Matrix3().setFromMatrix4(inverse) };
  };
  if (!skin) {
    const fixed = build(primitive.object.matrixWorld);
    return () => fixed;
  }
  const matrix = new THREE.Matrix4();
  return (local) => build(skin(local, matrix));
}

function unit(vector, fallback) {
  const length = vector.length();
  return length > 1e-20 && Number.isFinite(length) ? vector.multiplyScalar(1 / length) : vector.copy(fallback);
}

const Z = new THREE.Vector3(0, 0, 1);
const X = new THREE.Vector3(1, 0, 0);

// The simplified values of one output primitive's vertices, per semantic it had, back in its space.
// vertices: output vertex per new vertex; sources: its source's vertex within the primitive (-1: none).
function simplifiedStreams(mesh, layout, flat, vertices, semantics) {
  const stride = layout.reduce((sum, group) => sum + group.width, 0);
  const streams = { POSITION: new Float32Array(vertices.length * 3) };
  const offsets = {};
  let offset = 0;
  for (const group of layout) {
    const semantic = SEMANTIC_OF[group.name];
    if (semantic && semantics.includes(semantic)) {
      offsets[semantic] = offset;
      streams[semantic] = new Float32Array(vertices.length * group.width);
    }
    offset += group.width;
  }
  const undo = new Map();
  const vector = new THREE.Vector3();
  vertices.forEach((v, i) => {
    const source = mesh.sourceVertex[v];
    const owner = primitiveOf(flat.primitives, source);
    if (!undo.has(owner)) undo.set(owner, undoTransforms(flat.primitives[owner]));
    const matrices = undo.get(owner)(source - flat.primitives[owner].vertexStart);
    vector.fromArray(mesh.positions, 3 * v).applyMatrix4(matrices.inverse).toArray(streams.POSITION, 3 * i);
    const a = v * stride;
    for (const [semantic, o] of Object.entries(offsets)) {
      const out = streams[semantic];
      if (semantic === 'NORMAL') unit(vector.fromArray(mesh.attributes, a + o).applyMatrix3(matrices.normal), Z).toArray(out, 3 * i);
      else if (semantic === 'TANGENT') {
        unit(vector.fromArray(mesh.attributes, a + o).applyMatrix3(matrices.tangent), X).toArray(out, 4 * i);
        out[4 * i + 3] = mesh.attributes[a + o + 3] < 0 ? -1 : 1;
      } else {
        const width = out.length / vertices.length;
        for (let k = 0; k < width; k++) {
          const value = mesh.attributes[a + o + k];
          out[width * i + k] = semantic === 'COLOR_0' ? Math.min(1, Math.max(0, value)) : value;
        }
      }
    }
  });
  return streams;
}

// An accessor of `source`'s type holding its elements at `locals` (-1 takes element 0).
function gathered(document, buffer, source, locals) {
  const array = source.getArray();
  const size = source.getElementSize();
  const out = new array.constructor(locals.length * size);
  locals.forEach((local, i) => {
    const from = Math.max(0, local) * size;
    for (let k = 0; k < size; k++) out[i * size + k] = array[from + k];
  });
  return document.createAccessor().setType(source.getType()).setArray(out).setNormalized(source.getNormalized()).setBuffer(buffer);
}

// The new glTF primitive for one group of the simplified mesh (its faces in one flattened primitive).
function rebuiltPrimitive(document, buffer, original, mesh, layout, flat, group) {
  const primitive = flat.primitives[group.primitive];
  const newIndex = new Map();
  const vertices = [];
  const indices = new Uint32Array(group.count);
  for (let i = 0; i < group.count; i++) {
    const v = mesh.indices[group.start + i];
    if (!newIndex.has(v)) {
      newIndex.set(v, vertices.length);
      vertices.push(v);
    }
    indices[i] = newIndex.get(v);
  }
  const locals = vertices.map((v) => {
    const local = mesh.sourceVertex[v] - primitive.vertexStart;
    return local >= 0 && local < primitive.vertexCount ? local : -1;
  });
  const semantics = original.listSemantics();
  const streams = simplifiedStreams(mesh, layout, flat, vertices, semantics);
  const rebuilt = document.createPrimitive().setName(original.getName()).setMaterial(original.getMaterial())
    .setExtras(original.getExtras());
  // The primitive's own extensions (KHR_materials_variants' mappings) move over with it.
  for (const extension of original.listExtensions()) rebuilt.setExtension(extension.extensionName, extension);
  for (const semantic of semantics) {
    const type = { POSITION: 'VEC3', NORMAL: 'VEC3', TANGENT: 'VEC4', TEXCOORD_0: 'VEC2', TEXCOORD_1: 'VEC2' }[semantic] ||
      (semantic === 'COLOR_0' && streams.COLOR_0 ? (streams.COLOR_0.length / vertices.length === 4 ? 'VEC4' : 'VEC3') : null);
    const accessor = streams[semantic] && type
      ? document.createAccessor().setType(type).setArray(streams[semantic]).setBuffer(buffer)
      : gathered(document, buffer, original.getAttribute(semantic), locals);
    rebuilt.setAttribute(semantic, accessor);
  }
  for (const target of original.listTargets()) {
    const copy = document.createPrimitiveTarget(target.getName());
    for (const semantic of target.listSemantics()) copy.setAttribute(semantic, gathered(document, buffer, target.getAttribute(semantic), locals));
    rebuilt.addTarget(copy);
  }
  const small = vertices.length <= 65535;
  rebuilt.setIndices(document.createAccessor().setType('SCALAR').setArray(small ? new Uint16Array(indices) : indices).setBuffer(buffer));
  return rebuilt;
}

// Resolves to the .glb of `model` (the model worker's current one) with its triangle primitives
// replaced by `mesh`: { indices (grouped by primitive), positions, attributes, sourceVertex,
// groups: [{ primitive (flattened index), start, count (indices) }] } in the flattened layout.
export async function exportScene(model, mesh, layout) {
  const { io, document } = await readSource(model);
  const root = document.getRoot();
  const buffer = root.listBuffers()[0] || document.createBuffer();
  const nodes = root.listNodes();
  const originalMeshes = root.listMeshes();
  const replaced = new Set();
  const byNode = new Map();
  mesh.groups.forEach((group) => {
    const reference = model.references[group.primitive];
    if (reference.node === undefined || reference.mesh === undefined) return;
    if (!byNode.has(reference.node)) byNode.set(reference.node, new Map());
    byNode.get(reference.node).set(reference.primitive, group);
  });
  // A flattened primitive left with no faces still replaces its primitive: by one without triangles.
  model.references.forEach((reference, p) => {
    if (reference.node === undefined || reference.mesh === undefined) return;
    if (!byNode.has(reference.node)) byNode.set(reference.node, new Map());
    if (!byNode.get(reference.node).has(reference.primitive)) byNode.get(reference.node).set(reference.primitive, { primitive: p, start: 0, count: 0 });
  });
  for (const [nodeIndex, groups] of byNode) {
    const node = nodes[nodeIndex];
    const original = node.getMesh() || originalMeshes[model.references[[...groups.values()][0].primitive].mesh];
    const copy = document.createMesh(original.getName()).setWeights(original.getWeights()).setExtras(original.getExtras());
    original.listPrimitives().forEach((primitive, p) => {
      const group = groups.get(p);
      if (!group) {
        copy.addPrimitive(primitive); // lines, points: not simplified, shared as they were
        return;
      }
      replaced.add(primitive);
      if (group.count > 0) copy.addPrimitive(rebuiltPrimitive(document, buffer, primitive, mesh, layout, model.flat, group));
    });
    if (copy.listPrimitives().length === 0) {
      copy.dispose(); // every triangle of the mesh was collapsed away: the node keeps no mesh
      node.setMesh(null);
    } else {
      node.setMesh(copy);
    }
  }
  for (const primitive of replaced) primitive.dispose();
  for (const old of originalMeshes) if (old.listParents().every((parent) => parent === root)) old.dispose();
  // A .glb holds one buffer: a .gltf's several are merged; accessors nothing uses any more are dropped.
  for (const accessor of root.listAccessors()) {
    if (accessor.listParents().every((parent) => parent === root)) accessor.dispose();
    else accessor.setBuffer(buffer);
  }
  for (const other of root.listBuffers()) if (other !== buffer) other.dispose();
  // Decoded on reading; written plain (this demo has no meshopt encoder).
  for (const extension of root.listExtensionsUsed()) if (extension.extensionName === 'EXT_meshopt_compression') extension.dispose();
  buffer.setURI('');
  return io.writeBinary(document);
}
