/**
 * Intersections, planes and bounds for picking and visibility (`glmx/geometry`, also `geometry`
 * from the root; docs/picking.md). Plain functions over gl-matrix-style arrays, computing in
 * float64 and rounding once on store.
 *
 * Shapes:
 * - a ray is an origin and a direction (vec3s; the direction need not be unit, `t` is in its
 *   units: the hit is `origin + t · direction`), as `vec3.screenRay*` writes them;
 * - a plane is `[a, b, c, d]`, the points with `a·x + b·y + c·z + d = 0`, its inner side `≥ 0`,
 *   as `mat4.getFrustumPlanes*` writes them;
 * - a sphere is `[x, y, z, r]`;
 * - an axis-aligned box (AABB) is `[minX, minY, minZ, maxX, maxY, maxZ]`; the empty box is
 *   `[+∞, +∞, +∞, −∞, −∞, −∞]` (what {@link aabbFromPoints} gives for no points);
 * - points are packed in a flat array, `[x0, y0, z0, x1, …]`.
 *
 * The ray queries return the hit distance `t ≥ 0`, or `null` for no hit.
 * @module geometry
 */

import { slabEntry } from "./box-tests.js";
import { pointCount } from "./internal.js";
import type { IndexedCollection, Out, ReadonlyMat4, ReadonlyVec3, ReadonlyVec4, vec3, vec4 } from "./types.js";
import { hitWeights, ray, shearedHit, shearRay } from "./watertight.js";

/**
 * The distance along the ray to the plane: the `t ≥ 0` with `origin + t · direction` on it.
 * Either side of the plane is hit (it is not culled by facing).
 *
 * Degenerate input: a ray parallel to the plane (`n · direction` = 0, also a ray lying in it)
 * or a plane behind the origin gives `null`; a zero normal gives `null`; NaN gives `null`.
 * @param origin the ray origin
 * @param direction the ray direction
 * @param plane `[a, b, c, d]` (need not be normalized)
 * @returns t, or null
 */
export function rayPlane(origin: ReadonlyVec3, direction: ReadonlyVec3, plane: ReadonlyVec4): number | null {
  const a = plane[0];
  const b = plane[1];
  const c = plane[2];
  const denom = a * direction[0] + b * direction[1] + c * direction[2];
  if (denom === 0) return null;
  const t = -(a * origin[0] + b * origin[1] + c * origin[2] + plane[3]) / denom;
  // + 0 turns −0 into 0
  return t >= 0 ? t + 0 : null;
}

/**
 * The distance along the ray to the sphere's surface: the nearest `t ≥ 0` (from inside the
 * sphere, the exit point, as three.js's `Ray.intersectSphere`). Computed from the closest
 * approach to the centre (Ray Tracing Gems, ch. 7), which keeps a far sphere accurate.
 *
 * Degenerate input: a zero direction, a negative radius, or NaN gives `null`; a radius of 0 is
 * hit only by a ray through the centre.
 * @param origin the ray origin
 * @param direction the ray direction
 * @param sphere `[x, y, z, r]`
 * @returns t, or null
 */
export function raySphere(origin: ReadonlyVec3, direction: ReadonlyVec3, sphere: ReadonlyVec4): number | null {
  const dx = direction[0];
  const dy = direction[1];
  const dz = direction[2];
  const r = sphere[3];
  const a = dx * dx + dy * dy + dz * dz;
  if (!(a > 0) || !(r >= 0)) return null;
  const ox = origin[0] - sphere[0];
  const oy = origin[1] - sphere[1];
  const oz = origin[2] - sphere[2];
  const tm = -(ox * dx + oy * dy + oz * dz) / a;
  // the centre's offset from the closest point of the line
  const lx = ox + tm * dx;
  const ly = oy + tm * dy;
  const lz = oz + tm * dz;
  const h2 = r * r - (lx * lx + ly * ly + lz * lz);
  if (!(h2 >= 0)) return null;
  const h = Math.sqrt(h2 / a);
  const t1 = tm + h;
  if (t1 < 0) return null;
  const t0 = tm - h;
  return t0 >= 0 ? t0 : t1;
}

