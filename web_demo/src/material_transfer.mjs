// material_transfer.mjs — three.js materials and their textures across a postMessage: the model worker
// (model_worker.mjs) loads the glTF with three's GLTFLoader and sends each material as plain values;
// the page builds the same materials again. three's own Material.toJSON cannot be used: it encodes
// every image through a DOM canvas, which a worker does not have, and it copies the pixels. Here a
// texture's image (an ImageBitmap, what GLTFLoader's ImageBitmapLoader makes in a worker) is
// transferred, not copied, and the page uploads it at the first render.
//
// A material is { type: 'MeshStandardMaterial' | …, values: { key: value } }, value one of: a number,
// string, boolean or null as it is; { texture: i } (into textures); { color: [r, g, b] } (working
// colour space, as three keeps it); { vector2: [x, y] }; a plain array as it is. Anything else (functions,
// other objects) is left out and keeps the constructor's default.

import * as THREE from 'three';

// Texture fields that describe how it is sampled (its image is sent separately).
const TEXTURE_FIELDS = ['name', 'colorSpace', 'wrapS', 'wrapT', 'magFilter', 'minFilter', 'flipY', 'channel', 'rotation',
  'generateMipmaps', 'anisotropy', 'premultiplyAlpha', 'unpackAlignment'];
const SKIPPED = new Set(['uuid', 'id', 'type', 'version', 'userData', 'defines', 'needsUpdate']);

function sendTexture(texture, state) {
  if (state.textureIndex.has(texture)) return state.textureIndex.get(texture);
  const fields = Object.fromEntries(TEXTURE_FIELDS.map((field) => [field, texture[field]]));
  fields.offset = texture.offset.toArray();
  fields.repeat = texture.repeat.toArray();
  fields.center = texture.center.toArray();
  const image = texture.image;
  const transferable = typeof ImageBitmap !== 'undefined' && image instanceof ImageBitmap;
  if (transferable && !state.transfer.includes(image)) state.transfer.push(image);
  state.textures.push({ image: transferable ? image : null, fields });
  state.textureIndex.set(texture, state.textures.length - 1);
  return state.textures.length - 1;
}

function sendValue(value, state) {
  if (value === null || ['number', 'string', 'boolean'].includes(typeof value)) return value;
  if (value.isTexture) return { texture: sendTexture(value, state) };
  if (value.isColor) return { color: value.toArray() };
  if (value.isVector2) return { vector2: value.toArray() };
  if (Array.isArray(value) && value.every((item) => typeof item === 'number')) return [...value];
  return undefined;
}

// Resolves to { materials, textures, transfer } for postMessage(…, transfer). Texture images that are
// not ImageBitmaps (a canvas) are turned into ones first.
export async function sendMaterials(materials) {
  const state = { textures: [], textureIndex: new Map(), transfer: [] };
  for (const material of materials) {
    for (const value of Object.values(material)) {
      if (value && value.isTexture && value.image && typeof ImageBitmap !== 'undefined' && !(value.image instanceof ImageBitmap)) {
        value.image = await createImageBitmap(value.image);
      }
    }
  }
  const sent = materials.map((material) => {
    const values = {};
    for (const [key, value] of Object.entries(material)) {
      // Some fields are kept as '_name' behind a 'name' accessor (alphaTest, clearcoat, transmission…).
      const name = key.startsWith('_') ? key.slice(1) : key;
      if (SKIPPED.has(name) || name.startsWith('is') || (name !== key && !(name in material))) continue;
      const plain = sendValue(value, state);
      if (plain !== undefined) values[name] = plain;
    }
    return { type: material.type, values };
  });
  return { materials: sent, textures: state.textures, transfer: state.transfer };
}

function receiveTexture({ image, fields }) {
  const texture = new THREE.Texture(image || undefined);
  const { offset, repeat, center, ...rest } = fields;
  Object.assign(texture, rest);
  texture.offset.fromArray(offset);
  texture.repeat.fromArray(repeat);
  texture.center.fromArray(center);
  if (image) texture.needsUpdate = true;
  return texture;
}

// The materials of sendMaterials again, as THREE.Material objects (an unknown type becomes a
// MeshStandardMaterial with the same values).
export function receiveMaterials({ materials, textures }) {
  const built = textures.map(receiveTexture);
  return materials.map(({ type, values }) => {
    const known = /Material$/.test(type) && typeof THREE[type] === 'function' ? new THREE[type]() : null;
    const material = known && known.isMaterial ? known : new THREE.MeshStandardMaterial();
    for (const [key, value] of Object.entries(values)) {
      if (!(key in material)) continue;
      if (value && typeof value === 'object' && 'texture' in value) material[key] = built[value.texture];
      else if (value && typeof value === 'object' && 'color' in value) {
        if (material[key] && material[key].isColor) material[key].fromArray(value.color);
        else material[key] = new THREE.Color().fromArray(value.color);
      } else if (value && typeof value === 'object' && 'vector2' in value) {
        if (material[key] && material[key].isVector2) material[key].fromArray(value.vector2);
        else material[key] = new THREE.Vector2().fromArray(value.vector2);
      } else material[key] = value;
    }
    material.needsUpdate = true;
    return material;
  });
}
