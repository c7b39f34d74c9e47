/**
 * glmx/batch against gl-matrix 3.4.4, point by point, on both backends.
 *
 * The js backend must be bit-identical to gl-matrix's per-vector functions. The wasm
 * backend computes in float32 (each f32x4 operation rounds), gl-matrix in float64
 * with one rounding on store; their difference is measured in float32 ulps of each
 * component's magnitude scale (see `scale*` below and WASM_MAX_ULPS in src/batch.ts).
 */

import { execFileSync } from "node:child_process";
import * as fc from "fast-check";
import * as gl from "gl-matrix";
import { afterAll, afterEach, describe, expect, it, vi } from "vitest";
import * as batch from "../src/batch.js";
import { ulp } from "./harness/ulp.js";

/**
 * The bound the wasm backend is held to, in float32 ulps of a component's scale (the
 * sum of the absolute values of its terms; see `Oracle.unit`). First-order analysis:
 * 3 roundings on the sum, each ≤ ½ ulp of the scale, one more for the normalization or
 * two for the reciprocal of w and the multiply by it, and gl-matrix's own rounding on
 * store: about 3. The worst seen is
 * printed after the run: 2.00 (vec4s; points and vectors 1.00, normals 0.50) over
 * 5000 runs per property (`BATCH_RUNS=5000`), so 4 keeps a margin of 2×.
 */
const WASM_ULPS = batch.WASM_MAX_ULPS;

type Op = "points" | "vectors" | "normals" | "vec4s";
const WIDTH: Record<Op, number> = { points: 3, vectors: 3, normals: 3, vec4s: 4 };

/**
 * What gl-matrix gives for one vector, and for each component the size of one "ulp"
 * of the wasm bound: the float32 ulp of the component's magnitude scale (the sum of
 * the absolute values of its terms, which bounds the rounding error of each float32
 * operation), plus, for points, the smallest subnormal divided by |w| (an underflow
 * in float32 is an absolute error of up to 2⁻¹⁴⁹, which the divide by w magnifies).
 */
interface Oracle {
  value: Float32Array;
  unit: number[];
  /** normals: the length of the transformed (unnormalized) normal */
  length?: number;
  /** points: w before `w || 1` */
  w?: number;
}

const t3 = new Float32Array(3);
const t4 = new Float32Array(4);
const g9 = new Float32Array(9);

function oracle(op: Op, v: number[], m: Float32Array): Oracle {
  const [x = 0, y = 0, z = 0, w = 0] = v;
  if (op === "points") {
    gl.vec3.transformMat4(t3, [x, y, z], m);
    const wt = Math.abs(m[3]! * x) + Math.abs(m[7]! * y) + Math.abs(m[11]! * z) + Math.abs(m[15]!);
    const w0 = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
    const ww = Math.abs(w0 || 1);
    const unit = [0, 1, 2].map((i) => {
      const num = Math.abs(m[i]! * x) + Math.abs(m[4 + i]! * y) + Math.abs(m[8 + i]! * z) + Math.abs(m[12 + i]!);
      return ulp((num + Math.abs(t3[i]!) * wt) / ww + Math.abs(t3[i]!), "f32") + 2 ** -149 / ww;
    });
    return { value: t3.slice(), unit, w: w0 };
  }
  if (op === "vectors") {
    gl.vec3.transformMat3(t3, [x, y, z], gl.mat3.fromMat4(g9, m));
    const unit = [0, 1, 2].map((i) =>
      ulp(Math.abs(m[i]! * x) + Math.abs(m[4 + i]! * y) + Math.abs(m[8 + i]! * z), "f32"),
    );
    return { value: t3.slice(), unit };
  }
  if (op === "vec4s") {
    gl.vec4.transformMat4(t4, [x, y, z, w], m);
    const unit = [0, 1, 2, 3].map((i) =>
      ulp(Math.abs(m[i]! * x) + Math.abs(m[4 + i]! * y) + Math.abs(m[8 + i]! * z) + Math.abs(m[12 + i]! * w), "f32"),
    );
    return { value: t4.slice(), unit };
  }
  // normals: G = (M⁻¹)ᵀ as a Float32Array mat3, or M's cofactor matrix where M is singular
  gl.mat3.fromMat4(g9, m);
  if (gl.mat3.invert(g9, g9) === null) gl.mat3.adjoint(g9, gl.mat3.fromMat4(g9, m));
  gl.mat3.transpose(g9, g9);
  gl.vec3.transformMat3(t3, [x, y, z], g9);
  const vx = t3[0]!;
  const vy = t3[1]!;
  const vz = t3[2]!;
  gl.vec3.normalize(t3, t3);
  const len = Math.sqrt(vx * vx + vy * vy + vz * vz);
  const terms = [0, 1, 2].map((i) => Math.abs(x * g9[i]!) + Math.abs(y * g9[3 + i]!) + Math.abs(z * g9[6 + i]!));
  const total = terms[0]! + terms[1]! + terms[2]!;
  const unit = [0, 1, 2].map((i) => ulp((len > 0 ? (terms[i]! + Math.abs(t3[i]!) * total) / len : 0) + 1, "f32"));
  return { value: t3.slice(), unit, length: len };
}

