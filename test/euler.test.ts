/**
 * Euler angles in all 24 sequences (docs/euler.md): quat / mat3 / mat4 `fromEulerAngles` and
 * `getEulerAngles` against an independent product of axis rotations, gl-matrix's
 * `quat.fromEuler`, three.js's Euler, and their own round trips; the gimbal-lock rule, ranges,
 * scale, containers and aliasing. Accuracy against a 40-digit reference: euler-accuracy.test.ts.
 */
import fc from "fast-check";
import * as gl from "gl-matrix";
import { Euler, Matrix4, Quaternion } from "three";
import { describe, expect, it } from "vitest";
import * as xmat3 from "../src/extensions/mat3.js";
import * as xmat4 from "../src/extensions/mat4.js";
import * as xquat from "../src/extensions/quat.js";
import * as mat3 from "../src/mat3.js";
import type { EulerSequence } from "../src/types.js";
import { isProper, productOfAxisRotations, SEQUENCES } from "./harness/euler.js";
import { ulpsApart } from "./harness/ulp.js";

// ---------------------------------------------------------------------------------------------
// Tolerances

/** Two float64 constructions of the same unit quaternion or rotation matrix: a few ε each. */
const F64 = 1e-15;
/**
 * Angles back from their own rotation with the middle angle at least 1e-3 from its limit:
 * the first and third are conditioned by 1/cos(δ) ≤ 1e3, so ~1e3·ε ≈ 2e-13; 1e-12 is safe.
 */
const ANGLES_AWAY = 1e-12;
/** A rotation reproduced by the extracted angles outside the lock band: a few ε (measured ≤ 4ε). */
const REPRODUCE = 2e-15;
/**
 * A rotation reproduced at the lock (middle angle within 1e-9 of its limit): setting the third
 * angle to 0 moves the rotation by about 2δ; measured at most 1.8e-9 rad in
 * euler-accuracy.test.ts, and held to this bound.
 */
const REPRODUCE_LOCK = 5e-9;
/** The distance of the middle angle from its nearest limit. */
function lockDistance(middle: number, sequence: string): number {
  return isProper(sequence) ? Math.min(middle, Math.PI - middle) : Math.PI / 2 - Math.abs(middle);
}
/**
 * What a rotation → angles → rotation trip may move: a few ε, plus, in the lock band
 * (δ ≤ ~1e-9, where the third angle is set to 0), at most 2π·δ.
 */
function reproduceBound(form: Form, angles: ArrayLike<number>, sequence: string): number {
  const d = lockDistance(angles[1] as number, sequence);
  return (form === "quat" ? REPRODUCE : 2 * REPRODUCE) + (d <= 1.1e-9 ? 2 * Math.PI * d : 0);
}
/** three.js reads the middle angle with asin (error ~ε/cos δ) and builds through float64 too. */
const THREE_ANGLES = 1e-11;
const RUNS = { numRuns: Number(process.env.EULER_RUNS ?? 60) };

// ---------------------------------------------------------------------------------------------
// Independent constructions (gl-matrix 3.4.4's setAxisAngle and multiply, float64)

const f64 = (n: number) => new Float64Array(n);

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs((a[i] as number) - (b[i] as number)));
  return d;
}
/** Distance between the rotations of quaternions a and b (q and −q are the same rotation). */
function quatDistance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const minus = Array.from(b, (x) => -x);
  return Math.min(maxDiff(a, b), maxDiff(a, minus));
}
/** |a − b| modulo 2π. */
function angleDiff(a: number, b: number): number {
  const d = Math.abs(a - b) % (2 * Math.PI);
  return Math.min(d, 2 * Math.PI - d);
}
function expectAtMost(actual: number, bound: number, what: string): void {
  expect(actual, `${what}: ${actual} > ${bound}`).toBeLessThanOrEqual(bound);
}
function expectRanges(a: ArrayLike<number>, sequence: string): void {
  const [a1, a2, a3] = [a[0] as number, a[1] as number, a[2] as number];
  expect(a1 > -Math.PI && a1 <= Math.PI, `first ${a1}`).toBe(true);
  expect(a3 > -Math.PI && a3 <= Math.PI, `third ${a3}`).toBe(true);
  if (isProper(sequence)) expect(a2 >= 0 && a2 <= Math.PI, `middle ${a2}`).toBe(true);
  else expect(a2 >= -Math.PI / 2 && a2 <= Math.PI / 2, `middle ${a2}`).toBe(true);
}

