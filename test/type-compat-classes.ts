/**
 * Compile-time check (run by `tsc --noEmit` in `npm test`) that glmx's classes take what
 * gl-matrix 4 beta.2's declarations take: for every static and instance method beta.2
 * declares (found from its types, so none is skipped), glmx has it and accepts every argument
 * list beta.2 accepts; and a glmx instance is usable where a beta.2 instance is typed (its
 * accessors, methods and return types, structurally). A mismatch is a type error naming the
 * member. test/types/classes-beta.ts is beta.2-typed code compiled against both.
 */
import type * as beta from "gl-matrix-4";
import type * as glmx from "../src/classes/index.js";

// biome-ignore lint/suspicious/noExplicitAny: any function shape
type Fn = (...args: any) => any;

/** Members of G whose parameter lists O does not accept, or that O lacks. */
type Mismatch<G, O> = {
  [K in keyof G]: K extends keyof O
    ? G[K] extends Fn
      ? O[K] extends Fn
        ? Parameters<G[K]> extends Parameters<O[K]>
          ? never
          : `${K & string}: parameters`
        : `${K & string}: not a function`
      : never
    : `${K & string}: missing`;
}[keyof G];

type None<T extends never> = T;
/** beta.2's `sqrLen(a, b)` declares a parameter it never reads (docs/compat.md): glmx's `sqrLen(a)` says what is read. */
type Typos = "sqrLen: parameters";
/**
 * beta.2's `frustum(…, far?)` defaults `far` to Infinity; glmx keeps 3.4.4's frustum, whose
 * omitted `far` gives NaN (docs/compat.md): a compile error there is better than a silent NaN.
 */
type KeptFrom344 = "frustum: parameters" | "frustumNO: parameters";

export type StaticsChecked = [
  None<Mismatch<typeof beta.Mat2, typeof glmx.Mat2>>,
  None<Mismatch<typeof beta.Mat2d, typeof glmx.Mat2d>>,
  None<Mismatch<typeof beta.Mat3, typeof glmx.Mat3>>,
  None<Exclude<Mismatch<typeof beta.Mat4, typeof glmx.Mat4>, KeptFrom344>>,
  None<Mismatch<typeof beta.Quat, typeof glmx.Quat>>,
  None<Mismatch<typeof beta.Quat2, typeof glmx.Quat2>>,
  None<Exclude<Mismatch<typeof beta.Vec2, typeof glmx.Vec2>, Typos>>,
  None<Exclude<Mismatch<typeof beta.Vec3, typeof glmx.Vec3>, Typos>>,
  None<Mismatch<typeof beta.Vec4, typeof glmx.Vec4>>,
];
export type InstanceMethodsChecked = [
  None<Mismatch<beta.Mat2, glmx.Mat2>>,
  None<Mismatch<beta.Mat2d, glmx.Mat2d>>,
  None<Mismatch<beta.Mat3, glmx.Mat3>>,
  None<Mismatch<beta.Mat4, glmx.Mat4>>,
  None<Mismatch<beta.Quat, glmx.Quat>>,
  None<Mismatch<beta.Quat2, glmx.Quat2>>,
  None<Mismatch<beta.Vec2, glmx.Vec2>>,
  None<Mismatch<beta.Vec3, glmx.Vec3>>,
  None<Mismatch<beta.Vec4, glmx.Vec4>>,
];

type Assignable<A, B> = [A] extends [B] ? true : false;
export const instancesUsableAsBeta: [
  Assignable<glmx.Mat2, beta.Mat2>,
  Assignable<glmx.Mat2d, beta.Mat2d>,
  Assignable<glmx.Mat3, beta.Mat3>,
  Assignable<glmx.Mat4, beta.Mat4>,
  Assignable<glmx.Quat, beta.Quat>,
  Assignable<glmx.Quat2, beta.Quat2>,
  Assignable<glmx.Vec2, beta.Vec2>,
  Assignable<glmx.Vec3, beta.Vec3>,
  Assignable<glmx.Vec4, beta.Vec4>,
] = [true, true, true, true, true, true, true, true, true];

// Exactly those are excluded: each is a mismatch.
export const excludedAreMismatches: [
  Assignable<KeptFrom344, Mismatch<typeof beta.Mat4, typeof glmx.Mat4>>,
  Assignable<Typos, Mismatch<typeof beta.Vec2, typeof glmx.Vec2>>,
  Assignable<Typos, Mismatch<typeof beta.Vec3, typeof glmx.Vec3>>,
] = [true, true, true];

// The check can fail: a method glmx lacks, or one taking less than beta.2's, is named.
declare class Narrow extends Float32Array {
  multiply(b: Float64Array): this;
}
export const controlFound: [
  Assignable<"multiply: parameters" | "copy: missing", Mismatch<beta.Mat4, Narrow>>,
  Assignable<Narrow, beta.Mat4>,
] = [true, false];
