/**
 * Compile-time check (run by `tsc --noEmit` in `npm test`) that glmx's declared
 * types are a drop-in for gl-matrix 3.4.4's: for every function gl-matrix
 * declares, glmx has it, accepts every argument list gl-matrix accepts, and
 * returns something assignable to what gl-matrix declares. A mismatch shows up
 * as a type error naming the function.
 */
import type * as gl from "gl-matrix";
import type * as glmx from "../src/index.js";

// biome-ignore lint/suspicious/noExplicitAny: any function shape
type Fn = (...args: any) => any;

type Mismatch<G, O> = {
  [K in keyof G]: K extends keyof O
    ? G[K] extends Fn
      ? O[K] extends Fn
        ? Parameters<G[K]> extends Parameters<O[K]>
          ? ReturnType<O[K]> extends ReturnType<G[K]>
            ? never
            : `${K & string}: return type`
          : `${K & string}: parameters`
        : `${K & string}: not a function`
      : never
    : `${K & string}: missing`;
}[keyof G];

/** Fails to compile, naming the first mismatched function, unless there is none. */
type None<T extends never> = T;
export type Checked = [
  None<Mismatch<typeof gl.mat2, typeof glmx.mat2>>,
  None<Mismatch<typeof gl.mat2d, typeof glmx.mat2d>>,
  None<Mismatch<typeof gl.mat3, typeof glmx.mat3>>,
  None<Mismatch<typeof gl.mat4, typeof glmx.mat4>>,
  None<Mismatch<typeof gl.quat, typeof glmx.quat>>,
  None<Mismatch<typeof gl.quat2, typeof glmx.quat2>>,
  None<Mismatch<typeof gl.vec2, typeof glmx.vec2>>,
  None<Mismatch<typeof gl.vec3, typeof glmx.vec3>>,
  None<Mismatch<typeof gl.vec4, typeof glmx.vec4>>,
];

// gl-matrix's type names are glmx's too, in both directions.
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
export const sameTypeNames: [
  Same<gl.mat2, glmx.mat2>,
  Same<gl.mat2d, glmx.mat2d>,
  Same<gl.mat3, glmx.mat3>,
  Same<gl.mat4, glmx.mat4>,
  Same<gl.quat, glmx.quat>,
  Same<gl.quat2, glmx.quat2>,
  Same<gl.vec2, glmx.vec2>,
  Same<gl.vec3, glmx.vec3>,
  Same<gl.vec4, glmx.vec4>,
  Same<gl.ReadonlyMat4, glmx.ReadonlyMat4>,
  Same<gl.ReadonlyQuat, glmx.ReadonlyQuat>,
  Same<gl.ReadonlyVec3, glmx.ReadonlyVec3>,
] = [true, true, true, true, true, true, true, true, true, true, true, true];
