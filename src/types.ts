/**
 * The array types of gl-matrix 3.4.4, by the same names, so code typed against
 * gl-matrix compiles unchanged. Each mutable type accepts a tuple of the right
 * length or any indexed collection of numbers (Float32Array, Float64Array,
 * number[]); the Readonly variants are what functions take as inputs.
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
