import fc from "fast-check";
import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as glMatrix from "../src/common.js";
import * as mat2d from "../src/mat2d.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

const m = "mat2d" as const;
const out = "out:mat2d" as const;
const n = "number" as const;

const signatures: Signatures = {
  create: { args: [] },
  clone: { args: [m] },
  copy: { args: [out, m] },
  identity: { args: [out] },
  fromValues: { args: [n, n, n, n, n, n] },
  set: { args: [out, n, n, n, n, n, n] },
  invert: { args: [out, m] },
  determinant: { args: [m] },
  multiply: { args: [out, m, m] },
  mul: { args: [out, m, m] },
  rotate: { args: [out, m, "angle"] },
  scale: { args: [out, m, "vec2"] },
  translate: { args: [out, m, "vec2"] },
  fromRotation: { args: [out, "angle"] },
  fromScaling: { args: [out, "vec2"] },
  fromTranslation: { args: [out, "vec2"] },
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

writeSummaryAfterAll("mat2d");
describeNamespace("mat2d", mat2d, gl.mat2d, signatures, []);

// uniform in [-10, 10] (fc.double spreads over bit patterns, so mostly tiny values)
const finite = fc.integer({ min: -1000, max: 1000 }).map((k) => k / 100);
const matrix = fc.array(finite, { minLength: 6, maxLength: 6 });
const point = fc.array(finite, { minLength: 2, maxLength: 2 });

/** The point `a` maps `p` to: `(a·x + c·y + tx, b·x + d·y + ty)`. */
function apply(a: ArrayLike<number>, p: number[]): number[] {
  const [x, y] = p as [number, number];
  return [
    (a[0] as number) * x + (a[2] as number) * y + (a[4] as number),
    (a[1] as number) * x + (a[3] as number) * y + (a[5] as number),
  ];
}

describe("mat2d: properties", () => {
  it("create, clone and fromValues follow setMatrixArrayType, zero-filled", () => {
    for (const type of [Array, Float64Array, Float32Array] as const) {
      try {
        glMatrix.setMatrixArrayType(type);
        for (const made of [mat2d.create(), mat2d.clone([1, 0, 0, 1, 0, 0]), mat2d.fromValues(1, 0, 0, 1, 0, 0)]) {
          expect(made.constructor).toBe(type);
          expect(Array.from(made)).toEqual([1, 0, 0, 1, 0, 0]);
        }
      } finally {
        glMatrix.setMatrixArrayType(Float32Array);
      }
    }
  });

  it("multiply(a, b) maps p to a(b(p))", () => {
    fc.assert(
      fc.property(matrix, matrix, point, (a, b, p) => {
        const ab = mat2d.multiply(new Float64Array(6), a, b);
        const [x, y] = apply(ab, p);
        const [ex, ey] = apply(a, apply(b, p));
        expect(x).toBeCloseTo(ex as number, 8);
        expect(y).toBeCloseTo(ey as number, 8);
      }),
    );
  });

  it("invert undoes the transform, and is null for a singular linear part", () => {
    fc.assert(
      fc.property(matrix, point, (a, p) => {
        fc.pre(Math.abs(mat2d.determinant(a)) > 1e-1);
        const inv = mat2d.invert(new Float64Array(6), a) as Float64Array;
        const [x, y] = apply(inv, apply(a, p));
        expect(x).toBeCloseTo(p[0] as number, 6);
        expect(y).toBeCloseTo(p[1] as number, 6);
      }),
    );
    const o = new Float32Array([9, 9, 9, 9, 9, 9]);
    expect(mat2d.invert(o, [1, 2, 2, 4, 5, 6])).toBeNull();
    expect(Array.from(o)).toEqual([9, 9, 9, 9, 9, 9]);
  });

  it("translate(a, v) maps p to a(p + v)", () => {
    fc.assert(
      fc.property(matrix, point, point, (a, v, p) => {
        const [x, y] = apply(mat2d.translate(new Float64Array(6), a, v), p);
        const [ex, ey] = apply(a, [(p[0] as number) + (v[0] as number), (p[1] as number) + (v[1] as number)]);
        expect(x).toBeCloseTo(ex as number, 8);
        expect(y).toBeCloseTo(ey as number, 8);
      }),
    );
  });

  it("frob is the Frobenius norm of the 3×3 form, counting its implicit 1", () => {
    expect(mat2d.frob([1, 0, 0, 1, 0, 0])).toBe(Math.sqrt(3));
    expect(mat2d.frob([0, 0, 0, 0, 0, 0])).toBe(1);
  });

  it("str lists the six stored values", () => {
    expect(mat2d.str([1, 2, 3, 4, 5, -6])).toBe("mat2d(1, 2, 3, 4, 5, -6)");
  });
});
