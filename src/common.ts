/**
 * Shared configuration and scalar helpers, exported as the `glMatrix` namespace
 * (and the `glmx/common` subpath), exactly as gl-matrix 3.4.4 defines them.
 * @module glMatrix
 */

/** Tolerance used by every `equals` function: absolute up to 1, relative above. */
export const EPSILON = 0.000001;

/** Constructor of the arrays that `create`, `clone` and `fromValues` return. */
export let ARRAY_TYPE: Float32ArrayConstructor | Float64ArrayConstructor | ArrayConstructor =
  typeof Float32Array !== "undefined" ? Float32Array : Array;

/** Source of uniform random numbers in [0, 1) for the `random` functions. */
export const RANDOM: () => number = Math.random;

/** Default intrinsic rotation order of `quat.fromEuler`. */
export const ANGLE_ORDER = "zyx";

/**
 * Symmetric rounding: halves round away from zero (`round(-1.5) === -2`),
 * unlike `Math.round`, which rounds them up.
 * @param a value to round
 * @returns the nearest integer; NaN and ±Infinity are returned unchanged
 */
export function round(a: number): number {
  if (a >= 0) return Math.round(a);
  return a % 0.5 === 0 ? Math.floor(a) : Math.round(a);
}

/**
 * Sets the type of array that `create`, `clone` and `fromValues` return from now on.
 * Existing arrays are not changed. `Array` gives plain, float64 `number[]` storage.
 * @param type Float32Array (the default), Float64Array or Array
 */
export function setMatrixArrayType(type: Float32ArrayConstructor | Float64ArrayConstructor | ArrayConstructor): void {
  ARRAY_TYPE = type;
}

const degree = Math.PI / 180;
const radian = 180 / Math.PI;

/**
 * Converts degrees to radians.
 * @param a angle in degrees
 * @returns the angle in radians
 */
export function toRadian(a: number): number {
  return a * degree;
}

/**
 * Converts radians to degrees.
 * @param a angle in radians
 * @returns the angle in degrees
 */
export function toDegree(a: number): number {
  return a * radian;
}

/**
 * Whether two numbers are approximately equal: within `tolerance` absolutely for
 * magnitudes up to 1, relatively above. NaN equals nothing.
 * @param a the first number
 * @param b the second number
 * @param tolerance absolute or relative tolerance, {@link EPSILON} by default
 * @returns true if `|a − b| ≤ tolerance · max(1, |a|, |b|)`
 */
export function equals(a: number, b: number, tolerance: number = EPSILON): boolean {
  return Math.abs(a - b) <= tolerance * Math.max(1, Math.abs(a), Math.abs(b));
}
