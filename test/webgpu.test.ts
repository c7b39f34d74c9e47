/**
 * The WebGPU extensions (src/extensions/webgpu.ts, wgsl.ts, wgsl-batch.ts), checked three
 * ways: against exact rational arithmetic (the depth rows' accuracy), against the identity
 * reverse-Z = ZO followed by z → w − z in clip space, and against wgpu-matrix 3.4.2 where
 * the two libraries overlap, with the distances in ulps printed. Then the WGSL layouts:
 * the padded mat3x3<f32> and vec3 arrays at a 16-byte stride.
 */
import fc from "fast-check";
import * as gl from "gl-matrix";
import { afterAll, describe, expect, it } from "vitest";
import { mat4 as wmat4, mat4d as wmat4d } from "wgpu-matrix";
import * as batch from "../src/batch.js";
import * as webgpu from "../src/extensions/webgpu.js";
import * as wgsl from "../src/extensions/wgsl.js";
import * as wgslBatch from "../src/extensions/wgsl-batch.js";
import * as mat3 from "../src/mat3.js";
import * as mat4 from "../src/mat4.js";
import { sameBits } from "./harness/bits.js";
import { cotangent, div, exact, inUlpsOf, mul, type Rational, sub, ulpError } from "./harness/exact.js";
import { SPECIAL_VALUES } from "./harness/kinds.js";
import { type Precision, ulpDistance } from "./harness/ulp.js";

const RUNS = { numRuns: Number(process.env.WEBGPU_RUNS ?? 400) };

// ---------------------------------------------------------------------------------------------
// Tolerances

/**
 * The depth row of a reverse-Z matrix against the exact value of its formula on the same
 * inputs, for results in the normal range. Float64: at most 3 roundings of ½ ulp (a
 * subtraction, a division, a multiply; 2 for all but perspective's out[14]) give a relative
 * error below 3u, under 3 ulps of the result (measured: 1.5). Float32Array: the float64
 * value, within 3·2⁻⁵³ relative, is rounded once to float32, so it is the correctly rounded
 * result unless the exact value lies within 3·2⁻²⁹ ulp of a tie between two float32s.
 */
const DEPTH_ULPS: Record<Precision, number> = { f64: 3, f32: 0.5 + 2 ** -26 };
/**
 * The identity reverse-Z = (w − z) of ZO, entry by entry in the depth row, measured exactly
 * from the two stored matrices, in ulps of the larger of the ZO entries it subtracts (the
 * scale of the cancellation in w − z). Float64: the ZO entry carries up to 3 roundings (3u of
 * it), the reverse-Z entry up to 3u of itself, which is at most 2 × the scale (ortho's
 * 1 − z); so below 3 + 6 = 9 ulps of the scale to first order (measured: 2). Float32: each
 * side stored with ½ ulp: ½ + 2 · ½ (measured: 1).
 */
const IDENTITY_ULPS: Record<Precision, number> = { f64: 9, f32: 1.5 + 2 ** -20 };
/**
 * glmx against wgpu-matrix 3.4.2, largest difference in ulps of any entry: the same formulas
 * up to the order of their roundings (2/(r − l) against −2 · 1/(l − r), tan(π/2 − θ/2)
 * against 1/tan(θ/2), …). Float64 results differ by a few ulps; in a Float32Array the
 * float64 differences mostly round away (≤ 1). Measured values are printed after the run.
 */
const WGPU_ULPS: Record<Precision, number> = { f64: 4, f32: 1 };
/**
 * Except wgpu-matrix's `perspective` (ZO), which takes f = tan(π/2 − fovy/2): the subtraction
 * from π/2 (itself rounded) costs an absolute 1e-16 in the angle, a relative error of about
 * 1e-16 / (fovy/2) in f, so hundreds of float64 ulps at narrow fields of view. glmx's
 * 1 / tan(fovy/2) stays within COT_ULPS (2) of the exact cotangent (measured 1.4); the depth row
 * agrees within WGPU_ULPS.
 */
const WGPU_PERSPECTIVE_XY_ULPS: Record<Precision, number> = { f64: 2000, f32: 1 };
/** glmx's f = 1 / Math.tan(fovy / 2) against the exact cotangent: two roundings plus tan's own error. */
const COT_ULPS = 2;

// ---------------------------------------------------------------------------------------------
// Inputs

