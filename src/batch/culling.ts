/**
 * Frustum culling kernels of glmx/batch: many bounding spheres `[x, y, z, r]` or boxes
 * `[cx, cy, cz, ex, ey, ez]` (centre and half-extent) in a flat Float32Array against the six
 * planes `mat4.getFrustumPlanesNO/ZO` writes, into a Uint8Array of 1 (may be visible) / 0
 * (wholly outside some plane), or a compacted Uint32Array of the visible indices; each returns
 * the number visible. Spheres are tested by their centre's signed distance against −r, boxes
 * by the plane's positive vertex (the corner furthest along its normal), as Frostbite's
 * "Culling the Battlefield" (GDC 2011).
 *
 * Conservative, to the last bit: an object is culled only if the exact distance (real
 * arithmetic on the inputs) of its sphere or of its box's positive vertex is below 0 for some
 * plane, so a visible object is never dropped. Each backend widens its test by a bound on its
 * own rounding, {@link CULL_WASM_SLACK} or {@link CULL_JS_SLACK} times the terms' magnitudes,
 * and so keeps, besides the usual plane test's false positives near the frustum's corners, the
 * objects within that band outside a plane. Non-finite values keep the object.
 *
 * Backends (src/batch.ts): js computes in float64 on the inputs; wasm (culling.wat) in float32,
 * four objects at a time in SoA, with relaxed SIMD's multiply-add where the engine has it
 * (backend.ts, `usesRelaxedSimd`; fused or not, the bound holds) and plain SIMD elsewhere. Where
 * the objects and `outVisible` are views of one `allocateGroup` memory, wasm reads and writes
 * them in place, and the planes too where they are a Float32Array there (otherwise their 24
 * numbers are copied into the memory's parameter bytes); otherwise it copies the objects into
 * its memory in chunks (16 bytes a sphere, 24 a box) and the bytes back.
 * @module
 */
import { boxVisible, cullSlack, planeScales } from "../box-tests.js";
import { memoryOf, PARAMETERS, put, relaxedKernels, scratchMemory, span, store, useWasm } from "./backend.js";
import { objectCount, worldObjectCount } from "./counts.js";

/**
 * The wasm backend's widening, relative: it culls only below −w, where for spheres w =
 * CULL_WASM_SLACK · (|r| + D + N · max(|x|, |y|, |z|)) and for boxes w = CULL_WASM_SLACK · (D + N
 * · (max(|cx|, |cy|, |cz|) + max(|ex|, |ey|, |ez|))), N the largest |a| + |b| + |c| and D the
 * largest |d| among the planes (rounded to float32), plus 2⁻¹⁴⁶: more than float32's rounding
 * of the distance (at most 7 roundings per term, fused or not; culling.wat derives it), so an
 * object culled is outside the planes' float32 values exactly.
 */
export const CULL_WASM_SLACK = 2 ** -20;

export { CULL_JS_SLACK } from "../box-tests.js";

/**
 * The culling kernels of the module (culling.wat): the planes' 24 floats at `planes`, for boxes
 * their |a|, |b|, |c| at `absPlanes`, then 4 N and 4 D + 2⁻¹²⁴ of the bound.
 */
interface CullKernels {
  cullSpheres(src: number, out: number, n: number, planes: number, n4: number, d4: number): number;
  cullBoxes(src: number, out: number, n: number, planes: number, absPlanes: number, n4: number, d4: number): number;
}

/** Objects per chunk of the copying path: 8192 spheres (128 KiB) or boxes (192 KiB). */
const CULL_CHUNK = 8192;
/** Byte addresses in a memory's parameter bytes: the planes as float32 (unless resident there), their |a|, |b|, |c|. */
const PLANES = PARAMETERS;
const ABS_PLANES = PARAMETERS + 96;
/** Byte address of the objects in the copying memory (the flags after them, three objects' room between). */
const OBJECTS = 256;

