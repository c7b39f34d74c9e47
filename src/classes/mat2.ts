// Types only: the statics are the kernels, declared as the public functions (src/mat2.ts).
import type * as mat2Functions from "../mat2.js";
import type { mat2 as Mat2Like, Out, ReadonlyMat2, ReadonlyVec2 } from "../types.js";
import * as mat2 from "./kernels/mat2.js";

/** The identity, copied by the constructor with no arguments. */
const IDENTITY = [1, 0, 0, 1];

/**
 * A 2×2 matrix, column-major, as gl-matrix 4's `Mat2` class: a Float32Array of 4 with static methods
 * (glmx's `mat2` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Mat2 extends Float32Array {
  /** Bytes in one Mat2: 4 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 4 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 4 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Mat2()` is the identity; 4 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 4 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyMat2 | ArrayBufferLike, number?] | number[]) {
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
        super(IDENTITY);
    }
  }

  /** `Mat2.str(this)`: `"Mat2(…)"`. */
  get str(): string {
    return Mat2.str(this);
  }

  /** Copies `a` into `this`: `mat2.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyMat2): this {
    mat2.copy(this, a);
    return this;
  }

  /** Sets `this` to the identity: `mat2.identity(this)`. @returns this */
  identity(): this {
    mat2.identity(this);
    return this;
  }

  /** `this = this · b`: `mat2.multiply(this, this, b)`. @param b the right operand @returns this */
  multiply(b: ReadonlyMat2): this {
    mat2.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Mat2#multiply | multiply}. @param b the right operand @returns this */
  mul(b: ReadonlyMat2): this {
    mat2.multiply(this, this, b);
    return this;
  }

  /** Transposes `this`: `mat2.transpose(this, this)`. @returns this */
  transpose(): this {
    mat2.transpose(this, this);
    return this;
  }

  /** Inverts `this`: `mat2.invert(this, this)`. @returns this, or null (and `this` unchanged) if it is singular at run time (declared `this`, as gl-matrix 4 declares it, so strict code written against it compiles) */
  invert(): this {
    // null (singular input) passes through; otherwise the result is this.
    return (mat2.invert(this, this) === null ? null : this) as this;
  }

  /** `this = this · S(v)`: `mat2.scale(this, this, v)`. @param v the scale per axis @returns this */
  scale(v: ReadonlyVec2): this {
    mat2.scale(this, this, v);
    return this;
  }

  /** `this = this · R(rad)`: `mat2.rotate(this, this, rad)`. @param rad the angle in radians @returns this */
  rotate(rad: number): this {
    mat2.rotate(this, this, rad);
    return this;
  }

  /** A new Mat2, the identity. @returns a new Mat2 */
  static create(): Mat2 {
    return new Mat2();
  }

  /** A new Mat2 with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Mat2 */
  static clone(a: ReadonlyMat2): Mat2 {
    return new Mat2(a);
  }

  /** A new Mat2 from values, as the constructor. @returns a new Mat2 */
  static fromValues(...values: number[]): Mat2 {
    return new Mat2(...values);
  }

  /** `"Mat2(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `mat2.str` gives `"mat2(…)"`). @param a the mat2 @returns the string */
  static str(a: ReadonlyMat2): string {
    return `Mat2(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `mat2.copy`. */
  static copy: typeof mat2Functions.copy = mat2.copy;

  /**
   * `mat2.set`, typed as gl-matrix 4 declares it (`...values: number[]`), so a spread array compiles.
   * @param out the receiving matrix
   * @param values the 4 values, column-major
   * @returns out
   */
  static set<T extends Mat2Like>(out: T, ...values: number[]): Out<T, Mat2Like> {
    return (mat2.set as (out: T, ...v: number[]) => Out<T, Mat2Like>)(out, ...values);
  }

  /** `mat2.identity`. */
  static identity: typeof mat2Functions.identity = mat2.identity;

  /** `mat2.transpose`. */
  static transpose: typeof mat2Functions.transpose = mat2.transpose;

  /** `mat2.invert`. */
  static invert: typeof mat2Functions.invert = mat2.invert;

  /** `mat2.adjoint`. */
  static adjoint: typeof mat2Functions.adjoint = mat2.adjoint;

  /** `mat2.determinant`. */
  static determinant: typeof mat2Functions.determinant = mat2.determinant;

  /** `mat2.add`. */
  static add: typeof mat2Functions.add = mat2.add;

  /** `mat2.subtract`. */
  static subtract: typeof mat2Functions.subtract = mat2.subtract;

  /** `mat2.sub`. */
  static sub: typeof mat2Functions.sub = mat2.sub;

  /** `mat2.multiply`. */
  static multiply: typeof mat2Functions.multiply = mat2.multiply;

  /** `mat2.mul`. */
  static mul: typeof mat2Functions.mul = mat2.mul;

  /** `mat2.rotate`. */
  static rotate: typeof mat2Functions.rotate = mat2.rotate;

  /** `mat2.scale`. */
  static scale: typeof mat2Functions.scale = mat2.scale;

  /** `mat2.fromRotation`. */
  static fromRotation: typeof mat2Functions.fromRotation = mat2.fromRotation;

  /** `mat2.fromScaling`. */
  static fromScaling: typeof mat2Functions.fromScaling = mat2.fromScaling;

  /** `mat2.frob`. */
  static frob: typeof mat2Functions.frob = mat2.frob;

  /** `mat2.multiplyScalar`. */
  static multiplyScalar: typeof mat2Functions.multiplyScalar = mat2.multiplyScalar;

  /** `mat2.multiplyScalarAndAdd`. */
  static multiplyScalarAndAdd: typeof mat2Functions.multiplyScalarAndAdd = mat2.multiplyScalarAndAdd;

  /** `mat2.LDU`. */
  static LDU: typeof mat2Functions.LDU = mat2.LDU;

  /** `mat2.exactEquals`. */
  static exactEquals: typeof mat2Functions.exactEquals = mat2.exactEquals;

  /** `mat2.equals`. */
  static equals: typeof mat2Functions.equals = mat2.equals;
}
