/**
 * glmx extensions to `mat4` for visibility (docs/picking.md): the six frustum planes of a
 * view-projection matrix (Gribb and Hartmann, "Fast Extraction of Viewing Frustum Planes from
 * the World-View-Projection Matrix", 2001), as `batch.cullSpheres` / `cullBoxes` and the
 * geometry functions take them.
 *
 * A plane is `[a, b, c, d]`: the point `p` is on its inner side when `a·x + b·y + c·z + d ≥ 0`,
 * and `(a, b, c)` is a unit vector, so that value is the signed distance. Six planes, 24
 * numbers, in the order left, right, bottom, top, near, far, where "near" is NDC z = −1 (NO)
 * or 0 (ZO) and "far" is z = 1. Each plane is a sum of two rows of the matrix (exact in
 * float64 for float32 entries), divided by its normal's length; one rounding on store.
 * @module
 */
import type { IndexedCollection, Out, ReadonlyMat4 } from "../types.js";

/**
 * Writes the frustum planes of `m` for NDC z ∈ [−1, 1] (`perspectiveNO`, `orthoNO`, `frustum`,
 * WebGL) into `out[0..23]`: left `w + x ≥ 0`, right `w − x ≥ 0`, bottom `w + y`, top `w − y`,
 * near `w + z`, far `w − z`, each row combination of `m` normalized (see the module).
 *
 * With `m = projection · view` the planes are in world space; with `projection · view · model`,
 * in the model's space. For an infinite far plane (`perspectiveNO(out, fovy, aspect, near,
 * Infinity)`) the far plane's normal is exactly zero: it is written as `[0, 0, 0, 1]`, which
 * every point passes. Any plane whose normal is zero is written `[0, 0, 0, 1]` if its `d` ≥ 0
 * and `[0, 0, 0, −1]` (no point inside) if `d` < 0. NaN in `m` gives NaN planes.
 * @param out the receiving planes, 24 numbers (nothing is written past `out.length`)
 * @param m the view-projection matrix
 * @returns out
 */
export function getFrustumPlanesNO<T extends IndexedCollection>(out: T, m: ReadonlyMat4): Out<T, IndexedCollection> {
  return writePlanes(out, m, false) as Out<T, IndexedCollection>;
}

/**
 * Writes the frustum planes of `m` for NDC z ∈ [0, 1] (`perspectiveZO`, `orthoZO`, `frustumZO`,
 * the reverse-Z matrices, WebGPU) into `out[0..23]`: as {@link getFrustumPlanesNO}, with plane 4
 * `z ≥ 0` and plane 5 `w − z ≥ 0`.
 *
 * For a **reverse-Z** matrix (depth 1 at the near plane), plane 4 (depth 0) is the geometric
 * **far** plane and plane 5 (depth 1) the **near** plane; culling needs no distinction. For an
 * infinite far plane, the far plane's normal is zero: `perspectiveZO(…, Infinity)` writes plane 5
 * as `[0, 0, 0, 1]`, and `perspectiveReverseZ(…, Infinity)` writes plane 4 so. Zero normals in
 * general as in {@link getFrustumPlanesNO}.
 * @param out the receiving planes, 24 numbers (nothing is written past `out.length`)
 * @param m the view-projection matrix
 * @returns out
 */
export function getFrustumPlanesZO<T extends IndexedCollection>(out: T, m: ReadonlyMat4): Out<T, IndexedCollection> {
  return writePlanes(out, m, true) as Out<T, IndexedCollection>;
}

function writePlanes(out: IndexedCollection, m: ReadonlyMat4, zo: boolean): IndexedCollection {
  // rows of m: row i is (m[i], m[4 + i], m[8 + i], m[12 + i])
  const x0 = m[0];
  const x1 = m[4];
  const x2 = m[8];
  const x3 = m[12];
  const y0 = m[1];
  const y1 = m[5];
  const y2 = m[9];
  const y3 = m[13];
  const z0 = m[2];
  const z1 = m[6];
  const z2 = m[10];
  const z3 = m[14];
  const w0 = m[3];
  const w1 = m[7];
  const w2 = m[11];
  const w3 = m[15];
  const n = Math.min(Math.floor(out.length / 4), 6);
  const planes = [
    w0 + x0,
    w1 + x1,
    w2 + x2,
    w3 + x3,
    w0 - x0,
    w1 - x1,
    w2 - x2,
    w3 - x3,
    w0 + y0,
    w1 + y1,
    w2 + y2,
    w3 + y3,
    w0 - y0,
    w1 - y1,
    w2 - y2,
    w3 - y3,
    zo ? z0 : w0 + z0,
    zo ? z1 : w1 + z1,
    zo ? z2 : w2 + z2,
    zo ? z3 : w3 + z3,
    w0 - z0,
    w1 - z1,
    w2 - z2,
    w3 - z3,
  ];
  for (let i = 0; i < n; i++) {
    const a = planes[4 * i] as number;
    const b = planes[4 * i + 1] as number;
    const c = planes[4 * i + 2] as number;
    const d = planes[4 * i + 3] as number;
    // scaled first, so that the squares neither overflow nor underflow
    const s = Math.max(Math.abs(a), Math.abs(b), Math.abs(c));
    if (s === 0) {
      out[4 * i] = 0;
      out[4 * i + 1] = 0;
      out[4 * i + 2] = 0;
      out[4 * i + 3] = d < 0 ? -1 : d >= 0 ? 1 : Number.NaN;
      continue;
    }
    const as = a / s;
    const bs = b / s;
    const cs = c / s;
    const len = s * Math.sqrt(as * as + bs * bs + cs * cs);
    out[4 * i] = a / len;
    out[4 * i + 1] = b / len;
    out[4 * i + 2] = c / len;
    out[4 * i + 3] = d / len;
  }
  return out;
}