/**
 * One kernel call on the memory of `buffer`: the planes read in place where they are a
 * Float32Array there (resident), else copied as float32 into its parameter bytes; for boxes
 * their |a|, |b|, |c| written beside them.
 */
function call(
  k: CullKernels,
  boxes: boolean,
  buffer: ArrayBufferLike,
  resident: boolean,
  src: number,
  out: number,
  n: number,
  planes: ArrayLike<number>,
): number {
  let p: Float32Array;
  if (resident && planes instanceof Float32Array && planes.buffer === buffer && planes.length >= 24) p = planes;
  else {
    p = new Float32Array(buffer, PLANES, 24);
    for (let i = 0; i < 24; i++) p[i] = planes[i] as number;
  }
  const [N, D] = planeScales(p);
  const n4 = 4 * N;
  const d4 = 4 * D + 2 ** -124;
  if (!boxes) return k.cullSpheres(src, out, n, p.byteOffset, n4, d4);
  const abs = new Float32Array(buffer, ABS_PLANES, 18);
  for (let j = 0; j < 6; j++) for (let c = 0; c < 3; c++) abs[3 * j + c] = Math.abs(p[4 * j + c]!);
  return k.cullBoxes(src, out, n, p.byteOffset, ABS_PLANES, n4, d4);
}

function runWasm(boxes: boolean, out: Uint8Array, src: Float32Array, planes: ArrayLike<number>, n: number): number {
  const width = boxes ? 6 : 4;
  // in place: the objects and the flags in one allocateGroup memory, the last group's reads
  // (up to three objects past the end) inside it
  const o = memoryOf(src, Float32Array);
  if (
    o !== undefined &&
    memoryOf(out, Uint8Array) === o &&
    src.byteOffset + Math.ceil(n / 4) * 16 * width <= src.buffer.byteLength
  ) {
    const k = relaxedKernels(o.k) as unknown as CullKernels;
    return call(k, boxes, src.buffer, true, src.byteOffset, out.byteOffset, n, planes);
  }
  const per = Math.min(n, CULL_CHUNK);
  const outAt = OBJECTS + (per + 3) * width * 4;
  const [sk, buffer] = scratchMemory(outAt + per + 64);
  const k = relaxedKernels(sk) as unknown as CullKernels;
  const objects = new Float32Array(buffer, OBJECTS, per * width);
  const bytes = new Uint8Array(buffer, outAt, per);
  let visible = 0;
  for (let done = 0; done < n; done += per) {
    const m = Math.min(per, n - done);
    put(objects, span(src, width * done, width * (done + m)), 0);
    visible += call(k, boxes, buffer, false, OBJECTS, outAt, m, planes);
    store(out, m === per ? bytes : bytes.subarray(0, m), done);
  }
  return visible;
}

function jsCullSpheres(out: Uint8Array, s: Float32Array, p: ArrayLike<number>, n: number): number {
  const [N, D] = planeScales(p);
  let visible = 0;
  for (let i = 0; i < n; i++) {
    const x = s[4 * i]!;
    const y = s[4 * i + 1]!;
    const z = s[4 * i + 2]!;
    const radius = s[4 * i + 3]!;
    // the plain test's bound, −r, until a plane culls; then the widened one for this and the
    // later planes (the earlier ones passed the plain test, so they pass it too; a NaN bound
    // keeps the sphere)
    let r = -radius;
    let widened = false;
    let v = 1;
    for (let j = 0; j < 24; j += 4) {
      const dist = (p[j] as number) * x + (p[j + 1] as number) * y + (p[j + 2] as number) * z + (p[j + 3] as number);
      if (dist < r) {
        if (!widened) {
          widened = true;
          r -= cullSlack(Math.abs(radius) + N * (Math.abs(x) + Math.abs(y) + Math.abs(z)) + D);
          if (!(dist < r)) continue;
        }
        v = 0;
        break;
      }
    }
    out[i] = v;
    visible += v;
  }
  return visible;
}