/**
 * The distance along the ray to the box (slab test): the entry `t`, or 0 when the origin is
 * inside the box (or on it). Exact for zero direction components: that axis's slab is then
 * all of `t` if the origin is within it (bounds included) and nothing otherwise, with no
 * division by zero and no NaN from `0 · ∞`.
 *
 * Degenerate input: the empty box (a min above its max) and NaN give `null`; a zero
 * direction gives 0 for an origin in the box and `null` otherwise.
 * @param origin the ray origin
 * @param direction the ray direction
 * @param aabb `[minX, minY, minZ, maxX, maxY, maxZ]`
 * @returns t, or null
 */
export function rayAABB(origin: ReadonlyVec3, direction: ReadonlyVec3, aabb: IndexedCollection): number | null {
  // the slab test of bvh.raycastBoxes too (src/box-tests.ts)
  const t = slabEntry(
    origin[0],
    origin[1],
    origin[2],
    direction[0],
    direction[1],
    direction[2],
    aabb[0] as number,
    aabb[1] as number,
    aabb[2] as number,
    aabb[3] as number,
    aabb[4] as number,
    aabb[5] as number,
  );
  return t < 0 ? null : t;
}

/**
 * Watertight ray–triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
 * Intersection", JCGT 2(1), 2013): the ray is sheared onto its major axis, so that an edge
 * shared by two triangles gives both the same edge function (exactly negated), and an edge
 * function whose float64 sign is not certain (by Shewchuk's error bound) is recomputed exactly
 * (error-free products), so every sign is exact for the sheared vertices. A ray through a
 * shared edge or vertex is given to exactly one of the triangles by a fixed infinitesimal
 * offset of the ray (a tie-break), so a ray crossing a closed mesh hits it once per
 * crossing: never a crack, and never twice at an edge. Both facings are hit. The code is
 * batch.raycastMesh's and glmx/bvh's (src/watertight.ts): the same t and weights.
 *
 * Degenerate input: a zero direction, a degenerate triangle (collinear or coincident
 * vertices, as seen along the ray), a ray in the triangle's plane, a hit behind the origin,
 * NaN, or an infinite coordinate that leaves no finite distance gives `null`, and
 * `outBarycentric` is not written.
 * @param outBarycentric receives the hit's weights `[u, v, w]` of `a`, `b`, `c` (u + v + w = 1)
 * @param origin the ray origin
 * @param direction the ray direction
 * @param a the first vertex
 * @param b the second vertex
 * @param c the third vertex
 * @returns t, or null
 */
export function rayTriangle(
  outBarycentric: vec3,
  origin: ReadonlyVec3,
  direction: ReadonlyVec3,
  a: ReadonlyVec3,
  b: ReadonlyVec3,
  c: ReadonlyVec3,
): number | null {
  if (!shearRay(origin[0], origin[1], origin[2], direction[0], direction[1], direction[2])) return null;
  const kx = ray[0]! | 0;
  const ky = ray[1]! | 0;
  const kz = ray[2]! | 0;
  const sx = ray[3]!;
  const sy = ray[4]!;
  const ox = ray[6]!;
  const oy = ray[7]!;
  const oz = ray[8]!;
  // each vertex sheared as batch.raycastMesh and glmx/bvh shear it (src/watertight.ts)
  const az = (a[kz] as number) - oz;
  const bz = (b[kz] as number) - oz;
  const cz = (c[kz] as number) - oz;
  const t = shearedHit(
    (a[kx] as number) - ox - sx * az,
    (a[ky] as number) - oy - sy * az,
    az,
    (b[kx] as number) - ox - sx * bz,
    (b[ky] as number) - oy - sy * bz,
    bz,
    (c[kx] as number) - ox - sx * cz,
    (c[ky] as number) - oy - sy * cz,
    cz,
    ray[5]!,
  );
  if (t < 0) return null;
  outBarycentric[0] = hitWeights[0]!;
  outBarycentric[1] = hitWeights[1]!;
  outBarycentric[2] = hitWeights[2]!;
  return t;
}

