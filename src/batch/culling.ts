/**
 * Frustum culling kernels of glmx/batch: many bounding spheres `[x, y, z, r]` or boxes
 * `[cx, cy, cz, ex, ey, ez]` (centre and half-extent) in a flat Float32Array against the six
 * planes `mat4.getFrustumPlanesNO/ZO` writes, into a Uint8Array of 1 (may be visible) / 0
 * (wholly outside some plane), or a compacted Uint32Array of the visible indices; each returns
 * the number visible. Spheres are tested by their centre's signed distance against −r, boxes
 * by the plane's positive vertex (the corner furthest along its normal), as Frostbite's
 * "Culling the Battlefield" (GDC 2011). The test is conservative: an object that meets the
 * frustum is kept, and so may be one near a corner that meets no plane's inner side together
 * with the others (the usual plane test's false positives). NaN in an object keeps it.
 *
 * Backends (src/batch.ts): js computes in float64 on the float32 inputs (each product exact,
 * the sums rounded); wasm (culling.wat) in float32, four objects at a time in SoA (x, y, z and
 * r of four spheres, or the centres and extents of four boxes, per f32x4, each plane splatted),
 * the last few one at a time against the six planes in two f32x4 vectors. They agree except for objects within rounding of touching a plane: float32's
 * relative 2⁻²² of the terms' magnitudes for wasm, 2⁻⁵⁰ for js. The wasm backend copies the
 * objects into its memory in chunks (16 bytes a sphere, 24 a box) and the bytes back.
 * @module
 */
import { boxVisible } from "../box-tests.js";
import { scratchMemory, useWasm } from "./backend.js";

/** The culling kernels of the module (culling.wat). */
interface CullKernels {
  cullSpheres(src: number, raw: number, planes: number, out: number, n: number): number;
  cullBoxes(src: number, raw: number, planes: number, out: number, n: number): number;
}

/** Objects per chunk of the copying path: 8192 spheres (128 KiB) or boxes (192 KiB). */
const CULL_CHUNK = 8192;
/** Byte addresses in the scratch memory: the planes as given, the planes laid out, their |a|, |b|, |c|, then the objects. */
const RAW = 32;
const PLANES = 128;
const ABS = RAW + 320;
const OBJECTS = 512;

function objectCount(outLength: number, src: Float32Array, width: number, count: number | undefined): number {
  let n = Math.min(outLength, Math.floor(src.length / width));
  if (count !== undefined) n = count < n ? Math.floor(count) : n;
  // NaN and negative counts: none
  if (!(n > 0)) return 0;
  return n;
}

/** Writes the planes in the kernels' layout (see culling.wat) at `PLANES`. */
function writePlanes(buffer: ArrayBuffer, planes: ArrayLike<number>): void {
  const raw = new Float32Array(buffer, RAW, 24);
  for (let i = 0; i < 24; i++) raw[i] = planes[i] as number;
  const abs = new Float32Array(buffer, ABS, 18);
  for (let i = 0; i < 6; i++) for (let k = 0; k < 3; k++) abs[3 * i + k] = Math.abs(planes[4 * i + k] as number);
  const p = new Float32Array(buffer, PLANES, 56);
  // lanes 2 and 3 of the second group repeat planes 4 and 5, so they change no result
  for (let lane = 0; lane < 8; lane++) {
    const i = lane < 6 ? lane : lane - 2;
    const g = lane < 4 ? 0 : 16;
    const l = lane & 3;
    for (let k = 0; k < 4; k++) p[g + 4 * k + l] = planes[4 * i + k] as number;
    for (let k = 0; k < 3; k++) p[32 + (lane < 4 ? 0 : 12) + 4 * k + l] = Math.abs(planes[4 * i + k] as number);
  }
}

function runWasm(boxes: boolean, out: Uint8Array, src: Float32Array, planes: ArrayLike<number>, n: number): number {
  const width = boxes ? 6 : 4;
  const per = Math.min(n, CULL_CHUNK);
  const outAt = OBJECTS + per * width * 4;
  const [k, buffer] = scratchMemory(outAt + per + 64);
  const kernels = k as unknown as CullKernels;
  writePlanes(buffer, planes);
  const objects = new Float32Array(buffer, OBJECTS, per * width);
  const bytes = new Uint8Array(buffer, outAt, per);
  let visible = 0;
  for (let done = 0; done < n; done += per) {
    const m = Math.min(per, n - done);
    objects.set(src.subarray(width * done, width * (done + m)));
    visible += boxes
      ? kernels.cullBoxes(OBJECTS, RAW, PLANES, outAt, m)
      : kernels.cullSpheres(OBJECTS, RAW, PLANES, outAt, m);
    out.set(m === per ? bytes : bytes.subarray(0, m), done);
  }
  return visible;
}

