/**
 * glmx extensions to `mat4` for WebGPU (see docs/webgpu.md): the ZO frustum (NDC z ∈ [0, 1],
 * which gl-matrix 3.4.4 lacks, its issue #369), and the reverse-Z projections (near plane →
 * depth 1, far plane → 0, used with a float depth buffer and depth compare "greater").
 *
 * Each reverse-Z matrix is the ZO matrix followed by z → w − z in clip space (depth
 * z/w → 1 − z/w), computed directly rather than by that subtraction, which cancels: its
 * first, second and fourth rows are the ZO function's, bit for bit. The depth row is within
 * 3 ulps of the exact value of its formula in float64 (measured: 1.5) and correctly rounded
 * in a Float32Array (test/webgpu.test.ts, against exact rational arithmetic), for results in
 * the normal range. Camera looks down −z, column-major, as the other projections.
 * @module
 */
import type { mat4, Out } from "../types.js";

/** Writes the zero entries and the w row (0, 0, −1, 0) that every perspective matrix shares. */
function setPerspectiveFrame(out: mat4): void {
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[6] = 0;
  out[7] = 0;
  out[11] = -1;
  out[12] = 0;
  out[13] = 0;
  out[15] = 0;
}

/** Writes x and y of a frustum projection: the same arithmetic as `mat4.frustum`. */
function setFrustumXY(out: mat4, left: number, right: number, bottom: number, top: number, near: number): void {
  const rl = 1 / (right - left);
  const tb = 1 / (top - bottom);
  out[0] = near * 2 * rl;
  out[5] = near * 2 * tb;
  out[8] = (right + left) * rl;
  out[9] = (top + bottom) * tb;
}

/**
 * Writes the reverse-Z depth row of a perspective projection: depth 1 at `z = −near`, 0 at
 * `z = −far`, i.e. `out[10] = near / (far − near)`, `out[14] = near · far / (far − near)`;
 * at `far = Infinity` the exact limit `out[10] = 0`, `out[14] = near`.
 */
function setReverseDepth(out: mat4, near: number, far: number): void {
  if (far === Number.POSITIVE_INFINITY && Number.isFinite(near)) {
    out[10] = 0;
    out[14] = near;
  } else {
    const d = far - near;
    out[10] = near / d;
    // near · (far / d), not (near · far) / d: no overflow for huge far, one rounding fewer.
    out[14] = near * (far / d);
  }
}

/**
 * Sets `out` to the perspective projection of the view frustum with the given bounds on the
 * near plane, for WebGPU/Vulkan/Metal/Direct3D (NDC z ∈ [0, 1]: `z = −near` → 0,
 * `z = −far` → 1). The ZO counterpart of `mat4.frustum`, with the same x and y rows bit for
 * bit, and the depth row of `mat4.perspectiveZO` (`out[10] = far / (near − far)`,
 * `out[14] = far · near / (near − far)`).
 * @param out the receiving matrix
 * @param left left bound on the near plane
 * @param right right bound on the near plane
 * @param bottom bottom bound on the near plane
 * @param top top bound on the near plane
 * @param near distance to the near plane (> 0)
 * @param far distance to the far plane (> near), or Infinity for the exact limit
 *   `out[10] = −1`, `out[14] = −near` (as `perspectiveZO` without a far plane)
 * @returns out; `left = right`, `bottom = top` or `near = far` give ±Infinity or NaN entries
 * @group WebGPU extensions
 */
export function frustumZO<T extends mat4>(
  out: T,
  left: number,
  right: number,
  bottom: number,
  top: number,
  near: number,
  far: number,
): Out<T, mat4> {
  setFrustumXY(out, left, right, bottom, top, near);
  setPerspectiveFrame(out);
  if (far === Number.POSITIVE_INFINITY && Number.isFinite(near)) {
    out[10] = -1;
    out[14] = -near;
  } else {
    const nf = 1 / (near - far);
    out[10] = far * nf;
    out[14] = far * near * nf;
  }
  return out;
}

