// Images and morph animations through the `lodkit` CLI (issue 18, item 6), checked by the Khronos
// validator: a .gltf exported on Windows (image URIs with '\' and spaces) with a TGA, an image nothing
// decodes and a missing image, morphed and animated, gives outputs with 0 validator errors wherever they
// are written — the .glb embeds its images, the .gltf has them copied beside it — and the morph
// animation drives every LOD node.
import { after, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { deflateSync } from 'node:zlib';
import { validateBytes } from 'gltf-validator';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const lodkit = process.env.LODKIT_CLI ?? join(root, 'build', 'native', 'lodkit');
const skip = existsSync(lodkit) ? false : `skipped: ${lodkit} is not built`;
const work = mkdtempSync(join(tmpdir(), 'lodkit-assets-'));
after(() => rmSync(work, { recursive: true, force: true }));

const fast = ['--levels', '1,0.5,0.25', '--samples', '2000'];

function run(...args) {
  const result = spawnSync(lodkit, args, { encoding: 'utf8', cwd: work });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

// Validates an output with its side files read from its own folder (URIs percent-decoded).
async function validate(path) {
  const folder = dirname(path);
  const report = await validateBytes(new Uint8Array(readFileSync(path)), {
    uri: path,
    maxIssues: 100,
    externalResourceFunction: async (uri) => new Uint8Array(readFileSync(join(folder, decodeURIComponent(uri)))),
  });
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  return { errors: report.issues.numErrors, codes: report.issues.messages.map((m) => m.code),
    detail: errors.map((m) => `${m.code} ${m.pointer ?? ''} ${m.message}`).join('\n') };
}

function crc32(bytes) {
  let crc = 0xffffffff;
  for (const byte of bytes) {
    let c = (crc ^ byte) & 0xff;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    crc = (crc >>> 8) ^ c;
  }
  return (crc ^ 0xffffffff) >>> 0;
}

// An 8-bit RGB PNG of width × height pixels, all `rgb`.
function png(width, height, rgb) {
  const chunk = (type, data) => {
    const length = Buffer.alloc(4);
    length.writeUInt32BE(data.length);
    const body = Buffer.concat([Buffer.from(type, 'ascii'), data]);
    const crc = Buffer.alloc(4);
    crc.writeUInt32BE(crc32(body));
    return Buffer.concat([length, body, crc]);
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header.set([8, 2, 0, 0, 0], 8);
  const rows = [];
  for (let y = 0; y < height; y++) rows.push(0, ...Array.from({ length: width }, () => rgb).flat());
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', header),
    chunk('IDAT', deflateSync(Buffer.from(rows))), chunk('IEND', Buffer.alloc(0))]);
}

// An uncompressed 24-bit TGA (no magic number) of width × height pixels, all `rgb`.
function tga(width, height, [r, g, b]) {
  const header = Buffer.from([0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, width & 255, width >> 8, height & 255, height >> 8, 24, 0x20]);
  return Buffer.concat([header, Buffer.from(Array.from({ length: width * height }, () => [b, g, r]).flat())]);
}

// A 9×9 grid with TEXCOORD_0 and one morph target (a lift growing with x) whose weight an animation
// takes from 0 to 1; its material uses four textures: a PNG at a Windows path with a space, a TGA, an
// image nothing decodes (a DDS header) and a missing file.
function writeInput(folder) {
  mkdirSync(join(folder, 'textures'), { recursive: true });
  const n = 9;
  const positions = [], uvs = [], lift = [], indices = [];
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      positions.push(i / (n - 1), j / (n - 1), 0.01 * ((i * 7 + j * 3) % 5));
      uvs.push(i / (n - 1), j / (n - 1));
      lift.push(0, 0, i / (n - 1));
    }
  }
  for (let i = 0; i + 1 < n; i++) {
    for (let j = 0; j + 1 < n; j++) {
      const a = i * n + j, b = a + n;
      indices.push(a, b, b + 1, a, b + 1, a + 1);
    }
  }
  const parts = [new Float32Array(positions), new Float32Array(uvs), new Float32Array(lift), new Uint16Array(indices),
    new Float32Array([0, 1]), new Float32Array([0, 1])];
  const views = [], chunks = [];
  let offset = 0;
  for (const part of parts) {
    const bytes = Buffer.from(part.buffer);
    views.push({ buffer: 0, byteOffset: offset, byteLength: bytes.length });
    chunks.push(bytes, Buffer.alloc((4 - (bytes.length % 4)) % 4));
    offset += bytes.length + ((4 - (bytes.length % 4)) % 4);
  }
  const bin = Buffer.concat(chunks);
  const gltf = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name: 'flag' }],
    meshes: [{ name: 'flag', weights: [0], primitives: [{ attributes: { POSITION: 0, TEXCOORD_0: 1 }, indices: 3, material: 0,
      targets: [{ POSITION: 2 }] }] }],
    materials: [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 }, metallicRoughnessTexture: { index: 2 } },
      emissiveTexture: { index: 1 }, occlusionTexture: { index: 3 }, emissiveFactor: [1, 1, 1] }],
    textures: [{ source: 0 }, { source: 1 }, { source: 2 }, { source: 3 }],
    images: [{ uri: 'textures\\Spider%20Tex.png' }, { uri: 'paint.tga' }, { uri: 'textures\\detail.dds' }, { uri: 'missing.png' }],
    animations: [{ samplers: [{ input: 4, output: 5 }], channels: [{ sampler: 0, target: { node: 0, path: 'weights' } }] }],
    buffers: [{ byteLength: bin.length, uri: 'flag.bin' }],
    bufferViews: views,
    accessors: [
      { bufferView: 0, componentType: 5126, count: n * n, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0.04] },
      { bufferView: 1, componentType: 5126, count: n * n, type: 'VEC2' },
      { bufferView: 2, componentType: 5126, count: n * n, type: 'VEC3', min: [0, 0, 0], max: [0, 0, 1] },
      { bufferView: 3, componentType: 5123, count: indices.length, type: 'SCALAR' },
      { bufferView: 4, componentType: 5126, count: 2, type: 'SCALAR', min: [0], max: [1] },
      { bufferView: 5, componentType: 5126, count: 2, type: 'SCALAR' },
    ],
  };
  const images = { spider: png(4, 4, [200, 40, 40]), paint: tga(4, 2, [10, 200, 10]),
    dds: Buffer.from('DDS \x7c\x00\x00\x00 not decodable here', 'latin1') };
  writeFileSync(join(folder, 'flag.gltf'), JSON.stringify(gltf));
  writeFileSync(join(folder, 'flag.bin'), bin);
  writeFileSync(join(folder, 'textures', 'Spider Tex.png'), images.spider);
  writeFileSync(join(folder, 'paint.tga'), images.paint);
  writeFileSync(join(folder, 'textures', 'detail.dds'), images.dds);
  return { input: join(folder, 'flag.gltf'), images };
}