// ---------------------------------------------------------------------------------------------
// Generators

const anyAngle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
/** The middle angle at least `minDelta` from the lock, for the sequence's range. */
function middleAway(sequence: string, minDelta: number): fc.Arbitrary<number> {
  return isProper(sequence)
    ? fc.double({ min: minDelta, max: Math.PI - minDelta, noNaN: true })
    : fc.double({ min: -Math.PI / 2 + minDelta, max: Math.PI / 2 - minDelta, noNaN: true });
}
/** The middle angle at distance δ ∈ [lo, hi] from one of its limits (either side inward). */
function middleNearLock(sequence: string, lo: number, hi: number): fc.Arbitrary<number> {
  return fc.tuple(fc.boolean(), fc.double({ min: lo, max: hi, noNaN: true })).map(([upper, d]) => {
    if (isProper(sequence)) return upper ? Math.PI - d : d;
    return upper ? Math.PI / 2 - d : -Math.PI / 2 + d;
  });
}
const unitQuat = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter((q) => Math.hypot(...q) > 1e-3)
  .map((q) => {
    const l = Math.hypot(...q);
    return q.map((v) => v / l);
  });

/** The three forms: build from angles, read angles back, and the rotation as a quaternion. */
const FORMS = {
  quat: {
    from: (a: readonly number[], s: EulerSequence) => xquat.fromEulerAngles(f64(4), a[0]!, a[1]!, a[2]!, s),
    get: (x: Float64Array | number[], s: EulerSequence) => xquat.getEulerAngles(f64(3), x, s),
    ofQuat: (q: Float64Array | number[]) => Float64Array.from(q),
  },
  mat3: {
    from: (a: readonly number[], s: EulerSequence) => xmat3.fromEulerAngles(f64(9), a[0]!, a[1]!, a[2]!, s),
    get: (x: Float64Array | number[], s: EulerSequence) => xmat3.getEulerAngles(f64(3), x, s),
    ofQuat: (q: Float64Array | number[]) => mat3.fromQuat(f64(9), q),
  },
  mat4: {
    from: (a: readonly number[], s: EulerSequence) => xmat4.fromEulerAngles(f64(16), a[0]!, a[1]!, a[2]!, s),
    get: (x: Float64Array | number[], s: EulerSequence) => xmat4.getEulerAngles(f64(3), x, s),
    ofQuat: (q: Float64Array | number[]) => gl.mat4.fromQuat(f64(16), q) as Float64Array,
  },
} as const;
type Form = keyof typeof FORMS;
const FORM_NAMES = Object.keys(FORMS) as Form[];

/** The rotation of form `form` built from `angles`, compared with the exact rotation of `q`. */
function reproductionError(
  form: Form,
  angles: ArrayLike<number>,
  q: Float64Array | number[],
  s: EulerSequence,
): number {
  const back = FORMS[form].from(Array.from(angles), s);
  return form === "quat" ? quatDistance(back, q) : maxDiff(back, FORMS[form].ofQuat(q));
}

// ---------------------------------------------------------------------------------------------

