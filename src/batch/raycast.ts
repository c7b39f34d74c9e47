/**
 * Ray casting against an indexed triangle mesh (glmx/batch): the nearest hit of one ray among
 * all triangles, no BVH, with the watertight test of `geometry.rayTriangle` (Woop, Benthin and
 * Wald 2013, its error-free fallback and its tie-break, so a ray through a shared edge or
 * vertex hits exactly one triangle): the same code (src/watertight.ts), also glmx/bvh's. The ray's shear is applied to each vertex once per call
 * (a scratch array of 3 floats per vertex), so each triangle costs three edge functions and a
 * depth: the per-vertex work is shared by the ~6 triangles around a vertex.
 *
 * Backends (src/batch.ts): js in float64 on the float32 positions; wasm (raycast.wat) in
 * float32, four triangles per f32x4: the ray (origin, shear) rounded to float32, each vertex
 * sheared once in float32, the edge functions in float32 and, where one is 0, recomputed
 * exactly from the same float32 values (then the same tie-break). Each edge function is
 * computed from the same values by every triangle of the edge and exactly negated, so the
 * wasm path is watertight too. t and the weights agree with js's within
 * {@link RAYCAST_WASM_MAX_ULPS}; the triangle is the same except for rays within float32
 * rounding of an edge or of an equally near triangle. The wasm path copies the positions and
 * indices into its memory on every call; `"auto"` takes it from 128 triangles on.
 * @module
 */
import type { ReadonlyVec3, vec4 } from "../types.js";
import { hitWeights, ray, shearedHit, shearRay } from "../watertight.js";
import { put, scratchMemory, span, useWasmFrom } from "./backend.js";
import { meshVertexCount, triangleCount } from "./counts.js";

/**
 * How far the wasm backend's t and weights may be from the js backend's when both hit the same
 * triangle, in float32 ulps (2⁻²⁴) of the ray's scale: with L = ‖origin‖∞ + ‖positions‖∞ and
 * cos the cosine between the ray and the triangle's normal, |Δt| ≤ this · 2⁻²⁴ · L / (‖direction‖∞
 * cos), and each weight's |Δ| ≤ this · 2⁻²⁴ · L / (h cos), h the triangle's least height
 * (test/batch-raycast.test.ts measures up to 2.1 and 0.9 on 6200 rays).
 */
export const RAYCAST_WASM_MAX_ULPS = 8;

/** Triangle vertex indices: 2 or 4 bytes each. */
export type TriangleIndices = Uint16Array | Uint32Array;

let sheared: Float64Array | null = null;

/**
 * The nearest hit of the ray `origin + t · direction` (t ≥ 0) on an indexed triangle mesh:
 * writes `[t, u, v, w]` into `outHit` (u, v, w the barycentric weights of the triangle's three
 * vertices, in index order) and returns the triangle's number (its first index is at
 * `3 × triangle`), or returns −1 and writes nothing when no triangle is hit. Both facings are
 * hit. The same hits, t and weights as `geometry.rayTriangle` on each triangle, the nearest
 * taken (the lowest triangle number among equal t).
 *
 * Degenerate input: a zero or NaN direction gives −1; degenerate triangles are never hit;
 * an index past the positions' end (or NaN positions) makes that triangle miss.
 * @param outHit receives `[t, u, v, w]`
 * @param origin the ray origin
 * @param direction the ray direction (need not be unit; t is in its units)
 * @param positions packed vertex positions `[x0, y0, z0, x1, …]`
 * @param indices three vertex indices per triangle
 * @param count how many triangles (default: all whole triangles in `indices`)
 * @returns the hit triangle's number, or −1
 */