const F32 = (n = 16) => new Float32Array(n);
const F64 = (n = 16) => new Float64Array(n);
type Container = "Float32Array" | "Float64Array" | "Array";
const CONTAINERS: Record<Container, (n: number) => Float32Array | Float64Array | number[]> = {
  Float32Array: (n) => new Float32Array(n).fill(Number.NaN),
  Float64Array: (n) => new Float64Array(n).fill(Number.NaN),
  Array: (n) => new Array<number>(n).fill(Number.NaN),
};

/** A distance to the near plane: 1e-6 … 1e6, spread over the exponent. */
const nearArb = fc.double({ min: -6, max: 6, noNaN: true }).map((e) => 10 ** e);
/** far / near − 1: from a thin slab (1e-6) to 1e12 deep. */
const depthArb = fc.double({ min: -6, max: 12, noNaN: true }).map((e) => 10 ** e);
const planes = fc.tuple(nearArb, depthArb).map(([n, t]) => [n, n * (1 + t)] as const);
const bound = fc.double({ min: -100, max: 100, noNaN: true });
/** Two bounds of a real view volume: not (nearly) equal, so that 1 / (r − l) is far from overflow. */
const apart = (a: number, b: number) => Math.abs(a - b) > 1e-6 * Math.max(1, Math.abs(a), Math.abs(b));
/** left < right, bottom < top (any order would do for the formulas; this is the real use). */
const box = fc
  .tuple(bound, bound, bound, bound)
  .filter(([l, r, b, t]) => apart(l, r) && apart(b, t))
  .map(([l, r, b, t]) => [Math.min(l, r), Math.max(l, r), Math.min(b, t), Math.max(b, t)] as const);
const fovyArb = fc.double({ min: 0.01, max: 3.1, noNaN: true });
const aspectArb = fc.double({ min: 0.1, max: 10, noNaN: true });
/** Orthographic near/far: any order and sign, not equal. */
const orthoPlanes = fc.tuple(bound, bound).filter(([n, f]) => apart(n, f));
const special = fc.constantFrom(...SPECIAL_VALUES);

// ---------------------------------------------------------------------------------------------
// Exact references for the reverse-Z depth rows

const R = exact;
const ONE = R(1);
/** Exact reverse-Z perspective depth row: near / (far − near), near · far / (far − near). */
function exactPerspectiveDepth(near: number, far: number): [Rational, Rational] {
  const d = sub(R(far), R(near));
  return [div(R(near), d), div(mul(R(near), R(far)), d)];
}
/** Exact reverse-Z orthographic depth row: 1 / (far − near), far / (far − near). */
function exactOrthoDepth(near: number, far: number): [Rational, Rational] {
  const d = sub(R(far), R(near));
  return [div(ONE, d), div(R(far), d)];
}

const inNormalRange = (x: number, p: Precision) =>
  x === 0 || (Math.abs(x) >= (p === "f32" ? 2 ** -126 : 2 ** -1022) && Math.abs(x) <= (p === "f32" ? 3.4e38 : 1e308));

/** Whether every intermediate of the ZO and reverse-Z depth rows is 0 or normal and finite. */
function normalSteps(near: number, far: number): boolean {
  const steps = [near, far, far - near, 1 / (far - near), far * near, far / (far - near), near / (far - near)];
  return steps.every((x) => inNormalRange(x, "f64") && Number.isFinite(x));
}

// Largest errors seen, printed after the run.
const measured: Record<string, number> = {};
function note(key: string, value: number): void {
  measured[key] = Math.max(measured[key] ?? 0, value);
}
afterAll(() => {
  const rows = Object.entries(measured).map(([k, v]) => `  ${k.padEnd(58)} ${v}`);
  console.log(`webgpu extensions, largest distance in ulps:\n${rows.join("\n")}`);
});

// ---------------------------------------------------------------------------------------------

describe("exports", () => {
  it("mat4, mat3 and batch carry the extensions, and no name collides with gl-matrix 3.4.4", () => {
    const carried: Array<[Record<string, unknown>, Record<string, unknown>]> = [
      [mat4, webgpu],
      [mat3, wgsl],
      [batch, wgslBatch],
    ];
    for (const [ns, ext] of carried) for (const [k, v] of Object.entries(ext)) expect(ns[k], k).toBe(v);
    const glNames = new Set<string>(Object.keys(gl));
    for (const ns of Object.values(gl)) for (const k of Object.keys(ns)) glNames.add(k);
    const mine = [...Object.keys(webgpu), ...Object.keys(wgsl), ...Object.keys(wgslBatch)];
    expect(mine.filter((k) => glNames.has(k))).toEqual([]);
  });
  it("every export is tested here (this list is checked against the modules)", () => {
    expect(Object.keys(webgpu).sort()).toEqual([
      "frustumReverseZ",
      "frustumZO",
      "orthoReverseZ",
      "perspectiveReverseZ",
    ]);
    expect(Object.keys(wgsl).sort()).toEqual(["WGSL_MAT3_FLOATS", "fromPadded", "normalFromMat4Padded", "toPadded"]);
    expect(Object.keys(wgslBatch).sort()).toEqual([
      "padVec3s",
      "transformNormalsPadded",
      "transformPointsPadded",
      "unpadVec3s",
    ]);
  });
});

