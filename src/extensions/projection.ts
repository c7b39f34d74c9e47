/**
 * glmx extensions to `vec3` for picking (docs/picking.md): projection to window coordinates
 * and back (GLM's `project` / `unProject`, which gl-matrix lacks: its issue #101), and the
 * screen ray through a pixel.
 *
 * Window coordinates are OpenGL's (as `glViewport` and GLM): `[x, y, depth]` with `x` from the
 * viewport's left edge, `y` from its **bottom** edge, and depth ∈ [0, 1] as the depth buffer
 * stores it. A viewport is `[x, y, width, height]`. For a DOM pointer event on a canvas of CSS
 * height `h`, the window y is `h − offsetY` (and the viewport `[0, 0, w, h]`).
 *
 * The NO functions are for NDC z ∈ [−1, 1] (`mat4.perspectiveNO`, `orthoNO`, WebGL): depth =
 * (z + 1) / 2. The ZO functions are for NDC z ∈ [0, 1] (`perspectiveZO`, `orthoZO`,
 * `frustumZO` and the reverse-Z matrices, WebGPU): depth = z, so a reverse-Z matrix gives depth
 * 1 at the near plane and 0 at the far one, as its depth buffer does. All compute in float64
 * and round once on store.
 * @module
 */
import type { Out, ReadonlyMat4, ReadonlyVec3, ReadonlyVec4, vec3 } from "../types.js";

/**
 * Projects the point `a` to window coordinates: `viewProjection · (a, 1)`, divided by its w,
 * mapped to the viewport and to depth ∈ [0, 1] by `(z + 1) / 2` (NDC z ∈ [−1, 1], WebGL). The
 * same result as GLM's `projectNO` (with its model and projection matrices multiplied).
 *
 * Degenerate input: a point in the camera plane (clip w = 0, e.g. the eye of a perspective)
 * gives `null` and writes nothing. A point behind a perspective camera (w < 0) is projected
 * through the eye (mirrored), with depth outside [0, 1]; test `out[2]` to reject it. A zero
 * width or height maps every point to the viewport's edge. NaN anywhere gives NaN.
 * @param out the receiving window coordinates `[x, y, depth]`
 * @param a the point, in the space `viewProjection` maps from (world space for projection · view)
 * @param viewProjection the matrix to clip space
 * @param viewport `[x, y, width, height]`
 * @returns out, or null if the clip w is 0
 */
export function projectNO<V extends vec3>(
  out: V,
  a: ReadonlyVec3,
  viewProjection: ReadonlyMat4,
  viewport: ReadonlyVec4,
): Out<V, vec3> | null {
  return projectWith(out, a, viewProjection, viewport, false) as Out<V, vec3> | null;
}

/**
 * Projects the point `a` to window coordinates as {@link projectNO} does, for NDC z ∈ [0, 1]
 * (WebGPU, `perspectiveZO`, reverse-Z): depth = NDC z (GLM's `projectZO`). For a reverse-Z
 * matrix, the near plane gives depth 1 and the far plane 0; with an infinite far plane, a point
 * at any finite distance has a finite depth > 0 (reverse-Z) or < 1 (ZO).
 *
 * Degenerate input: clip w = 0 gives `null` and writes nothing; see {@link projectNO}.
 * @param out the receiving window coordinates `[x, y, depth]`
 * @param a the point
 * @param viewProjection the matrix to clip space
 * @param viewport `[x, y, width, height]`
 * @returns out, or null if the clip w is 0
 */
export function projectZO<V extends vec3>(
  out: V,
  a: ReadonlyVec3,
  viewProjection: ReadonlyMat4,
  viewport: ReadonlyVec4,
): Out<V, vec3> | null {
  return projectWith(out, a, viewProjection, viewport, true) as Out<V, vec3> | null;
}

function projectWith(out: vec3, a: ReadonlyVec3, m: ReadonlyMat4, viewport: ReadonlyVec4, zo: boolean): vec3 | null {
  const x = a[0];
  const y = a[1];
  const z = a[2];
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  if (w === 0) return null;
  const cx = m[0] * x + m[4] * y + m[8] * z + m[12];
  const cy = m[1] * x + m[5] * y + m[9] * z + m[13];
  const cz = m[2] * x + m[6] * y + m[10] * z + m[14];
  const vx = viewport[0];
  const vy = viewport[1];
  const vw = viewport[2];
  const vh = viewport[3];
  out[0] = vx + (cx / w + 1) * 0.5 * vw;
  out[1] = vy + (cy / w + 1) * 0.5 * vh;
  out[2] = zo ? cz / w : (cz / w + 1) * 0.5;
  return out;
}

