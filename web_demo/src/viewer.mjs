// viewer.mjs — two side-by-side views (LODkit left, meshoptimizer right) drawn by one WebGL renderer into
// two scissored halves of one canvas, both seen through the same camera: the cameras are linked because
// there is only one. Rendering happens on demand (orbit, resize, new mesh, mode change), never in a loop,
// so the main thread is idle while the workers simplify.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export const PANES = ['lodkit', 'meshopt'];

// sRGB stops of the heat ramp, low → high error (dark blue, blue, green, yellow, red).
const HEAT_STOPS = [
  [0.16, 0.11, 0.42],
  [0.13, 0.5, 0.92],
  [0.16, 0.78, 0.42],
  [0.98, 0.8, 0.16],
  [0.82, 0.1, 0.08],
];

export function heatColor(t, target) {
  const x = Math.min(1, Math.max(0, t)) * (HEAT_STOPS.length - 1);
  const i = Math.min(HEAT_STOPS.length - 2, Math.floor(x));
  const f = x - i;
  const a = HEAT_STOPS[i];
  const b = HEAT_STOPS[i + 1];
  return target.setRGB(a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f, THREE.SRGBColorSpace);
}

export const HEAT_RAMP_CSS = `linear-gradient(to right, ${HEAT_STOPS.map(
  (s) => `rgb(${s.map((c) => Math.round(c * 255)).join(',')})`,
).join(', ')})`;

// A 256-entry table of the ramp in linear RGB (what vertex colours are in), so colouring a mesh is a
// lookup per vertex rather than a colour-space conversion.
const HEAT_TABLE = (() => {
  const table = new Float32Array(256 * 3);
  const color = new THREE.Color();
  for (let i = 0; i < 256; i++) {
    heatColor(i / 255, color);
    table.set([color.r, color.g, color.b], 3 * i);
  }
  return table;
})();

// Heat colours (rgb per vertex) for distances, 0 … scale mapped onto the ramp.
export function heatColors(distances, scale) {
  const colors = new Float32Array(distances.length * 3);
  const factor = scale > 0 ? 255 / scale : 0;
  for (let v = 0; v < distances.length; v++) {
    const entry = 3 * Math.min(255, Math.round(distances[v] * factor));
    colors[3 * v] = HEAT_TABLE[entry];
    colors[3 * v + 1] = HEAT_TABLE[entry + 1];
    colors[3 * v + 2] = HEAT_TABLE[entry + 2];
  }
  return colors;
}

function extractGroup(attributes, stride, offset, width, vertexCount) {
  const values = new Float32Array(vertexCount * width);
  for (let v = 0, source = offset, target = 0; v < vertexCount; v++, source += stride) {
    for (let k = 0; k < width; k++) values[target++] = attributes[source + k];
  }
  return values;
}

// The three.js attribute of a layout group (flatten.mjs names each; a layout without names is the older
// one-of-each-kind form).
function attributeName(group) {
  return group.name || { normal: 'normal', texcoord: 'uv', color: 'color', tangent: 'tangent' }[group.kind];
}

// De-interleaves a mesh { indices, positions, attributes } with the flattened layout into a
// BufferGeometry (normals computed when the layout has none). groups: [{ start, count, material }]
// (ranges of indices, material an index into the pane's material array) become the geometry's groups,
// so each primitive is drawn with its own material.
export function buildGeometry(mesh, layout, groups = []) {
  const geometry = new THREE.BufferGeometry();
  geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
  geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
  const vertexCount = mesh.positions.length / 3;
  const stride = layout.reduce((sum, group) => sum + group.width, 0);
  let offset = 0;
  for (const group of layout) {
    const values = extractGroup(mesh.attributes, stride, offset, group.width, vertexCount);
    const name = attributeName(group);
    if (name) geometry.setAttribute(name, new THREE.BufferAttribute(values, group.width));
    offset += group.width;
  }
  if (!geometry.getAttribute('normal')) geometry.computeVertexNormals();
  for (const group of groups) geometry.addGroup(group.start, group.count, Math.max(0, group.material));
  geometry.computeBoundingSphere();
  return geometry;
}

// The surface materials of a pane, one per model material (index = a group's material): the model's
// own, keeping their textures, drawn double-sided; a neutral one when the model has none. Vertex colours
// are on wherever the layout has them (primitives without get white, which changes nothing).
export function makeSurfaceMaterials(materials, layout) {
  const hasColor = layout.some((group) => group.kind === 'color');
  const own = materials.filter((material) => material && material.isMaterial).map((material) => {
    const copy = material.clone();
    copy.vertexColors = hasColor;
    copy.side = THREE.DoubleSide;
    return copy;
  });
  return own.length > 0 ? own : [new THREE.MeshStandardMaterial({
    color: 0xc9ced6, roughness: 0.55, metalness: 0.15, vertexColors: hasColor, side: THREE.DoubleSide,
  })];
}

// What a pane draws, per geometry group: { groups: [{ material (name), color ([r, g, b], working colour
// space), triangles }], textured (a material has a colour map) } (for window.lodkitDemo.views).
export function describeView(geometry, materials) {
  const groups = geometry.groups.length > 0 ? geometry.groups : [{ start: 0, count: geometry.index.count, materialIndex: 0 }];
  return {
    groups: groups.map((group) => {
      const material = materials[group.materialIndex] || materials[0];
      return { material: material.name, color: material.color ? material.color.toArray() : null, triangles: group.count / 3 };
    }),
    textured: materials.some((material) => Boolean(material.map)),
  };
}