describe("projections: contract", () => {
  type Call = (out: Float32Array | Float64Array | number[]) => unknown;
  const calls: Record<string, Call> = {
    frustumZO: (o) => webgpu.frustumZO(o, -1, 2, -0.5, 1.5, 0.1, 100),
    frustumReverseZ: (o) => webgpu.frustumReverseZ(o, -1, 2, -0.5, 1.5, 0.1, 100),
    perspectiveReverseZ: (o) => webgpu.perspectiveReverseZ(o, 1, 1.5, 0.1, 100),
    orthoReverseZ: (o) => webgpu.orthoReverseZ(o, -1, 2, -0.5, 1.5, 0.1, 100),
  };
  it("covers every projection", () => expect(Object.keys(calls).sort()).toEqual(Object.keys(webgpu).sort()));
  for (const [name, call] of Object.entries(calls)) {
    it(`${name}: returns out, writes all 16 entries in every container, the same values`, () => {
      const results = (Object.keys(CONTAINERS) as Container[]).map((c) => {
        const out = CONTAINERS[c](16);
        expect(call(out)).toBe(out);
        expect(Array.from(out).some(Number.isNaN), c).toBe(false);
        return Array.from(out);
      });
      expect(results[1]).toEqual(results[2]);
      expect(results[0]).toEqual(results[1].map(Math.fround));
    });
  }
  it("maps the near plane to its depth and the far plane to the other (ZO 0 → 1, reverse 1 → 0)", () => {
    const depth = (m: Float64Array, z: number) => (m[10] * z + m[14]) / (m[11] * z + m[15]);
    const zo = webgpu.frustumZO(F64(), -1, 1, -1, 1, 0.5, 8);
    const rev = webgpu.frustumReverseZ(F64(), -1, 1, -1, 1, 0.5, 8);
    const pr = webgpu.perspectiveReverseZ(F64(), 1, 1, 0.5, 8);
    const or = webgpu.orthoReverseZ(F64(), -1, 1, -1, 1, 0.5, 8);
    expect([depth(zo, -0.5), depth(zo, -8)]).toEqual([0, 1]);
    expect([depth(rev, -0.5), depth(rev, -8)]).toEqual([1, 0]);
    expect([depth(pr, -0.5), depth(pr, -8)]).toEqual([1, 0]);
    expect([depth(or, -0.5), depth(or, -8)]).toEqual([1, 0]);
  });
});

describe("projections: far = Infinity gives the exact limit", () => {
  it("frustumZO: out[10] = −1, out[14] = −near; perspectiveReverseZ and frustumReverseZ: 0 and near", () => {
    fc.assert(
      fc.property(box, nearArb, fovyArb, aspectArb, ([l, r, b, t], near, fovy, aspect) => {
        const zo = webgpu.frustumZO(F64(), l, r, b, t, near, Number.POSITIVE_INFINITY);
        expect([zo[10], zo[11], zo[14], zo[15]]).toEqual([-1, -1, -near, 0]);
        const fr = webgpu.frustumReverseZ(F64(), l, r, b, t, near, Number.POSITIVE_INFINITY);
        expect([fr[10], fr[11], fr[14], fr[15]]).toEqual([0, -1, near, 0]);
        for (const far of [Number.POSITIVE_INFINITY, null, undefined]) {
          const pr = webgpu.perspectiveReverseZ(F64(), fovy, aspect, near, far);
          expect([pr[10], pr[11], pr[14], pr[15]]).toEqual([0, -1, near, 0]);
        }
        // The x and y rows do not depend on far.
        const finite = webgpu.frustumZO(F64(), l, r, b, t, near, near * 2);
        for (const i of [0, 5, 8, 9]) expect(Object.is(zo[i], finite[i]) && Object.is(fr[i], finite[i])).toBe(true);
      }),
      RUNS,
    );
  });
  it("is the limit: a far plane 1e200 times the near one gives the same entries within 1 ulp", () => {
    fc.assert(
      fc.property(box, nearArb, fovyArb, ([l, r, b, t], near, fovy) => {
        const far = near * 1e200;
        const pairs: Array<[Float64Array, Float64Array]> = [
          [webgpu.frustumZO(F64(), l, r, b, t, near, far), webgpu.frustumZO(F64(), l, r, b, t, near, Infinity)],
          [
            webgpu.frustumReverseZ(F64(), l, r, b, t, near, far),
            webgpu.frustumReverseZ(F64(), l, r, b, t, near, Infinity),
          ],
          [webgpu.perspectiveReverseZ(F64(), fovy, 1, near, far), webgpu.perspectiveReverseZ(F64(), fovy, 1, near)],
        ];
        for (const [a, b] of pairs) {
          for (let i = 0; i < 16; i++) {
            // out[10] of reverse-Z is near/far = 1e-200 against 0: absolutely tiny, not in ulps.
            if (b[i] === 0 && i === 10) expect(Math.abs(a[i])).toBeLessThan(1e-199);
            else expect(ulpDistance(a[i], b[i], "f64"), `entry ${i}`).toBeLessThanOrEqual(1);
          }
        }
      }),
      RUNS,
    );
  });
  it("orthoReverseZ keeps NaN in out[14] at far = Infinity (as mat4.ortho: no useful limit)", () => {
    const o = webgpu.orthoReverseZ(F64(), -1, 1, -1, 1, 0.1, Number.POSITIVE_INFINITY);
    expect(o[10]).toBe(0);
    expect(o[14]).toBeNaN();
  });
});