/**
 * Unprojects window coordinates `[x, y, depth]` to the point they show: the inverse of
 * {@link projectNO} (GLM's `unProjectNO`), for NDC z ∈ [−1, 1]. Takes the **inverse** of the
 * view-projection matrix (`mat4.invert`, once per frame), not the matrix itself.
 *
 * Degenerate input: window coordinates whose homogeneous point has w = 0 give `null` and write
 * nothing: depth 1 for an infinite far plane (`perspectiveNO(out, fovy, aspect, near,
 * Infinity)`), which is a point at infinity; use {@link screenRayNO} for a direction there. A
 * zero width or height gives ±Infinity or NaN in the point. NaN anywhere gives NaN.
 * @param out the receiving point
 * @param win window coordinates `[x, y, depth]` (y from the viewport's bottom)
 * @param inverseViewProjection the inverse of the matrix to clip space
 * @param viewport `[x, y, width, height]`
 * @returns out, or null if the point is at infinity (w = 0)
 */
export function unprojectNO<V extends vec3>(
  out: V,
  win: ReadonlyVec3,
  inverseViewProjection: ReadonlyMat4,
  viewport: ReadonlyVec4,
): Out<V, vec3> | null {
  return unprojectWith(out, win, inverseViewProjection, viewport, false) as Out<V, vec3> | null;
}

/**
 * Unprojects window coordinates to the point they show, for NDC z ∈ [0, 1] (WebGPU, reverse-Z):
 * the inverse of {@link projectZO} (GLM's `unProjectZO`). For a reverse-Z matrix, depth 1 is
 * the near plane and depth 0 the far one.
 *
 * Degenerate input: w = 0 gives `null` and writes nothing (depth 1 for `perspectiveZO` with an
 * infinite far plane, depth 0 for `perspectiveReverseZ` with one); see {@link unprojectNO}.
 * @param out the receiving point
 * @param win window coordinates `[x, y, depth]` (y from the viewport's bottom)
 * @param inverseViewProjection the inverse of the matrix to clip space
 * @param viewport `[x, y, width, height]`
 * @returns out, or null if the point is at infinity (w = 0)
 */
export function unprojectZO<V extends vec3>(
  out: V,
  win: ReadonlyVec3,
  inverseViewProjection: ReadonlyMat4,
  viewport: ReadonlyVec4,
): Out<V, vec3> | null {
  return unprojectWith(out, win, inverseViewProjection, viewport, true) as Out<V, vec3> | null;
}

function unprojectWith(
  out: vec3,
  win: ReadonlyVec3,
  m: ReadonlyMat4,
  viewport: ReadonlyVec4,
  zo: boolean,
): vec3 | null {
  const x = ((win[0] - viewport[0]) / viewport[2]) * 2 - 1;
  const y = ((win[1] - viewport[1]) / viewport[3]) * 2 - 1;
  const z = zo ? win[2] : win[2] * 2 - 1;
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  if (w === 0) return null;
  const px = m[0] * x + m[4] * y + m[8] * z + m[12];
  const py = m[1] * x + m[5] * y + m[9] * z + m[13];
  const pz = m[2] * x + m[6] * y + m[10] * z + m[14];
  out[0] = px / w;
  out[1] = py / w;
  out[2] = pz / w;
  return out;
}

/** Alias for {@link projectNO}, as `mat4.perspective` is `perspectiveNO`. */
export const project = projectNO;

/** Alias for {@link unprojectNO}, as `mat4.perspective` is `perspectiveNO`. */
export const unproject = unprojectNO;

/**
 * The ray through the window point `(x, y)`, for NDC z ∈ [−1, 1] (`perspectiveNO`, `orthoNO`,
 * `frustum`, with finite or infinite far): its origin on the near plane (for an orthographic
 * camera too, as three.js's `Raycaster.setFromCamera`) and its unit direction, away from the
 * camera. It never unprojects the far plane (a point at infinity for an infinite far): it
 * takes the homogeneous points at NDC z = −1 (near) and z = 0 (between near and far for every
 * projection glmx makes, finite even when far = Infinity), `P₀` and `P₁`, and the direction
 * `(P₁.xyz · P₀.w − P₀.xyz · P₁.w) · sign(P₀.w · P₁.w)`, the difference of the two points
 * without the divisions.
 *
 * Degenerate input: when either point has w = 0, or the direction is zero or not finite
 * (a singular or NaN matrix, a zero-size viewport), it returns false and writes nothing.
 * @param outOrigin the receiving ray origin
 * @param outDirection the receiving unit direction
 * @param x window x (from the viewport's left)
 * @param y window y (from the viewport's bottom)
 * @param inverseViewProjection the inverse of the matrix to clip space
 * @param viewport `[x, y, width, height]`
 * @returns true if the ray was written
 */