/**
 * Sets `out` to the reverse-Z counterpart of {@link frustumZO}: the same x and y rows, depth
 * 1 at `z = −near` and 0 at `z = −far` (NDC z ∈ [0, 1], reversed). Use it with a
 * `depth32float` buffer cleared to 0 and depth compare `"greater"` (docs/webgpu.md).
 * @param out the receiving matrix
 * @param left left bound on the near plane
 * @param right right bound on the near plane
 * @param bottom bottom bound on the near plane
 * @param top top bound on the near plane
 * @param near distance to the near plane (> 0)
 * @param far distance to the far plane (> near), or Infinity for the exact limit
 *   `out[10] = 0`, `out[14] = near` (a point infinitely far away gets depth 0)
 * @returns out; `left = right`, `bottom = top` or `near = far` give ±Infinity or NaN entries
 * @group WebGPU extensions
 */
export function frustumReverseZ<T extends mat4>(
  out: T,
  left: number,
  right: number,
  bottom: number,
  top: number,
  near: number,
  far: number,
): Out<T, mat4> {
  setFrustumXY(out, left, right, bottom, top, near);
  setPerspectiveFrame(out);
  setReverseDepth(out, near, far);
  return out;
}

/**
 * Sets `out` to a reverse-Z perspective projection for WebGPU: the x and y rows of
 * `mat4.perspectiveZO` bit for bit, depth 1 at `z = −near` and 0 at `z = −far`. Use it with a
 * `depth32float` buffer cleared to 0 and depth compare `"greater"` (docs/webgpu.md).
 * @param out the receiving matrix
 * @param fovy vertical field of view in radians
 * @param aspect aspect ratio, width / height
 * @param near distance to the near plane (> 0)
 * @param far distance to the far plane, or null/undefined/Infinity for none: the exact
 *   limit `out[10] = 0`, `out[14] = near`
 * @returns out; `fovy = 0`, `aspect = 0` or `near = far` give ±Infinity or NaN entries
 * @group WebGPU extensions
 */
export function perspectiveReverseZ<T extends mat4>(
  out: T,
  fovy: number,
  aspect: number,
  near: number,
  far?: number | null,
): Out<T, mat4> {
  const f = 1.0 / Math.tan(fovy / 2);
  out[0] = f / aspect;
  out[5] = f;
  out[8] = 0;
  out[9] = 0;
  setPerspectiveFrame(out);
  setReverseDepth(out, near, far ?? Number.POSITIVE_INFINITY);
  return out;
}

/**
 * Sets `out` to a reverse-Z orthographic projection for WebGPU: the x and y rows of
 * `mat4.orthoZO` bit for bit, depth 1 at `z = −near` and 0 at `z = −far`
 * (`out[10] = 1 / (far − near)`, `out[14] = far / (far − near)`).
 * An orthographic projection maps depth linearly, so reverse-Z gains it little precision;
 * it is here so that one depth test (`"greater"`) serves both kinds of camera.
 * `far = Infinity` gives `out[10] = 0` and `out[14] = NaN`, as `mat4.ortho` does: its limit
 * would put every depth on the near plane. Use a finite far plane.
 * @param out the receiving matrix
 * @param left left bound
 * @param right right bound
 * @param bottom bottom bound
 * @param top top bound
 * @param near near bound
 * @param far far bound
 * @returns out; equal opposite bounds give ±Infinity or NaN entries
 * @group WebGPU extensions
 */
export function orthoReverseZ<T extends mat4>(
  out: T,
  left: number,
  right: number,
  bottom: number,
  top: number,
  near: number,
  far: number,
): Out<T, mat4> {
  const lr = 1 / (left - right);
  const bt = 1 / (bottom - top);
  const d = far - near;
  out[0] = -2 * lr;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  out[4] = 0;
  out[5] = -2 * bt;
  out[6] = 0;
  out[7] = 0;
  out[8] = 0;
  out[9] = 0;
  out[10] = 1 / d;
  out[11] = 0;
  out[12] = (left + right) * lr;
  out[13] = (top + bottom) * bt;
  out[14] = far / d;
  out[15] = 1;
  return out;
}