describe("projections: accuracy of the reverse-Z depth row against exact rationals", () => {
  const check = (name: string, got: ArrayLike<number>, want: [Rational, Rational], p: Precision) => {
    for (const [k, i] of [10, 14].entries()) {
      const x = got[i] as number;
      if (!inNormalRange(x, p)) continue;
      const e = ulpError(x, want[k] as Rational, p);
      note(`${name} out[${i}] vs exact (${p})`, e);
      expect(e, `${name} out[${i}] = ${x}`).toBeLessThanOrEqual(DEPTH_ULPS[p]);
    }
  };
  it(`perspectiveReverseZ and frustumReverseZ: within ${DEPTH_ULPS.f64} ulps (float64), correctly rounded (float32)`, () => {
    fc.assert(
      fc.property(planes, box, fovyArb, ([near, far], [l, r, b, t], fovy) => {
        const want = exactPerspectiveDepth(near, far);
        for (const [p, make] of [
          ["f64", F64],
          ["f32", F32],
        ] as const) {
          check("perspectiveReverseZ", webgpu.perspectiveReverseZ(make(), fovy, 1.5, near, far), want, p);
          check("frustumReverseZ", webgpu.frustumReverseZ(make(), l, r, b, t, near, far), want, p);
        }
      }),
      RUNS,
    );
  });
  it(`orthoReverseZ: within ${DEPTH_ULPS.f64} ulps (float64), correctly rounded (float32), near and far of any sign`, () => {
    fc.assert(
      fc.property(fc.oneof(orthoPlanes, planes), box, ([near, far], [l, r, b, t]) => {
        const want = exactOrthoDepth(near, far);
        check("orthoReverseZ", webgpu.orthoReverseZ(F64(), l, r, b, t, near, far), want, "f64");
        check("orthoReverseZ", webgpu.orthoReverseZ(F32(), l, r, b, t, near, far), want, "f32");
      }),
      RUNS,
    );
  });
});