function jsCullSpheres(out: Uint8Array, s: Float32Array, p: ArrayLike<number>, n: number): number {
  const a0 = p[0] as number,
    b0 = p[1] as number,
    c0 = p[2] as number,
    d0 = p[3] as number;
  const a1 = p[4] as number,
    b1 = p[5] as number,
    c1 = p[6] as number,
    d1 = p[7] as number;
  const a2 = p[8] as number,
    b2 = p[9] as number,
    c2 = p[10] as number,
    d2 = p[11] as number;
  const a3 = p[12] as number,
    b3 = p[13] as number,
    c3 = p[14] as number,
    d3 = p[15] as number;
  const a4 = p[16] as number,
    b4 = p[17] as number,
    c4 = p[18] as number,
    d4 = p[19] as number;
  const a5 = p[20] as number,
    b5 = p[21] as number,
    c5 = p[22] as number,
    d5 = p[23] as number;
  let visible = 0;
  for (let i = 0; i < n; i++) {
    const x = s[4 * i]!;
    const y = s[4 * i + 1]!;
    const z = s[4 * i + 2]!;
    const r = -s[4 * i + 3]!;
    const v =
      a0 * x + b0 * y + c0 * z + d0 < r ||
      a1 * x + b1 * y + c1 * z + d1 < r ||
      a2 * x + b2 * y + c2 * z + d2 < r ||
      a3 * x + b3 * y + c3 * z + d3 < r ||
      a4 * x + b4 * y + c4 * z + d4 < r ||
      a5 * x + b5 * y + c5 * z + d5 < r
        ? 0
        : 1;
    out[i] = v;
    visible += v;
  }
  return visible;
}

function jsCullBoxes(out: Uint8Array, s: Float32Array, p: ArrayLike<number>, n: number): number {
  let visible = 0;
  for (let i = 0; i < n; i++) {
    // the test of bvh.cullBoxes' leaves too (src/box-tests.ts)
    const v = boxVisible(p, s[6 * i]!, s[6 * i + 1]!, s[6 * i + 2]!, s[6 * i + 3]!, s[6 * i + 4]!, s[6 * i + 5]!);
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
 * Degenerate input: a negative radius shrinks the sphere (a point with r = −ε inside is kept
 * only ε inside every plane); a plane `[0, 0, 0, 1]` (an infinite far plane) keeps all; NaN
 * keeps the sphere.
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
 * Degenerate input: negative extents count by their absolute value's negation (a smaller
 * box); NaN keeps the box.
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
 * radius scales by its largest column length (conservative under non-uniform scale). JS
 * backend (float64).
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
  const n = objectCount(Math.min(outVisible.length, Math.floor(worldMatrices.length / 16)), spheres, 4, count);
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
    const wx = m0 * x + m4 * y + m8 * z + worldMatrices[m + 12]!;
    const wy = m1 * x + m5 * y + m9 * z + worldMatrices[m + 13]!;
    const wz = m2 * x + m6 * y + m10 * z + worldMatrices[m + 14]!;
    const s2 = Math.max(m0 * m0 + m1 * m1 + m2 * m2, m4 * m4 + m5 * m5 + m6 * m6, m8 * m8 + m9 * m9 + m10 * m10);
    const r = -spheres[4 * i + 3]! * Math.sqrt(s2);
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
 * absolute values), then is tested as in {@link cullBoxes}. JS backend (float64).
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
  const n = objectCount(Math.min(outVisible.length, Math.floor(worldMatrices.length / 16)), boxes, 6, count);
  let visible = 0;
  for (let i = 0; i < n; i++) {
    const m = 16 * i;
    const x = boxes[6 * i]!;
    const y = boxes[6 * i + 1]!;
    const z = boxes[6 * i + 2]!;
    const ex = boxes[6 * i + 3]!;
    const ey = boxes[6 * i + 4]!;
    const ez = boxes[6 * i + 5]!;
    let v = 1;
    const c = [0, 0, 0];
    const e = [0, 0, 0];
    for (let k = 0; k < 3; k++) {
      const a = worldMatrices[m + k]!;
      const b = worldMatrices[m + 4 + k]!;
      const d = worldMatrices[m + 8 + k]!;
      c[k] = a * x + b * y + d * z + worldMatrices[m + 12 + k]!;
      e[k] = Math.abs(a) * ex + Math.abs(b) * ey + Math.abs(d) * ez;
    }
    for (let j = 0; j < 24; j += 4) {
      const a = planes[j] as number;
      const b = planes[j + 1] as number;
      const d = planes[j + 2] as number;
      const dist = a * c[0]! + b * c[1]! + d * c[2]! + (planes[j + 3] as number);
      if (dist + Math.abs(a) * e[0]! + Math.abs(b) * e[1]! + Math.abs(d) * e[2]! < 0) {
        v = 0;
        break;
      }
    }
    outVisible[i] = v;
    visible += v;
  }
  return visible;
}
