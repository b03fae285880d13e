// web_demo/serve.mjs — a read-only static server for the LODkit browser demo (node http, no dependencies).
//
//   node web_demo/serve.mjs [--port 8080] [--host 127.0.0.1]     (or PORT=8080 node web_demo/serve.mjs)
//
// Serves what the page loads and nothing else — web_demo/, the LODkit package (wasm/js, wasm/dist) and
// the npm packages it imports (three, meshoptimizer; gltf-transform with its two dependencies for the
// per-side downloads) — at the repository's paths, and opens at http://127.0.0.1:<port>/web_demo/.
// Why these choices:
// - only GET/HEAD, only regular files under those folders whose real path (symlinks resolved) stays
//   there, and no dot-files or dot-folders, so nothing else of the checkout (sources, .git, tests) leaks;
// - only requests whose Host is this machine by name (localhost, 127.0.0.1, [::1], or the --host given):
//   a page elsewhere that rebinds its own name to 127.0.0.1 (DNS rebinding) is refused;
// - a request the URL parser refuses gets 400, and no request can take the server down;
// - .mjs and .wasm get their proper MIME types: browsers refuse module scripts served as text/plain and
//   WebAssembly.instantiateStreaming needs application/wasm;
// - COOP/COEP make the page crossOriginIsolated, which SharedArrayBuffer (wasm threads) requires;
// - JavaScript is served with the page's import map applied (BARE_IMPORTS: `from 'three'` becomes
//   `from '/node_modules/three/build/three.module.js'`), because module workers have no import map
//   (Chromium 156 still ignores the page's in workers), and the model worker imports three.js's
//   GLTFLoader, which imports 'three'; on the page the rewritten URL is the one the map gives, so both
//   load one module instance;
// - binds 127.0.0.1 by default: a development tool, not a public server.
// Port 0 picks a free port; the actual URL is printed on stdout and returned by startServer().

import { createServer } from 'node:http';
import { createReadStream } from 'node:fs';
import { readFile, realpath, stat } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

const MIME_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.cjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json',
  '.bin': 'application/octet-stream',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.webp': 'image/webp',
  '.ktx2': 'image/ktx2',
  '.svg': 'image/svg+xml',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/plain; charset=utf-8',
};

const SECURITY_HEADERS = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'same-origin',
  'X-Content-Type-Options': 'nosniff',
  'Cache-Control': 'no-cache',
};

function sendText(response, statusCode, text) {
  response.writeHead(statusCode, { ...SECURITY_HEADERS, 'Content-Type': 'text/plain; charset=utf-8' });
  response.end(text + '\n');
}

// The folders served, relative to the repository root.
const SERVED = ['web_demo', 'wasm/js', 'wasm/dist', 'node_modules/three', 'node_modules/meshoptimizer',
  'node_modules/@gltf-transform/core', 'node_modules/@gltf-transform/extensions', 'node_modules/property-graph',
  'node_modules/ktx-parse'];

// The page's import map (index.html), applied by the server to every JavaScript file it sends (see
// above). A key ending in '/' maps a prefix.
export const BARE_IMPORTS = {
  three: '/node_modules/three/build/three.module.js',
  'three/addons/': '/node_modules/three/examples/jsm/',
  '@gltf-transform/core': '/node_modules/@gltf-transform/core/dist/index.js',
  '@gltf-transform/extensions': '/node_modules/@gltf-transform/extensions/dist/index.js',
  'property-graph': '/node_modules/property-graph/dist/index.mjs',
  'ktx-parse': '/node_modules/ktx-parse/dist/ktx-parse.modern.js',
};