/** The worst wasm difference seen, in scale ulps, per op (printed after the run). */
const worst: Record<Op, number> = { points: 0, vectors: 0, normals: 0, vec4s: 0 };

/** Difference of a wasm result from gl-matrix's, in the component's units (0 when the same value). */
function scaleUlps(got: number, want: number, unit: number): number {
  if (Object.is(got, want) || (Number.isNaN(got) && Number.isNaN(want))) return 0;
  if (!Number.isFinite(got) || !Number.isFinite(want)) return Number.POSITIVE_INFINITY;
  return Math.abs(got - want) / unit;
}

/**
 * Normals whose transformed length is outside [2⁻⁶³, 2⁶³] have a squared length that
 * underflows or overflows float32: the wasm backend documents (0, 0, 0) or a degraded
 * direction for them (tested on its own below), so the bound does not apply.
 */
function outsideNormalRange(length: number): boolean {
  return length < 2 ** -63 || length > 2 ** 63;
}

/**
 * Points whose w is nonzero but below float32's smallest normal (2⁻¹²⁶) can have a
 * float32 w of 0, which `w || 1` turns into 1, or a reciprocal 1 / w of ±Infinity,
 * where gl-matrix divides by the tiny w; where |w| > 2¹²⁶, 1 / w is subnormal. The
 * wasm backend documents both, so the bound does not apply.
 */
function wOutsideRange(w: number): boolean {
  return (w !== 0 && Math.abs(w) < 2 ** -126) || Math.abs(w) > 2 ** 126;
}

function call(
  op: Op,
  out: Float32Array,
  src: Float32Array,
  m: Float32Array,
  layout: { stride: number; offset: number } | null,
  count?: number,
): Float32Array {
  if (layout === null) {
    if (op === "points") return batch.transformPoints(out, src, m, count);
    if (op === "vectors") return batch.transformVectors(out, src, m, count);
    if (op === "normals") return batch.transformNormals(out, src, m, count);
    return batch.transformVec4s(out, src, m, count);
  }
  const { stride, offset } = layout;
  if (op === "points") return batch.transformPointsStrided(out, src, m, stride, offset, count);
  if (op === "vectors") return batch.transformVectorsStrided(out, src, m, stride, offset, count);
  if (op === "normals") return batch.transformNormalsStrided(out, src, m, stride, offset, count);
  return batch.transformVec4sStrided(out, src, m, stride, offset, count);
}

// --- generators ---

