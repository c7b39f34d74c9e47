/**
 * glmx: gl-matrix 3.4.4, bit for bit, in TypeScript.
 *
 * Each namespace is both a value (the module of functions) and a type (the
 * array type of the same name), as in gl-matrix, so `const m: mat4 = mat4.create()`
 * compiles. Bundler users who want the smallest output with esbuild should import
 * the subpaths (`import * as mat4 from "glmx/mat4"`).
 * @module glmx
 */
import * as batch from "./batch.js";
import * as bvh from "./bvh.js";
import * as glMatrix from "./common.js";
import * as geometry from "./geometry.js";
import * as mat2 from "./mat2.js";
import * as mat2d from "./mat2d.js";
import * as mat3 from "./mat3.js";
import * as mat4 from "./mat4.js";
import * as quat from "./quat.js";
import * as quat2 from "./quat2.js";
import type * as T from "./types.js";
import * as vec2 from "./vec2.js";
import * as vec3 from "./vec3.js";
import * as vec4 from "./vec4.js";

type mat2 = T.mat2;
type mat2d = T.mat2d;
type mat3 = T.mat3;
type mat4 = T.mat4;
type quat = T.quat;
type quat2 = T.quat2;
type vec2 = T.vec2;
type vec3 = T.vec3;
type vec4 = T.vec4;

export * as animation from "./animation.js";
// gl-matrix 4's classes, by their capitalized names only: the lowercase ones here are 3.x's
// namespaces (glmx/classes has the lowercase aliases). Unused, they bundle to nothing.
export { EnableSwizzles, Mat2, Mat2d, Mat3, Mat4, Quat, Quat2, Vec2, Vec3, Vec4 } from "./classes/index.js";
export type {
  EulerSequence,
  IndexedCollection,
  Out,
  ReadonlyMat2,
  ReadonlyMat2d,
  ReadonlyMat3,
  ReadonlyMat4,
  ReadonlyQuat,
  ReadonlyQuat2,
  ReadonlyVec2,
  ReadonlyVec3,
  ReadonlyVec4,
} from "./types.js";
export { batch, bvh, geometry, glMatrix, mat2, mat2d, mat3, mat4, quat, quat2, vec2, vec3, vec4 };