function glbJson(path) {
  const bytes = readFileSync(path);
  const length = bytes.readUInt32LE(12);
  return JSON.parse(bytes.subarray(20, 20 + length).toString('utf8'));
}

const isPng = (bytes) => bytes.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));

test('a .glb embeds its images (the TGA as PNG), keeps the undecodable one beside it and drops the missing one', { skip }, async () => {
  const { input, images } = writeInput(join(work, 'art'));
  const output = join(work, 'build', 'glb', 'flag.glb');
  const result = run('lods', input, '-o', output, ...fast, '--json');
  assert.equal(result.code, 0, result.stderr);
  const { warnings } = JSON.parse(result.stdout).files[0];
  assert.deepEqual(warnings.slice(0, 3), [
    `${input}: /images/3/uri: cannot open '${join(work, 'art')}/missing.png': no such file (image 3 is left out of the output, with the textures that use it)`,
    `${input}: /images/1 ('paint.tga'): TGA image converted to PNG (glTF allows PNG and JPEG); embedded`,
    `${input}: /images/2 ('textures/detail.dds'): DDS image, which glTF does not allow and stb cannot read it (unknown image type): not embedded; written as the side file 'textures/detail.dds'`,
  ]);
  const { errors, codes, detail } = await validate(output);
  assert.equal(errors, 0, detail);
  assert.ok(!codes.includes('IO_ERROR'));
  const document = glbJson(output);
  assert.deepEqual(document.images.map((image) => image.mimeType ?? image.uri), ['image/png', 'image/png', 'textures/detail.dds']);
  assert.ok(!('uri' in document.images[0]) && !('uri' in document.images[1]));
  assert.deepEqual(document.textures, [{ source: 0 }, { source: 1 }, { source: 2 }]);
  assert.deepEqual(document.materials[0], { pbrMetallicRoughness: { baseColorTexture: { index: 0 }, metallicRoughnessTexture: { index: 2 } },
    emissiveTexture: { index: 1 }, emissiveFactor: [1, 1, 1] });
  assert.deepEqual(readFileSync(join(dirname(output), 'textures', 'detail.dds')), images.dds);
});