export function raycastMesh(
  outHit: vec4,
  origin: ReadonlyVec3,
  direction: ReadonlyVec3,
  positions: Float32Array,
  indices: TriangleIndices,
  count?: number,
): number {
  const nt = triangleCount(indices, count);
  if (!(nt > 0)) return -1;
  if (!shearRay(origin[0], origin[1], origin[2], direction[0], direction[1], direction[2])) return -1;
  const kx = ray[0]! | 0;
  const ky = ray[1]! | 0;
  const kz = ray[2]! | 0;
  const sx = ray[3]!;
  const sy = ray[4]!;
  const sz = ray[5]!;
  const ox = ray[6]!;
  const oy = ray[7]!;
  const oz = ray[8]!;
  const dkz = ray[9]!;
  if (useWasmFrom(nt, RAYCAST_AUTO_MIN))
    return wasmRaycast(outHit, positions, indices, nt, kx, ky, kz, ox, oy, oz, sx, sy, dkz);
  // each vertex sheared once: (x − sx·z, y − sy·z, z) relative to the origin
  const nv = meshVertexCount(positions);
  if (sheared === null || sheared.length < 3 * nv) sheared = new Float64Array(Math.max(3 * nv, 3072));
  shearVertices(sheared, positions, nv, kx, ky, kz, ox, oy, oz, sx, sy);
  return nearestSheared(outHit, sheared, indices, nt, nv, sz);
}

// The two loops are functions of their own: V8 then optimizes each whole, where one function
// with both, entered once with a long loop, kept leaving its on-stack-replaced code.
function shearVertices(
  S: Float64Array,
  positions: Float32Array,
  nv: number,
  kx: number,
  ky: number,
  kz: number,
  ox: number,
  oy: number,
  oz: number,
  sx: number,
  sy: number,
): void {
  for (let i = 0; i < nv; i++) {
    const z = positions[3 * i + kz]! - oz;
    S[3 * i] = positions[3 * i + kx]! - ox - sx * z;
    S[3 * i + 1] = positions[3 * i + ky]! - oy - sy * z;
    S[3 * i + 2] = z;
  }
}

/** The nearest of the triangles over sheared vertices `S` (the lowest number among equal t). */
function nearestSheared(
  outHit: vec4,
  S: Float64Array,
  indices: TriangleIndices,
  nt: number,
  nv: number,
  sz: number,
): number {
  let best = -1;
  let bestT = Number.POSITIVE_INFINITY;
  let bu = 0;
  let bv = 0;
  let bw = 0;
  for (let tri = 0; tri < nt; tri++) {
    const ia = indices[3 * tri]!;
    const ib = indices[3 * tri + 1]!;
    const ic = indices[3 * tri + 2]!;
    if (ia >= nv || ib >= nv || ic >= nv) continue;
    const t = shearedHit(
      S[3 * ia]!,
      S[3 * ia + 1]!,
      S[3 * ia + 2]!,
      S[3 * ib]!,
      S[3 * ib + 1]!,
      S[3 * ib + 2]!,
      S[3 * ic]!,
      S[3 * ic + 1]!,
      S[3 * ic + 2]!,
      sz,
    );
    if (t >= 0 && t < bestT) {
      bestT = t;
      best = tri;
      bu = hitWeights[0]!;
      bv = hitWeights[1]!;
      bw = hitWeights[2]!;
    }
  }
  if (best >= 0) {
    outHit[0] = bestT;
    outHit[1] = bu;
    outHit[2] = bv;
    outHit[3] = bw;
  }
  return best;
}

/**
 * Below this many triangles, `"auto"` takes the js backend: the wasm call's fixed cost (views,
 * copies, the shear pass) outweighs its speed (measured crossover on the bench's machine: between
 * 80 triangles, js 1.3 µs / wasm 1.4 µs, and 168, js 1.8 / wasm 1.2).
 */
const RAYCAST_AUTO_MIN = 128;

/** The wasm kernels of raycast.wat. */
interface RaycastKernels {
  shearVertices(src: number, dst: number, n: number, ray: number): void;
  raycast(sheared: number, indices: number, groups: number, nv: number, sz: number, best: number): void;
}

/** Byte addresses in the scratch memory: the ray, the nearest hits (see raycast.wat), the positions. */
const RAY = 0;
const BEST = 64;
const POSITIONS = 256;

