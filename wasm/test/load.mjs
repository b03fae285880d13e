// Loads the package for a test file, or says why it cannot (the WASM build has not run: tools/build.sh
// builds it when Emscripten is installed and the core's simplifier exists).

import { existsSync } from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from './meshes.mjs';

export const MODULE_FILE = path.join(REPO_ROOT, 'wasm/dist/lodkit_wasm.mjs');

/** {lodkit} (the loaded package, ready) or {skip: reason}. */
export async function loadLodkit() {
  if (!existsSync(MODULE_FILE)) return { skip: `${MODULE_FILE} is absent: the WASM build has not run` };
  const lodkit = await import('../js/index.mjs');
  await lodkit.ready;
  return { lodkit };
}