/** Float32 values of moderate size (products stay far from float32 overflow), with zeros and tiny values. */
const coord = fc.oneof(
  { weight: 8, arbitrary: fc.float({ min: -1e4, max: 1e4, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, -0, 1, -1, 1e-30, -3e-39, 0.5) },
);
/** Special values, which must come out as gl-matrix's (NaN for NaN, the same infinities). */
const special = fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY, 0, -0, 1.4e-45);

const entry = fc.float({ min: -100, max: 100, noNaN: true });
const randomMat = fc.array(entry, { minLength: 16, maxLength: 16 }).map((a) => new Float32Array(a));
const affineMat = fc.array(entry, { minLength: 12, maxLength: 12 }).map((a) => {
  const m = new Float32Array(16);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 3; r++) m[c * 4 + r] = a[c * 3 + r]!;
  m[15] = 1;
  return m;
});
const projectiveMat = fc
  .tuple(
    fc.double({ min: 0.2, max: 2.5, noNaN: true }),
    fc.double({ min: 0.5, max: 2, noNaN: true }),
    fc.double({ min: 0.01, max: 1, noNaN: true }),
    fc.option(fc.double({ min: 2, max: 1000, noNaN: true }), { nil: Number.POSITIVE_INFINITY }),
    affineMat,
  )
  .map(([fovy, aspect, near, far, view]) => {
    const p = new Float32Array(16);
    gl.mat4.perspective(p, fovy, aspect, near, far);
    return gl.mat4.multiply(p, p, view) as Float32Array;
  });
/** Upper-left 3×3 of rank < 3: a zero column, or two equal ones. */
const singularMat = fc.tuple(affineMat, fc.integer({ min: 0, max: 3 })).map(([m, k]) => {
  const s = new Float32Array(m);
  if (k < 3) s.fill(0, k * 4, k * 4 + 3);
  else s.set(s.subarray(0, 3), 4);
  return s;
});
const anyMat = fc.oneof(randomMat, affineMat, projectiveMat, singularMat);

interface Case {
  m: Float32Array;
  vectors: number[][];
  stride: number;
  offset: number;
  strided: boolean;
  inPlace: boolean;
  /** undefined: all; otherwise a count that may be below or above the number of vectors */
  count: number | undefined;
  fill: number;
}

function caseArb(op: Op, values: fc.Arbitrary<number>, mats: fc.Arbitrary<Float32Array>): fc.Arbitrary<Case> {
  const w = WIDTH[op];
  return fc.record({
    m: mats,
    vectors: fc.array(fc.array(values, { minLength: w, maxLength: w }), { minLength: 0, maxLength: 24 }),
    stride: fc.integer({ min: w, max: w + 5 }),
    offset: fc.integer({ min: 0, max: 5 }),
    strided: fc.boolean(),
    inPlace: fc.boolean(),
    count: fc.option(fc.integer({ min: 0, max: 30 }), { nil: undefined }),
    fill: fc.float({ noNaN: true }),
  });
}