function jsCullBoxes(out: Uint8Array, s: Float32Array, p: ArrayLike<number>, n: number): number {
  const [N, D] = planeScales(p);
  let visible = 0;
  for (let i = 0; i < n; i++) {
    // the test of bvh.cullBoxes' leaves too (src/box-tests.ts)
    const v = boxVisible(
      p,
      63,
      N,
      D,
      s[6 * i]!,
      s[6 * i + 1]!,
      s[6 * i + 2]!,
      s[6 * i + 3]!,
      s[6 * i + 4]!,
      s[6 * i + 5]!,
    );
    out[i] = v;
    visible += v;
  }
  return visible;
}

/**
 * Culls bounding spheres against frustum planes: `outVisible[i]` = 1 where sphere i may be
 * visible (no plane has its centre more than r outside), 0 where it is wholly outside one.
 * `count` defaults to, and is clamped to, the spheres that fit in both arrays; nothing past
 * `outVisible.length` is written.
 *
 * Conservative (see the module): culled only where the exact distance of the centre from some
 * plane is below −r; spheres within the backend's rounding band outside a plane are kept.
 *
 * Degenerate input: a negative radius shrinks the sphere (a point with r = −ε is kept where it
 * is ε inside every plane, to within the band); a plane `[0, 0, 0, 1]` (an infinite far plane)
 * keeps all; NaN or ±Infinity in a sphere keeps it, and non-finite planes keep all.
 * @param outVisible receives 1 or 0 per sphere
 * @param spheres `[x, y, z, r]` per sphere
 * @param planes 24 numbers: six planes `[a, b, c, d]`, inside where `a·x + b·y + c·z + d ≥ 0`
 * @param count how many spheres (default: all that fit)
 * @returns the number visible
 */
export function cullSpheres(
  outVisible: Uint8Array,
  spheres: Float32Array,
  planes: ArrayLike<number>,
  count?: number,
): number {
  const n = objectCount(outVisible.length, spheres, 4, count);
  if (n === 0) return 0;
  return useWasm(n) ? runWasm(false, outVisible, spheres, planes, n) : jsCullSpheres(outVisible, spheres, planes, n);
}

/**
 * Culls axis-aligned boxes `[cx, cy, cz, ex, ey, ez]` (centre and half-extent) against frustum
 * planes by each plane's positive vertex: `outVisible[i]` = 1 where box i may be visible, 0
 * where it is wholly outside one plane. `count` and `outVisible` as in {@link cullSpheres}.
 *
 * Conservative, as {@link cullSpheres}: culled only where the positive vertex is outside some
 * plane exactly.
 *
 * Degenerate input: negative extents count by their absolute value's negation (a smaller
 * box); NaN or ±Infinity in a box keeps it, and non-finite planes keep all.
 * @param outVisible receives 1 or 0 per box
 * @param boxes `[cx, cy, cz, ex, ey, ez]` per box
 * @param planes 24 numbers, as `mat4.getFrustumPlanesNO/ZO` writes
 * @param count how many boxes (default: all that fit)
 * @returns the number visible
 */
export function cullBoxes(
  outVisible: Uint8Array,
  boxes: Float32Array,
  planes: ArrayLike<number>,
  count?: number,
): number {
  const n = objectCount(outVisible.length, boxes, 6, count);
  if (n === 0) return 0;
  return useWasm(n) ? runWasm(true, outVisible, boxes, planes, n) : jsCullBoxes(outVisible, boxes, planes, n);
}

let flags: Uint8Array | null = null;

function compact(outIndices: Uint32Array, visible: Uint8Array, n: number): number {
  let k = 0;
  for (let i = 0; i < n; i++) if (visible[i] === 1) outIndices[k++] = i;
  return k;
}

function scratchFlags(n: number): Uint8Array {
  if (flags === null || flags.length < n) flags = new Uint8Array(Math.max(n, 1024));
  return flags;
}

