/**
 * Helpers shared by the namespace modules; not exported from the package.
 * @internal
 * @module internal
 */

/**
 * `|a − b| ≤ EPSILON · max(1, |a|, |b|)`, the test of every `equals`, as three
 * comparisons: the same boolean (multiplying by EPSILON > 0 is monotonic, also after
 * rounding) without Math.max, and usually decided by the first. EPSILON (1e-6) is a
 * literal: V8 folds it, where a bundled module variable is reloaded at every use.
 */
export function nearlyEqual(a: number, b: number): boolean {
  const d = Math.abs(a - b);
  return d <= 0.000001 || d <= 0.000001 * Math.abs(a) || d <= 0.000001 * Math.abs(b);
}

/**
 * `a·b − c·d` to about 1 ulp even when the two products nearly cancel (as in the cross
 * product of nearly parallel vectors): each product is split exactly into its rounded value
 * and its rounding error (Dekker's two-product, Veltkamp splitting; no FMA in JS), and the
 * errors are added back after the difference of the rounded products, which is exact when
 * they are close. Valid for |factors| below ~1e150 (the split multiplies by 2^27 + 1).
 */
export function differenceOfProducts(a: number, b: number, c: number, d: number): number {
  const p = a * b;
  const q = c * d;
  return p - q + (productError(a, b, p) - productError(c, d, q));
}

/** The rounding error `a·b − fl(a·b)`, exactly (Dekker). */
export function productError(a: number, b: number, p: number): number {
  const sa = 134217729 * a;
  const ah = sa - (sa - a);
  const al = a - ah;
  const sb = 134217729 * b;
  const bh = sb - (sb - b);
  const bl = b - bh;
  return ah * bh - p + ah * bl + al * bh + al * bl;
}

/**
 * Whether a sum of squares `n` lies outside [2^-900, 2^900], where squares may have overflowed or
 * underflowed (false for NaN, which propagates). Callers test it on the squares they need
 * anyway, and only then take the rare path through {@link rangeDivisor}.
 */
export function outOfSquareRange(n: number): boolean {
  return n < 1.2e-271 || n > 8.5e270;
}

/**
 * The divisor that brings up to four components into the range where their squares neither
 * overflow nor underflow: `max|component|` (one rounding per component when divided; the
 * direction is kept to ~1 ulp), or 1 for all-zero, infinite or NaN input, which keep their usual
 * results. Lets a function accept any finite non-zero length.
 */
export function rangeDivisor(x: number, y: number, z: number, w: number): number {
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w));
  return m === 0 || m === Infinity || Number.isNaN(m) ? 1 : m;
}

/** Written by {@link scaledDifference}: `(q − p)/k` in [0], [1], [2] and its length `|q − p|/k` in [3]. */
export const scaledDiff = /*@__PURE__*/ new Float64Array(4);

/**
 * `q − p` for any finite points, as a direction and a length that neither overflow nor
 * underflow: writes `(q − p)/k` and `|q − p|/k` into {@link scaledDiff} and returns `|q − p|`
 * (Infinity if that exceeds float64). k = 1 while `|q − p|²` is within [2^-900, 2^900] (the
 * plain formula, bit for bit); beyond, k is the largest |component| ({@link rangeDivisor}), and
 * a difference that overflows (coordinates more than ~1.8e308 apart) is taken as `q/2 − p/2`
 * with k doubled. NaN or infinite coordinates give the plain formula's NaN or Infinity.
 * Callers compute the plain difference inline and come here only when {@link outOfSquareRange}
 * says its squared length left the range, so the common path pays one comparison.
 */
export function scaledDifference(p: { readonly [i: number]: number }, q: { readonly [i: number]: number }): number {
  let x = (q[0] as number) - (p[0] as number);
  let y = (q[1] as number) - (p[1] as number);
  let z = (q[2] as number) - (p[2] as number);
  let k = 1;
  let s = x * x + y * y + z * z;
  if (outOfSquareRange(s)) {
    if (x - x + (y - y) + (z - z) !== 0) {
      // a difference overflowed (or the input is not finite): halves keep the direction
      x = (q[0] as number) / 2 - (p[0] as number) / 2;
      y = (q[1] as number) / 2 - (p[1] as number) / 2;
      z = (q[2] as number) / 2 - (p[2] as number) / 2;
      k = 2;
    }
    const m = rangeDivisor(x, y, z, 0);
    x /= m;
    y /= m;
    z /= m;
    k *= m;
    s = x * x + y * y + z * z;
  }
  const length = Math.sqrt(s);
  const out = scaledDiff;
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = length;
  return k * length;
}

/**
 * Writes the cofactor matrix of the upper-left 3×3 of `a` (columns x, y, z read at stride
 * `inStride`): columns y × z, z × x, x × y, at stride `outStride`. It is det · (A⁻¹)ᵀ, the
 * normal matrix up to scale, without a division (gl-matrix 4's `normalFromMat4Fast`, meant as this).
 * A singular matrix gives a singular (possibly zero) result, never NaN from finite input.
 */
export function cofactorColumns(
  out: { [i: number]: number },
  a: { readonly [i: number]: number },
  inStride: number,
  outStride: number,
): void {
  const ax = a[0] as number;
  const ay = a[1] as number;
  const az = a[2] as number;
  const bx = a[inStride] as number;
  const by = a[inStride + 1] as number;
  const bz = a[inStride + 2] as number;
  const cx = a[2 * inStride] as number;
  const cy = a[2 * inStride + 1] as number;
  const cz = a[2 * inStride + 2] as number;
  out[0] = by * cz - bz * cy;
  out[1] = bz * cx - bx * cz;
  out[2] = bx * cy - by * cx;
  out[outStride] = cy * az - cz * ay;
  out[outStride + 1] = cz * ax - cx * az;
  out[outStride + 2] = cx * ay - cy * ax;
  out[2 * outStride] = ay * bz - az * by;
  out[2 * outStride + 1] = az * bx - ax * bz;
  out[2 * outStride + 2] = ax * by - ay * bx;
}

/**
 * Number of whole points `[x, y, z]` in `points`, or `count` if smaller (floored; negative or
 * NaN: 0): the points geometry's bounds read (and the development build checks).
 */
export function pointCount(points: ArrayLike<number>, count: number | undefined): number {
  const n = Math.floor(points.length / 3);
  if (count === undefined) return n;
  const c = Math.floor(count);
  return c >= 0 && c < n ? c : c >= n ? n : 0;
}

/** Whether `offset` is a valid index with `floats` elements from it in `a` (the WGSL padded layouts). */
export function fits(a: { readonly length: number }, offset: number, floats: number): boolean {
  return Number.isInteger(offset) && offset >= 0 && offset + floats <= a.length;
}
