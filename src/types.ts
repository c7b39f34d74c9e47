/**
 * The array types of gl-matrix 3.4.4, by the same names, so code typed against
 * gl-matrix compiles unchanged. Each mutable type accepts a tuple of the right
 * length or any indexed collection of numbers (Float32Array, Float64Array,
 * number[]); the Readonly variants are what functions take as inputs.
 * @module types
 */

/** Any array-like of numbers: Float32Array, Float64Array, number[], … */
export interface IndexedCollection extends Iterable<number> {
  readonly length: number;
  [index: number]: number;
}

// biome-ignore format: the matrix shape is the point
export type mat2 = [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type mat2d = [number, number, number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type mat3 =
  | [number, number, number,
     number, number, number,
     number, number, number]
  | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type mat4 =
  | [number, number, number, number,
     number, number, number, number,
     number, number, number, number,
     number, number, number, number]
  | IndexedCollection;
export type quat = [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type quat2 = [number, number, number, number, number, number, number, number] | IndexedCollection;
export type vec2 = [number, number] | IndexedCollection;
export type vec3 = [number, number, number] | IndexedCollection;
export type vec4 = [number, number, number, number] | IndexedCollection;

// biome-ignore format: the matrix shape is the point
export type ReadonlyMat2 = readonly [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type ReadonlyMat2d = readonly [number, number, number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type ReadonlyMat3 =
  | readonly [number, number, number,
              number, number, number,
              number, number, number]
  | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type ReadonlyMat4 =
  | readonly [number, number, number, number,
              number, number, number, number,
              number, number, number, number,
              number, number, number, number]
  | IndexedCollection;
export type ReadonlyQuat = readonly [number, number, number, number] | IndexedCollection;
// biome-ignore format: the matrix shape is the point
export type ReadonlyQuat2 = readonly [number, number, number, number, number, number, number, number] | IndexedCollection;
export type ReadonlyVec2 = readonly [number, number] | IndexedCollection;
export type ReadonlyVec3 = readonly [number, number, number] | IndexedCollection;
export type ReadonlyVec4 = readonly [number, number, number, number] | IndexedCollection;