function wasmRaycast(
  outHit: vec4,
  positions: Float32Array,
  indices: TriangleIndices,
  nt: number,
  kx: number,
  ky: number,
  kz: number,
  ox: number,
  oy: number,
  oz: number,
  sx: number,
  sy: number,
  dkz: number,
): number {
  const nv = meshVertexCount(positions);
  const groups = Math.ceil(nt / 4);
  // positions (12 bytes a vertex, and 16 read past the last), sheared (16 bytes, one spare), indices
  const shearAt = POSITIONS + Math.ceil((12 * nv + 16) / 16) * 16;
  const indexAt = shearAt + 16 * (nv + 1);
  const [k, buffer] = scratchMemory(indexAt + 48 * groups + 64);
  const kernels = k as unknown as RaycastKernels;
  const mask = new Uint8Array(buffer, RAY, 16);
  for (let b = 0; b < 4; b++) {
    mask[b] = 4 * kx + b;
    mask[4 + b] = 4 * ky + b;
    mask[8 + b] = 4 * kz + b;
    mask[12 + b] = 0x80;
  }
  new Float32Array(buffer, RAY + 16, 8).set([ox, oy, oz, 0, sx, sy, 0, 0]);
  new Float32Array(buffer, BEST, 4).fill(Number.POSITIVE_INFINITY);
  new Int32Array(buffer, BEST + 16, 4).fill(-1);
  new Float64Array(buffer, BEST + 96, 1)[0] = Number.POSITIVE_INFINITY;
  new Int32Array(buffer, BEST + 104, 1)[0] = -1;
  put(new Float32Array(buffer, POSITIONS, 3 * nv + 4), span(positions, 0, 3 * nv), 0);
  const sheared = new Float32Array(buffer, shearAt, 4 * (nv + 1));
  // the spare vertex, read for indices past the last: NaN, so that their triangles miss
  sheared.fill(Number.NaN, 4 * nv);
  const idx = new Uint32Array(buffer, indexAt, 12 * groups);
  put(idx, span(indices, 0, 3 * nt), 0);
  // the last group's missing triangles: indices past the vertices, so they miss
  idx.fill(0xffffffff, 3 * nt);
  kernels.shearVertices(POSITIONS, shearAt, nv, RAY);
  // t in units of |dkz| (the kernel's 1 / dkz is its sign), so that no direction over- or
  // underflows float32; divided out below
  kernels.raycast(shearAt, indexAt, groups, nv, dkz > 0 ? 1 : -1, BEST);
  // the nearest of the four lanes and the exact slot (equal t: the lower triangle)
  const lanes = new Float32Array(buffer, BEST, 4);
  const tris = new Int32Array(buffer, BEST + 16, 4);
  const exact = new Float64Array(buffer, BEST + 96, 6);
  let tri = new Int32Array(buffer, BEST + 104, 1)[0]!;
  let t = exact[0]!;
  let fromLanes = false;
  for (let l = 0; l < 4; l++) {
    const lt = lanes[l]!;
    const ltri = tris[l]!;
    if (ltri >= 0 && (tri < 0 || lt < t || (lt === t && ltri < tri))) {
      t = lt;
      tri = ltri;
      fromLanes = true;
    }
  }
  if (tri < 0) return -1;
  let u = exact[2]!;
  let v = exact[3]!;
  let w = exact[4]!;
  if (fromLanes) {
    // the weights from the triangle's sheared float32 vertices (float64: each product exact)
    const a = 4 * idx[3 * tri]!;
    const b = 4 * idx[3 * tri + 1]!;
    const c = 4 * idx[3 * tri + 2]!;
    u = sheared[c]! * sheared[b + 1]! - sheared[c + 1]! * sheared[b]!;
    v = sheared[a]! * sheared[c + 1]! - sheared[a + 1]! * sheared[c]!;
    w = sheared[b]! * sheared[a + 1]! - sheared[b + 1]! * sheared[a]!;
  }
  const det = u + v + w;
  outHit[0] = t / Math.abs(dkz);
  outHit[1] = u / det;
  outHit[2] = v / det;
  outHit[3] = w / det;
  return tri;
}
