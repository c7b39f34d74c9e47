/**
 * The array types of gl-matrix 3.4.4, by the same names, so code typed against
 * gl-matrix compiles unchanged. Each mutable type accepts a tuple of the right
 * length or any indexed collection of numbers (Float32Array, Float64Array,
 * number[]); the Readonly variants are what functions take as inputs.
 *
 * ## The `out` pattern (every function that writes into an `out` argument follows it)
 *
 * ```ts
 * export function add<T extends vec3>(out: T, a: ReadonlyVec3, b: ReadonlyVec3): Out<T, vec3> {
 *   …
 *   return out;
 * }
 * ```
 *
 * - The type parameter is constrained by gl-matrix's mutable type (`vec3`, `mat4`, …), or by
 *   `Float32Array` where only that is accepted (batch).
 * - The return type is {@link Out}`<T, V>` with `V` the type gl-matrix 3.4.4 declares as the
 *   result (the same type as the constraint); `| null` where the function can fail.
 *   A function returning several outs returns a tuple of `Out`s (`mat2.LDU`).
 * - Inputs are the Readonly types, so readonly tuples and `as const` arrays are accepted.
 *
 * What a caller gets back, by the type of the `out` it passes:
 *
 * | out | result |
 * |---|---|
 * | `Float32Array`, `Float64Array`, a subclass, any other collection that is not an Array | the same type |
 * | an Array: `[]`, `[0, 0, 0]`, `new Array(16)`, `number[]`, `any[]` | `vec3`, gl-matrix's type |
 * | gl-matrix's own type (`vec3`, a `create()` result) | `vec3` |
 *
 * Why: with a plain `T` result, `vec3.add([], a, b)` infers `T = []`, the empty tuple, and
 * indexing the result is an error (TS2493) where gl-matrix's declarations give `vec3`.
 * A conditional return type rather than an overload pair keeps one signature per function
 * (one doc comment, one entry in the API docs; `Parameters<>`, `ReturnType<>` and callbacks
 * see that signature; a wrong argument gets one error, not "no overload matches"). Its cost,
 * measured on the type fixtures of test/types/ (docs/switching.md): 8.5k type instantiations
 * against 6.5k for overloads and 5k for a plain `T`. Arrays give exactly gl-matrix's type
 * rather than keeping `number[]` or a tuple: keeping those tripled the instantiations.
 * It is written non-distributively (`[T] extends […]`), so that `return out` type-checks in
 * the implementation and in generic code; there a call's result is the deferred
 * `Out<T, vec3>`, assignable to `vec3` but not to `T`: a generic wrapper that must return
 * `T` returns `out` itself.
 * @module types
 */

/** Any array-like of numbers: Float32Array, Float64Array, number[], … */
export interface IndexedCollection extends Iterable<number> {
  /** Number of elements. */
  readonly length: number;
  [index: number]: number;
}

