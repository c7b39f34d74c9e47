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
