// Types only: the statics are the kernels, declared as the public functions (src/quat.ts).
import type * as quatFunctions from "../quat.js";
import type { Out, quat as QuatLike, ReadonlyQuat } from "../types.js";
import * as quat from "./kernels/quat.js";

/**
 * A quaternion `[x, y, z, w]`, as gl-matrix 4's `Quat` class: a Float32Array of 4 with static methods
 * (glmx's `quat` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Quat extends Float32Array {
  /** Bytes in one Quat: 4 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 4 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 4 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Quat()` is the identity; 4 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 4 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyQuat | ArrayBufferLike, number?] | number[]) {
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
        this[3] = 1;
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

  /** The length, `quat.length(this)` (`length` is the element count of a typed array). */
  get magnitude(): number {
    return quat.length(this);
  }

  /** Alias for {@link Quat.magnitude | magnitude}. */
  get mag(): number {
    return quat.length(this);
  }

  /** `Quat.str(this)`: `"Quat(…)"`. */
  get str(): string {
    return Quat.str(this);
  }

  /** Copies `a` into `this`: `quat.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyQuat): this {
    quat.copy(this, a);
    return this;
  }

  /** Sets `this` to the identity: `quat.identity(this)`. @returns this */
  identity(): this {
    quat.identity(this);
    return this;
  }

  /** `this = this · b`: `quat.multiply(this, this, b)`. @param b the right operand @returns this */
  multiply(b: ReadonlyQuat): this {
    quat.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Quat#multiply | multiply}. @param b the right operand @returns this */
  mul(b: ReadonlyQuat): this {
    quat.multiply(this, this, b);
    return this;
  }

  /** Rotates `this` about x: `quat.rotateX(this, this, rad)`. @param rad the angle in radians @returns this */
  rotateX(rad: number): this {
    quat.rotateX(this, this, rad);
    return this;
  }

  /** Rotates `this` about y: `quat.rotateY(this, this, rad)`. @param rad the angle in radians @returns this */
  rotateY(rad: number): this {
    quat.rotateY(this, this, rad);
    return this;
  }

  /** Rotates `this` about z: `quat.rotateZ(this, this, rad)`. @param rad the angle in radians @returns this */
  rotateZ(rad: number): this {
    quat.rotateZ(this, this, rad);
    return this;
  }

  /** Inverts `this`: `quat.invert(this, this)` (a zero quaternion gives zeros). @returns this */
  invert(): this {
    quat.invert(this, this);
    return this;
  }

  /** Multiplies each component by `b`: `quat.scale(this, this, b)`. @param b the factor @returns this */
  scale(b: number): this {
    quat.scale(this, this, b);
    return this;
  }

  /** The dot product with `b`: `quat.dot(this, b)`. @param b the other operand @returns this · b */
  dot(b: ReadonlyQuat): number {
    return quat.dot(this, b);
  }

  /** A new Quat, the identity. @returns a new Quat */
  static create(): Quat {
    return new Quat();
  }

  /** A new Quat with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Quat */
  static clone(a: ReadonlyQuat): Quat {
    return new Quat(a);
  }

  /** A new Quat from its components. @returns a new Quat */
  static fromValues(x: number, y: number, z: number, w: number): Quat {
    return new Quat(x, y, z, w);
  }

  /** `"Quat(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `quat.str` gives `"quat(…)"`). @param a the quat @returns the string */
  static str(a: ReadonlyQuat): string {
    return `Quat(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `quat.length`, as a static method (a static field may not be named `length`). @param a the input @returns its length */
  // @ts-expect-error TS2699: a class method may be named `length` (it is defined, not assigned,
  // so it replaces Function.length); TypeScript's check is for assigned static fields.
  static length(a: ReadonlyQuat): number {
    return quat.length(a);
  }

  /** The length, `quat.length`. */
  static magnitude: typeof quatFunctions.length = quat.length;

  /** Alias for {@link Quat.magnitude}. */
  static mag: typeof quatFunctions.length = quat.length;

  /** `quat.identity`. */
  static identity: typeof quatFunctions.identity = quat.identity;

  /** `quat.setAxisAngle`. */
  static setAxisAngle: typeof quatFunctions.setAxisAngle = quat.setAxisAngle;

  /** `quat.getAxisAngle`. */
  static getAxisAngle: typeof quatFunctions.getAxisAngle = quat.getAxisAngle;

  /** `quat.getAngle`. */
  static getAngle: typeof quatFunctions.getAngle = quat.getAngle;

  /** `quat.multiply`. */
  static multiply: typeof quatFunctions.multiply = quat.multiply;

  /** `quat.rotateX`. */
  static rotateX: typeof quatFunctions.rotateX = quat.rotateX;

  /** `quat.rotateY`. */
  static rotateY: typeof quatFunctions.rotateY = quat.rotateY;

  /** `quat.rotateZ`. */
  static rotateZ: typeof quatFunctions.rotateZ = quat.rotateZ;

  /** `quat.calculateW`. */
  static calculateW: typeof quatFunctions.calculateW = quat.calculateW;

  /** `quat.exp`. */
  static exp: typeof quatFunctions.exp = quat.exp;

  /** `quat.ln`. */
  static ln: typeof quatFunctions.ln = quat.ln;

  /** `quat.pow`. */
  static pow: typeof quatFunctions.pow = quat.pow;

  /** `quat.slerp`. */
  static slerp: typeof quatFunctions.slerp = quat.slerp;

  /** `quat.invert`. */
  static invert: typeof quatFunctions.invert = quat.invert;

  /** `quat.conjugate`. */
  static conjugate: typeof quatFunctions.conjugate = quat.conjugate;

  /** `quat.fromMat3`. */
  static fromMat3: typeof quatFunctions.fromMat3 = quat.fromMat3;

  /**
   * `quat.fromEuler`, with `order` typed `string` as gl-matrix 4 declares it (an unknown
   * order throws, as in gl-matrix).
   */
  static fromEuler: <T extends QuatLike>(out: T, x: number, y: number, z: number, order?: string) => Out<T, QuatLike> =
    quat.fromEuler as <T extends QuatLike>(out: T, x: number, y: number, z: number, order?: string) => Out<T, QuatLike>;

  /** `quat.copy`. */
  static copy: typeof quatFunctions.copy = quat.copy;

  /** `quat.set`. */
  static set: typeof quatFunctions.set = quat.set;

  /** `quat.add`. */
  static add: typeof quatFunctions.add = quat.add;

  /** `quat.mul`. */
  static mul: typeof quatFunctions.mul = quat.mul;

  /** `quat.scale`. */
  static scale: typeof quatFunctions.scale = quat.scale;

  /** `quat.dot`. */
  static dot: typeof quatFunctions.dot = quat.dot;

  /** `quat.lerp`. */
  static lerp: typeof quatFunctions.lerp = quat.lerp;

  /** `quat.len`. */
  static len: typeof quatFunctions.len = quat.len;

  /** `quat.squaredLength`. */
  static squaredLength: typeof quatFunctions.squaredLength = quat.squaredLength;

  /** `quat.sqrLen`. */
  static sqrLen: typeof quatFunctions.sqrLen = quat.sqrLen;

  /** `quat.normalize`. */
  static normalize: typeof quatFunctions.normalize = quat.normalize;

  /** `quat.exactEquals`. */
  static exactEquals: typeof quatFunctions.exactEquals = quat.exactEquals;

  /** `quat.equals`. */
  static equals: typeof quatFunctions.equals = quat.equals;

  /** `quat.rotationTo`. */
  static rotationTo: typeof quatFunctions.rotationTo = quat.rotationTo;

  /** `quat.sqlerp`. */
  static sqlerp: typeof quatFunctions.sqlerp = quat.sqlerp;

  /** `quat.setAxes`. */
  static setAxes: typeof quatFunctions.setAxes = quat.setAxes;

  /** `quat.random` (a 3.x function gl-matrix 4 beta.2 lacks). */
  static random: typeof quatFunctions.random = quat.random;
}
