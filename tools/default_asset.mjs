// Writes LODkit's embedded default asset: a torus knot with smooth normals and a vertex-colour field,
// as an OBJ (v x y z r g b, vn, f v//vn). No dependencies, deterministic.
//   node tools/default_asset.mjs OUT.obj [tubularSegments] [radialSegments]
import { writeFileSync } from 'node:fs';

const [out = 'default.obj', tubularArg = '600', radialArg = '48'] = process.argv.slice(2);
const tubular = Number(tubularArg), radial = Number(radialArg);
const p = 2, q = 3, radius = 1, tube = 0.3;

function knot(u) {
  const cu = Math.cos(u), su = Math.sin(u), quOverP = (q / p) * u, cs = Math.cos(quOverP);
  return [radius * (2 + cs) * 0.5 * cu, radius * (2 + cs) * su * 0.5, radius * Math.sin(quOverP) * 0.5];
}
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const normalize = (a) => { const l = Math.hypot(...a); return [a[0] / l, a[1] / l, a[2] / l]; };

const lines = ['# LODkit default asset: (2,3) torus knot with normals and vertex colours'];
const normals = [];
for (let i = 0; i < tubular; ++i) {
  const u = (i / tubular) * p * Math.PI * 2;
  const P1 = knot(u), P2 = knot(u + 0.01);
  const T = sub(P2, P1), N = add(P2, P1), B = normalize(cross(T, N)), Nn = normalize(cross(B, T));
  for (let j = 0; j < radial; ++j) {
    const v = (j / radial) * Math.PI * 2, cx = -tube * Math.cos(v), cy = tube * Math.sin(v);
    const pos = [P1[0] + cx * Nn[0] + cy * B[0], P1[1] + cx * Nn[1] + cy * B[1], P1[2] + cx * Nn[2] + cy * B[2]];
    const n = normalize(sub(pos, P1));
    const r = 0.5 + 0.5 * Math.sin(3 * u), g = 0.5 + 0.5 * Math.cos(2 * v), b = 0.5 + 0.5 * Math.sin(u + v);
    lines.push(`v ${pos.map((x) => x.toFixed(6)).join(' ')} ${[r, g, b].map((x) => x.toFixed(4)).join(' ')}`);
    normals.push(`vn ${n.map((x) => x.toFixed(6)).join(' ')}`);
  }
}
lines.push(...normals);
const index = (i, j) => ((i % tubular) * radial + (j % radial)) + 1;
for (let i = 0; i < tubular; ++i)
  for (let j = 0; j < radial; ++j) {
    const a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
    lines.push(`f ${a}//${a} ${b}//${b} ${d}//${d}`, `f ${b}//${b} ${c}//${c} ${d}//${d}`);
  }
writeFileSync(out, lines.join('\n') + '\n');
console.log(`wrote ${out}: ${tubular * radial} vertices, ${2 * tubular * radial} triangles`);