/**
 * {@link cullSpheres}, with the result as the compacted list of the visible spheres' indices,
 * ascending, in `outIndices[0 .. returned count)` (the rest is not written).
 * @param outIndices receives the visible indices; at most its length spheres are tested
 * @param spheres `[x, y, z, r]` per sphere
 * @param planes 24 numbers, as `mat4.getFrustumPlanesNO/ZO` writes
 * @param count how many spheres (default: all that fit)
 * @returns the number visible
 */
export function cullSpheresToIndices(
  outIndices: Uint32Array,
  spheres: Float32Array,
  planes: ArrayLike<number>,
  count?: number,
): number {
  const n = objectCount(outIndices.length, spheres, 4, count);
  const f = scratchFlags(n);
  cullSpheres(f, spheres, planes, n);
  return compact(outIndices, f, n);
}

/**
 * {@link cullBoxes}, with the result as the compacted list of the visible boxes' indices,
 * ascending, in `outIndices[0 .. returned count)`.
 * @param outIndices receives the visible indices; at most its length boxes are tested
 * @param boxes `[cx, cy, cz, ex, ey, ez]` per box
 * @param planes 24 numbers, as `mat4.getFrustumPlanesNO/ZO` writes
 * @param count how many boxes (default: all that fit)
 * @returns the number visible
 */
export function cullBoxesToIndices(
  outIndices: Uint32Array,
  boxes: Float32Array,
  planes: ArrayLike<number>,
  count?: number,
): number {
  const n = objectCount(outIndices.length, boxes, 6, count);
  const f = scratchFlags(n);
  cullBoxes(f, boxes, planes, n);
  return compact(outIndices, f, n);
}

/**
 * Culls spheres given in their objects' local spaces, each with its own world matrix (16
 * floats per instance in `worldMatrices`, column-major): the centre moves by the matrix and the
 * radius scales by its largest column length (conservative under non-uniform scale), and the
 * moved sphere is tested as in {@link cullSpheres}, conservatively (see the module). JS backend
 * (float64).
 * @param outVisible receives 1 or 0 per sphere
 * @param spheres `[x, y, z, r]` per sphere, local
 * @param worldMatrices 16 floats per sphere (affine)
 * @param planes 24 numbers, world space
 * @param count how many spheres (default: all that fit in every array)
 * @returns the number visible
 */
export function cullSpheresWorld(
  outVisible: Uint8Array,
  spheres: Float32Array,
  worldMatrices: Float32Array,
  planes: ArrayLike<number>,
  count?: number,
): number {
  const n = worldObjectCount(outVisible, spheres, worldMatrices, 4, count);
  const [N, D] = planeScales(planes);
  let visible = 0;
  for (let i = 0; i < n; i++) {
    const m = 16 * i;
    const x = spheres[4 * i]!;
    const y = spheres[4 * i + 1]!;
    const z = spheres[4 * i + 2]!;
    const m0 = worldMatrices[m]!,
      m1 = worldMatrices[m + 1]!,
      m2 = worldMatrices[m + 2]!;
    const m4 = worldMatrices[m + 4]!,
      m5 = worldMatrices[m + 5]!,
      m6 = worldMatrices[m + 6]!;
    const m8 = worldMatrices[m + 8]!,
      m9 = worldMatrices[m + 9]!,
      m10 = worldMatrices[m + 10]!;
    const m12 = worldMatrices[m + 12]!,
      m13 = worldMatrices[m + 13]!,
      m14 = worldMatrices[m + 14]!;
    const wx = m0 * x + m4 * y + m8 * z + m12;
    const wy = m1 * x + m5 * y + m9 * z + m13;
    const wz = m2 * x + m6 * y + m10 * z + m14;
    const s2 = Math.max(m0 * m0 + m1 * m1 + m2 * m2, m4 * m4 + m5 * m5 + m6 * m6, m8 * m8 + m9 * m9 + m10 * m10);
    const radius = spheres[4 * i + 3]! * Math.sqrt(s2);
    // the bound takes the centre's terms (its rounding, and its size)
    const ax = Math.abs(x);
    const ay = Math.abs(y);
    const az = Math.abs(z);
    const M = Math.max(
      Math.abs(m0) * ax + Math.abs(m4) * ay + Math.abs(m8) * az + Math.abs(m12),
      Math.abs(m1) * ax + Math.abs(m5) * ay + Math.abs(m9) * az + Math.abs(m13),
      Math.abs(m2) * ax + Math.abs(m6) * ay + Math.abs(m10) * az + Math.abs(m14),
    );
    const r = -radius - cullSlack(Math.abs(radius) + N * M + D);
    let v = 1;
    for (let j = 0; j < 24; j += 4) {
      if (
        (planes[j] as number) * wx +
          (planes[j + 1] as number) * wy +
          (planes[j + 2] as number) * wz +
          (planes[j + 3] as number) <
        r
      ) {
        v = 0;
        break;
      }
    }
    outVisible[i] = v;
    visible += v;
  }
  return visible;
}