function makeScene() {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1d2129);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404656, 1.6));
  const key = new THREE.DirectionalLight(0xffffff, 2.2);
  key.position.set(3, 5, 4);
  scene.add(key);
  const fill = new THREE.DirectionalLight(0xffffff, 0.6);
  fill.position.set(-4, -2, -3);
  scene.add(fill);
  return scene;
}

export class DualViewer {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 1.5));
    this.renderer.setScissorTest(true);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => {
      if (this.onCameraChange) this.onCameraChange();
      this.requestRender();
    });
    this.farFactor = 1;
    this.scenes = { lodkit: makeScene(), meshopt: makeScene() };
    this.objects = { lodkit: null, meshopt: null };
    this.renderPending = false;
    this.paused = false;
    this.renderCount = 0;
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  resize() {
    const width = Math.max(1, this.canvas.clientWidth);
    const height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / 2 / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  // While paused, render requests are remembered and served on resume (used while new results are put
  // in place, so a half-updated view is never drawn and drawing never lands inside a simplification).
  pauseRendering() {
    this.paused = true;
  }

  resumeRendering() {
    this.paused = false;
    if (this.renderWanted) this.requestRender();
  }

  requestRender() {
    if (this.paused) {
      this.renderWanted = true;
      return;
    }
    this.renderWanted = false;
    if (this.renderPending) return;
    this.renderPending = true;
    requestAnimationFrame(() => {
      this.renderPending = false;
      this.render();
    });
  }

  render() {
    const started = performance.now();
    const width = this.canvas.clientWidth;
    const height = this.canvas.clientHeight;
    const half = Math.floor(width / 2);
    PANES.forEach((pane, i) => {
      const x = i === 0 ? 0 : half;
      const w = i === 0 ? half : width - half;
      this.renderer.setViewport(x, 0, w, height);
      this.renderer.setScissor(x, 0, w, height);
      this.renderer.render(this.scenes[pane], this.camera);
    });
    this.renderCount++;
    if (this.onRender) this.onRender(started);
  }

  // Shows geometry in a pane with its surface materials (one per geometry group) and, when heatColors (Float32Array, rgb per vertex)
  // is given, a second geometry sharing the same buffers for the heat-map mode. The previous object's GPU
  // resources are released.
  setPane(pane, geometry, surfaceMaterial, heatColors) {
    const previous = this.objects[pane];
    if (previous) {
      this.scenes[pane].remove(previous.group);
      previous.dispose();
    }
    const group = new THREE.Group();
    const surface = new THREE.Mesh(geometry, surfaceMaterial);
    group.add(surface);
    let heatMesh = null;
    if (heatColors) {
      const heatGeometry = new THREE.BufferGeometry();
      heatGeometry.setIndex(geometry.index);
      heatGeometry.setAttribute('position', geometry.getAttribute('position'));
      heatGeometry.setAttribute('normal', geometry.getAttribute('normal'));
      heatGeometry.setAttribute('color', new THREE.BufferAttribute(heatColors, 3));
      heatGeometry.boundingSphere = geometry.boundingSphere;
      heatMesh = new THREE.Mesh(heatGeometry, new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide }));
      group.add(heatMesh);
    }
    const wire = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: 0x0b0d12, wireframe: true, transparent: true, opacity: 0.35 }));
    group.add(wire);
    this.scenes[pane].add(group);
    this.objects[pane] = {
      group, surface, heatMesh, wire,
      dispose: () => {
        geometry.dispose();
        for (const material of [surface.material].flat()) material.dispose();
        wire.material.dispose();
        if (heatMesh) {
          heatMesh.geometry.dispose();
          heatMesh.material.dispose();
        }
      },
    };
    this.applyModes();
  }

  setModes({ wireframe, heatmap }) {
    this.modes = { wireframe, heatmap };
    this.applyModes();
  }

  applyModes() {
    const { wireframe = false, heatmap = false } = this.modes || {};
    for (const pane of PANES) {
      const object = this.objects[pane];
      if (!object) continue;
      object.surface.visible = !(heatmap && object.heatMesh);
      if (object.heatMesh) object.heatMesh.visible = heatmap;
      object.wire.visible = wireframe;
    }
    this.requestRender();
  }

  // Points the camera at a bounding sphere (center: Vector3, radius) from a three-quarter view.
  frame(center, radius) {
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 1.05;
    this.framed = { center: center.clone(), radius };
    this.camera.near = Math.max(distance / 1000, radius / 1000);
    this.camera.far = (distance * 10 + radius) * this.farFactor;
    this.camera.position.copy(center).add(new THREE.Vector3(0.55, 0.45, 0.7).normalize().multiplyScalar(distance));
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(center);
    this.controls.update();
    this.requestRender();
  }

  // The far plane at `factor` × the framing's (the LOD chain's distance mode moves the camera far away).
  setFarFactor(factor) {
    this.farFactor = factor;
    if (!this.framed) return;
    const { radius } = this.framed;
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 1.05;
    this.camera.far = (distance * 10 + radius) * factor;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  // Puts the camera `radii` framed radii from the framed centre, on its current line of sight.
  placeCamera(radii) {
    const { center, radius } = this.framed;
    const direction = this.camera.position.clone().sub(center).normalize();
    this.camera.position.copy(center).add(direction.multiplyScalar(radii * radius));
    this.controls.target.copy(center);
    this.controls.update();
    this.requestRender();
  }
}