/** Runs one case through the current backend and checks every float of out. */
function check(op: Op, c: Case, exact: boolean): void {
  const w = WIDTH[op];
  const stride = c.strided ? c.stride : w;
  const offset = c.strided ? c.offset : 0;
  const n = c.vectors.length;
  const len = n === 0 ? offset : offset + (n - 1) * stride + w;
  const src = new Float32Array(len).fill(c.fill);
  for (let i = 0; i < n; i++) src.set(c.vectors[i]!, offset + i * stride);
  const before = src.slice();
  const out = c.inPlace ? src : new Float32Array(len).fill(-c.fill);
  const outBefore = out.slice();
  const got = call(op, out, src, c.m, c.strided ? { stride, offset } : null, c.count);
  expect(got).toBe(out);
  if (!c.inPlace) expect(src).toEqual(before);
  const done = c.count === undefined ? n : Math.min(c.count, n);
  for (let j = 0; j < len; j++) {
    const i = Math.floor((j - offset) / stride);
    const k = j - offset - i * stride;
    const inVector = j >= offset && k < w && i < done;
    if (!inVector) {
      // untouched: other attributes, the gap before offset, vectors past count
      expect(Object.is(out[j], outBefore[j])).toBe(true);
      continue;
    }
    const o = oracle(op, Array.from(before.subarray(offset + i * stride, offset + i * stride + w)), c.m);
    const want = o.value[k]!;
    const have = out[j]!;
    if (exact) {
      if (!Object.is(have, want)) {
        throw new Error(`${op} vector ${i} [${k}]: got ${have}, gl-matrix ${want} (m = ${Array.from(c.m)})`);
      }
    } else {
      if (op === "normals" && outsideNormalRange(o.length!)) continue;
      if (op === "points" && wOutsideRange(o.w!)) continue;
      const d = scaleUlps(have, want, o.unit[k]!);
      if (d > worst[op] && Number.isFinite(d)) worst[op] = d;
      if (!(d <= WASM_ULPS)) {
        throw new Error(
          `${op} vector ${i} [${k}]: wasm ${have}, gl-matrix ${want}, ${d} units of ${o.unit[k]} > ${WASM_ULPS} (input ${Array.from(before.subarray(offset + i * stride, offset + i * stride + w))}, m = ${Array.from(c.m)})`,
        );
      }
    }
  }
}

const OPS: Op[] = ["points", "vectors", "normals", "vec4s"];
const RUNS = Number(process.env.BATCH_RUNS ?? 300);

afterEach(() => batch.setBackend("auto"));
afterAll(() => {
  console.log(
    `batch wasm vs gl-matrix, worst seen (float32 ulps of scale; bound ${WASM_ULPS}): ${OPS.map((o) => `${o} ${worst[o].toFixed(2)}`).join(", ")}`,
  );
});

describe("batch: js backend is bit-identical to gl-matrix", () => {
  for (const op of OPS) {
    it(`${op}: random, affine, projective and singular matrices; packed, strided, in place, count`, () => {
      batch.setBackend("js");
      fc.assert(
        fc.property(caseArb(op, coord, anyMat), (c) => check(op, c, true)),
        { numRuns: RUNS },
      );
    });
    it(`${op}: special values (NaN, ±Infinity, ±0, subnormals)`, () => {
      batch.setBackend("js");
      fc.assert(
        fc.property(caseArb(op, fc.oneof(coord, special), anyMat), (c) => check(op, c, true)),
        { numRuns: RUNS },
      );
    });
  }
});

describe("batch: js backend's 4-at-a-time packed points loop", () => {
  it("points: long packed buffers, offsets (stride 3), counts, in place and into another array: gl-matrix's bits", () => {
    batch.setBackend("js");
    const long = caseArb("points", fc.oneof(coord, special), fc.oneof(affineMat, projectiveMat, anyMat)).chain((c) =>
      fc
        .array(fc.array(coord, { minLength: 3, maxLength: 3 }), { minLength: 0, maxLength: 70 })
        .map((vectors) => ({ ...c, vectors, stride: 3 })),
    );
    fc.assert(
      fc.property(long, (c) => check("points", c, true)),
      { numRuns: 200 },
    );
  });
});

// The wasm suites below skip only where WebAssembly SIMD is missing; Node 20 has it,
// so here that would be a defect, not a reason to skip.
it("finds WebAssembly SIMD in Node, so the wasm suites below run", () => {
  expect(batch.hasWasmSimd()).toBe(true);
});