/**
 * Culls boxes given in their objects' local spaces, each with its own affine world matrix: the
 * box moves as `geometry.transformAABB` moves it (Arvo: centre by the matrix, extent by its
 * absolute values), then is tested as in {@link cullBoxes}, conservatively (see the module). JS
 * backend (float64).
 * @param outVisible receives 1 or 0 per box
 * @param boxes `[cx, cy, cz, ex, ey, ez]` per box, local
 * @param worldMatrices 16 floats per box (affine)
 * @param planes 24 numbers, world space
 * @param count how many boxes (default: all that fit in every array)
 * @returns the number visible
 */
export function cullBoxesWorld(
  outVisible: Uint8Array,
  boxes: Float32Array,
  worldMatrices: Float32Array,
  planes: ArrayLike<number>,
  count?: number,
): number {
  const n = worldObjectCount(outVisible, boxes, worldMatrices, 6, count);
  const [N, D] = planeScales(planes);
  const c = [0, 0, 0];
  const e = [0, 0, 0];
  let visible = 0;
  for (let i = 0; i < n; i++) {
    const m = 16 * i;
    const x = boxes[6 * i]!;
    const y = boxes[6 * i + 1]!;
    const z = boxes[6 * i + 2]!;
    const ex = boxes[6 * i + 3]!;
    const ey = boxes[6 * i + 4]!;
    const ez = boxes[6 * i + 5]!;
    // the bound's M: the largest sums of the centre's and the extent's absolute terms
    let mc = 0;
    let me = 0;
    for (let k = 0; k < 3; k++) {
      const a = worldMatrices[m + k]!;
      const b = worldMatrices[m + 4 + k]!;
      const d = worldMatrices[m + 8 + k]!;
      const t = worldMatrices[m + 12 + k]!;
      c[k] = a * x + b * y + d * z + t;
      e[k] = Math.abs(a) * ex + Math.abs(b) * ey + Math.abs(d) * ez;
      const sc = Math.abs(a) * Math.abs(x) + Math.abs(b) * Math.abs(y) + Math.abs(d) * Math.abs(z) + Math.abs(t);
      const se = Math.abs(a) * Math.abs(ex) + Math.abs(b) * Math.abs(ey) + Math.abs(d) * Math.abs(ez);
      // written so that NaN wins
      mc = sc > mc || Number.isNaN(sc) ? sc : mc;
      me = se > me || Number.isNaN(se) ? se : me;
    }
    const w = -cullSlack(N * (mc + me) + D);
    let v = 1;
    for (let j = 0; j < 24; j += 4) {
      const a = planes[j] as number;
      const b = planes[j + 1] as number;
      const d = planes[j + 2] as number;
      const dist = a * c[0]! + b * c[1]! + d * c[2]! + (planes[j + 3] as number);
      if (dist + (Math.abs(a) * e[0]! + Math.abs(b) * e[1]! + Math.abs(d) * e[2]!) < w) {
        v = 0;
        break;
      }
    }
    outVisible[i] = v;
    visible += v;
  }
  return visible;
}
