/**
 * Per-box tests shared by batch, geometry and glmx/bvh, one code each so that their answers
 * agree bit for bit by construction: a box against six frustum planes (batch.cullBoxes' js
 * backend, bvh.cullBoxes' leaves) and a ray against a box (geometry.rayAABB,
 * bvh.raycastBoxes' leaves). Not exported from the package.
 * @module
 */

/**
 * The js backend's widening (batch.cullSpheres, cullBoxes and their world-matrix variants;
 * bvh.cullBoxes), as batch's CULL_WASM_SLACK in float64 (plus 2⁻¹⁰⁰⁰), on the planes as given,
 * with M the sum of the components' magnitudes (|x| + |y| + |z|; for a box, of its centre's and
 * extent's six), which is at least their largest; the world-matrix variants take the moved
 * sphere's |r|, and for M the largest sum of the transform's absolute terms (of the moved
 * centre's, plus the moved extent's for a box). It is computed only for objects the plain test
 * culls.
 */
export const CULL_JS_SLACK = 2 ** -48;

/** N and D of the culling bounds (CULL_JS_SLACK, batch's CULL_WASM_SLACK): the largest |a| + |b| + |c| and |d| of the six planes (NaN if one is NaN). */
export function planeScales(p: ArrayLike<number>): [number, number] {
  let n = 0;
  let d = 0;
  for (let j = 0; j < 24; j += 4) {
    const s = Math.abs(p[j] as number) + Math.abs(p[j + 1] as number) + Math.abs(p[j + 2] as number);
    const e = Math.abs(p[j + 3] as number);
    // written so that NaN wins
    n = s > n || Number.isNaN(s) ? s : n;
    d = e > d || Number.isNaN(e) ? e : d;
  }
  return [n, d];
}

/** The widening for terms of magnitude `t`: CULL_JS_SLACK · t (∞ where 4t overflows) + 2⁻¹⁰⁰⁰. */
export const cullSlack = (t: number): number => t * 4 * (CULL_JS_SLACK / 4) + 2 ** -1000;

/**
 * Whether the box of centre `(x, y, z)` and half-extent `(ex, ey, ez)` may be visible against
 * the planes `[a, b, c, d]` of `planes` (24 numbers) that `mask` names (bit k: plane k; 63: all
 * six; the others known to keep the box), of scales `n` and `d` ({@link planeScales}): 0 where
 * some plane has the box's positive vertex below −w ({@link CULL_JS_SLACK}), in float64 in this
 * order of operations, `a·x + b·y + c·z + d + (|a|·ex + |b|·ey + |c|·ez)`. NaN keeps the box.
 */
export function boxVisible(
  planes: ArrayLike<number>,
  mask: number,
  n: number,
  d: number,
  x: number,
  y: number,
  z: number,
  ex: number,
  ey: number,
  ez: number,
): number {
  // the plain bound, 0, until a plane's distance is below it; then the widened one, computed
  // once (a plane above 0 is above −w too; a NaN bound keeps the box)
  let w = 0;
  let widened = false;
  for (let k = 0; k < 6; k++) {
    if (!((mask >> k) & 1)) continue;
    const dist = positiveVertexDistance(planes, 4 * k, x, y, z, ex, ey, ez);
    if (dist < w) {
      if (!widened) {
        widened = true;
        w = -cullSlack(n * (Math.abs(x) + Math.abs(y) + Math.abs(z) + Math.abs(ex) + Math.abs(ey) + Math.abs(ez)) + d);
        if (!(dist < w)) continue;
      }
      return 0;
    }
  }
  return 1;
}

/** The signed distance of the box's positive vertex from plane `planes[j … j + 3]`: the one expression of both. */
function positiveVertexDistance(
  planes: ArrayLike<number>,
  j: number,
  x: number,
  y: number,
  z: number,
  ex: number,
  ey: number,
  ez: number,
): number {
  const a = planes[j] as number;
  const b = planes[j + 1] as number;
  const c = planes[j + 2] as number;
  return a * x + b * y + c * z + (planes[j + 3] as number) + (Math.abs(a) * ex + Math.abs(b) * ey + Math.abs(c) * ez);
}

/**
 * The slab test of the ray `o + t·d` against the box `[lx, ly, lz] … [hx, hy, hz]`: the entry
 * t (0 when the origin is inside or on the box), or −1 for a miss. A zero direction component
 * takes that axis's slab as all t when the origin is within it (bounds included), none otherwise.
 * `geometry.rayAABB` is this with `null` for −1.
 */
export function slabEntry(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  lx: number,
  ly: number,
  lz: number,
  hx: number,
  hy: number,
  hz: number,
): number {
  let tNear = 0;
  let tFar = Number.POSITIVE_INFINITY;
  for (let i = 0; i < 3; i++) {
    const o = i === 0 ? ox : i === 1 ? oy : oz;
    const d = i === 0 ? dx : i === 1 ? dy : dz;
    const lo = i === 0 ? lx : i === 1 ? ly : lz;
    const hi = i === 0 ? hx : i === 1 ? hy : hz;
    if (d === 0) {
      if (!(o >= lo && o <= hi)) return -1;
      continue;
    }
    let t0 = (lo - o) / d;
    let t1 = (hi - o) / d;
    if (t0 > t1) {
      const s = t0;
      t0 = t1;
      t1 = s;
    }
    // written so that NaN fails
    if (!(t0 <= tNear)) tNear = t0;
    if (!(t1 >= tFar)) tFar = t1;
    if (!(tNear <= tFar)) return -1;
  }
  return tNear;
}