describe("fromEulerAngles: the convention (docs/euler.md)", () => {
  it("there are 24 sequences, and any other string throws a RangeError without writing out", () => {
    expect(new Set(SEQUENCES).size).toBe(24);
    for (const bad of ["xxy", "xy", "XYz", "", "constructor", "toString", "abc"]) {
      const out = f64(4).fill(7);
      expect(() => xquat.fromEulerAngles(out, 1, 2, 3, bad as EulerSequence)).toThrow(RangeError);
      expect(() => xquat.getEulerAngles(f64(3), [0, 0, 0, 1], bad as EulerSequence)).toThrow(RangeError);
      expect(() => xmat3.fromEulerAngles(f64(9), 1, 2, 3, bad as EulerSequence)).toThrow(RangeError);
      expect(() => xmat4.getEulerAngles(f64(3), f64(16), bad as EulerSequence)).toThrow(RangeError);
      expect(Array.from(out)).toEqual([7, 7, 7, 7]);
    }
  });

  it.each(SEQUENCES)("%s: quat is the product of the axis rotations, first angle applied first", (s) => {
    fc.assert(
      fc.property(anyAngle, anyAngle, anyAngle, (a1, a2, a3) => {
        const q = xquat.fromEulerAngles(f64(4), a1, a2, a3, s);
        expectAtMost(maxDiff(q, productOfAxisRotations([a1, a2, a3], s)), F64, "q vs product");
        expectAtMost(Math.abs(Math.hypot(...q) - 1), F64, "|q| − 1");
      }),
      RUNS,
    );
  });

  it("lowercase is extrinsic: 'xyz' turns about world x first, then world y, then world z", () => {
    // a point on +y, turned 90° about x lands on +z; then 90° about world y takes +z to +x
    const q = xquat.fromEulerAngles(f64(4), Math.PI / 2, Math.PI / 2, 0, "xyz");
    const p = gl.vec3.transformQuat(f64(3), [0, 1, 0], q);
    expectAtMost(maxDiff(p, [1, 0, 0]), F64, "extrinsic");
    // intrinsic 'XYZ': after 90° about x, the body's y axis is world z: +z stays +z ... then
    // the point (on body y = world z) turns about world z, staying at +z
    const r = xquat.fromEulerAngles(f64(4), Math.PI / 2, Math.PI / 2, 0, "XYZ");
    expectAtMost(maxDiff(gl.vec3.transformQuat(f64(3), [0, 1, 0], r), [0, 0, 1]), F64, "intrinsic");
    // extrinsic "ijk" (a, b, c) is intrinsic "KJI" (c, b, a)
    fc.assert(
      fc.property(anyAngle, anyAngle, anyAngle, fc.constantFrom(...SEQUENCES), (a1, a2, a3, s) => {
        const other = [...s].reverse().join("");
        const flipped = (other === other.toLowerCase() ? other.toUpperCase() : other.toLowerCase()) as EulerSequence;
        const q = xquat.fromEulerAngles(f64(4), a1, a2, a3, s);
        expectAtMost(maxDiff(q, xquat.fromEulerAngles(f64(4), a3, a2, a1, flipped)), F64, `${s} vs ${flipped}`);
      }),
      RUNS,
    );
  });

  it.each(SEQUENCES)("%s: mat3 and mat4 are the matrix of the same rotation", (s) => {
    fc.assert(
      fc.property(anyAngle, anyAngle, anyAngle, (a1, a2, a3) => {
        const q = productOfAxisRotations([a1, a2, a3], s);
        const m3 = xmat3.fromEulerAngles(f64(9), a1, a2, a3, s);
        expectAtMost(maxDiff(m3, mat3.fromQuat(f64(9), q)), 2 * F64, "mat3");
        const m4 = xmat4.fromEulerAngles(f64(16), a1, a2, a3, s);
        expect(Array.from(mat3.fromMat4(f64(9), m4))).toEqual(Array.from(m3));
        expect([m4[3], m4[7], m4[11], m4[12], m4[13], m4[14], m4[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
      }),
      RUNS,
    );
  });
});

describe("gl-matrix's quat.fromEuler(out, x°, y°, z°, order) is fromEulerAngles with ORDER (intrinsic) and the radians in the order's letters", () => {
  const ulps = (a: number, b: number) => ulpsApart(a, b, "f64");
  it.each(["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"] as const)("order %s: within 4 ulp, and bit for bit", (order) => {
    // Below 1e-300° the half angle in radians is subnormal: x·(π/180)·0.5 and gl-matrix's
    // x·(π/360) then round differently on the subnormal grid (checked separately below).
    const deg = fc
      .oneof(fc.constant(0), fc.double({ min: 1e-300, max: 720, noNaN: true }))
      .chain((d) => fc.constantFrom(d, -d));
    fc.assert(
      fc.property(deg, deg, deg, (x, y, z) => {
        const theirs = gl.quat.fromEuler(f64(4), x, y, z, order);
        const sequence = order.toUpperCase() as EulerSequence;
        const rad = { x: gl.glMatrix.toRadian(x), y: gl.glMatrix.toRadian(y), z: gl.glMatrix.toRadian(z) };
        const [a1, a2, a3] = [...order].map((l) => rad[l as "x" | "y" | "z"]) as [number, number, number];
        const ours = xquat.fromEulerAngles(f64(4), a1, a2, a3, sequence);
        for (let i = 0; i < 4; i++) expectAtMost(ulps(ours[i]!, theirs[i]!), 4, `component ${i}`);
        // in fact bit for bit: the same products in the same order
        expect(Array.from(ours)).toEqual(Array.from(theirs));
      }),
      { numRuns: 300 },
    );
  });
  it("subnormal half angles (below ~1e-305 rad) differ by a few units of 2^-1074 at most", () => {
    for (const d of [2.55e-321, -3e-310, 1e-306, 5e-324]) {
      for (const order of ["xyz", "zyx", "yxz"] as const) {
        const theirs = gl.quat.fromEuler(f64(4), d, -d, d, order);
        const r = gl.glMatrix.toRadian(d);
        const rad = { x: r, y: -r, z: r };
        const [a1, a2, a3] = [...order].map((l) => rad[l as "x" | "y" | "z"]) as [number, number, number];
        const ours = xquat.fromEulerAngles(f64(4), a1, a2, a3, order.toUpperCase() as EulerSequence);
        expectAtMost(maxDiff(ours, theirs), 8 * 2 ** -1074, `${d}° ${order}`);
      }
    }
  });
});

describe("three.js 0.187.0: Euler(x, y, z, ORDER) is the intrinsic sequence ORDER with the angles in its letters' order", () => {
  const ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"] as const;
  /** Our angles in sequence order from three's (x, y, z). */
  const ours = (e: { x: number; y: number; z: number }, order: string) =>
    [...order.toLowerCase()].map((l) => e[l as "x" | "y" | "z"]);
  it.each(ORDERS)("%s: Quaternion.setFromEuler and Matrix4.makeRotationFromEuler", (order) => {
    fc.assert(
      fc.property(anyAngle, anyAngle, anyAngle, (x, y, z) => {
        const e = new Euler(x, y, z, order);
        const a = ours(e, order);
        const tq = new Quaternion().setFromEuler(e);
        const q = xquat.fromEulerAngles(f64(4), a[0]!, a[1]!, a[2]!, order);
        expectAtMost(maxDiff(q, [tq.x, tq.y, tq.z, tq.w]), F64, "quat");
        const tm = new Matrix4().makeRotationFromEuler(e);
        expectAtMost(maxDiff(xmat4.fromEulerAngles(f64(16), a[0]!, a[1]!, a[2]!, order), tm.elements), F64, "mat4");
        // the extrinsic reading of the same rotation: reversed letters and angles
        const rev = [...order.toLowerCase()].reverse().join("") as EulerSequence;
        expectAtMost(maxDiff(xquat.fromEulerAngles(f64(4), a[2]!, a[1]!, a[0]!, rev), q), F64, rev);
      }),
      RUNS,
    );
  });
  it.each(ORDERS)(
    "%s: Euler.setFromRotationMatrix / setFromQuaternion give our angles (middle ≥ 1e-3 from the lock, beyond three's threshold)",
    (order) => {
      fc.assert(
        fc.property(anyAngle, middleAway(order, 1e-3), anyAngle, (a1, a2, a3) => {
          const m = xmat4.fromEulerAngles(f64(16), a1, a2, a3, order);
          const q = xquat.fromEulerAngles(f64(4), a1, a2, a3, order);
          const fromM = new Euler().setFromRotationMatrix(new Matrix4().fromArray(Array.from(m)), order);
          const fromQ = new Euler().setFromQuaternion(new Quaternion(q[0], q[1], q[2], q[3]), order);
          const mine = xmat4.getEulerAngles(f64(3), m, order);
          const mineQ = xquat.getEulerAngles(f64(3), q, order);
          const tm = ours(fromM, order);
          const tq = ours(fromQ, order);
          for (let i = 0; i < 3; i++) {
            expectAtMost(angleDiff(mine[i]!, tm[i]!), THREE_ANGLES, `matrix angle ${i}`);
            expectAtMost(angleDiff(mineQ[i]!, tq[i]!), THREE_ANGLES, `quat angle ${i}`);
          }
        }),
        RUNS,
      );
    },
  );
  it.each(ORDERS)("%s: at the exact lock both set the third angle to 0 and agree on the first", (order) => {
    fc.assert(
      fc.property(anyAngle, fc.constantFrom(-Math.PI / 2, Math.PI / 2), anyAngle, (a1, a2, a3) => {
        const m = xmat4.fromEulerAngles(f64(16), a1, a2, a3, order);
        const three = ours(new Euler().setFromRotationMatrix(new Matrix4().fromArray(Array.from(m)), order), order);
        const mine = xmat4.getEulerAngles(f64(3), m, order);
        expect(mine[2]).toBe(0);
        expect(Math.abs(three[2]!)).toBe(0);
        expectAtMost(angleDiff(mine[0]!, three[0]!), 1e-15, "first");
        expectAtMost(Math.abs(mine[1]! - three[1]!), 1e-7, "middle (three: asin of a clamped entry)");
      }),
      RUNS,
    );
  });
});

describe("getEulerAngles: round trips, ranges, the gimbal lock", () => {
  for (const form of FORM_NAMES) {
    it.each(SEQUENCES)(`${form} %s: angles back (middle ≥ 1e-3 from the lock), in range`, (s) => {
      fc.assert(
        fc.property(anyAngle, middleAway(s, 1e-3), anyAngle, (a1, a2, a3) => {
          const back = FORMS[form].get(FORMS[form].from([a1, a2, a3], s), s);
          expectRanges(back, s);
          expectAtMost(angleDiff(back[0]!, a1), ANGLES_AWAY, "first");
          expectAtMost(Math.abs(back[1]! - a2), ANGLES_AWAY, "middle");
          expectAtMost(angleDiff(back[2]!, a3), ANGLES_AWAY, "third");
        }),
        RUNS,
      );
    });
    it.each(SEQUENCES)(`${form} %s: any rotation → angles → the same rotation`, (s) => {
      fc.assert(
        fc.property(unitQuat, (q) => {
          const back = FORMS[form].get(FORMS[form].ofQuat(q), s);
          expectRanges(back, s);
          expectAtMost(reproductionError(form, back, q, s), reproduceBound(form, back, s), "rotation");
        }),
        RUNS,
      );
    });
    it.each(SEQUENCES)(`${form} %s: middle angle 1e-9 to 1e-7 from the lock: reproduces the rotation`, (s) => {
      fc.assert(
        fc.property(anyAngle, middleNearLock(s, 1.1e-9, 1e-7), anyAngle, (a1, a2, a3) => {
          const q = xquat.fromEulerAngles(f64(4), a1, a2, a3, s);
          const back = FORMS[form].get(FORMS[form].ofQuat(q), s);
          expectRanges(back, s);
          expectAtMost(reproductionError(form, back, q, s), form === "quat" ? REPRODUCE : 2 * REPRODUCE, "rotation");
        }),
        RUNS,
      );
    });
    it.each(SEQUENCES)(`${form} %s: at the lock (within 1e-9, and exactly): third 0, first carries it all`, (s) => {
      const limit = fc.oneof(
        middleNearLock(s, 0, 0.9e-9),
        fc.constantFrom(...(isProper(s) ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2])),
      );
      fc.assert(
        fc.property(anyAngle, limit, anyAngle, (a1, a2, a3) => {
          const q = xquat.fromEulerAngles(f64(4), a1, a2, a3, s);
          const back = FORMS[form].get(FORMS[form].ofQuat(q), s);
          expectRanges(back, s);
          expect(back[2]).toBe(0);
          expectAtMost(Math.abs(back[1]! - a2), 2e-15, "middle");
          expectAtMost(reproductionError(form, back, q, s), REPRODUCE_LOCK, "rotation");
        }),
        RUNS,
      );
    });
  }

  it.each(SEQUENCES)("%s: first or third angle at ±π comes back in (−π, π]", (s) => {
    const mid = isProper(s) ? 1 : 0.5;
    for (const [a1, a3] of [
      [Math.PI, 0.3],
      [-Math.PI, 0.3],
      [0.3, Math.PI],
      [0.3, -Math.PI],
      [-Math.PI, -Math.PI],
    ] as const) {
      for (const form of FORM_NAMES) {
        const back = FORMS[form].get(FORMS[form].from([a1, mid, a3], s), s);
        expectRanges(back, s);
        expectAtMost(angleDiff(back[0]!, a1) + angleDiff(back[2]!, a3), 1e-15, `${form} (${a1}, ${a3})`);
      }
    }
  });

  it("the zero quaternion and the zero matrix give [0, 0, 0] (possibly −0)", () => {
    const zeros = (a: ArrayLike<number>) => Array.from(a, (v) => v + 0);
    for (const s of SEQUENCES) {
      expect(zeros(xquat.getEulerAngles(f64(3), [0, 0, 0, 0], s))).toEqual([0, 0, 0]);
      expect(zeros(xmat3.getEulerAngles(f64(3), f64(9), s))).toEqual([0, 0, 0]);
      expect(zeros(xmat4.getEulerAngles(f64(3), f64(16), s))).toEqual([0, 0, 0]);
    }
  });
});

describe("scale: non-unit quaternions, uniformly scaled matrices", () => {
  // Scaling up by a power of two is exact in every step; scaling down can make an intermediate
  // product subnormal (and round), so there only the rotation is checked.
  const powersOfTwo = [8, 2 ** 500, 2 ** 1000];
  const factors = [2 ** -1000, 1e-300, 1e-160, 2 ** -500, 3e-7, 7.3, 1e160, 1e300];
  it.each(SEQUENCES)("%s: q·k and −q give q's angles (k = 2^n ≥ 1: bit for bit)", (s) => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const ref = xquat.getEulerAngles(f64(3), q, s);
        for (const k of powersOfTwo) {
          if (q.some((v) => v !== 0 && Math.abs(v) < 2 ** -1020)) continue; // a subnormal input
          const back = xquat.getEulerAngles(
            f64(3),
            q.map((v) => v * k),
            s,
          );
          expect(Array.from(back, (v) => v + 0)).toEqual(Array.from(ref, (v) => v + 0));
        }
        for (const k of [...factors, -1, -1e200]) {
          const back = xquat.getEulerAngles(
            f64(3),
            q.map((v) => v * k),
            s,
          );
          expectRanges(back, s);
          expectAtMost(reproductionError("quat", back, q, s), reproduceBound("quat", back, s), `k = ${k}`);
        }
      }),
      RUNS,
    );
  });
  it.each(SEQUENCES)("%s: k·R gives R's angles (k = 2^n ≥ 1: bit for bit; any k > 0 reproduces R)", (s) => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = mat3.fromQuat(f64(9), q);
        const ref = xmat3.getEulerAngles(f64(3), m, s);
        for (const k of powersOfTwo) {
          // bit for bit, up to the sign of a zero angle
          if (m.some((v) => v !== 0 && Math.abs(v) < 2 ** -1020)) continue; // a subnormal input
          const back = xmat3.getEulerAngles(
            f64(3),
            m.map((v) => v * k),
            s,
          );
          expect(Array.from(back, (v) => v + 0)).toEqual(Array.from(ref, (v) => v + 0));
        }
        for (const k of factors) {
          const back = xmat3.getEulerAngles(
            f64(3),
            m.map((v) => v * k),
            s,
          );
          expectRanges(back, s);
          expectAtMost(reproductionError("mat3", back, q, s), reproduceBound("mat3", back, s), `k = ${k}`);
        }
      }),
      RUNS,
    );
  });
  it("a non-uniform scale gives finite angles that do not reproduce the rotation (documented)", () => {
    const q = xquat.fromEulerAngles(f64(4), 0.3, 0.4, 0.5, "XYZ");
    const m = gl.mat4.fromRotationTranslationScale(f64(16), q, [0, 0, 0], [1, 2, 3]);
    const back = xmat4.getEulerAngles(f64(3), m, "XYZ");
    expect(back.every(Number.isFinite)).toBe(true);
    expect(maxDiff(back, [0.3, 0.4, 0.5])).toBeGreaterThan(1e-3);
  });
});

