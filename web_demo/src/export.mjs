// export.mjs — .glb bytes from three.js objects (GLTFExporter) and browser downloads.

import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

// Resolves to the binary glTF of object (a Mesh, Group or Scene) as a Uint8Array.
export async function exportGlb(object) {
  const exporter = new GLTFExporter();
  const result = await exporter.parseAsync(object, { binary: true, onlyVisible: false });
  return new Uint8Array(result);
}

// Offers bytes to the user as a file download named fileName.
export function downloadBytes(bytes, fileName, mimeType = 'model/gltf-binary') {
  const url = URL.createObjectURL(new Blob([bytes], { type: mimeType }));
  const anchor = document.createElement('a');
  anchor.href = url;
  anchor.download = fileName;
  document.body.append(anchor);
  anchor.click();
  anchor.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