export function screenRayNO(
  outOrigin: vec3,
  outDirection: vec3,
  x: number,
  y: number,
  inverseViewProjection: ReadonlyMat4,
  viewport: ReadonlyVec4,
): boolean {
  return rayWith(outOrigin, outDirection, x, y, inverseViewProjection, viewport, -1, 0);
}

/**
 * The ray through the window point `(x, y)` for NDC z ∈ [0, 1] (`perspectiveZO`, `orthoZO`,
 * `frustumZO`, finite or infinite far): as {@link screenRayNO}, from NDC z = 0 (near) through
 * z = 0.5. For reverse-Z matrices use {@link screenRayReverseZ}.
 *
 * Degenerate input: false, nothing written; see {@link screenRayNO}.
 * @param outOrigin the receiving ray origin
 * @param outDirection the receiving unit direction
 * @param x window x (from the viewport's left)
 * @param y window y (from the viewport's bottom)
 * @param inverseViewProjection the inverse of the matrix to clip space
 * @param viewport `[x, y, width, height]`
 * @returns true if the ray was written
 */
export function screenRayZO(
  outOrigin: vec3,
  outDirection: vec3,
  x: number,
  y: number,
  inverseViewProjection: ReadonlyMat4,
  viewport: ReadonlyVec4,
): boolean {
  return rayWith(outOrigin, outDirection, x, y, inverseViewProjection, viewport, 0, 0.5);
}

/**
 * The ray through the window point `(x, y)` for reverse-Z matrices (`perspectiveReverseZ`,
 * `orthoReverseZ`, `frustumReverseZ`, finite or infinite far): as {@link screenRayNO}, from NDC
 * z = 1 (the near plane) through z = 0.5 (away from the camera; depth 0, the far plane, is at
 * infinity for an infinite far).
 *
 * Degenerate input: false, nothing written; see {@link screenRayNO}.
 * @param outOrigin the receiving ray origin
 * @param outDirection the receiving unit direction
 * @param x window x (from the viewport's left)
 * @param y window y (from the viewport's bottom)
 * @param inverseViewProjection the inverse of the matrix to clip space
 * @param viewport `[x, y, width, height]`
 * @returns true if the ray was written
 */
export function screenRayReverseZ(
  outOrigin: vec3,
  outDirection: vec3,
  x: number,
  y: number,
  inverseViewProjection: ReadonlyMat4,
  viewport: ReadonlyVec4,
): boolean {
  return rayWith(outOrigin, outDirection, x, y, inverseViewProjection, viewport, 1, 0.5);
}

/** Alias for {@link screenRayNO}, as `mat4.perspective` is `perspectiveNO`. */
export const screenRay = screenRayNO;

function rayWith(
  outOrigin: vec3,
  outDirection: vec3,
  wx: number,
  wy: number,
  m: ReadonlyMat4,
  viewport: ReadonlyVec4,
  zNear: number,
  zMid: number,
): boolean {
  const x = ((wx - viewport[0]) / viewport[2]) * 2 - 1;
  const y = ((wy - viewport[1]) / viewport[3]) * 2 - 1;
  // x and y terms shared by both homogeneous points
  const bx = m[0] * x + m[4] * y + m[12];
  const by = m[1] * x + m[5] * y + m[13];
  const bz = m[2] * x + m[6] * y + m[14];
  const bw = m[3] * x + m[7] * y + m[15];
  const nx = bx + m[8] * zNear;
  const ny = by + m[9] * zNear;
  const nz = bz + m[10] * zNear;
  const nw = bw + m[11] * zNear;
  const fx = bx + m[8] * zMid;
  const fy = by + m[9] * zMid;
  const fz = bz + m[10] * zMid;
  const fw = bw + m[11] * zMid;
  if (nw === 0 || fw === 0 || !Number.isFinite(nw * fw)) return false;
  let dx = fx * nw - nx * fw;
  let dy = fy * nw - ny * fw;
  let dz = fz * nw - nz * fw;
  // scale before squaring, so that neither huge nor tiny direction over- or underflows
  const s = Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz));
  if (!(s > 0 && s < Number.POSITIVE_INFINITY)) return false;
  dx /= s;
  dy /= s;
  dz /= s;
  // the sign of P₀.w · P₁.w makes the difference point from near to far
  const sign = fw < 0 !== nw < 0 ? -1 : 1;
  const len = sign * Math.sqrt(dx * dx + dy * dy + dz * dz);
  const ox = nx / nw;
  const oy = ny / nw;
  const oz = nz / nw;
  outOrigin[0] = ox;
  outOrigin[1] = oy;
  outOrigin[2] = oz;
  outDirection[0] = dx / len;
  outDirection[1] = dy / len;
  outDirection[2] = dz / len;
  return true;
}
