// Type fixture: CommonJS consumers (`require` condition, dist/cjs declarations).
// Compiled by test/package.test.ts against the installed package under node16.
import glmx = require("glmx");
import mat4 = require("glmx/mat4");
import vec3 = require("glmx/vec3");

import type { ReadonlyMat4, ReadonlyVec3 } from "glmx";

export function modelViewProjection(eye: ReadonlyVec3, model: ReadonlyMat4): glmx.mat4 {
  const view: glmx.mat4 = mat4.lookAt(mat4.create(), eye, [0, 0, 0], [0, 1, 0]);
  const projection = glmx.mat4.perspective(glmx.mat4.create(), glmx.glMatrix.toRadian(60), 1.5, 0.1, 100);
  return mat4.multiply(mat4.create(), projection, mat4.multiply(mat4.create(), view, model));
}
export const up: glmx.vec3 = vec3.fromValues(0, 1, 0);
