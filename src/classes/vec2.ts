import type { Out, ReadonlyVec2, vec2 as Vec2Like } from "../types.js";
// Types only: the statics are the kernels, declared as the public functions (src/vec2.ts).
import type * as vec2Functions from "../vec2.js";
import * as vec2 from "./kernels/vec2.js";

/**
 * A 2D vector, as gl-matrix 4's `Vec2` class: a Float32Array of 2 with static methods
 * (glmx's `vec2` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Vec2 extends Float32Array {
  /** Bytes in one Vec2: 2 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 2 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 2 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Vec2()` is [0, 0]; `(x, y)` the two values; `(v)` fills both with a number `v`, or
   * copies an array (all of it) or views an ArrayBuffer; `(buffer, byteOffset)` views 2 elements of a buffer.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyVec2 | ArrayBufferLike, number?] | number[]) {
    switch (values.length) {
      case 2: {
        const v = values[0];
        if (typeof v === "number") super([v, values[1] as number]);
        else super(v as ArrayBuffer, values[1], 2);
        break;
      }
      case 1: {
        const v = values[0];
        if (typeof v === "number") {
          super(2);
          this.fill(v);
        } else super(v as ArrayBuffer, 0, 2);
        break;
      }
      default:
        super(2);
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

  /** The length, `vec2.length(this)` (`length` is the element count of a typed array). */
  get magnitude(): number {
    return vec2.length(this);
  }

  /** Alias for {@link Vec2.magnitude | magnitude}. */
  get mag(): number {
    return vec2.length(this);
  }

  /** The squared length, `vec2.squaredLength(this)`. */
  get squaredMagnitude(): number {
    return vec2.squaredLength(this);
  }

  /** Alias for {@link Vec2.squaredMagnitude | squaredMagnitude}. */
  get sqrMag(): number {
    return vec2.squaredLength(this);
  }

  /** `Vec2.str(this)`: `"Vec2(…)"`. */
  get str(): string {
    return Vec2.str(this);
  }

  /** Copies `a` into `this`: `vec2.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyVec2): this {
    vec2.copy(this, a);
    return this;
  }

  /** Adds `b`: `vec2.add(this, this, b)`. @param b the addend @returns this */
  add(b: ReadonlyVec2): this {
    vec2.add(this, this, b);
    return this;
  }

  /** Subtracts `b`: `vec2.subtract(this, this, b)`. @param b the subtrahend @returns this */
  subtract(b: ReadonlyVec2): this {
    vec2.subtract(this, this, b);
    return this;
  }

  /** Alias for {@link Vec2#subtract | subtract}. @param b the subtrahend @returns this */
  sub(b: ReadonlyVec2): this {
    vec2.subtract(this, this, b);
    return this;
  }

  /** Multiplies componentwise by `b`: `vec2.multiply(this, this, b)`. @param b the factor @returns this */
  multiply(b: ReadonlyVec2): this {
    vec2.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Vec2#multiply | multiply}. @param b the factor @returns this */
  mul(b: ReadonlyVec2): this {
    vec2.multiply(this, this, b);
    return this;
  }

  /** Divides componentwise by `b`: `vec2.divide(this, this, b)`. @param b the divisor @returns this */
  divide(b: ReadonlyVec2): this {
    vec2.divide(this, this, b);
    return this;
  }

  /** Alias for {@link Vec2#divide | divide}. @param b the divisor @returns this */
  div(b: ReadonlyVec2): this {
    vec2.divide(this, this, b);
    return this;
  }

  /** Multiplies each component by `b`: `vec2.scale(this, this, b)`. @param b the factor @returns this */
  scale(b: number): this {
    vec2.scale(this, this, b);
    return this;
  }

  /** Adds `b · scale`: `vec2.scaleAndAdd(this, this, b, scale)`. @param b the vector to add @param scale its factor @returns this */
  scaleAndAdd(b: ReadonlyVec2, scale: number): this {
    vec2.scaleAndAdd(this, this, b, scale);
    return this;
  }

  /** The distance to `b`: `vec2.distance(this, b)`. @param b the other point @returns the distance */
  distance(b: ReadonlyVec2): number {
    return vec2.distance(this, b);
  }

  /** Alias for {@link Vec2#distance | distance}. @param b the other point @returns the distance */
  dist(b: ReadonlyVec2): number {
    return vec2.distance(this, b);
  }

  /** The squared distance to `b`: `vec2.squaredDistance(this, b)`. @param b the other point @returns the squared distance */
  squaredDistance(b: ReadonlyVec2): number {
    return vec2.squaredDistance(this, b);
  }

  /** Alias for {@link Vec2#squaredDistance | squaredDistance}. @param b the other point @returns the squared distance */
  sqrDist(b: ReadonlyVec2): number {
    return vec2.squaredDistance(this, b);
  }

  /** Negates each component: `vec2.negate(this, this)`. @returns this */
  negate(): this {
    vec2.negate(this, this);
    return this;
  }

  /** Sets each component to its reciprocal: `vec2.inverse(this, this)`. @returns this */
  invert(): this {
    vec2.inverse(this, this);
    return this;
  }

  /** Sets each component to its absolute value: `Vec2.abs(this, this)`. @returns this */
  abs(): this {
    Vec2.abs(this, this);
    return this;
  }

  /** The dot product with `b`: `vec2.dot(this, b)`. @param b the other operand @returns this · b */
  dot(b: ReadonlyVec2): number {
    return vec2.dot(this, b);
  }

  /** Scales `this` to unit length: `vec2.normalize(this, this)` (a zero vector stays zero). @returns this */
  normalize(): this {
    vec2.normalize(this, this);
    return this;
  }

  /** A new Vec2, zero. @returns a new Vec2 */
  static create(): Vec2 {
    return new Vec2();
  }

  /** A new Vec2 with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Vec2 */
  static clone(a: ReadonlyVec2): Vec2 {
    return new Vec2(a);
  }

  /** A new Vec2 from its components. @returns a new Vec2 */
  static fromValues(x: number, y: number): Vec2 {
    return new Vec2(x, y);
  }

  /** `"Vec2(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `vec2.str` gives `"vec2(…)"`). @param a the vec2 @returns the string */
  static str(a: ReadonlyVec2): string {
    return `Vec2(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `vec2.length`, as a static method (a static field may not be named `length`). @param a the input @returns its length */
  // @ts-expect-error TS2699: a class method may be named `length` (it is defined, not assigned,
  // so it replaces Function.length); TypeScript's check is for assigned static fields.
  static length(a: ReadonlyVec2): number {
    return vec2.length(a);
  }

  /** The length, `vec2.length`. */
  static magnitude: typeof vec2Functions.length = vec2.length;

  /** Alias for {@link Vec2.magnitude}. */
  static mag: typeof vec2Functions.length = vec2.length;

  /**
   * Sets each component of `out` to the absolute value of `a`'s (gl-matrix 4; no 3.x function).
   * @param out the receiving vector
   * @param a the vector
   * @returns out
   */
  static abs<T extends Vec2Like>(out: T, a: ReadonlyVec2): Out<T, Vec2Like> {
    out[0] = Math.abs(a[0] as number);
    out[1] = Math.abs(a[1] as number);
    return out;
  }

  /** `vec2.copy`. */
  static copy: typeof vec2Functions.copy = vec2.copy;

  /** `vec2.set`. */
  static set: typeof vec2Functions.set = vec2.set;

  /** `vec2.add`. */
  static add: typeof vec2Functions.add = vec2.add;

  /** `vec2.subtract`. */
  static subtract: typeof vec2Functions.subtract = vec2.subtract;

  /** `vec2.sub`. */
  static sub: typeof vec2Functions.sub = vec2.sub;

  /** `vec2.multiply`. */
  static multiply: typeof vec2Functions.multiply = vec2.multiply;

  /** `vec2.mul`. */
  static mul: typeof vec2Functions.mul = vec2.mul;

  /** `vec2.divide`. */
  static divide: typeof vec2Functions.divide = vec2.divide;

  /** `vec2.div`. */
  static div: typeof vec2Functions.div = vec2.div;

  /** `vec2.ceil`. */
  static ceil: typeof vec2Functions.ceil = vec2.ceil;

  /** `vec2.floor`. */
  static floor: typeof vec2Functions.floor = vec2.floor;

  /** `vec2.min`. */
  static min: typeof vec2Functions.min = vec2.min;

  /** `vec2.max`. */
  static max: typeof vec2Functions.max = vec2.max;

  /** `vec2.round`. */
  static round: typeof vec2Functions.round = vec2.round;

  /** `vec2.scale`. */
  static scale: typeof vec2Functions.scale = vec2.scale;

  /** `vec2.scaleAndAdd`. */
  static scaleAndAdd: typeof vec2Functions.scaleAndAdd = vec2.scaleAndAdd;

  /** `vec2.distance`. */
  static distance: typeof vec2Functions.distance = vec2.distance;

  /** `vec2.dist`. */
  static dist: typeof vec2Functions.dist = vec2.dist;

  /** `vec2.squaredDistance`. */
  static squaredDistance: typeof vec2Functions.squaredDistance = vec2.squaredDistance;

  /** `vec2.sqrDist`. */
  static sqrDist: typeof vec2Functions.sqrDist = vec2.sqrDist;

  /** `vec2.len`. */
  static len: typeof vec2Functions.len = vec2.len;

  /** `vec2.squaredLength`. */
  static squaredLength: typeof vec2Functions.squaredLength = vec2.squaredLength;

  /** `vec2.sqrLen`. */
  static sqrLen: typeof vec2Functions.sqrLen = vec2.sqrLen;

  /** `vec2.negate`. */
  static negate: typeof vec2Functions.negate = vec2.negate;

  /** `vec2.inverse`. */
  static inverse: typeof vec2Functions.inverse = vec2.inverse;

  /** `vec2.normalize`. */
  static normalize: typeof vec2Functions.normalize = vec2.normalize;

  /** `vec2.dot`. */
  static dot: typeof vec2Functions.dot = vec2.dot;

  /** `vec2.cross`. */
  static cross: typeof vec2Functions.cross = vec2.cross;

  /** `vec2.lerp`. */
  static lerp: typeof vec2Functions.lerp = vec2.lerp;

  /** `vec2.transformMat2`. */
  static transformMat2: typeof vec2Functions.transformMat2 = vec2.transformMat2;

  /** `vec2.transformMat2d`. */
  static transformMat2d: typeof vec2Functions.transformMat2d = vec2.transformMat2d;

  /** `vec2.transformMat3`. */
  static transformMat3: typeof vec2Functions.transformMat3 = vec2.transformMat3;

  /** `vec2.transformMat4`. */
  static transformMat4: typeof vec2Functions.transformMat4 = vec2.transformMat4;

  /** `vec2.rotate`. */
  static rotate: typeof vec2Functions.rotate = vec2.rotate;

  /** `vec2.angle`. */
  static angle: typeof vec2Functions.angle = vec2.angle;

  /** `vec2.zero`. */
  static zero: typeof vec2Functions.zero = vec2.zero;

  /** `vec2.exactEquals`. */
  static exactEquals: typeof vec2Functions.exactEquals = vec2.exactEquals;

  /** `vec2.equals`. */
  static equals: typeof vec2Functions.equals = vec2.equals;

  /** `vec2.forEach` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static forEach: typeof vec2Functions.forEach = vec2.forEach;

  /** `vec2.random` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static random: typeof vec2Functions.random = vec2.random;

  /** `vec2.signedAngle` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static signedAngle: typeof vec2Functions.signedAngle = vec2.signedAngle;
}