describe("heading–pitch–roll is the intrinsic sequence ZXY with (roll, −pitch, −heading)", () => {
  it("the matrices and quaternions agree", () => {
    fc.assert(
      fc.property(anyAngle, anyAngle, anyAngle, (h, p, r) => {
        expectAtMost(
          maxDiff(xmat3.fromHeadingPitchRoll(f64(9), h, p, r), xmat3.fromEulerAngles(f64(9), r, -p, -h, "ZXY")),
          F64,
          "mat3",
        );
        expectAtMost(
          quatDistance(xquat.fromHeadingPitchRoll(f64(4), h, p, r), xquat.fromEulerAngles(f64(4), r, -p, -h, "ZXY")),
          F64,
          "quat",
        );
      }),
      RUNS,
    );
  });
  it("getHeadingPitchRoll = [−a3, −a2, a1] of getEulerAngles(ZXY), with the same lock rule (h = 0)", () => {
    const pitch = fc.oneof(
      fc.double({ min: -1.57, max: 1.57, noNaN: true }),
      fc.constantFrom(-Math.PI / 2, Math.PI / 2),
    );
    fc.assert(
      fc.property(anyAngle, pitch, anyAngle, (h, p, r) => {
        const m = xmat3.fromHeadingPitchRoll(f64(9), h, p, r);
        const hpr = xmat3.getHeadingPitchRoll(f64(3), m);
        const e = xmat3.getEulerAngles(f64(3), m, "ZXY");
        expectAtMost(angleDiff(hpr[0]!, -e[2]!), 1e-12, "heading");
        expectAtMost(Math.abs(hpr[1]! + e[1]!), 1e-9, "pitch (getHeadingPitchRoll rounds it to ±π/2 at the lock)");
        expectAtMost(angleDiff(hpr[2]!, e[0]!), 1e-12, "roll");
        if (hpr[0] === 0) expect(Math.abs(e[2]!)).toBe(0);
      }),
      RUNS,
    );
  });
});

