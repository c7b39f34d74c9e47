import type { Out, ReadonlyVec3, vec3 as Vec3Like } from "../types.js";
// Types only: the statics are the kernels, declared as the public functions (src/vec3.ts).
import type * as vec3Functions from "../vec3.js";
import * as vec3 from "./kernels/vec3.js";

/**
 * A 3D vector, as gl-matrix 4's `Vec3` class: a Float32Array of 3 with static methods
 * (glmx's `vec3` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Vec3 extends Float32Array {
  /** Bytes in one Vec3: 3 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 3 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 3 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Vec3()` is the zero vector; 3 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 3 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyVec3 | ArrayBufferLike, number?] | number[]) {
    switch (values.length) {
      case 3:
        super(values as number[]);
        break;
      case 2:
        super(values[0] as ArrayBuffer, values[1] as number, 3);
        break;
      case 1: {
        const v = values[0];
        if (typeof v === "number") {
          super(3);
          this.fill(v);
        } else super(v as ArrayBuffer, 0, 3);
        break;
      }
      default:
        super(3);
    }
  }

  /** Component 0, `this[0]`. */
  get x(): number {
    return this[0] as number;
  }
  /** Sets component 0. @param value the new value */
  set x(value: number) {
    this[0] = value;
  }

  /** Component 1, `this[1]`. */
  get y(): number {
    return this[1] as number;
  }
  /** Sets component 1. @param value the new value */
  set y(value: number) {
    this[1] = value;
  }

  /** Component 2, `this[2]`. */
  get z(): number {
    return this[2] as number;
  }
  /** Sets component 2. @param value the new value */
  set z(value: number) {
    this[2] = value;
  }

  /** Component 0 as a colour channel, `this[0]`. */
  get r(): number {
    return this[0] as number;
  }
  /** Sets component 0. @param value the new value */
  set r(value: number) {
    this[0] = value;
  }

  /** Component 1 as a colour channel, `this[1]`. */
  get g(): number {
    return this[1] as number;
  }
  /** Sets component 1. @param value the new value */
  set g(value: number) {
    this[1] = value;
  }

  /** Component 2 as a colour channel, `this[2]`. */
  get b(): number {
    return this[2] as number;
  }
  /** Sets component 2. @param value the new value */
  set b(value: number) {
    this[2] = value;
  }

  /** The length, `vec3.length(this)` (`length` is the element count of a typed array). */
  get magnitude(): number {
    return vec3.length(this);
  }

  /** Alias for {@link Vec3.magnitude | magnitude}. */
  get mag(): number {
    return vec3.length(this);
  }

  /** The squared length, `vec3.squaredLength(this)`. */
  get squaredMagnitude(): number {
    return vec3.squaredLength(this);
  }

  /** Alias for {@link Vec3.squaredMagnitude | squaredMagnitude}. */
  get sqrMag(): number {
    return vec3.squaredLength(this);
  }

  /** `Vec3.str(this)`: `"Vec3(…)"`. */
  get str(): string {
    return Vec3.str(this);
  }

  /** Copies `a` into `this`: `vec3.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyVec3): this {
    vec3.copy(this, a);
    return this;
  }

  /** Adds `b`: `vec3.add(this, this, b)`. @param b the addend @returns this */
  add(b: ReadonlyVec3): this {
    vec3.add(this, this, b);
    return this;
  }

  /** Subtracts `b`: `vec3.subtract(this, this, b)`. @param b the subtrahend @returns this */
  subtract(b: ReadonlyVec3): this {
    vec3.subtract(this, this, b);
    return this;
  }

  /** Alias for {@link Vec3#subtract | subtract}. @param b the subtrahend @returns this */
  sub(b: ReadonlyVec3): this {
    vec3.subtract(this, this, b);
    return this;
  }

  /** Multiplies componentwise by `b`: `vec3.multiply(this, this, b)`. @param b the factor @returns this */
  multiply(b: ReadonlyVec3): this {
    vec3.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Vec3#multiply | multiply}. @param b the factor @returns this */
  mul(b: ReadonlyVec3): this {
    vec3.multiply(this, this, b);
    return this;
  }

  /** Divides componentwise by `b`: `vec3.divide(this, this, b)`. @param b the divisor @returns this */
  divide(b: ReadonlyVec3): this {
    vec3.divide(this, this, b);
    return this;
  }

  /** Alias for {@link Vec3#divide | divide}. @param b the divisor @returns this */
  div(b: ReadonlyVec3): this {
    vec3.divide(this, this, b);
    return this;
  }

  /** Multiplies each component by `b`: `vec3.scale(this, this, b)`. @param b the factor @returns this */
  scale(b: number): this {
    vec3.scale(this, this, b);
    return this;
  }

  /** Adds `b · scale`: `vec3.scaleAndAdd(this, this, b, scale)`. @param b the vector to add @param scale its factor @returns this */
  scaleAndAdd(b: ReadonlyVec3, scale: number): this {
    vec3.scaleAndAdd(this, this, b, scale);
    return this;
  }

  /** The distance to `b`: `vec3.distance(this, b)`. @param b the other point @returns the distance */
  distance(b: ReadonlyVec3): number {
    return vec3.distance(this, b);
  }

  /** Alias for {@link Vec3#distance | distance}. @param b the other point @returns the distance */
  dist(b: ReadonlyVec3): number {
    return vec3.distance(this, b);
  }

  /** The squared distance to `b`: `vec3.squaredDistance(this, b)`. @param b the other point @returns the squared distance */
  squaredDistance(b: ReadonlyVec3): number {
    return vec3.squaredDistance(this, b);
  }

  /** Alias for {@link Vec3#squaredDistance | squaredDistance}. @param b the other point @returns the squared distance */
  sqrDist(b: ReadonlyVec3): number {
    return vec3.squaredDistance(this, b);
  }

  /** Negates each component: `vec3.negate(this, this)`. @returns this */
  negate(): this {
    vec3.negate(this, this);
    return this;
  }

  /** Sets each component to its reciprocal: `vec3.inverse(this, this)`. @returns this */
  invert(): this {
    vec3.inverse(this, this);
    return this;
  }

  /** Sets each component to its absolute value: `Vec3.abs(this, this)`. @returns this */
  abs(): this {
    Vec3.abs(this, this);
    return this;
  }

  /** The dot product with `b`: `vec3.dot(this, b)`. @param b the other operand @returns this · b */
  dot(b: ReadonlyVec3): number {
    return vec3.dot(this, b);
  }

  /** Scales `this` to unit length: `vec3.normalize(this, this)` (a zero vector stays zero). @returns this */
  normalize(): this {
    vec3.normalize(this, this);
    return this;
  }

  /** A new Vec3, zero. @returns a new Vec3 */
  static create(): Vec3 {
    return new Vec3();
  }

  /** A new Vec3 with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Vec3 */
  static clone(a: ReadonlyVec3): Vec3 {
    return new Vec3(a);
  }

  /** A new Vec3 from its components. @returns a new Vec3 */
  static fromValues(x: number, y: number, z: number): Vec3 {
    return new Vec3(x, y, z);
  }

  /** `"Vec3(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `vec3.str` gives `"vec3(…)"`). @param a the vec3 @returns the string */
  static str(a: ReadonlyVec3): string {
    return `Vec3(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `vec3.length`, as a static method (a static field may not be named `length`). @param a the input @returns its length */
  // @ts-expect-error TS2699: a class method may be named `length` (it is defined, not assigned,
  // so it replaces Function.length); TypeScript's check is for assigned static fields.
  static length(a: ReadonlyVec3): number {
    return vec3.length(a);
  }

  /** The length, `vec3.length`. */
  static magnitude: typeof vec3Functions.length = vec3.length;

  /** Alias for {@link Vec3.magnitude}. */
  static mag: typeof vec3Functions.length = vec3.length;

  /** `vec3.len`. */
  static len: typeof vec3Functions.len = vec3.len;

  /**
   * Sets each component of `out` to the absolute value of `a`'s (gl-matrix 4; no 3.x function).
   * @param out the receiving vector
   * @param a the vector
   * @returns out
   */
  static abs<T extends Vec3Like>(out: T, a: ReadonlyVec3): Out<T, Vec3Like> {
    out[0] = Math.abs(a[0] as number);
    out[1] = Math.abs(a[1] as number);
    out[2] = Math.abs(a[2] as number);
    return out;
  }

  /** `vec3.copy`. */
  static copy: typeof vec3Functions.copy = vec3.copy;

  /** `vec3.set`. */
  static set: typeof vec3Functions.set = vec3.set;

  /** `vec3.add`. */
  static add: typeof vec3Functions.add = vec3.add;

  /** `vec3.subtract`. */
  static subtract: typeof vec3Functions.subtract = vec3.subtract;

  /** `vec3.sub`. */
  static sub: typeof vec3Functions.sub = vec3.sub;

  /** `vec3.multiply`. */
  static multiply: typeof vec3Functions.multiply = vec3.multiply;

  /** `vec3.mul`. */
  static mul: typeof vec3Functions.mul = vec3.mul;

  /** `vec3.divide`. */
  static divide: typeof vec3Functions.divide = vec3.divide;

  /** `vec3.div`. */
  static div: typeof vec3Functions.div = vec3.div;

  /** `vec3.ceil`. */
  static ceil: typeof vec3Functions.ceil = vec3.ceil;

  /** `vec3.floor`. */
  static floor: typeof vec3Functions.floor = vec3.floor;

  /** `vec3.min`. */
  static min: typeof vec3Functions.min = vec3.min;

  /** `vec3.max`. */
  static max: typeof vec3Functions.max = vec3.max;

  /** `vec3.scale`. */
  static scale: typeof vec3Functions.scale = vec3.scale;

  /** `vec3.scaleAndAdd`. */
  static scaleAndAdd: typeof vec3Functions.scaleAndAdd = vec3.scaleAndAdd;

  /** `vec3.distance`. */
  static distance: typeof vec3Functions.distance = vec3.distance;

  /** `vec3.dist`. */
  static dist: typeof vec3Functions.dist = vec3.dist;

  /** `vec3.squaredDistance`. */
  static squaredDistance: typeof vec3Functions.squaredDistance = vec3.squaredDistance;

  /** `vec3.sqrDist`. */
  static sqrDist: typeof vec3Functions.sqrDist = vec3.sqrDist;

  /** `vec3.squaredLength`. */
  static squaredLength: typeof vec3Functions.squaredLength = vec3.squaredLength;

  /** `vec3.sqrLen`. */
  static sqrLen: typeof vec3Functions.sqrLen = vec3.sqrLen;

  /** `vec3.negate`. */
  static negate: typeof vec3Functions.negate = vec3.negate;

  /** `vec3.inverse`. */
  static inverse: typeof vec3Functions.inverse = vec3.inverse;

  /** `vec3.normalize`. */
  static normalize: typeof vec3Functions.normalize = vec3.normalize;

  /** `vec3.dot`. */
  static dot: typeof vec3Functions.dot = vec3.dot;

  /** `vec3.cross`. */
  static cross: typeof vec3Functions.cross = vec3.cross;

  /** `vec3.lerp`. */
  static lerp: typeof vec3Functions.lerp = vec3.lerp;

  /** `vec3.slerp`. */
  static slerp: typeof vec3Functions.slerp = vec3.slerp;

  /** `vec3.hermite`. */
  static hermite: typeof vec3Functions.hermite = vec3.hermite;

  /** `vec3.bezier`. */
  static bezier: typeof vec3Functions.bezier = vec3.bezier;

  /** `vec3.transformMat4`. */
  static transformMat4: typeof vec3Functions.transformMat4 = vec3.transformMat4;

  /** `vec3.transformMat3`. */
  static transformMat3: typeof vec3Functions.transformMat3 = vec3.transformMat3;

  /** `vec3.transformQuat`. */
  static transformQuat: typeof vec3Functions.transformQuat = vec3.transformQuat;

  /** `vec3.rotateX`. */
  static rotateX: typeof vec3Functions.rotateX = vec3.rotateX;

  /** `vec3.rotateY`. */
  static rotateY: typeof vec3Functions.rotateY = vec3.rotateY;

  /** `vec3.rotateZ`. */
  static rotateZ: typeof vec3Functions.rotateZ = vec3.rotateZ;

  /** `vec3.angle`. */
  static angle: typeof vec3Functions.angle = vec3.angle;

  /** `vec3.zero`. */
  static zero: typeof vec3Functions.zero = vec3.zero;

  /** `vec3.exactEquals`. */
  static exactEquals: typeof vec3Functions.exactEquals = vec3.exactEquals;

  /** `vec3.equals`. */
  static equals: typeof vec3Functions.equals = vec3.equals;

  /** `vec3.forEach` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static forEach: typeof vec3Functions.forEach = vec3.forEach;

  /** `vec3.random` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static random: typeof vec3Functions.random = vec3.random;

  /** `vec3.round` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static round: typeof vec3Functions.round = vec3.round;
}