describe.skipIf(!batch.hasWasmSimd())(`batch: wasm backend is within ${WASM_ULPS} ulps of gl-matrix`, () => {
  for (const op of OPS) {
    it(`${op}: random, affine, projective and singular matrices; packed, strided, in place, count`, () => {
      batch.setBackend("wasm");
      fc.assert(
        fc.property(caseArb(op, coord, anyMat), (c) => check(op, c, false)),
        { numRuns: RUNS },
      );
    });
    it(`${op}: affine and projective matrices on long packed buffers (4-at-a-time kernels and their tails)`, () => {
      batch.setBackend("wasm");
      const long = caseArb(op, coord, fc.oneof(affineMat, projectiveMat)).chain((c) =>
        fc
          .array(fc.array(coord, { minLength: WIDTH[op], maxLength: WIDTH[op] }), { minLength: 0, maxLength: 70 })
          .map((vectors) => ({ ...c, vectors, strided: false, count: undefined })),
      );
      fc.assert(
        fc.property(long, (c) => check(op, c, false)),
        { numRuns: 100 },
      );
    });
    it(`${op}: special values give gl-matrix's NaN and infinities`, () => {
      batch.setBackend("wasm");
      fc.assert(
        fc.property(caseArb(op, fc.oneof(coord, special), anyMat), (c) => check(op, c, false)),
        { numRuns: RUNS },
      );
    });
  }
});

describe.skipIf(!batch.hasWasmSimd())("batch: wasm points by a projective matrix use a reciprocal", () => {
  it("x · (1 / w) in float32, not x / w: one more rounding, within the bound", () => {
    batch.setBackend("wasm");
    const f = Math.fround;
    const w = 3;
    // m maps (x, 0, 0) to X = x, W = 3; x chosen where the two formulas differ in float32
    const m = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, w]);
    const xs: number[] = [];
    for (let k = 1; xs.length < 42; k++) {
      const x = f(1 + k / 64);
      if (f(x * f(1 / w)) !== f(x / w)) xs.push(x);
    }
    const a = new Float32Array(xs.length * 3);
    for (let i = 0; i < xs.length; i++) a[i * 3] = xs[i]!;
    batch.transformPoints(a, a, m);
    for (let i = 0; i < xs.length; i++) {
      const x = xs[i]!;
      const got = a[i * 3]!;
      expect(got).toBe(f(x * f(1 / w))); // the reciprocal
      expect(got).not.toBe(f(x / w)); // gl-matrix's divide
      expect(Math.abs(got - f(x / w))).toBeLessThanOrEqual(ulp(x / w, "f32"));
    }
  });
});