// `from '<specifier>'`, `import '<specifier>'` and `import('<specifier>')`, either quote. Only the
// specifiers of BARE_IMPORTS are changed, so a match in a comment or a string is harmless.
const IMPORT_SPECIFIER = /(\b(?:from|import)\s*\(?\s*)(["'])([^"'\n]+)\2/g;

function mapSpecifier(specifier) {
  if (Object.hasOwn(BARE_IMPORTS, specifier) && !specifier.endsWith('/')) return BARE_IMPORTS[specifier];
  const prefix = Object.keys(BARE_IMPORTS).find((key) => key.endsWith('/') && specifier.startsWith(key));
  return prefix ? BARE_IMPORTS[prefix] + specifier.slice(prefix.length) : null;
}

// The source with BARE_IMPORTS applied.
export function applyImportMap(source) {
  return source.replace(IMPORT_SPECIFIER, (match, head, quote, specifier) => {
    const mapped = mapSpecifier(specifier);
    return mapped ? `${head}${quote}${mapped}${quote}` : match;
  });
}

// Whether a Host header names this machine (or the host the server was told to bind).
function isLocalHost(header, boundHost) {
  if (typeof header !== 'string') return false;
  const name = header.startsWith('[') ? header.slice(0, header.indexOf(']') + 1) : header.split(':')[0];
  return ['localhost', '127.0.0.1', '[::1]', boundHost].includes(name.toLowerCase());
}

// Maps a request path to a file inside one of the served folders, or null when the request must be
// refused. The check is done on the real path so a symlink cannot point outside them.
async function resolveRequestPath(root, urlPath, served) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const segments = decoded.split('/').filter((segment) => segment.length > 0);
  if (segments.some((segment) => segment.startsWith('.'))) return null;
  let candidate = path.join(root, ...segments);
  try {
    let info = await stat(candidate);
    if (info.isDirectory()) {
      candidate = path.join(candidate, 'index.html');
      info = await stat(candidate);
    }
    if (!info.isFile()) return null;
    const real = await realpath(candidate);
    if (!served.some((folder) => real.startsWith(folder + path.sep))) return null;
    return { file: real, size: info.size };
  } catch {
    return null;
  }
}

// Starts the server. options: port (0 = any free port; default 8080), host (default 127.0.0.1),
// root (default the repository root), alsoServe (more folders under root, for tests' own pages).
// Resolves to { server, url, port } once listening.
export async function startServer({ port = 8080, host = '127.0.0.1', root = REPO_ROOT, alsoServe = [] } = {}) {
  const realRoot = await realpath(root);
  // Each folder by its real path: node_modules may be a symlink (a git worktree sharing another's).
  const served = [];
  for (const folder of [...SERVED, ...alsoServe]) {
    try {
      served.push(await realpath(path.join(realRoot, folder)));
    } catch {
      // not there (e.g. wasm/dist before the package is built): nothing under it is served
    }
  }
  const server = createServer((request, response) => {
    handle(request, response).catch(() => {
      if (!response.headersSent) sendText(response, 500, 'internal error');
      else response.destroy();
    });
  });
  async function handle(request, response) {
    if (!isLocalHost(request.headers.host, host)) {
      sendText(response, 421, 'this server answers to localhost only');
      return;
    }
    if (request.method !== 'GET' && request.method !== 'HEAD') {
      response.setHeader('Allow', 'GET, HEAD');
      sendText(response, 405, 'read-only server: only GET and HEAD');
      return;
    }
    let url;
    try {
      url = new URL(request.url, 'http://localhost');
    } catch {
      sendText(response, 400, 'bad request: the path is not a URL');
      return;
    }
    if (url.pathname === '/') {
      response.writeHead(302, { ...SECURITY_HEADERS, Location: '/web_demo/' });
      response.end();
      return;
    }
    const target = await resolveRequestPath(realRoot, url.pathname, served);
    if (!target) {
      sendText(response, 404, `not found: ${url.pathname}`);
      return;
    }
    const extension = path.extname(target.file).toLowerCase();
    const type = MIME_TYPES[extension] || 'application/octet-stream';
    if (extension === '.js' || extension === '.mjs') {
      const body = Buffer.from(applyImportMap(await readFile(target.file, 'utf8')));
      response.writeHead(200, { ...SECURITY_HEADERS, 'Content-Type': type, 'Content-Length': body.length });
      response.end(request.method === 'HEAD' ? undefined : body);
      return;
    }
    response.writeHead(200, { ...SECURITY_HEADERS, 'Content-Type': type, 'Content-Length': target.size });
    if (request.method === 'HEAD') {
      response.end();
      return;
    }
    const stream = createReadStream(target.file);
    stream.on('error', () => response.destroy());
    stream.pipe(response);
  }
  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, resolve);
  });
  const actualPort = server.address().port;
  return { server, port: actualPort, url: `http://${host}:${actualPort}/web_demo/` };
}

function parsePort(argv, env) {
  const flag = argv.indexOf('--port');
  const text = flag >= 0 ? argv[flag + 1] : env.PORT;
  if (text === undefined) return 8080;
  const port = Number(text);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    console.error(`serve.mjs: invalid port '${text}' (expected an integer 0..65535)`);
    process.exit(2);
  }
  return port;
}

function parseHost(argv) {
  const flag = argv.indexOf('--host');
  return flag >= 0 ? argv[flag + 1] : '127.0.0.1';
}

if (import.meta.url === pathToFileURL(process.argv[1] || '').href) {
  const argv = process.argv.slice(2);
  startServer({ port: parsePort(argv, process.env), host: parseHost(argv) }).then(
    ({ url }) => console.log(`LODkit demo: ${url}  (serving ${SERVED.join(', ')} of ${REPO_ROOT} read-only; Ctrl+C to stop)`),
    (error) => {
      console.error(`serve.mjs: cannot listen: ${error.message}`);
      process.exit(1);
    },
  );
}
