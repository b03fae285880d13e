// export.mjs — .glb bytes from three.js objects (GLTFExporter; in the model worker, with OffscreenCanvas).

import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

// Resolves to the binary glTF of object (a Mesh, Group or Scene) as a Uint8Array.
export async function exportGlb(object) {
  const exporter = new GLTFExporter();
  const result = await exporter.parseAsync(object, { binary: true, onlyVisible: false });
  return new Uint8Array(result);
}
