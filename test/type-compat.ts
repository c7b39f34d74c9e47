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

// No function anywhere in glmx (gl-matrix's namespaces, the lecture extensions, batch, and
// whatever a namespace exports next, classes' static methods included) infers
// the empty tuple from a `[]` argument. The functions are found from the module's exports:
// given `[]` in one parameter and its declared types in the others, a function fails the
// check if its result is an empty tuple (or null, or a tuple holding one): TypeScript infers the
// type parameters of a generic function from the parameter list it is compared with.

/** Parameter list P with `[]` in position I. */
type EmptyAt<P extends readonly unknown[], I extends string> = { [K in keyof P]: K extends I ? [] : P[K] };
/** What a function returns when it has inferred `[]` as an out type: `[]`, or a tuple holding one (mat2.LDU). */
type EmptyResult =
  | readonly []
  | readonly [readonly [], ...unknown[]]
  | readonly [unknown, readonly [], ...unknown[]]
  | readonly [unknown, unknown, readonly [], ...unknown[]]
  | readonly [unknown, unknown, unknown, readonly [], ...unknown[]]
  | null;
/** `"path (argument i)"` for each parameter i of F where `[]` gives an empty-tuple result. */
type InfersEmpty<F extends Fn, Path extends string> =
  Parameters<F> extends infer P extends readonly unknown[]
    ? {
        [I in keyof P & `${number}`]: [] extends P[I]
          ? F extends (...args: EmptyAt<P, I>) => EmptyResult
            ? `${Path} (argument ${I})`
            : never
          : never;
      }[keyof P & `${number}`]
    : never;
/**
 * InfersEmpty over every function reachable from M through at most three property steps,
 * not through `prototype` (instance methods; and glMatrix.ARRAY_TYPE is Array's constructor).
 */
type EmptyAnywhere<M, Path extends string, Depth extends unknown[] = []> = {
  [K in Exclude<keyof M & string, "prototype">]: M[K] extends Fn
    ? InfersEmpty<M[K], `${Path}.${K}`>
    : M[K] extends object
      ? Depth["length"] extends 3
        ? never
        : EmptyAnywhere<M[K], `${Path}.${K}`, [...Depth, unknown]>
      : never;
}[Exclude<keyof M & string, "prototype">];
export type NoEmptyTuples = None<EmptyAnywhere<typeof glmx, "glmx">>;

// The check can fail: it finds the functions typed as glmx's were before issue 16.
declare function plainOut<T extends glmx.vec3>(out: T, a: glmx.ReadonlyVec3): T;
declare function plainOuts<A extends glmx.mat2, B extends glmx.mat2>(a: A, b: B, m: glmx.ReadonlyMat2): [A, B];
type Control = { ns: { plainOut: typeof plainOut; plainOuts: typeof plainOuts; copy: typeof glmx.vec3.copy } };
export const controlFound: Same<
  EmptyAnywhere<Control, "control">,
  "control.ns.plainOut (argument 0)" | "control.ns.plainOuts (argument 0)" | "control.ns.plainOuts (argument 1)"
> = true;

// In generic code a call's result is the deferred Out<T, vec3>: a vec3, not a T (return `out`).
export function genericCaller<T extends glmx.vec3>(out: T, add: typeof glmx.vec3.add): [glmx.vec3, T] {
  const sum: glmx.vec3 = add(out, out, out);
  // @ts-expect-error Out<T, vec3> is not assignable to T
  const same: T = add(out, out, out);
  return [sum, same];
}
