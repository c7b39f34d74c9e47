import fc from "fast-check";
import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as glMatrix from "../src/common.js";
import * as mat2 from "../src/mat2.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

const m = "mat2" as const;
const out = "out:mat2" as const;
const n = "number" as const;

const signatures: Signatures = {
  create: { args: [] },
  clone: { args: [m] },
  copy: { args: [out, m] },
  identity: { args: [out] },
  fromValues: { args: [n, n, n, n] },
  set: { args: [out, n, n, n, n] },
  transpose: { args: [out, m] },
  invert: { args: [out, m] },
  adjoint: { args: [out, m] },
  determinant: { args: [m] },
  multiply: { args: [out, m, m] },
  mul: { args: [out, m, m] },
  rotate: { args: [out, m, "angle"] },
  scale: { args: [out, m, "vec2"] },
  fromRotation: { args: [out, "angle"] },
  fromScaling: { args: [out, "vec2"] },
  str: { args: [m] },
  frob: { args: [m] },
  add: { args: [out, m, m] },
  subtract: { args: [out, m, m] },
  sub: { args: [out, m, m] },
  exactEquals: { args: [m, m] },
  equals: { args: [m, m] },
  multiplyScalar: { args: [out, m, n] },
  multiplyScalarAndAdd: { args: [out, m, m, n] },
  LDU: { args: [out, out, out, m] },
};

writeSummaryAfterAll("mat2");
describeNamespace("mat2", mat2, gl.mat2, signatures, []);

// uniform in [-10, 10] (fc.double spreads over bit patterns, so mostly tiny values)
const finite = fc.integer({ min: -1000, max: 1000 }).map((k) => k / 100);
const matrix = fc.array(finite, { minLength: 4, maxLength: 4 });

describe("mat2: properties", () => {
  it("create, clone and fromValues follow setMatrixArrayType, zero-filled", () => {
    for (const type of [Array, Float64Array, Float32Array] as const) {
      try {
        glMatrix.setMatrixArrayType(type);
        for (const made of [mat2.create(), mat2.clone([1, 0, 0, 1]), mat2.fromValues(1, 0, 0, 1)]) {
          expect(made.constructor).toBe(type);
          expect(Array.from(made)).toEqual([1, 0, 0, 1]);
        }
      } finally {
        glMatrix.setMatrixArrayType(Float32Array);
      }
    }
  });

  it("invert · a is the identity for a well-conditioned matrix, null for a singular one", () => {
    fc.assert(
      fc.property(matrix, (a) => {
        fc.pre(Math.abs(mat2.determinant(a)) > 1e-2);
        const inv = mat2.invert(new Float64Array(4), a) as Float64Array;
        expect(mat2.equals(mat2.multiply(new Float64Array(4), inv, a), mat2.create())).toBe(true);
      }),
    );
    const o = new Float32Array([9, 9, 9, 9]);
    expect(mat2.invert(o, [1, 2, 2, 4])).toBeNull();
    expect(Array.from(o)).toEqual([9, 9, 9, 9]);
  });

  it("rotate(a, θ) is a · fromRotation(θ)", () => {
    fc.assert(
      fc.property(matrix, fc.double({ min: -7, max: 7, noNaN: true }), (a, rad) => {
        const r = mat2.rotate(new Float64Array(4), a, rad);
        const p = mat2.multiply(new Float64Array(4), a, mat2.fromRotation(new Float64Array(4), rad));
        expect(mat2.equals(r, p)).toBe(true);
      }),
    );
  });

  it("LDU returns its three argument objects and writes only L[2], U[0], U[1], U[3]", () => {
    const L = mat2.create();
    const D = new Float64Array([7, 7, 7, 7]);
    const U = new Float64Array([5, 5, 5, 5]);
    const result = mat2.LDU(L, D, U, [4, 3, 6, 3]);
    expect(result).toHaveLength(3);
    expect(result[0]).toBe(L);
    expect(result[1]).toBe(D);
    expect(result[2]).toBe(U);
    expect(Array.from(L)).toEqual([1, 0, 1.5, 1]);
    expect(Array.from(D)).toEqual([7, 7, 7, 7]);
    expect(Array.from(U)).toEqual([4, 3, 5, 3 - 1.5 * 3]);
  });

  it("str lists the elements in storage order", () => {
    expect(mat2.str([1, 2, 3, -0.5])).toBe("mat2(1, 2, 3, -0.5)");
  });
});
