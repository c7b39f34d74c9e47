import type { Out, ReadonlyVec4, vec4 as Vec4Like } from "../types.js";
// Types only: the statics are the kernels, declared as the public functions (src/vec4.ts).
import type * as vec4Functions from "../vec4.js";
import * as vec4 from "./kernels/vec4.js";

/**
 * A 4D vector, as gl-matrix 4's `Vec4` class: a Float32Array of 4 with static methods
 * (glmx's `vec4` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Vec4 extends Float32Array {
  /** Bytes in one Vec4: 4 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 4 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 4 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Vec4()` is the zero vector; 4 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 4 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyVec4 | ArrayBufferLike, number?] | number[]) {
    switch (values.length) {
      case 4:
        super(values as number[]);
        break;
      case 2:
        super(values[0] as ArrayBuffer, values[1] as number, 4);
        break;
      case 1: {
        const v = values[0];
        if (typeof v === "number") {
          super(4);
          this.fill(v);
        } else super(v as ArrayBuffer, 0, 4);
        break;
      }
      default:
        super(4);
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

  /** Component 3, `this[3]`. */
  get w(): number {
    return this[3] as number;
  }
  /** Sets component 3. @param value the new value */
  set w(value: number) {
    this[3] = value;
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

  /** Component 3 as a colour channel, `this[3]`. */
  get a(): number {
    return this[3] as number;
  }
  /** Sets component 3. @param value the new value */
  set a(value: number) {
    this[3] = value;
  }

  /** The length, `vec4.length(this)` (`length` is the element count of a typed array). */
  get magnitude(): number {
    return vec4.length(this);
  }

  /** Alias for {@link Vec4.magnitude | magnitude}. */
  get mag(): number {
    return vec4.length(this);
  }

  /** `Vec4.str(this)`: `"Vec4(…)"`. */
  get str(): string {
    return Vec4.str(this);
  }

  /** Copies `a` into `this`: `vec4.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyVec4): this {
    vec4.copy(this, a);
    return this;
  }

  /** Adds `b`: `vec4.add(this, this, b)`. @param b the addend @returns this */
  add(b: ReadonlyVec4): this {
    vec4.add(this, this, b);
    return this;
  }

  /** Subtracts `b`: `vec4.subtract(this, this, b)`. @param b the subtrahend @returns this */
  subtract(b: ReadonlyVec4): this {
    vec4.subtract(this, this, b);
    return this;
  }

  /** Alias for {@link Vec4#subtract | subtract}. @param b the subtrahend @returns this */
  sub(b: ReadonlyVec4): this {
    vec4.subtract(this, this, b);
    return this;
  }

  /** Multiplies componentwise by `b`: `vec4.multiply(this, this, b)`. @param b the factor @returns this */
  multiply(b: ReadonlyVec4): this {
    vec4.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Vec4#multiply | multiply}. @param b the factor @returns this */
  mul(b: ReadonlyVec4): this {
    vec4.multiply(this, this, b);
    return this;
  }

  /** Divides componentwise by `b`: `vec4.divide(this, this, b)`. @param b the divisor @returns this */
  divide(b: ReadonlyVec4): this {
    vec4.divide(this, this, b);
    return this;
  }

  /** Alias for {@link Vec4#divide | divide}. @param b the divisor @returns this */
  div(b: ReadonlyVec4): this {
    vec4.divide(this, this, b);
    return this;
  }

  /** Multiplies each component by `b`: `vec4.scale(this, this, b)`. @param b the factor @returns this */
  scale(b: number): this {
    vec4.scale(this, this, b);
    return this;
  }

  /** Adds `b · scale`: `vec4.scaleAndAdd(this, this, b, scale)`. @param b the vector to add @param scale its factor @returns this */
  scaleAndAdd(b: ReadonlyVec4, scale: number): this {
    vec4.scaleAndAdd(this, this, b, scale);
    return this;
  }

  /** The distance to `b`: `vec4.distance(this, b)`. @param b the other point @returns the distance */
  distance(b: ReadonlyVec4): number {
    return vec4.distance(this, b);
  }

  /** Alias for {@link Vec4#distance | distance}. @param b the other point @returns the distance */
  dist(b: ReadonlyVec4): number {
    return vec4.distance(this, b);
  }

  /** The squared distance to `b`: `vec4.squaredDistance(this, b)`. @param b the other point @returns the squared distance */
  squaredDistance(b: ReadonlyVec4): number {
    return vec4.squaredDistance(this, b);
  }

  /** Alias for {@link Vec4#squaredDistance | squaredDistance}. @param b the other point @returns the squared distance */
  sqrDist(b: ReadonlyVec4): number {
    return vec4.squaredDistance(this, b);
  }

  /** Negates each component: `vec4.negate(this, this)`. @returns this */
  negate(): this {
    vec4.negate(this, this);
    return this;
  }

  /** Sets each component to its reciprocal: `vec4.inverse(this, this)`. @returns this */
  invert(): this {
    vec4.inverse(this, this);
    return this;
  }

  /** Sets each component to its absolute value: `Vec4.abs(this, this)`. @returns this */
  abs(): this {
    Vec4.abs(this, this);
    return this;
  }

  /** The dot product with `b`: `vec4.dot(this, b)`. @param b the other operand @returns this · b */
  dot(b: ReadonlyVec4): number {
    return vec4.dot(this, b);
  }

  /** Scales `this` to unit length: `vec4.normalize(this, this)` (a zero vector stays zero). @returns this */
  normalize(): this {
    vec4.normalize(this, this);
    return this;
  }

  /** A new Vec4, zero. @returns a new Vec4 */
  static create(): Vec4 {
    return new Vec4();
  }

  /** A new Vec4 with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Vec4 */
  static clone(a: ReadonlyVec4): Vec4 {
    return new Vec4(a);
  }

  /** A new Vec4 from its components. @returns a new Vec4 */
  static fromValues(x: number, y: number, z: number, w: number): Vec4 {
    return new Vec4(x, y, z, w);
  }

  /** `"Vec4(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `vec4.str` gives `"vec4(…)"`). @param a the vec4 @returns the string */
  static str(a: ReadonlyVec4): string {
    return `Vec4(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `vec4.length`, as a static method (a static field may not be named `length`). @param a the input @returns its length */
  // @ts-expect-error TS2699: a class method may be named `length` (it is defined, not assigned,
  // so it replaces Function.length); TypeScript's check is for assigned static fields.
  static length(a: ReadonlyVec4): number {
    return vec4.length(a);
  }

  /** The length, `vec4.length`. */
  static magnitude: typeof vec4Functions.length = vec4.length;

  /** Alias for {@link Vec4.magnitude}. */
  static mag: typeof vec4Functions.length = vec4.length;

  /**
   * Sets each component of `out` to the absolute value of `a`'s (gl-matrix 4; no 3.x function).
   * @param out the receiving vector
   * @param a the vector
   * @returns out
   */
  static abs<T extends Vec4Like>(out: T, a: ReadonlyVec4): Out<T, Vec4Like> {
    out[0] = Math.abs(a[0] as number);
    out[1] = Math.abs(a[1] as number);
    out[2] = Math.abs(a[2] as number);
    out[3] = Math.abs(a[3] as number);
    return out;
  }

  /** `vec4.copy`. */
  static copy: typeof vec4Functions.copy = vec4.copy;

  /** `vec4.set`. */
  static set: typeof vec4Functions.set = vec4.set;

  /** `vec4.add`. */
  static add: typeof vec4Functions.add = vec4.add;

  /** `vec4.subtract`. */
  static subtract: typeof vec4Functions.subtract = vec4.subtract;

  /** `vec4.sub`. */
  static sub: typeof vec4Functions.sub = vec4.sub;

  /** `vec4.multiply`. */
  static multiply: typeof vec4Functions.multiply = vec4.multiply;

  /** `vec4.mul`. */
  static mul: typeof vec4Functions.mul = vec4.mul;

  /** `vec4.divide`. */
  static divide: typeof vec4Functions.divide = vec4.divide;

  /** `vec4.div`. */
  static div: typeof vec4Functions.div = vec4.div;

  /** `vec4.ceil`. */
  static ceil: typeof vec4Functions.ceil = vec4.ceil;

  /** `vec4.floor`. */
  static floor: typeof vec4Functions.floor = vec4.floor;

  /** `vec4.min`. */
  static min: typeof vec4Functions.min = vec4.min;

  /** `vec4.max`. */
  static max: typeof vec4Functions.max = vec4.max;

  /** `vec4.round`. */
  static round: typeof vec4Functions.round = vec4.round;

  /** `vec4.scale`. */
  static scale: typeof vec4Functions.scale = vec4.scale;

  /** `vec4.scaleAndAdd`. */
  static scaleAndAdd: typeof vec4Functions.scaleAndAdd = vec4.scaleAndAdd;

  /** `vec4.distance`. */
  static distance: typeof vec4Functions.distance = vec4.distance;

  /** `vec4.dist`. */
  static dist: typeof vec4Functions.dist = vec4.dist;

  /** `vec4.squaredDistance`. */
  static squaredDistance: typeof vec4Functions.squaredDistance = vec4.squaredDistance;

  /** `vec4.sqrDist`. */
  static sqrDist: typeof vec4Functions.sqrDist = vec4.sqrDist;

  /** `vec4.len`. */
  static len: typeof vec4Functions.len = vec4.len;

  /** `vec4.squaredLength`. */
  static squaredLength: typeof vec4Functions.squaredLength = vec4.squaredLength;

  /** `vec4.sqrLen`. */
  static sqrLen: typeof vec4Functions.sqrLen = vec4.sqrLen;

  /** `vec4.negate`. */
  static negate: typeof vec4Functions.negate = vec4.negate;

  /** `vec4.inverse`. */
  static inverse: typeof vec4Functions.inverse = vec4.inverse;

  /** `vec4.normalize`. */
  static normalize: typeof vec4Functions.normalize = vec4.normalize;

  /** `vec4.dot`. */
  static dot: typeof vec4Functions.dot = vec4.dot;

  /** `vec4.cross`. */
  static cross: typeof vec4Functions.cross = vec4.cross;

  /** `vec4.lerp`. */
  static lerp: typeof vec4Functions.lerp = vec4.lerp;

  /** `vec4.transformMat4`. */
  static transformMat4: typeof vec4Functions.transformMat4 = vec4.transformMat4;

  /** `vec4.transformQuat`. */
  static transformQuat: typeof vec4Functions.transformQuat = vec4.transformQuat;

  /** `vec4.zero`. */
  static zero: typeof vec4Functions.zero = vec4.zero;

  /** `vec4.exactEquals`. */
  static exactEquals: typeof vec4Functions.exactEquals = vec4.exactEquals;

  /** `vec4.equals`. */
  static equals: typeof vec4Functions.equals = vec4.equals;

  /** `vec4.forEach` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static forEach: typeof vec4Functions.forEach = vec4.forEach;

  /** `vec4.random` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static random: typeof vec4Functions.random = vec4.random;
}