describe("containers and aliasing", () => {
  const containers = {
    Float64Array: (n: number) => new Float64Array(n),
    Float32Array: (n: number) => new Float32Array(n),
    Array: (n: number) => new Array<number>(n).fill(0),
  } as const;
  it.each(Object.keys(containers) as (keyof typeof containers)[])(
    "%s out and inputs: the float64 result, rounded once on a Float32Array store",
    (kind) => {
      const make = containers[kind];
      for (const s of SEQUENCES) {
        const q64 = xquat.fromEulerAngles(f64(4), 0.3, 0.7, -2, s);
        const q = xquat.fromEulerAngles(make(4), 0.3, 0.7, -2, s);
        expect(Array.from(q)).toEqual(Array.from(q64, kind === "Float32Array" ? Math.fround : Number));
        const m3 = xmat3.fromEulerAngles(make(9), 0.3, 0.7, -2, s);
        expect(Array.from(m3)).toEqual(
          Array.from(xmat3.fromEulerAngles(f64(9), 0.3, 0.7, -2, s), kind === "Float32Array" ? Math.fround : Number),
        );
        const m4 = xmat4.fromEulerAngles(make(16), 0.3, 0.7, -2, s);
        expect(Array.from(m4)).toEqual(
          Array.from(xmat4.fromEulerAngles(f64(16), 0.3, 0.7, -2, s), kind === "Float32Array" ? Math.fround : Number),
        );
        // reading a container: the same as reading its values as float64
        for (const [get, x] of [
          [xquat.getEulerAngles, q],
          [xmat3.getEulerAngles, m3],
          [xmat4.getEulerAngles, m4],
        ] as const) {
          const out = make(3);
          expect(get(out, x, s)).toBe(out);
          const ref = get(f64(3), Float64Array.from(x), s);
          expect(Array.from(out)).toEqual(Array.from(ref, kind === "Float32Array" ? Math.fround : Number));
        }
      }
    },
  );
  it("out may alias the input (getEulerAngles(q, q, s) reads q before writing)", () => {
    for (const s of SEQUENCES) {
      const q = xquat.fromEulerAngles(f64(4), 0.3, 0.7, -2, s);
      const ref = xquat.getEulerAngles(f64(3), q, s);
      expect(Array.from(xquat.getEulerAngles(q, q, s).subarray(0, 3))).toEqual(Array.from(ref));
      const m = xmat3.fromEulerAngles(f64(9), 0.3, 0.7, -2, s);
      const refM = xmat3.getEulerAngles(f64(3), m, s);
      expect(Array.from(xmat3.getEulerAngles(m, m, s).subarray(0, 3))).toEqual(Array.from(refM));
      const m4 = xmat4.fromEulerAngles(f64(16), 0.3, 0.7, -2, s);
      const ref4 = xmat4.getEulerAngles(f64(3), m4, s);
      expect(Array.from(xmat4.getEulerAngles(m4, m4, s).subarray(0, 3))).toEqual(Array.from(ref4));
    }
  });
});
