// Type fixture: the subpaths, `import * as mat4 from "glmx/mat4"` as esbuild users should
// write it, and named imports from a subpath. Compiled by test/package.test.ts against the
// installed package (moduleResolution bundler and node16).

import type { mat4 as Mat4, ReadonlyMat4, ReadonlyVec3, vec3 as Vec3 } from "glmx";
import * as batch from "glmx/batch";
import * as common from "glmx/common";
import * as mat2 from "glmx/mat2";
import * as mat2d from "glmx/mat2d";
import * as mat3 from "glmx/mat3";
import * as mat4 from "glmx/mat4";
import { create, multiply } from "glmx/mat4";
import * as quat from "glmx/quat";
import * as quat2 from "glmx/quat2";
import * as vec2 from "glmx/vec2";
import * as vec3 from "glmx/vec3";
import * as vec4 from "glmx/vec4";

export const m: Mat4 = multiply(create(), mat4.create(), mat4.identity(mat4.create()));
export const epsilon: number = common.EPSILON + common.toRadian(1);
export function place(out: Vec3, v: ReadonlyVec3, model: ReadonlyMat4): Vec3 {
  return vec3.transformMat4(out, v, model);
}
// A Float32Array `out` comes back typed as a Float32Array.
export const f32: Float32Array = mat4.multiply(new Float32Array(16), m, m);
export const v32: Float32Array = vec3.transformMat4(new Float32Array(3), [1, 2, 3], m);
export const all = [
  mat2.create(),
  mat2d.create(),
  mat3.create(),
  quat.create(),
  quat2.create(),
  vec2.create(),
  vec4.create(),
];
// Batch transforms of flat vertex buffers.
export const moved: Float32Array = batch.transformPoints(new Float32Array(6), new Float32Array(6), m);
batch.transformPointsStrided(new Float32Array(12), new Float32Array(12), m, 6, 0);
