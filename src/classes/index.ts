/**
 * The class API of gl-matrix 4 (4.0.0-beta.2), over glmx's functions: `Mat2 … Vec4`
 * extend Float32Array; static methods are the 3.x functions (`Mat4.multiply(out, a, b)`; the
 * classes' own copy of them, src/classes/kernels, so class instances and plain arrays keep apart),
 * instance methods change `this` and return it (`m.multiply(b)`), vectors have `.x/.y/.z/.w`
 * and `.r/.g/.b/.a`. The lowercase names are the classes too, as in gl-matrix 4.
 * Where beta.2 has a bug, or a formula other than 3.4.4's, glmx keeps 3.4.4's result
 * (docs/compat.md lists each). `glmx/f64/classes` has the same classes over Float64Array.
 * @module classes
 */
import { Mat2 } from "./mat2.js";
import { Mat2d } from "./mat2d.js";
import { Mat3 } from "./mat3.js";
import { Mat4 } from "./mat4.js";
import { Quat } from "./quat.js";
import { Quat2 } from "./quat2.js";
import { Vec2 } from "./vec2.js";
import { Vec3 } from "./vec3.js";
import { Vec4 } from "./vec4.js";

export { EnableSwizzles } from "./swizzle.js";
export { Mat2, Mat2d, Mat3, Mat4, Quat, Quat2, Vec2, Vec3, Vec4 };

/** {@link Mat2}, by gl-matrix 4's lowercase alias. */
export const mat2: typeof Mat2 = Mat2;
/** {@link Mat2d}, by gl-matrix 4's lowercase alias. */
export const mat2d: typeof Mat2d = Mat2d;
/** {@link Mat3}, by gl-matrix 4's lowercase alias. */
export const mat3: typeof Mat3 = Mat3;
/** {@link Mat4}, by gl-matrix 4's lowercase alias. */
export const mat4: typeof Mat4 = Mat4;
/** {@link Quat}, by gl-matrix 4's lowercase alias. */
export const quat: typeof Quat = Quat;
/** {@link Quat2}, by gl-matrix 4's lowercase alias. */
export const quat2: typeof Quat2 = Quat2;
/** {@link Vec2}, by gl-matrix 4's lowercase alias. */
export const vec2: typeof Vec2 = Vec2;
/** {@link Vec3}, by gl-matrix 4's lowercase alias. */
export const vec3: typeof Vec3 = Vec3;
/** {@link Vec4}, by gl-matrix 4's lowercase alias. */
export const vec4: typeof Vec4 = Vec4;
