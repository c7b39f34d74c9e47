/**
 * Per-box tests shared by batch, geometry and glmx/bvh, one code each so that their answers
 * agree bit for bit by construction: a box against six frustum planes (batch.cullBoxes' js
 * backend, bvh.cullBoxes' leaves) and a ray against a box (geometry.rayAABB,
 * bvh.raycastBoxes' leaves). Not exported from the package.
 * @module
 */

/**
 * Whether the box of centre `(x, y, z)` and half-extent `(ex, ey, ez)` may be visible: 1 unless
 * some plane `[a, b, c, d]` of `planes` (24 numbers) has its positive vertex outside, that is
 * `a·x + b·y + c·z + d + (|a|·ex + |b|·ey + |c|·ez) < 0` (in this order of operations, float64).
 * NaN keeps the box.
 */
export function boxVisible(
  planes: ArrayLike<number>,
  x: number,
  y: number,
  z: number,
  ex: number,
  ey: number,
  ez: number,
): number {
  for (let j = 0; j < 24; j += 4) if (outsidePlane(planes, j, x, y, z, ex, ey, ez)) return 0;
  return 1;
}

/**
 * {@link boxVisible} over the planes of `mask` only (bit k: plane k): the same answer where the
 * other planes are known to keep the box.
 */
export function boxVisibleMasked(
  planes: ArrayLike<number>,
  mask: number,
  x: number,
  y: number,
  z: number,
  ex: number,
  ey: number,
  ez: number,
): number {
  for (let k = 0; k < 6; k++) if ((mask >> k) & 1 && outsidePlane(planes, 4 * k, x, y, z, ex, ey, ez)) return 0;
  return 1;
}

/** Whether the box's positive vertex is outside plane `planes[j … j + 3]`: the one expression of both. */
function outsidePlane(
  planes: ArrayLike<number>,
  j: number,
  x: number,
  y: number,
  z: number,
  ex: number,
  ey: number,
  ez: number,
): boolean {
  const a = planes[j] as number;
  const b = planes[j + 1] as number;
  const c = planes[j + 2] as number;
  return (
    a * x + b * y + c * z + (planes[j + 3] as number) + (Math.abs(a) * ex + Math.abs(b) * ey + Math.abs(c) * ez) < 0
  );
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
