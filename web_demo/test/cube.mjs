// cube.mjs — the 0.1-unit cube the skinning tests build on (flatten.test.mjs as a three.js scene,
// demo_comparison.test.mjs as a .glb): corners 0–3 at y = 0 and 4–7 at y = 0.1, 12 triangles wound
// outwards.
//
//      7-----6        y
//     /|    /|        |
//    4-----5 |        +-- x
//    | 3---|-2       /
//    |/    |/       z
//    0-----1

export const CUBE_CORNERS = [[0, 0, 0], [0.1, 0, 0], [0.1, 0, 0.1], [0, 0, 0.1], [0, 0.1, 0], [0.1, 0.1, 0], [0.1, 0.1, 0.1], [0, 0.1, 0.1]];
export const CUBE_INDICES = [0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7];