describe("projections: reverse-Z is ZO followed by z → w − z (depth → 1 − depth)", () => {
  type Pair = { name: string; rev: (o: Float64Array | Float32Array) => ArrayLike<number>; zo: () => ArrayLike<number> };
  /** Rows 0, 1, 3 equal bit for bit; row 2 of rev against (row 3 − row 2) of zo, exactly. */
  function checkIdentity(name: string, rev: ArrayLike<number>, zo: ArrayLike<number>, p: Precision) {
    for (let i = 0; i < 16; i++) {
      if (i % 4 !== 2) {
        expect(Object.is(rev[i], zo[i]), `${name} entry ${i}: ${rev[i]} vs ${zo[i]}`).toBe(true);
        continue;
      }
      const z = zo[i] as number;
      const w = zo[i + 1] as number;
      const r = rev[i] as number;
      if (![z, w, r].every(Number.isFinite)) continue; // special inputs: NaN or ±Infinity, as ZO gives
      const scale = Math.max(Math.abs(z), Math.abs(w));
      if (!inNormalRange(scale, p) || !inNormalRange(r, p)) continue;
      // |r − (w − z)|, exactly, in ulps of the larger ZO entry
      const e = inUlpsOf(sub(R(r), sub(R(w), R(z))), R(scale), p);
      note(`identity ${name} (${p})`, e);
      expect(e, `${name} entry ${i}: ${r} vs ${w} − ${z}`).toBeLessThanOrEqual(IDENTITY_ULPS[p]);
    }
  }
  const run = (pair: Pair[], p: Precision) => {
    const make = p === "f64" ? F64 : F32;
    for (const { name, rev, zo } of pair) checkIdentity(name, rev(make()), zo(), p);
  };
  const pairsFor = (near: number, far: number, l: number, r: number, b: number, t: number, fovy: number): Pair[] => [
    {
      name: "perspectiveReverseZ / perspectiveZO",
      rev: (o) => webgpu.perspectiveReverseZ(o, fovy, 1.5, near, far),
      zo: () => mat4.perspectiveZO(F64(), fovy, 1.5, near, far),
    },
    {
      name: "frustumReverseZ / frustumZO",
      rev: (o) => webgpu.frustumReverseZ(o, l, r, b, t, near, far),
      zo: () => webgpu.frustumZO(F64(), l, r, b, t, near, far),
    },
    {
      name: "orthoReverseZ / orthoZO",
      rev: (o) => webgpu.orthoReverseZ(o, l, r, b, t, near, far),
      zo: () => mat4.orthoZO(F64(), l, r, b, t, near, far),
    },
  ];
  it(`holds within ${IDENTITY_ULPS.f64} ulps (float64), 1.5 (float32) for random planes (Float64Array and Float32Array)`, () => {
    fc.assert(
      fc.property(planes, box, fovyArb, ([near, far], [l, r, b, t], fovy) => {
        const pairs = pairsFor(near, far, l, r, b, t, fovy);
        run(pairs, "f64");
        // In float32 both sides are stored: compare against the ZO matrix rounded the same way.
        for (const { name, rev, zo } of pairs) checkIdentity(name, rev(F32()), Float32Array.from(zo()), "f32");
      }),
      RUNS,
    );
  });
  it("holds for special inputs (0, −0, NaN, ±Infinity, 1e±30, subnormals) where no step under- or overflows", () => {
    let checked = 0;
    fc.assert(
      fc.property(fc.tuple(special, special, special, special, special, special, special), (v) => {
        const [near, far, l, r, b, t, fovy] = v;
        if (!normalSteps(near, far)) return; // both sides lose precision in a subnormal or overflow
        checked++;
        run(pairsFor(near, far, l, r, b, t, fovy), "f64");
      }),
      RUNS,
    );
    note("identity: special-input cases checked (a count, not ulps)", checked);
    expect(checked).toBeGreaterThan(RUNS.numRuns / 20); // the filter leaves real cases
  });
  it("and in clip space: for points p, (R·p).z = (Z·p).w − (Z·p).z within rounding", () => {
    const point = fc.tuple(bound, bound, fc.double({ min: -1e4, max: -1e-3, noNaN: true }));
    fc.assert(
      fc.property(planes, fovyArb, point, ([near, far], fovy, [x, y, z]) => {
        const rev = webgpu.perspectiveReverseZ(F64(), fovy, 1.5, near, far);
        const zo = mat4.perspectiveZO(F64(), fovy, 1.5, near, far);
        const clip = (m: ArrayLike<number>, row: number) =>
          m[row]! * x + m[row + 4]! * y + m[row + 8]! * z + m[row + 12]!;
        const zr = clip(rev, 2);
        const expected = clip(zo, 3) - clip(zo, 2);
        // the terms' magnitudes bound the rounding of both sides
        const scale = Math.abs(zo[10]! * z) + Math.abs(zo[14]!) + Math.abs(z);
        expect(Math.abs(zr - expected)).toBeLessThanOrEqual(8 * Number.EPSILON * scale);
      }),
      RUNS,
    );
  });
});