describe("batch: API", () => {
  const m = gl.mat4.fromRotationTranslationScale(new Float32Array(16), [0.1, 0.2, 0.3, 0.927], [1, 2, 3], [2, 2, 2]);

  it("count is clamped to the whole vectors that fit in both buffers; nothing past out.length is written", () => {
    for (const backend of ["js", "wasm"] as const) {
      if (backend === "wasm" && !batch.hasWasmSimd()) continue;
      batch.setBackend(backend);
      const src = new Float32Array([1, 2, 3, 4, 5, 6, 7, 8]); // 2 whole vec3s and a partial one
      const out = new Float32Array(5).fill(9); // room for 1 whole vec3
      batch.transformPoints(out, src, m);
      const want = gl.vec3.transformMat4(new Float32Array(3), [1, 2, 3], m);
      expect(Array.from(out.subarray(0, 3))).toEqual(Array.from(want).map((v) => expect.closeTo(v, 4)));
      expect(Array.from(out.subarray(3))).toEqual([9, 9]);
      const big = new Float32Array(9).fill(9);
      batch.transformPoints(big, src, m, 100);
      expect(Array.from(big.subarray(6))).toEqual([9, 9, 9]);
      const none = new Float32Array(9).fill(9);
      batch.transformPoints(none, src, m, 0);
      batch.transformPoints(none, src, m, -3);
      batch.transformPointsStrided(none, src, m, 3, 100);
      expect(Array.from(none)).toEqual(new Array(9).fill(9));
    }
  });

  it("a stride below the vector width counts as the width; offsets are floored", () => {
    batch.setBackend("js");
    const src = new Float32Array([0, 1, 2, 3, 4, 5, 6]);
    const a = batch.transformPointsStrided(new Float32Array(7), src, m, 0, 1);
    const b = batch.transformPoints(new Float32Array(6), src.subarray(1), m);
    expect(Array.from(a.subarray(1))).toEqual(Array.from(b));
  });

  it("auto takes js below 32 vectors (bit-identical to gl-matrix) and wasm from 32 on", () => {
    const p = gl.mat4.perspective(new Float32Array(16), 1, 1.5, 0.1, 100);
    const pts = new Float32Array(3 * 64);
    for (let i = 0; i < pts.length; i++) pts[i] = Math.fround(Math.sin(i) * 10);
    const by = (b: batch.Backend, n: number) => {
      batch.setBackend(b);
      return batch.transformPoints(new Float32Array(pts.length), pts, p, n);
    };
    expect(by("auto", 31)).toEqual(by("js", 31));
    if (batch.hasWasmSimd()) expect(by("auto", 64)).toEqual(by("wasm", 64));
  });

  it("setBackend / getBackend", () => {
    batch.setBackend("js");
    expect(batch.getBackend()).toBe("js");
    batch.setBackend("auto");
    expect(batch.getBackend()).toBe(batch.hasWasmSimd() ? "wasm" : "js");
  });

  it.skipIf(!batch.hasWasmSimd())("10M points work on both backends, in place and strided into another buffer", () => {
    const n = 10_000_000;
    const pts = new Float32Array(n * 3);
    for (let i = 0; i < pts.length; i++) pts[i] = ((i * 7919) % 1000) / 10 - 50;
    const p = gl.mat4.perspective(new Float32Array(16), 1, 1.5, 0.1, 100);
    const probe = [0, 1, 4_999_999, n - 1];
    const want = probe.map((i) => gl.vec3.transformMat4(new Float32Array(3), pts.subarray(3 * i, 3 * i + 3), p));
    for (const backend of ["wasm", "js"] as const) {
      batch.setBackend(backend);
      const a = pts.slice();
      batch.transformPoints(a, a, p);
      probe.forEach((i, j) => {
        for (let k = 0; k < 3; k++) expect(a[3 * i + k]).toBeCloseTo(want[j]![k]!, 3);
      });
    }
    // stride 4 into a separate buffer, whose 4th floats must survive
    batch.setBackend("wasm");
    const inter = new Float32Array(n * 4);
    for (let i = 0; i < n; i++) inter.set(pts.subarray(3 * i, 3 * i + 3), 4 * i);
    const out = new Float32Array(n * 4).fill(7);
    batch.transformPointsStrided(out, inter, p, 4, 0);
    probe.forEach((i, j) => {
      for (let k = 0; k < 3; k++) expect(out[4 * i + k]).toBeCloseTo(want[j]![k]!, 3);
      expect(out[4 * i + 3]).toBe(7);
    });
  });

  it.skipIf(!batch.hasWasmSimd())(
    "results never live in wasm memory: earlier outputs stay valid after any call",
    () => {
      batch.setBackend("wasm");
      const small = batch.transformPoints(new Float32Array(30), new Float32Array(30).fill(1), m);
      const copy = small.slice();
      batch.transformPoints(new Float32Array(3 << 20), new Float32Array(3 << 20), m);
      batch.transformVec4sStrided(new Float32Array(1 << 20), new Float32Array(1 << 20), m, 7, 3);
      expect(small.buffer.byteLength).toBe(120);
      expect(Array.from(small)).toEqual(Array.from(copy));
    },
  );

  it.skipIf(!batch.hasWasmSimd())(
    "chunk boundaries: every point of a long buffer, packed and strided, matches js within the bound",
    () => {
      const p = gl.mat4.perspective(new Float32Array(16), 1, 1.5, 0.1, 100);
      for (const [stride, offset] of [
        [3, 0],
        [7, 2],
        [40000, 5], // wider than a chunk: one vector per chunk
      ] as const) {
        const n = stride === 40000 ? 5 : 25_000;
        const src = new Float32Array(offset + (n - 1) * stride + 3);
        for (let i = 0; i < src.length; i++) src[i] = ((i * 7919) % 2000) / 100 - 10;
        batch.setBackend("js");
        const js = batch.transformPointsStrided(src.slice(), src, p, stride, offset);
        batch.setBackend("wasm");
        const wa = batch.transformPointsStrided(src.slice(), src, p, stride, offset);
        const inPlace = src.slice();
        batch.transformPointsStrided(inPlace, inPlace, p, stride, offset);
        for (let i = 0; i < src.length; i++) {
          expect(Math.abs(wa[i]! - js[i]!)).toBeLessThanOrEqual(1e-4 * (1 + Math.abs(js[i]!)));
          expect(inPlace[i]).toBe(wa[i]);
        }
      }
    },
  );

  it("does nothing at import time and falls back to js where WebAssembly SIMD is missing", async () => {
    vi.resetModules();
    const validate = vi.spyOn(WebAssembly, "validate").mockReturnValue(false);
    try {
      const fresh = await import("../src/batch.js");
      expect(validate).not.toHaveBeenCalled();
      expect(fresh.getBackend()).toBe("js");
      expect(validate).toHaveBeenCalledTimes(1);
      expect(() => fresh.setBackend("wasm")).toThrow(/SIMD/);
      const out = fresh.transformPoints(new Float32Array(3), new Float32Array([1, 2, 3]), m);
      expect(Array.from(out)).toEqual(Array.from(gl.vec3.transformMat4(new Float32Array(3), [1, 2, 3], m)));
      const buf = fresh.allocate(6);
      expect(buf).toBeInstanceOf(Float32Array);
      expect(buf.length).toBe(6);
    } finally {
      validate.mockRestore();
    }
  });

  it.skipIf(!batch.hasWasmSimd())(
    "wasm normals: a transformed length outside float32's square range gives (0, 0, 0)",
    () => {
      batch.setBackend("wasm");
      const tiny = gl.mat4.fromScaling(new Float32Array(16), [1e30, 1e30, 1e30]); // G = 1e-30·I
      const huge = gl.mat4.fromScaling(new Float32Array(16), [1e-30, 1e-30, 1e-30]); // G = 1e30·I
      for (const m of [tiny, huge]) {
        const out = batch.transformNormals(new Float32Array(3), new Float32Array([0, 0.6, 0.8]), m);
        expect(Array.from(out)).toEqual([0, 0, 0]);
        batch.setBackend("js");
        const js = batch.transformNormals(new Float32Array(3), new Float32Array([0, 0.6, 0.8]), m);
        expect(gl.vec3.length(js)).toBeCloseTo(1, 6);
        batch.setBackend("wasm");
      }
    },
  );

  it("falls back to js where WebAssembly compiles nothing (a CSP without 'wasm-unsafe-eval')", async () => {
    vi.resetModules();
    const compile = vi.spyOn(WebAssembly, "Module").mockImplementation(() => {
      throw new WebAssembly.CompileError("Refused to compile: blocked by CSP");
    });
    try {
      const fresh = await import("../src/batch.js");
      expect(fresh.hasWasmSimd()).toBe(false);
      expect(fresh.getBackend()).toBe("js");
      const out = fresh.transformPoints(new Float32Array(300), new Float32Array(300).fill(1), m);
      const want = gl.vec3.transformMat4(new Float32Array(3), [1, 1, 1], m);
      expect(Array.from(out)).toEqual(Array.from({ length: 300 }, (_, i) => want[i % 3]));
    } finally {
      compile.mockRestore();
    }
  });

  it("normals: a singular matrix maps normals by its cofactor matrix", () => {
    batch.setBackend("js");
    const flat = gl.mat4.fromScaling(new Float32Array(16), [2, 3, 0]);
    const out = batch.transformNormals(new Float32Array(6), new Float32Array([0, 0, 5, 1, 0, 0]), flat);
    expect(Array.from(out)).toEqual([0, 0, 1, 0, 0, 0]);
  });
});

