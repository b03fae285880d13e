// default_model.mjs — the model the page opens on, made procedurally so the demo needs no asset files:
// a torus knot with normals, UVs (with the seam TorusKnotGeometry leaves where u and v wrap), a vertex
// colour ramp along the knot, and a procedural normal map. It exercises every attribute kind the
// simplifiers weigh: normals, texture coordinates across a seam, and colours.

import * as THREE from 'three';

// tubularSegments × radialSegments × 2 triangles: 512 × 64 × 2 = 65 536.
const TUBULAR_SEGMENTS = 512;
const RADIAL_SEGMENTS = 64;
const NORMAL_MAP_SIZE = 256;

// A tangent-space normal map of the height field h(u, v) = sin(2π·12u)·sin(2π·6v) (ridges around the
// tube). n = normalize(−∂h/∂u · s, −∂h/∂v · s, 1), encoded as (n + 1) / 2 in RGB; s sets the bump depth.
function makeNormalMap() {
  const size = NORMAL_MAP_SIZE;
  const data = new Uint8Array(size * size * 4);
  const strength = 0.04;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const u = x / size;
      const v = y / size;
      const dhdu = 2 * Math.PI * 12 * Math.cos(2 * Math.PI * 12 * u) * Math.sin(2 * Math.PI * 6 * v);
      const dhdv = 2 * Math.PI * 6 * Math.sin(2 * Math.PI * 12 * u) * Math.cos(2 * Math.PI * 6 * v);
      let nx = -dhdu * strength;
      let ny = -dhdv * strength;
      let nz = 1;
      const length = Math.hypot(nx, ny, nz);
      nx /= length;
      ny /= length;
      nz /= length;
      const o = 4 * (y * size + x);
      data[o] = Math.round((nx * 0.5 + 0.5) * 255);
      data[o + 1] = Math.round((ny * 0.5 + 0.5) * 255);
      data[o + 2] = Math.round((nz * 0.5 + 0.5) * 255);
      data[o + 3] = 255;
    }
  }
  // A canvas, not a DataTexture: GLTFExporter (the model worker writes this model as a .glb and loads
  // that, like a dropped file) re-draws normal maps through a 2D canvas, which accepts canvases and
  // images only. In a worker (no document) an OffscreenCanvas.
  const canvas = typeof document === 'undefined' ? new OffscreenCanvas(size, size) : document.createElement('canvas');
  canvas.width = size;
  canvas.height = size;
  canvas.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(data.buffer), size, size), 0, 0);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.NoColorSpace;
  texture.wrapS = THREE.RepeatWrapping;
  texture.wrapT = THREE.RepeatWrapping;
  texture.magFilter = THREE.LinearFilter;
  texture.minFilter = THREE.LinearMipmapLinearFilter;
  texture.generateMipmaps = true;
  texture.name = 'procedural-ridges-normal';
  return texture;
}

// Colour ramp along the knot from its u texture coordinate: hue cycles once, in linear RGB as glTF
// COLOR_0 expects.
function addColorRamp(geometry) {
  const uv = geometry.getAttribute('uv');
  const colors = new Float32Array(uv.count * 3);
  const color = new THREE.Color();
  for (let i = 0; i < uv.count; i++) {
    color.setHSL(uv.getX(i), 0.65, 0.55, THREE.SRGBColorSpace);
    colors[3 * i] = color.r;
    colors[3 * i + 1] = color.g;
    colors[3 * i + 2] = color.b;
  }
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
}

// Returns a THREE.Group holding one mesh (the scene the page would get from loading a glTF).
export function createDefaultModel() {
  const geometry = new THREE.TorusKnotGeometry(1, 0.32, TUBULAR_SEGMENTS, RADIAL_SEGMENTS, 2, 3);
  addColorRamp(geometry);
  const material = new THREE.MeshStandardMaterial({
    name: 'knot',
    vertexColors: true,
    roughness: 0.45,
    metalness: 0.05,
    normalMap: makeNormalMap(),
    normalScale: new THREE.Vector2(1, 1),
  });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = 'TorusKnot';
  const group = new THREE.Group();
  group.name = 'LODkit default model';
  group.add(mesh);
  return group;
}
