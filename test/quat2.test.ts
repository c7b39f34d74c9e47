import fc from "fast-check";
import * as gl from "gl-matrix";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import * as glMatrix from "../src/common.js";
import * as mat4 from "../src/mat4.js";
import * as quat from "../src/quat.js";
import * as quat2 from "../src/quat2.js";
import { unitQuat } from "./harness/kinds.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

const d = "quat2" as const;
const out = "out:quat2" as const;
const n = "number" as const;

/**
 * 3.4.4's getRotation (so fromMat4) pairs elements with the wrong column's scale; that only
 * matters when the three column scales, as stored in its float32 scaling vector, are not all equal.
 */
function scalesDiffer(args: unknown[], round: (x: number) => number = Math.fround): boolean {
  const m = args[1] as ArrayLike<number>;
  const s = [0, 4, 8].map((c) => {
    const x = m[c] as number;
    const y = m[c + 1] as number;
    const z = m[c + 2] as number;
    return round(Math.sqrt(x * x + y * y + z * z));
  });
  return !(Object.is(s[0], s[1]) && Object.is(s[1], s[2]));
}

const signatures: Signatures = {
  create: { args: [] },
  clone: { args: [d] },
  fromValues: { args: [n, n, n, n, n, n, n, n] },
  fromRotationTranslationValues: { args: [n, n, n, n, n, n, n] },
  fromRotationTranslation: { args: [out, "quat", "vec3"] },
  fromTranslation: { args: [out, "vec3"] },
  fromRotation: { args: [out, "quat"] },
  fromMat4: { args: [out, "mat4"], deviatesOn: scalesDiffer },
  copy: { args: [out, d] },
  identity: { args: [out] },
  set: { args: [out, n, n, n, n, n, n, n, n] },
  getReal: { args: ["out:quat", d] },
  getDual: { args: ["out:quat", d] },
  setReal: { args: [out, "quat"] },
  setDual: { args: [out, "quat"] },
  getTranslation: { args: ["out:vec3", d] },
  translate: { args: [out, d, "vec3"] },
  rotateX: { args: [out, d, "angle"] },
  rotateY: { args: [out, d, "angle"] },
  rotateZ: { args: [out, d, "angle"] },
  rotateByQuatAppend: { args: [out, d, "quat"] },
  rotateByQuatPrepend: { args: [out, "quat", d] },
  rotateAroundAxis: { args: [out, d, "vec3", "angle"] },
  add: { args: [out, d, d] },
  multiply: { args: [out, d, d] },
  mul: { args: [out, d, d] },
  scale: { args: [out, d, n] },
  dot: { args: [d, d] },
  lerp: { args: [out, d, d, "t"] },
  invert: { args: [out, d] },
  conjugate: { args: [out, d] },
  length: { args: [d] },
  len: { args: [d] },
  squaredLength: { args: [d] },
  sqrLen: { args: [d] },
  normalize: { args: [out, d] },
  str: { args: [d] },
  exactEquals: { args: [d, d] },
  equals: { args: [d, d] },
};

writeSummaryAfterAll("quat2");
describeNamespace("quat2", quat2, gl.quat2, signatures, []);

/** Float64 round-off of a few dozen operations on values up to ~10. */
const F64_TOLERANCE = 1e-12;

function expectClose(ours: ArrayLike<number>, expected: ArrayLike<number>, tolerance: number, label = ""): void {
  expect(ours.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const a = ours[i] as number;
    const b = expected[i] as number;
    const allowed = tolerance * Math.max(1, Math.abs(b));
    if (!(Math.abs(a - b) <= allowed)) {
      throw new Error(`${label}[${i}]: ${a} vs ${b}, difference ${Math.abs(a - b)}, allowed ${allowed}`);
    }
  }
}

const translation = fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 3, maxLength: 3 });
const rigid = fc
  .tuple(unitQuat, translation)
  .map(([r, t]) => quat2.fromRotationTranslation(new Float64Array(8), new Float64Array(r), t));

describe("quat2: shared with quat and vec4", () => {
  it("re-uses quat's functions as the same objects, as gl-matrix does", () => {
    expect(gl.quat2.getReal).toBe(gl.quat.copy);
    expect(quat2.getReal).toBe(quat.copy);
    expect(quat2.setReal).toBe(quat.copy);
    expect(quat2.dot).toBe(quat.dot);
    expect(quat2.length).toBe(quat.length);
    expect(quat2.squaredLength).toBe(quat.squaredLength);
  });
});