describe("projections: against wgpu-matrix 3.4.2 (ulps per entry)", () => {
  const precisions: Array<[Precision, typeof F64 | typeof F32, typeof wmat4d | typeof wmat4]> = [
    ["f64", F64, wmat4d],
    ["f32", F32, wmat4],
  ];
  const compare = (
    name: string,
    ours: ArrayLike<number>,
    theirs: ArrayLike<number>,
    p: Precision,
    entries = [...Array(16).keys()],
    allowed = WGPU_ULPS[p],
  ) => {
    let worst = 0;
    for (const i of entries) {
      const d = ulpDistance(ours[i] as number, theirs[i] as number, p);
      // wgpu-matrix writes −0 where glmx writes 0 in some zero entries: count a signed zero as 0 ulps
      worst = Math.max(worst, ours[i] === 0 && theirs[i] === 0 ? 0 : d);
    }
    note(`${name} vs wgpu-matrix (${p})`, worst);
    expect(worst, `${name} ${p}: ${Array.from(ours)} vs ${Array.from(theirs)}`).toBeLessThanOrEqual(allowed);
  };
  it("perspectiveReverseZ = perspectiveReverseZ; perspectiveZO = perspective (finite and infinite far)", () => {
    fc.assert(
      fc.property(planes, fovyArb, aspectArb, fc.boolean(), ([near, far0], fovy, aspect, inf) => {
        const far = inf ? Number.POSITIVE_INFINITY : far0;
        for (const [p, make, w] of precisions) {
          compare(
            "perspectiveReverseZ",
            webgpu.perspectiveReverseZ(make(), fovy, aspect, near, far),
            w.perspectiveReverseZ(fovy, aspect, near, far),
            p,
          );
          const zo = mat4.perspectiveZO(make(), fovy, aspect, near, far) as ArrayLike<number>;
          const theirs = w.perspective(fovy, aspect, near, far);
          const xy = [0, 5];
          const others = [...Array(16).keys()].filter((i) => !xy.includes(i));
          compare("perspectiveZO (out[0], out[5])", zo, theirs, p, xy, WGPU_PERSPECTIVE_XY_ULPS[p]);
          compare("perspectiveZO (other entries)", zo, theirs, p, others);
          if (p === "f64") {
            // who is right: both f = out[5] against the exact cotangent
            const cot = cotangent(fovy / 2);
            note("perspectiveZO out[5] vs exact cot (f64)", ulpError(zo[5] as number, cot, "f64"));
            note("wgpu-matrix perspective out[5] vs exact cot (f64)", ulpError(theirs[5] as number, cot, "f64"));
            expect(ulpError(zo[5] as number, cot, "f64")).toBeLessThanOrEqual(COT_ULPS);
          }
        }
      }),
      RUNS,
    );
  });
  it("frustumReverseZ = frustumReverseZ; frustumZO = frustum (finite far; wgpu's frustum has no infinite form)", () => {
    fc.assert(
      fc.property(planes, box, fc.boolean(), ([near, far0], [l, r, b, t], inf) => {
        for (const [p, make, w] of precisions) {
          const far = inf ? Number.POSITIVE_INFINITY : far0;
          compare(
            "frustumReverseZ",
            webgpu.frustumReverseZ(make(), l, r, b, t, near, far),
            w.frustumReverseZ(l, r, b, t, near, far),
            p,
          );
          compare("frustumZO", webgpu.frustumZO(make(), l, r, b, t, near, far0), w.frustum(l, r, b, t, near, far0), p);
        }
      }),
      RUNS,
    );
  });
  it("orthoZO = ortho; orthoReverseZ = ortho then z → 1 − z (wgpu-matrix has no reverse-Z ortho)", () => {
    fc.assert(
      fc.property(fc.oneof(orthoPlanes, planes), box, ([near, far], [l, r, b, t]) => {
        for (const [p, make, w] of precisions) {
          compare(
            "orthoZO",
            mat4.orthoZO(make(), l, r, b, t, near, far) as ArrayLike<number>,
            w.ortho(l, r, b, t, near, far),
            p,
          );
          // wgpu-matrix's ortho with near and far swapped is the reverse-Z ortho: z = −near → 1.
          compare(
            "orthoReverseZ",
            webgpu.orthoReverseZ(make(), l, r, b, t, near, far),
            w.ortho(l, r, b, t, far, near),
            p,
          );
        }
      }),
      RUNS,
    );
  });
});

// ---------------------------------------------------------------------------------------------
// WGSL layouts

const finite = fc.double({ min: -1e6, max: 1e6, noNaN: true });
const mat3Arb = fc.oneof(
  { weight: 4, arbitrary: fc.array(finite, { minLength: 9, maxLength: 9 }) },
  { weight: 1, arbitrary: fc.array(special, { minLength: 9, maxLength: 9 }) },
);
const mat4Arb = fc.oneof(
  { weight: 4, arbitrary: fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 16, maxLength: 16 }) },
  { weight: 1, arbitrary: fc.array(special, { minLength: 16, maxLength: 16 }) },
);
/** The 12-float layout written by hand: column j at 4j, padding 0. */
const padded = (m: ArrayLike<number>) => [0, 1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1].map((i) => (i < 0 ? 0 : m[i]!));

