import fc from "fast-check";
import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as glMatrix from "../src/common.js";
import * as mat3Extensions from "../src/extensions/mat3.js";
import * as wgslExtensions from "../src/extensions/wgsl.js";
import * as mat3 from "../src/mat3.js";
import { unitQuat } from "./harness/kinds.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

const m = "mat3" as const;
const out = "out:mat3" as const;
const n = "number" as const;

const signatures: Signatures = {
  create: { args: [] },
  fromMat4: { args: [out, "mat4"] },
  clone: { args: [m] },
  copy: { args: [out, m] },
  fromValues: { args: [n, n, n, n, n, n, n, n, n] },
  set: { args: [out, n, n, n, n, n, n, n, n, n] },
  identity: { args: [out] },
  transpose: { args: [out, m] },
  invert: { args: [out, m] },
  adjoint: { args: [out, m] },
  determinant: { args: [m] },
  multiply: { args: [out, m, m] },
  mul: { args: [out, m, m] },
  translate: { args: [out, m, "vec2"] },
  rotate: { args: [out, m, "angle"] },
  scale: { args: [out, m, "vec2"] },
  fromTranslation: { args: [out, "vec2"] },
  fromRotation: { args: [out, "angle"] },
  fromScaling: { args: [out, "vec2"] },
  fromMat2d: { args: [out, "mat2d"] },
  fromQuat: { args: [out, "quat"] },
  normalFromMat4: { args: [out, "mat4"] },
  projection: { args: [out, "positive", "positive"] },
  str: { args: [m] },
  frob: { args: [m] },
  add: { args: [out, m, m] },
  subtract: { args: [out, m, m] },
  sub: { args: [out, m, m] },
  multiplyScalar: { args: [out, m, n] },
  multiplyScalarAndAdd: { args: [out, m, m, n] },
  exactEquals: { args: [m, m] },
  equals: { args: [m, m] },
};

writeSummaryAfterAll("mat3");
describeNamespace(
  "mat3",
  mat3,
  gl.mat3,
  signatures,
  [],
  [...Object.keys(mat3Extensions), ...Object.keys(wgslExtensions)],
);

// uniform in [-10, 10] (fc.double spreads over bit patterns, so mostly tiny values)
const finite = fc.integer({ min: -1000, max: 1000 }).map((k) => k / 100);
const matrix = fc.array(finite, { minLength: 9, maxLength: 9 });