/**
 * The plane through three points, facing so that they run counter-clockwise seen from its
 * inner (positive) side: normal `(b − a) × (c − a)`, normalized, and `d = −n · a`.
 *
 * Degenerate input: collinear or coincident points (a zero normal) give `null` and write
 * nothing. NaN gives NaN.
 * @param out the receiving plane `[a, b, c, d]`
 * @param a the first point
 * @param b the second point
 * @param c the third point
 * @returns out, or null for collinear points
 */
export function planeFromPoints<T extends vec4>(
  out: T,
  a: ReadonlyVec3,
  b: ReadonlyVec3,
  c: ReadonlyVec3,
): Out<T, vec4> | null {
  const ax = a[0];
  const ay = a[1];
  const az = a[2];
  const ux = b[0] - ax;
  const uy = b[1] - ay;
  const uz = b[2] - az;
  const vx = c[0] - ax;
  const vy = c[1] - ay;
  const vz = c[2] - az;
  const nx = uy * vz - uz * vy;
  const ny = uz * vx - ux * vz;
  const nz = ux * vy - uy * vx;
  const len = Math.hypot(nx, ny, nz);
  if (len === 0) return null;
  const x = nx / len;
  const y = ny / len;
  const z = nz / len;
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = -(x * ax + y * ay + z * az);
  return out as Out<T, vec4>;
}

/**
 * The plane `plane` moved by the matrix `m`: as a row vector times `m⁻¹` (the transpose of
 * the inverse transpose, the lecture's rule for normals), so that `m · p` is on the new plane
 * exactly when `p` is on the old one, and then normalized (unit normal, same side inside).
 * Right for any invertible `m`, projective too.
 *
 * Degenerate input: a singular `m` (or NaN) gives `null` and writes nothing; a result with a
 * zero normal is written `[0, 0, 0, ±1]` as `getFrustumPlanes*` writes one.
 * @param out the receiving plane
 * @param plane the plane `[a, b, c, d]`
 * @param m the transform
 * @returns out, or null if `m` is singular
 */
export function transformPlane<T extends vec4>(out: T, plane: ReadonlyVec4, m: ReadonlyMat4): Out<T, vec4> | null {
  const inv = inverseMatrix(m);
  if (inv === null) return null;
  const p0 = plane[0];
  const p1 = plane[1];
  const p2 = plane[2];
  const p3 = plane[3];
  // row vector p times inv: column j of inv is inv[4j .. 4j + 3]
  const a = p0 * inv[0]! + p1 * inv[1]! + p2 * inv[2]! + p3 * inv[3]!;
  const b = p0 * inv[4]! + p1 * inv[5]! + p2 * inv[6]! + p3 * inv[7]!;
  const c = p0 * inv[8]! + p1 * inv[9]! + p2 * inv[10]! + p3 * inv[11]!;
  const d = p0 * inv[12]! + p1 * inv[13]! + p2 * inv[14]! + p3 * inv[15]!;
  const len = Math.hypot(a, b, c);
  if (len === 0) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    out[3] = d < 0 ? -1 : 1;
  } else {
    out[0] = a / len;
    out[1] = b / len;
    out[2] = c / len;
    out[3] = d / len;
  }
  return out as Out<T, vec4>;
}

/**
 * The inverse of a 4×4 matrix in float64 (gl-matrix's cofactor formula), or null if singular.
 * Not `mat4.invert`: that also inverts an infinite determinant (to zeros and NaN), where
 * `transformPlane` gives null.
 */
