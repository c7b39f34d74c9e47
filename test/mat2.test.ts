import fc from "fast-check";
import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as glMatrix from "../src/common.js";
import * as mat2 from "../src/mat2.js";
import { precisionOf, show, ulpDistance } from "./harness/bits.js";
import { argumentsFor, type Kind, MODES } from "./harness/kinds.js";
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
};

writeSummaryAfterAll("mat2");
// LDU is custom-tested below: the oracle's compareReturn sends gl-matrix's returned
// [L, D, U] (a plain Array) to its number-array comparison before its argument-array case.
describeNamespace("mat2", mat2, gl.mat2, signatures, ["LDU"]);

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

  describe("LDU matches gl-matrix bit for bit", () => {
    const kinds: Kind[] = [out, out, out, m];
    const containers: Array<(v: number[]) => Float32Array | Float64Array | number[]> = [
      (v: number[]) => new Float32Array(v),
      (v: number[]) => new Float64Array(v),
      (v: number[]) => v.slice(),
    ];
    for (const mode of MODES) {
      it(`on ${mode} inputs, in each container, with each out aliasing a`, () => {
        fc.assert(
          fc.property(argumentsFor(kinds, mode), (values) => {
            for (const make of containers) {
              for (const alias of [undefined, 0, 1, 2]) {
                const run = () => {
                  const args = (values as number[][]).map((v) => make(v));
                  if (alias !== undefined) {
                    // as the oracle does: the shared object holds a's values
                    args[alias] = make(values[3] as number[]);
                    args[3] = args[alias]!;
                  }
                  return args;
                };
                const ours = run();
                const theirs = run();
                const before = Array.from(ours[3] as ArrayLike<number>);
                const r = mat2.LDU(ours[0]!, ours[1]!, ours[2]!, ours[3]!);
                const t = gl.mat2.LDU(theirs[0]!, theirs[1]!, theirs[2]!, theirs[3]!) as unknown[];
                expect(r.length).toBe(t.length);
                for (let i = 0; i < 3; i++) expect(r[i]).toBe(ours[theirs.indexOf(t[i] as (typeof theirs)[number])]);
                ours.forEach((a, i) => {
                  const b = theirs[i] as ArrayLike<number>;
                  for (let j = 0; j < 4; j++) {
                    const d = ulpDistance(a[j] as number, b[j] as number, precisionOf(b));
                    if (d !== 0) throw new Error(`arg${i}[${j}]: glmx ${show(a)} vs gl-matrix ${show(b)}`);
                  }
                });
                if (alias === undefined) expect(Array.from(ours[3] as ArrayLike<number>)).toEqual(before);
              }
            }
          }),
          { numRuns: 200 },
        );
      });
    }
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