describe("mat3: properties", () => {
  it("create, clone and fromValues follow setMatrixArrayType, zero-filled", () => {
    for (const type of [Array, Float64Array, Float32Array] as const) {
      try {
        glMatrix.setMatrixArrayType(type);
        for (const made of [
          mat3.create(),
          mat3.clone([1, 0, 0, 0, 1, 0, 0, 0, 1]),
          mat3.fromValues(1, 0, 0, 0, 1, 0, 0, 0, 1),
        ]) {
          expect(made.constructor).toBe(type);
          expect(Array.from(made)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
        }
      } finally {
        glMatrix.setMatrixArrayType(Float32Array);
      }
    }
  });

  it("invert · a is the identity for a well-conditioned matrix", () => {
    fc.assert(
      fc.property(matrix, (a) => {
        const det = mat3.determinant(a);
        fc.pre(Math.abs(det) > 1e-2 && mat3.frob(a) < 20);
        const inv = mat3.invert(new Float64Array(9), a);
        expect(inv).not.toBeNull();
        const p = mat3.multiply(new Float64Array(9), inv as Float64Array, a);
        expect(mat3.equals(p, mat3.create())).toBe(true);
      }),
    );
  });

  it("invert and normalFromMat4 return null, and leave out alone, for a singular matrix", () => {
    const o = new Float32Array([9, 9, 9, 9, 9, 9, 9, 9, 9]);
    expect(mat3.invert(o, [1, 2, 3, 2, 4, 6, 0, 1, 1])).toBeNull();
    expect(mat3.normalFromMat4(o, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 3, 4, 5, 1])).toBeNull();
    expect(mat3.invert(o, [Number.NaN, 0, 0, 0, 1, 0, 0, 0, 1])).toBeNull();
    expect(Array.from(o)).toEqual([9, 9, 9, 9, 9, 9, 9, 9, 9]);
  });

  it("adjoint is det · inverse", () => {
    fc.assert(
      fc.property(matrix, (a) => {
        const det = mat3.determinant(a);
        fc.pre(Math.abs(det) > 1e-2);
        const adj = mat3.adjoint(new Float64Array(9), a);
        const inv = mat3.multiplyScalar(new Float64Array(9), mat3.invert(new Float64Array(9), a) as Float64Array, det);
        expect(mat3.equals(adj, inv)).toBe(true);
      }),
    );
  });

  it("fromQuat of a unit quaternion is a rotation: orthogonal with determinant 1 (eq. 51)", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const r = mat3.fromQuat(new Float64Array(9), q);
        const rtr = mat3.multiply(new Float64Array(9), mat3.transpose(new Float64Array(9), r), r);
        expect(mat3.equals(rtr, mat3.create())).toBe(true);
        expect(mat3.determinant(r)).toBeCloseTo(1, 9);
      }),
    );
  });

  it("normalFromMat4 keeps normals perpendicular to transformed tangents (G = (M⁻¹)ᵀ)", () => {
    const vec = fc.array(finite, { minLength: 3, maxLength: 3 });
    fc.assert(
      fc.property(matrix, vec, vec, (l, t, u) => {
        fc.pre(Math.abs(mat3.determinant(l)) > 1e-1);
        // an affine 4×4 with linear part l and a translation
        const m4 = [l[0], l[1], l[2], 0, l[3], l[4], l[5], 0, l[6], l[7], l[8], 0, 3, -2, 7, 1] as number[];
        const [t0, t1, t2] = t as [number, number, number];
        const [u0, u1, u2] = u as [number, number, number];
        const nrm = [t1 * u2 - t2 * u1, t2 * u0 - t0 * u2, t0 * u1 - t1 * u0]; // ⟂ t and u
        const g = mat3.normalFromMat4(new Float64Array(9), m4) as Float64Array;
        const mat = mat3.fromMat4(new Float64Array(9), m4);
        const apply = (x: ArrayLike<number>, v: number[]) =>
          [0, 1, 2].map(
            (r) =>
              (x[r] as number) * (v[0] as number) +
              (x[3 + r] as number) * (v[1] as number) +
              (x[6 + r] as number) * (v[2] as number),
          );
        const n2 = apply(g, nrm);
        const t2v = apply(mat, t);
        const dot = n2.reduce((s, x, i) => s + x * (t2v[i] as number), 0);
        const scale = Math.hypot(...n2) * Math.hypot(...t2v);
        expect(Math.abs(dot)).toBeLessThanOrEqual(1e-9 * Math.max(1, scale));
      }),
    );
  });

  it("normalFromMat4 of a rigid transform is its rotation", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const r = mat3.fromQuat(new Float64Array(9), q);
        const m4 = [r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 1, 2, 3, 1] as number[];
        const g = mat3.normalFromMat4(new Float64Array(9), m4) as Float64Array;
        expect(mat3.equals(g, r)).toBe(true);
      }),
    );
  });

  it("projection maps the drawing area's corners to clip space", () => {
    const p = mat3.projection(new Float64Array(9), 640, 480);
    const apply = (x: number, y: number) => [p[0] * x + p[3] * y + p[6], p[1] * x + p[4] * y + p[7]];
    expect(apply(0, 0)).toEqual([-1, 1]);
    expect(apply(640, 480)).toEqual([1, -1]);
  });

  it("str lists the elements in storage order", () => {
    expect(mat3.str([1, 2, 3, 4, 5, 6, 7, 8, -0])).toBe("mat3(1, 2, 3, 4, 5, 6, 7, 8, 0)");
  });
});