// biome-ignore format: the matrix shape is the point
/** A 2×2 matrix, column-major: `[m00, m01, m10, m11]`. As a type: the array the function writes. */
export type mat2 = [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A 2D affine matrix `[a, b, c, d, tx, ty]`: the 3×3 `[[a, c, tx], [b, d, ty], [0, 0, 1]]` without its constant last row. As a type: the array the function writes. */
export type mat2d = [number, number, number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A 3×3 matrix, column-major (index `column · 3 + row`). As a type: the array the function writes. */
export type mat3 =
  | [number, number, number,
     number, number, number,
     number, number, number]
  | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A 4×4 matrix, column-major (index `column · 4 + row`; `[12], [13], [14]` hold the translation). As a type: the array the function writes. */
export type mat4 =
  | [number, number, number, number,
     number, number, number, number,
     number, number, number, number,
     number, number, number, number]
  | IndexedCollection;
/** A quaternion `[x, y, z, w]`: vector part first, scalar part `w` last (the lecture writes `(s, v)`). As a type: the array the function writes. */
export type quat = [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A dual quaternion `[x, y, z, w, dx, dy, dz, dw]`: the real part (rotation), then the dual part (translation). As a type: the array the function writes. */
export type quat2 = [number, number, number, number, number, number, number, number] | IndexedCollection;
/** A 2D vector `[x, y]`. As a type: the array the function writes. */
export type vec2 = [number, number] | IndexedCollection;
/** A 3D vector `[x, y, z]`. As a type: the array the function writes. */
export type vec3 = [number, number, number] | IndexedCollection;
/** A 4D vector `[x, y, z, w]`. As a type: the array the function writes. */
export type vec4 = [number, number, number, number] | IndexedCollection;

// biome-ignore format: the matrix shape is the point
/** A 2×2 matrix, column-major: `[m00, m01, m10, m11]`. As a type: an input the function only reads. */
export type ReadonlyMat2 = readonly [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A 2D affine matrix `[a, b, c, d, tx, ty]`: the 3×3 `[[a, c, tx], [b, d, ty], [0, 0, 1]]` without its constant last row. As a type: an input the function only reads. */
export type ReadonlyMat2d = readonly [number, number, number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A 3×3 matrix, column-major (index `column · 3 + row`). As a type: an input the function only reads. */
export type ReadonlyMat3 =
  | readonly [number, number, number,
              number, number, number,
              number, number, number]
  | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A 4×4 matrix, column-major (index `column · 4 + row`; `[12], [13], [14]` hold the translation). As a type: an input the function only reads. */
export type ReadonlyMat4 =
  | readonly [number, number, number, number,
              number, number, number, number,
              number, number, number, number,
              number, number, number, number]
  | IndexedCollection;
/** A quaternion `[x, y, z, w]`: vector part first, scalar part `w` last (the lecture writes `(s, v)`). As a type: an input the function only reads. */
export type ReadonlyQuat = readonly [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
/** A dual quaternion `[x, y, z, w, dx, dy, dz, dw]`: the real part (rotation), then the dual part (translation). As a type: an input the function only reads. */
export type ReadonlyQuat2 = readonly [number, number, number, number, number, number, number, number] | IndexedCollection;
/** A 2D vector `[x, y]`. As a type: an input the function only reads. */
export type ReadonlyVec2 = readonly [number, number] | IndexedCollection;
/** A 3D vector `[x, y, z]`. As a type: an input the function only reads. */
export type ReadonlyVec3 = readonly [number, number, number] | IndexedCollection;
/** A 4D vector `[x, y, z, w]`. As a type: an input the function only reads. */
export type ReadonlyVec4 = readonly [number, number, number, number] | IndexedCollection;

/**
 * An Euler-angle sequence for `fromEulerAngles` / `getEulerAngles` (docs/euler.md), in scipy's
 * convention: three axis letters, the first angle about the first letter's axis.
 * Lowercase is **extrinsic** (each rotation about the fixed world axis: `"xyz"` is
 * `Rz(a3)·Ry(a2)·Rx(a1)`), uppercase **intrinsic** (each about the axis as already turned:
 * `"XYZ"` is `Rx(a1)·Ry(a2)·Rz(a3)`). In both the first angle is applied first.
 * Tait–Bryan: three different axes; proper Euler: first and third axis the same.
 */
export type EulerSequence =
  | "xyz"
  | "xzy"
  | "yxz"
  | "yzx"
  | "zxy"
  | "zyx"
  | "xyx"
  | "xzx"
  | "yxy"
  | "yzy"
  | "zxz"
  | "zyz"
  | "XYZ"
  | "XZY"
  | "YXZ"
  | "YZX"
  | "ZXY"
  | "ZYX"
  | "XYX"
  | "XZX"
  | "YXY"
  | "YZY"
  | "ZXZ"
  | "ZYZ";

/**
 * The result type of a function that writes into `out: T` and whose gl-matrix 3.4.4
 * declaration returns `V`: `V` if `T` is an Array (`[]`, a tuple, `number[]`, `any[]`),
 * else `T` itself (Float32Array, Float64Array, a subclass, gl-matrix's `V`).
 * See the table at the top of this module.
 */
export type Out<T extends IndexedCollection, V> = [T] extends [readonly unknown[]] ? V : T;