function inverseMatrix(m: ReadonlyMat4): Float64Array | null {
  const a00 = m[0];
  const a01 = m[1];
  const a02 = m[2];
  const a03 = m[3];
  const a10 = m[4];
  const a11 = m[5];
  const a12 = m[6];
  const a13 = m[7];
  const a20 = m[8];
  const a21 = m[9];
  const a22 = m[10];
  const a23 = m[11];
  const a30 = m[12];
  const a31 = m[13];
  const a32 = m[14];
  const a33 = m[15];
  const b00 = a00 * a11 - a01 * a10;
  const b01 = a00 * a12 - a02 * a10;
  const b02 = a00 * a13 - a03 * a10;
  const b03 = a01 * a12 - a02 * a11;
  const b04 = a01 * a13 - a03 * a11;
  const b05 = a02 * a13 - a03 * a12;
  const b06 = a20 * a31 - a21 * a30;
  const b07 = a20 * a32 - a22 * a30;
  const b08 = a20 * a33 - a23 * a30;
  const b09 = a21 * a32 - a22 * a31;
  const b10 = a21 * a33 - a23 * a31;
  const b11 = a22 * a33 - a23 * a32;
  const det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (!det || !Number.isFinite(det)) return null;
  const id = 1 / det;
  const o = new Float64Array(16);
  o[0] = (a11 * b11 - a12 * b10 + a13 * b09) * id;
  o[1] = (a02 * b10 - a01 * b11 - a03 * b09) * id;
  o[2] = (a31 * b05 - a32 * b04 + a33 * b03) * id;
  o[3] = (a22 * b04 - a21 * b05 - a23 * b03) * id;
  o[4] = (a12 * b08 - a10 * b11 - a13 * b07) * id;
  o[5] = (a00 * b11 - a02 * b08 + a03 * b07) * id;
  o[6] = (a32 * b02 - a30 * b05 - a33 * b01) * id;
  o[7] = (a20 * b05 - a22 * b02 + a23 * b01) * id;
  o[8] = (a10 * b10 - a11 * b08 + a13 * b06) * id;
  o[9] = (a01 * b08 - a00 * b10 - a03 * b06) * id;
  o[10] = (a30 * b04 - a31 * b02 + a33 * b00) * id;
  o[11] = (a21 * b02 - a20 * b04 - a23 * b00) * id;
  o[12] = (a11 * b07 - a10 * b09 - a12 * b06) * id;
  o[13] = (a00 * b09 - a01 * b07 + a02 * b06) * id;
  o[14] = (a31 * b01 - a30 * b03 - a32 * b00) * id;
  o[15] = (a20 * b03 - a21 * b01 + a22 * b00) * id;
  return o;
}

/**
 * The smallest AABB of packed points `[x0, y0, z0, x1, …]`.
 *
 * Degenerate input: no points give the empty box `[+∞, +∞, +∞, −∞, −∞, −∞]`; NaN coordinates
 * are skipped (each comparison with NaN fails), ±Infinity counts as a coordinate.
 * @param out the receiving box `[minX, minY, minZ, maxX, maxY, maxZ]`
 * @param points packed xyz
 * @param count how many points (default: all whole points)
 * @returns out
 */
export function aabbFromPoints<T extends IndexedCollection>(
  out: T,
  points: ArrayLike<number>,
  count?: number,
): Out<T, IndexedCollection> {
  const n = pointCount(points, count);
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = x0;
  let z0 = x0;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = x1;
  let z1 = x1;
  for (let i = 0; i < 3 * n; i += 3) {
    const x = points[i] as number;
    const y = points[i + 1] as number;
    const z = points[i + 2] as number;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
    if (z < z0) z0 = z;
    if (z > z1) z1 = z;
  }
  out[0] = x0;
  out[1] = y0;
  out[2] = z0;
  out[3] = x1;
  out[4] = y1;
  out[5] = z1;
  return out as Out<T, IndexedCollection>;
}

/**
 * The AABB of the box `aabb` moved by the affine matrix `m` (Arvo, "Transforming
 * Axis-Aligned Bounding Boxes", Graphics Gems, 1990): the new centre is `m · centre`, the
 * new half-extent along axis i is `Σⱼ |m_ij| · extentⱼ`. The result contains the moved box's
 * eight corners and is the smallest AABB that does. The same box as three.js's
 * `Box3.applyMatrix4` (which moves the eight corners), with 3 products instead of 8.
 *
 * Degenerate input: the last row of `m` is ignored (for a projective matrix move the corners
 * with `vec3.transformMat4` instead); the empty box stays empty; NaN gives NaN.
 * @param out the receiving box (may be `aabb`)
 * @param aabb `[minX, minY, minZ, maxX, maxY, maxZ]`
 * @param m an affine transform
 * @returns out
 */