describe("mat3.toPadded / fromPadded / normalFromMat4Padded (WGSL mat3x3<f32>)", () => {
  /** A mat3 or mat4 input in each container. */
  const inputs = (m: number[]) => [m, new Float32Array(m), new Float64Array(m)];
  it("toPadded writes the columns at 0, 4, 8 with zero padding, at any offset; fromPadded reads them back", () => {
    fc.assert(
      fc.property(mat3Arb, fc.integer({ min: 0, max: 8 }), fc.integer({ min: 0, max: 4 }), (m, offset, extra) => {
        for (const input of inputs(m)) {
          const out = new Float32Array(offset + 12 + extra).fill(Number.NaN);
          const before = Array.from(out);
          expect(wgsl.toPadded(out, input, offset)).toBe(out);
          const want = padded(input).map(Math.fround);
          expect(sameBits(Array.from(out).slice(offset, offset + 12), want)).toBe(true);
          // nothing outside the 12 floats changes
          expect(sameBits(Array.from(out).slice(0, offset), before.slice(0, offset))).toBe(true);
          expect(sameBits(Array.from(out).slice(offset + 12), before.slice(offset + 12))).toBe(true);
          // and it reads back, into every container, to the matrix rounded once to float32
          for (const make of Object.values(CONTAINERS)) {
            const back = make(9);
            expect(wgsl.fromPadded(back, out, offset)).toBe(back);
            expect(sameBits(back, Array.from(input, Math.fround))).toBe(true);
          }
        }
      }),
      RUNS,
    );
  });
  it("a buffer too short, or an offset that is negative or not an integer: null, nothing written", () => {
    const m = [1, 2, 3, 4, 5, 6, 7, 8, 9];
    for (const [length, offset] of [
      [11, 0],
      [12, 1],
      [0, 0],
      [20, -1],
      [20, 0.5],
      [20, Number.NaN],
      [20, Number.POSITIVE_INFINITY],
    ] as const) {
      const out = new Float32Array(length).fill(7);
      expect(wgsl.toPadded(out, m, offset), `${length} ${offset}`).toBeNull();
      expect(wgsl.normalFromMat4Padded(out, mat4.create(), offset)).toBeNull();
      expect(Array.from(out).every((x) => x === 7)).toBe(true);
    }
    // reading needs 11 floats (the last padding float may be missing); fewer: null, out unchanged
    const out = [1, 1, 1, 1, 1, 1, 1, 1, 1];
    expect(wgsl.fromPadded(out, new Float32Array(12), -1)).toBeNull();
    expect(wgsl.fromPadded(out, new Float32Array(10), 0)).toBeNull();
    expect(wgsl.fromPadded(out, new Float32Array(12), 2)).toBeNull();
    expect(out).toEqual([1, 1, 1, 1, 1, 1, 1, 1, 1]);
    expect(wgsl.fromPadded(out, new Float32Array([1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9]), 0)).toEqual([
      1, 2, 3, 4, 5, 6, 7, 8, 9,
    ]);
  });
  it("out may alias the input: toPadded(buf, buf) and fromPadded(buf, buf) read everything first", () => {
    fc.assert(
      fc.property(mat3Arb, (m) => {
        const buf = new Float32Array(12);
        buf.set(m);
        const m32 = Array.from(buf.subarray(0, 9));
        expect(sameBits(wgsl.toPadded(buf, buf)!, padded(m32))).toBe(true);
        expect(sameBits(wgsl.fromPadded(buf, buf)!.subarray(0, 9), m32)).toBe(true);
      }),
      RUNS,
    );
  });
  it("normalFromMat4Padded = toPadded of gl-matrix's mat3.normalFromMat4, bit for bit; singular: null", () => {
    fc.assert(
      fc.property(mat4Arb, fc.integer({ min: 0, max: 4 }), (a, offset) => {
        for (const input of inputs(a)) {
          const out = new Float32Array(offset + 12).fill(5);
          const theirs = gl.mat3.normalFromMat4(new Float32Array(9), input as gl.mat4);
          const ours = wgsl.normalFromMat4Padded(out, input, offset);
          if (theirs === null) {
            expect(ours).toBeNull();
            expect(Array.from(out).every((x) => x === 5)).toBe(true);
          } else {
            expect(ours).toBe(out);
            expect(sameBits(Array.from(out).slice(offset), padded(theirs))).toBe(true);
          }
        }
      }),
      RUNS,
    );
    const singular = [1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 0, 0, 0, 1, 1];
    expect(wgsl.normalFromMat4Padded(new Float32Array(12), singular)).toBeNull();
    expect(wgsl.normalFromMat4Padded(new Float32Array(12), new Array(16).fill(0))).toBeNull();
  });
  it("WGSL_MAT3_FLOATS is 12: mat3x3<f32> is 48 bytes", () => expect(wgsl.WGSL_MAT3_FLOATS).toBe(12));
});