test('a .gltf written elsewhere has its images copied beside it at their relative paths', { skip }, async () => {
  const { input, images } = writeInput(join(work, 'art2'));
  const output = join(work, 'elsewhere', 'deep', 'flag.gltf');
  const result = run('lods', input, '-o', output, ...fast);
  assert.equal(result.code, 0, result.stderr);
  const document = JSON.parse(readFileSync(output, 'utf8'));
  assert.deepEqual(document.images.map((image) => image.uri), ['textures/Spider%20Tex.png', 'paint.png', 'textures/detail.dds']);
  const folder = dirname(output);
  assert.deepEqual(readFileSync(join(folder, 'textures', 'Spider Tex.png')), images.spider);
  assert.ok(isPng(readFileSync(join(folder, 'paint.png'))));
  assert.ok(existsSync(join(folder, 'textures', 'detail.dds')));
  const { errors, codes, detail } = await validate(output);
  assert.equal(errors, 0, detail);
  assert.ok(!codes.includes('IO_ERROR'));
  // A second run changes nothing; a foreign file in an image's place is not overwritten without --force.
  assert.equal(run('lods', input, '-o', output, ...fast).code, 0);
  const other = join(work, 'other', 'flag.gltf');
  mkdirSync(join(work, 'other'), { recursive: true });
  writeFileSync(join(work, 'other', 'paint.png'), 'not ours');
  const refused = run('lods', input, '-o', other, ...fast);
  assert.equal(refused.code, 4, refused.stderr);
  assert.match(refused.stderr, /other\/paint\.png: exists with other content than image 'paint\.png' of .*flag\.gltf \(use --force to overwrite it\)/);
  assert.equal(existsSync(other), false);
  assert.equal(readFileSync(join(work, 'other', 'paint.png'), 'utf8'), 'not ours');
  assert.equal(run('lods', input, '-o', other, ...fast, '--force').code, 0);
  assert.ok(isPng(readFileSync(join(work, 'other', 'paint.png'))));
});

test('the morph-weight animation drives every LOD node, in both node layouts', { skip }, async () => {
  const { input } = writeInput(join(work, 'art3'));
  for (const layout of ['msft_lod', 'nodes']) {
    const output = join(work, 'morph', `flag.${layout}.glb`);
    const result = run('lods', input, '-o', output, ...fast, '--layout', layout);
    assert.equal(result.code, 0, result.stderr);
    const { errors, detail } = await validate(output);
    assert.equal(errors, 0, detail);
    const document = glbJson(output);
    assert.equal(document.nodes.length, 3);
    assert.deepEqual(document.animations[0].channels, [0, 1, 2].map((node) => ({ sampler: 0, target: { node, path: 'weights' } })));
    for (const node of document.nodes) assert.equal(document.meshes[node.mesh].primitives[0].targets.length, 1);
  }
});