describe.skipIf(!batch.hasWasmSimd())("batch: arrays allocated in wasm memory (zero copy)", () => {
  const p = gl.mat4.perspective(new Float32Array(16), 1, 1.5, 0.1, 100);
  const a = gl.mat4.fromRotationTranslationScale(new Float32Array(16), [0.1, 0.2, 0.3, 0.927], [1, 2, 3], [2, 2, 2]);

  it("in place on an allocated array gives the copying path's results bit for bit; other pairs copy", () => {
    batch.setBackend("wasm");
    const n = 30_001; // several chunks on the copying path, and a tail
    const data = new Float32Array(n * 4);
    for (let i = 0; i < data.length; i++) data[i] = ((i * 7919) % 2000) / 100 - 10;
    const runs: [string, (o: Float32Array, s: Float32Array) => Float32Array][] = [
      ["points affine", (o, s) => batch.transformPoints(o, s, a)],
      ["points projective", (o, s) => batch.transformPoints(o, s, p)],
      ["points strided", (o, s) => batch.transformPointsStrided(o, s, p, 4, 1)],
      ["vectors", (o, s) => batch.transformVectors(o, s, a)],
      ["normals strided", (o, s) => batch.transformNormalsStrided(o, s, a, 5, 2)],
      ["vec4s", (o, s) => batch.transformVec4s(o, s, p)],
    ];
    for (const [name, run] of runs) {
      const want = run(data.slice(), data);
      const inPlace = batch.allocate(data.length);
      inPlace.set(data);
      expect(run(inPlace, inPlace)).toBe(inPlace);
      // two allocated arrays, and a subarray of one: these take the copying path
      const src = batch.allocate(data.length);
      const dst = batch.allocate(data.length);
      src.set(data);
      dst.set(data);
      run(dst, src);
      const whole = batch.allocate(data.length + 4);
      whole.set(data, 4);
      const sub = whole.subarray(4);
      run(sub, sub);
      for (const got of [inPlace, dst, sub]) {
        if (!got.every((v, i) => Object.is(v, want[i]))) throw new Error(`${name}: differs from the copying path`);
      }
    }
  });

  it("nothing ever grows a WebAssembly memory (which would detach an ArrayBuffer)", () => {
    const grow = vi.spyOn(WebAssembly.Memory.prototype, "grow");
    try {
      batch.setBackend("wasm");
      const kept = batch.allocate(12);
      kept.set([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
      const big = batch.allocate(3 << 20);
      batch.transformPoints(big, big, p);
      batch.transformPoints(new Float32Array(3 << 20), new Float32Array(3 << 20), p);
      batch.transformVec4sStrided(new Float32Array(1 << 20), new Float32Array(1 << 20), p, 7, 3);
      expect(grow).not.toHaveBeenCalled();
      expect(Array.from(kept)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
      expect(big.length).toBe(3 << 20);
    } finally {
      grow.mockRestore();
    }
  });

  it("allocate gives zeroed arrays of the asked length (negative or NaN: empty)", () => {
    const x = batch.allocate(100);
    expect(x.length).toBe(100);
    expect(x.every((v) => v === 0)).toBe(true);
    expect(batch.allocate(-5).length).toBe(0);
    expect(batch.allocate(Number.NaN).length).toBe(0);
  });
});

describe("batch: the wasm module is generated from batch.wat", () => {
  it("regenerating src/wasm/batch-wasm.generated.ts from the .wat gives identical bytes", () => {
    const r = execFileSync(process.execPath, ["scripts/build-wasm.mjs", "--check"], { encoding: "utf8" });
    expect(r).toMatch(/up to date/);
  });
});