describe("batch: vec3s at WGSL's 16-byte array stride", () => {
  const vec3s = fc
    .array(fc.oneof({ weight: 6, arbitrary: finite }, { weight: 1, arbitrary: special }), { maxLength: 3 * 80 })
    .map((xs) => new Float32Array(xs.slice(0, xs.length - (xs.length % 3))));
  const sentinel = -12345;
  afterAll(() => batch.setBackend("auto"));

  it("padVec3s spreads vec3 i to 4i…4i+2, leaves every 4th float, and never writes past out", () => {
    fc.assert(
      fc.property(
        vec3s,
        fc.integer({ min: 0, max: 300 }),
        fc.option(fc.integer({ min: -2, max: 90 })),
        (v, len, count) => {
          const big = new Float32Array(len + 8).fill(sentinel);
          const out = big.subarray(0, len);
          expect(wgslBatch.padVec3s(out, v, count ?? undefined)).toBe(out);
          const fit = Math.min(v.length / 3, len >= 3 ? Math.floor((len - 3) / 4) + 1 : 0);
          const n = count == null ? fit : Math.max(0, Math.min(count, fit));
          for (let i = 0; i < len + 8; i++) {
            const slot = Math.floor(i / 4);
            const want = slot < n && i % 4 < 3 ? v[3 * slot + (i % 4)]! : sentinel;
            expect(Object.is(big[i], want), `float ${i}`).toBe(true);
          }
          // and back
          const back = new Float32Array(3 * n);
          wgslBatch.unpadVec3s(back, out, n);
          expect(sameBits(back, v.subarray(0, 3 * n))).toBe(true);
        },
      ),
      RUNS,
    );
  });
  it("padVec3s and unpadVec3s in place (out is the input)", () => {
    fc.assert(
      fc.property(vec3s, (v) => {
        const n = v.length / 3;
        const buf = new Float32Array(4 * n).fill(sentinel);
        buf.set(v);
        wgslBatch.padVec3s(buf, buf);
        for (let i = 0; i < n; i++) {
          expect(sameBits(buf.subarray(4 * i, 4 * i + 3), v.subarray(3 * i, 3 * i + 3))).toBe(true);
        }
        wgslBatch.unpadVec3s(buf, buf);
        expect(sameBits(buf.subarray(0, 3 * n), v)).toBe(true);
      }),
      RUNS,
    );
  });
  it("transformPointsPadded / transformNormalsPadded, js backend: vec3.transformMat4 and the normal transform, bit for bit", () => {
    batch.setBackend("js");
    fc.assert(
      fc.property(vec3s, mat4Arb, (v, m) => {
        const n = v.length / 3;
        const out = new Float32Array(4 * n).fill(sentinel);
        wgslBatch.transformPointsPadded(out, v, m);
        const normals = new Float32Array(4 * n).fill(sentinel);
        wgslBatch.transformNormalsPadded(normals, v, m);
        const wantNormals = batch.transformNormals(new Float32Array(3 * n), v, m);
        for (let i = 0; i < n; i++) {
          const p = gl.vec3.transformMat4(new Float32Array(3), v.subarray(3 * i, 3 * i + 3), m as gl.mat4);
          expect(sameBits(out.subarray(4 * i, 4 * i + 3), p), `point ${i}`).toBe(true);
          expect(sameBits(normals.subarray(4 * i, 4 * i + 3), wantNormals.subarray(3 * i, 3 * i + 3))).toBe(true);
          expect(out[4 * i + 3]).toBe(sentinel);
        }
      }),
      RUNS,
    );
  });
  it.skipIf(!batch.hasWasmSimd())(
    "transformPointsPadded, wasm backend: the same bits as batch's packed wasm kernel",
    () => {
      batch.setBackend("wasm");
      fc.assert(
        fc.property(vec3s, mat4Arb, (v, m) => {
          const n = v.length / 3;
          const out = batch.allocate(4 * n);
          wgslBatch.transformPointsPadded(out, v, m);
          const want = batch.transformPoints(new Float32Array(3 * n), v, m);
          expect(sameBits(wgslBatch.unpadVec3s(new Float32Array(3 * n), out), want)).toBe(true);
        }),
        RUNS,
      );
    },
  );
});