describe("quat2: rigid transforms", () => {
  // mat4.fromQuat2 and quat2.fromMat4 pass values through ARRAY_TYPE arrays: use float64 ones here
  beforeEach(() => glMatrix.setMatrixArrayType(Float64Array));
  afterEach(() => glMatrix.setMatrixArrayType(Float32Array));

  it("fromRotationTranslation: getReal gives the rotation back exactly, getTranslation the translation", () => {
    fc.assert(
      fc.property(unitQuat, translation, (r, t) => {
        const q = new Float64Array(r);
        const dq = quat2.fromRotationTranslation(new Float64Array(8), q, t);
        expect(Array.from(quat2.getReal(new Float64Array(4), dq))).toEqual(Array.from(q));
        expectClose(quat2.getTranslation(new Float64Array(3), dq), t, F64_TOLERANCE, "translation");
      }),
    );
  });

  it("fromRotationTranslation builds the same transform as mat4.fromRotationTranslation", () => {
    fc.assert(
      fc.property(unitQuat, translation, (r, t) => {
        const q = new Float64Array(r);
        const dq = quat2.fromRotationTranslation(new Float64Array(8), q, t);
        const expected = mat4.fromRotationTranslation(new Float64Array(16), q, t);
        expectClose(mat4.fromQuat2(new Float64Array(16), dq), expected, F64_TOLERANCE, "matrix");
      }),
    );
  });

  it("multiply composes like the matching mat4 product: M(a · b) = M(a) · M(b)", () => {
    fc.assert(
      fc.property(rigid, rigid, (a, b) => {
        const ab = quat2.multiply(new Float64Array(8), a, b);
        const expected = mat4.multiply(
          new Float64Array(16),
          mat4.fromQuat2(new Float64Array(16), a),
          mat4.fromQuat2(new Float64Array(16), b),
        );
        expectClose(mat4.fromQuat2(new Float64Array(16), ab), expected, F64_TOLERANCE, "product");
      }),
    );
  });

  it("q and −q give the same transform", () => {
    fc.assert(
      fc.property(rigid, (a) => {
        const negated = quat2.scale(new Float64Array(8), a, -1);
        expect(quat2.equals(a, negated)).toBe(false); // componentwise, not as transforms
        expectClose(
          mat4.fromQuat2(new Float64Array(16), negated),
          mat4.fromQuat2(new Float64Array(16), a),
          F64_TOLERANCE,
          "−q",
        );
      }),
    );
  });

  it("conjugate inverts a normalized rigid transform: a · a* is the identity", () => {
    fc.assert(
      fc.property(rigid, (a) => {
        const p = quat2.multiply(new Float64Array(8), a, quat2.conjugate(new Float64Array(8), a));
        expectClose(p, [0, 0, 0, 1, 0, 0, 0, 0], F64_TOLERANCE, "a · a*");
      }),
    );
  });

  it("fromMat4 recovers rotation and translation of a rigid matrix", () => {
    fc.assert(
      fc.property(unitQuat, translation, (r, t) => {
        const q = new Float64Array(r);
        const m = mat4.fromRotationTranslation(new Float64Array(16), q, t);
        const dq = quat2.fromMat4(new Float64Array(8), m);
        const real = quat2.getReal(new Float64Array(4), dq);
        const sign = quat.dot(real, q) < 0 ? -1 : 1;
        expectClose(
          real.map((x) => x * sign),
          q,
          F64_TOLERANCE,
          "rotation",
        );
        expectClose(quat2.getTranslation(new Float64Array(3), dq), t, F64_TOLERANCE, "translation");
      }),
    );
  });
});

describe("quat2.fromMat4: deviation (inherits mat4.getRotation's fix, upstream PR #501)", () => {
  it("gives the rotation of a non-uniformly scaled matrix, where 3.4.4 gives a wrong, non-unit one", () => {
    const r = quat.setAxisAngle(new Float64Array(4), [0, 0, 1], Math.PI / 2);
    const m = gl.mat4.fromRotationTranslationScale(new Float64Array(16), r, [1, 2, 3], [2, 3, 4]);
    expect(scalesDiffer([undefined, m])).toBe(true);
    const ours = quat2.fromMat4(new Float64Array(8), m);
    const theirs = gl.quat2.fromMat4(new Float64Array(8), m);
    // glmx: the unit rotation [0, 0, 0.7071, 0.7071] and translation (1, 2, 3)
    expectClose(quat2.getReal(new Float64Array(4), ours), r, 1e-6, "glmx rotation");
    expectClose(quat2.getTranslation(new Float64Array(3), ours), [1, 2, 3], 1e-6, "glmx translation");
    // 3.4.4: [0, 0, 0.766…, 0.707…], length 1.04
    expect(theirs[2]).toBeCloseTo(0.766, 3);
    expect(Math.abs(gl.quat.length(gl.quat2.getReal(gl.quat.create(), theirs)) - 1)).toBeGreaterThan(0.03);
  });

  it("is bit-identical to 3.4.4 for uniformly scaled matrices, in every ARRAY_TYPE", () => {
    const types = [Float32Array, Float64Array, Array] as const;
    try {
      for (const type of types) {
        glMatrix.setMatrixArrayType(type);
        gl.glMatrix.setMatrixArrayType(type as unknown as Float32ArrayConstructor);
        fc.assert(
          fc.property(unitQuat, translation, fc.constantFrom(1, 2, 0.5, 1e-3), fc.boolean(), (r, t, s, axisAligned) => {
            const q = axisAligned ? [0, 0, Math.SQRT1_2, Math.SQRT1_2] : r;
            const m = gl.mat4.fromRotationTranslationScale(new Float64Array(16), q, t, [s, s, s]);
            const round = type === Float32Array ? Math.fround : (x: number) => x;
            if (scalesDiffer([undefined, m], round)) return; // rounding made the columns' scales differ
            const ours = quat2.fromMat4(new Float64Array(8), m);
            const theirs = gl.quat2.fromMat4(new Float64Array(8), m);
            expect(Array.from(ours), type.name).toEqual(Array.from(theirs));
          }),
        );
      }
    } finally {
      glMatrix.setMatrixArrayType(Float32Array);
      gl.glMatrix.setMatrixArrayType(Float32Array);
    }
  });

  it("rounds the rotation and translation to the current ARRAY_TYPE, as 3.4.4 does", () => {
    const m = gl.mat4.fromRotationTranslation(new Float64Array(16), [0, 0, 0, 1], [0.1, 0.2, 0.3]);
    const f32 = quat2.fromMat4(new Float64Array(8), m);
    expect(f32[4]).toBe(Math.fround(0.1) * 0.5);
    try {
      glMatrix.setMatrixArrayType(Float64Array);
      const f64 = quat2.fromMat4(new Float64Array(8), m);
      expect(f64[4]).toBe(0.05);
    } finally {
      glMatrix.setMatrixArrayType(Float32Array);
    }
  });
});
