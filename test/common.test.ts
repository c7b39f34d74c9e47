import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as glMatrix from "../src/common.js";
import * as mat4 from "../src/mat4.js";
import * as vec3 from "../src/vec3.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

const signatures: Signatures = {
  equals: { args: ["number", "number"] },
  round: { args: ["number"] },
  toRadian: { args: ["degrees"] },
  toDegree: { args: ["angle"] },
};

writeSummaryAfterAll("glMatrix");
describeNamespace("glMatrix", glMatrix, gl.glMatrix, signatures, [
  "ANGLE_ORDER",
  "ARRAY_TYPE",
  "EPSILON",
  "RANDOM",
  "setMatrixArrayType",
]);

describe("glMatrix: constants and configuration", () => {
  it("has gl-matrix's constants", () => {
    expect(glMatrix.EPSILON).toBe(gl.glMatrix.EPSILON);
    expect(glMatrix.ANGLE_ORDER).toBe(gl.glMatrix.ANGLE_ORDER);
    expect(glMatrix.ARRAY_TYPE).toBe(Float32Array);
    expect(glMatrix.RANDOM).toBe(Math.random);
  });

  it("equals takes an explicit tolerance, as gl-matrix's third argument", () => {
    for (const [a, b, tol] of [
      [1, 1.05, 0.1],
      [1, 1.2, 0.1],
      [100, 105, 0.1],
      [0, 1e-7, undefined],
    ] as const) {
      expect(glMatrix.equals(a, b, tol)).toBe(gl.glMatrix.equals(a, b, tol));
    }
  });

  it("round rounds halves away from zero, like gl-matrix", () => {
    for (const x of [-2.5, -1.5, -0.5, 0.5, 1.5, -1.4999, -0, Number.NaN]) {
      expect(Object.is(glMatrix.round(x), gl.glMatrix.round(x))).toBe(true);
    }
  });

  describe("setMatrixArrayType changes what create, clone and fromValues return", () => {
    for (const type of [Array, Float64Array, Float32Array] as const) {
      it(`with ${type.name}`, () => {
        try {
          glMatrix.setMatrixArrayType(type);
          gl.glMatrix.setMatrixArrayType(type as Float32ArrayConstructor);
          expect(glMatrix.ARRAY_TYPE).toBe(type);
          for (const [ours, theirs] of [
            [mat4.create(), gl.mat4.create()],
            [
              mat4.clone([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]),
              gl.mat4.clone([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]),
            ],
            [vec3.create(), gl.vec3.create()],
            [vec3.fromValues(0.1, 2, 3), gl.vec3.fromValues(0.1, 2, 3)],
          ] as const) {
            expect(ours.constructor).toBe(type);
            expect(Array.from(ours)).toEqual(Array.from(theirs));
          }
        } finally {
          glMatrix.setMatrixArrayType(Float32Array);
          gl.glMatrix.setMatrixArrayType(Float32Array);
        }
      });
    }
  });
});