export function transformAABB<T extends IndexedCollection>(
  out: T,
  aabb: IndexedCollection,
  m: ReadonlyMat4,
): Out<T, IndexedCollection> {
  const lx = aabb[0] as number;
  const ly = aabb[1] as number;
  const lz = aabb[2] as number;
  const hx = aabb[3] as number;
  const hy = aabb[4] as number;
  const hz = aabb[5] as number;
  if (lx > hx || ly > hy || lz > hz) {
    out[0] = Number.POSITIVE_INFINITY;
    out[1] = Number.POSITIVE_INFINITY;
    out[2] = Number.POSITIVE_INFINITY;
    out[3] = Number.NEGATIVE_INFINITY;
    out[4] = Number.NEGATIVE_INFINITY;
    out[5] = Number.NEGATIVE_INFINITY;
    return out as Out<T, IndexedCollection>;
  }
  const cx = (lx + hx) * 0.5;
  const cy = (ly + hy) * 0.5;
  const cz = (lz + hz) * 0.5;
  const ex = (hx - lx) * 0.5;
  const ey = (hy - ly) * 0.5;
  const ez = (hz - lz) * 0.5;
  for (let i = 0; i < 3; i++) {
    const m0 = m[i] as number;
    const m1 = m[4 + i] as number;
    const m2 = m[8 + i] as number;
    const c = m0 * cx + m1 * cy + m2 * cz + (m[12 + i] as number);
    const e = Math.abs(m0) * ex + Math.abs(m1) * ey + Math.abs(m2) * ez;
    out[i] = c - e;
    out[i + 3] = c + e;
  }
  return out as Out<T, IndexedCollection>;
}

/**
 * A bounding sphere of packed points: centred on their AABB's centre, with the largest
 * distance to a point as the radius (as three.js's `Sphere.setFromPoints`). It contains every
 * point; it is not the smallest sphere, but its radius is at most √3 times the smallest's.
 *
 * Degenerate input: no points give `[0, 0, 0, −1]` (an empty sphere, as three.js's
 * `Sphere.makeEmpty`); NaN coordinates are skipped for the centre and ignored for the radius.
 * @param out the receiving sphere `[x, y, z, r]`
 * @param points packed xyz
 * @param count how many points (default: all whole points)
 * @returns out
 */
export function boundingSphereFromPoints<T extends vec4>(
  out: T,
  points: ArrayLike<number>,
  count?: number,
): Out<T, vec4> {
  const n = pointCount(points, count);
  const box = aabbFromPoints(new Float64Array(6), points, n);
  if (n === 0 || !(box[0]! <= box[3]!)) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    out[3] = -1;
    return out as Out<T, vec4>;
  }
  const cx = (box[0]! + box[3]!) * 0.5;
  const cy = (box[1]! + box[4]!) * 0.5;
  const cz = (box[2]! + box[5]!) * 0.5;
  out[0] = cx;
  out[1] = cy;
  out[2] = cz;
  // the radius from the centre as stored (rounded, in a Float32Array)
  const sx = out[0] as number;
  const sy = out[1] as number;
  const sz = out[2] as number;
  let r2 = 0;
  for (let i = 0; i < 3 * n; i += 3) {
    const x = (points[i] as number) - sx;
    const y = (points[i + 1] as number) - sy;
    const z = (points[i + 2] as number) - sz;
    const d = x * x + y * y + z * z;
    if (d > r2) r2 = d;
  }
  const r = Math.sqrt(r2);
  out[3] = r;
  // a Float32Array rounds to nearest: round up instead, so the sphere still holds the farthest point
  if ((out[3] as number) < r) out[3] = r * (1 + 2 ** -23);
  return out as Out<T, vec4>;
}
