// Types only: the statics are the kernels, declared as the public functions (src/mat2d.ts).
import type * as mat2dFunctions from "../mat2d.js";
import type { mat2d as Mat2dLike, Out, ReadonlyMat2d, ReadonlyVec2 } from "../types.js";
import * as mat2d from "./kernels/mat2d.js";

/** The identity, copied by the constructor with no arguments. */
const IDENTITY = [1, 0, 0, 1, 0, 0];

/**
 * A 2D affine matrix `[a, b, c, d, tx, ty]`, as gl-matrix 4's `Mat2d` class: a Float32Array of 6 with static methods
 * (glmx's `mat2d` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Mat2d extends Float32Array {
  /** Bytes in one Mat2d: 6 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 6 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 6 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Mat2d()` is the identity; 6 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 6 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyMat2d | ArrayBufferLike, number?] | number[]) {
    switch (values.length) {
      case 6:
        super(values as number[]);
        break;
      case 2:
        super(values[0] as ArrayBuffer, values[1] as number, 6);
        break;
      case 1: {
        const v = values[0];
        if (typeof v === "number") {
          super(6);
          this.fill(v);
        } else super(v as ArrayBuffer, 0, 6);
        break;
      }
      default:
        super(IDENTITY);
    }
  }

  /** `Mat2d.str(this)`: `"Mat2d(…)"`. */
  get str(): string {
    return Mat2d.str(this);
  }

  /** Copies `a` into `this`: `mat2d.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyMat2d): this {
    mat2d.copy(this, a);
    return this;
  }

  /** Sets `this` to the identity: `mat2d.identity(this)`. @returns this */
  identity(): this {
    mat2d.identity(this);
    return this;
  }

  /** `this = this · b`: `mat2d.multiply(this, this, b)`. @param b the right operand @returns this */
  multiply(b: ReadonlyMat2d): this {
    mat2d.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Mat2d#multiply | multiply}. @param b the right operand @returns this */
  mul(b: ReadonlyMat2d): this {
    mat2d.multiply(this, this, b);
    return this;
  }

  /** `this = this · T(v)`: `mat2d.translate(this, this, v)`. @param v the translation @returns this */
  translate(v: ReadonlyVec2): this {
    mat2d.translate(this, this, v);
    return this;
  }

  /** `this = this · R(rad)`: `mat2d.rotate(this, this, rad)`. @param rad the angle in radians @returns this */
  rotate(rad: number): this {
    mat2d.rotate(this, this, rad);
    return this;
  }

  /** `this = this · S(v)`: `mat2d.scale(this, this, v)`. @param v the scale per axis @returns this */
  scale(v: ReadonlyVec2): this {
    mat2d.scale(this, this, v);
    return this;
  }

  /** A new Mat2d, the identity. @returns a new Mat2d */
  static create(): Mat2d {
    return new Mat2d();
  }

  /** A new Mat2d with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Mat2d */
  static clone(a: ReadonlyMat2d): Mat2d {
    return new Mat2d(a);
  }

  /** A new Mat2d from values, as the constructor. @returns a new Mat2d */
  static fromValues(...values: number[]): Mat2d {
    return new Mat2d(...values);
  }

  /** `"Mat2d(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `mat2d.str` gives `"mat2d(…)"`). @param a the mat2d @returns the string */
  static str(a: ReadonlyMat2d): string {
    return `Mat2d(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `mat2d.copy`. */
  static copy: typeof mat2dFunctions.copy = mat2d.copy;

  /**
   * `mat2d.set`, typed as gl-matrix 4 declares it (`...values: number[]`), so a spread array compiles.
   * @param out the receiving matrix
   * @param values the 6 values, column-major
   * @returns out
   */
  static set<T extends Mat2dLike>(out: T, ...values: number[]): Out<T, Mat2dLike> {
    return (mat2d.set as (out: T, ...v: number[]) => Out<T, Mat2dLike>)(out, ...values);
  }

  /** `mat2d.identity`. */
  static identity: typeof mat2dFunctions.identity = mat2d.identity;

  /** `mat2d.invert`. */
  static invert: typeof mat2dFunctions.invert = mat2d.invert;

  /** `mat2d.determinant`. */
  static determinant: typeof mat2dFunctions.determinant = mat2d.determinant;

  /** `mat2d.add`. */
  static add: typeof mat2dFunctions.add = mat2d.add;

  /** `mat2d.subtract`. */
  static subtract: typeof mat2dFunctions.subtract = mat2d.subtract;

  /** `mat2d.sub`. */
  static sub: typeof mat2dFunctions.sub = mat2d.sub;

  /** `mat2d.multiply`. */
  static multiply: typeof mat2dFunctions.multiply = mat2d.multiply;

  /** `mat2d.mul`. */
  static mul: typeof mat2dFunctions.mul = mat2d.mul;

  /** `mat2d.translate`. */
  static translate: typeof mat2dFunctions.translate = mat2d.translate;

  /** `mat2d.rotate`. */
  static rotate: typeof mat2dFunctions.rotate = mat2d.rotate;

  /** `mat2d.scale`. */
  static scale: typeof mat2dFunctions.scale = mat2d.scale;

  /** `mat2d.fromTranslation`. */
  static fromTranslation: typeof mat2dFunctions.fromTranslation = mat2d.fromTranslation;

  /** `mat2d.fromRotation`. */
  static fromRotation: typeof mat2dFunctions.fromRotation = mat2d.fromRotation;

  /** `mat2d.fromScaling`. */
  static fromScaling: typeof mat2dFunctions.fromScaling = mat2d.fromScaling;

  /** `mat2d.frob`. */
  static frob: typeof mat2dFunctions.frob = mat2d.frob;

  /** `mat2d.multiplyScalar`. */
  static multiplyScalar: typeof mat2dFunctions.multiplyScalar = mat2d.multiplyScalar;

  /** `mat2d.multiplyScalarAndAdd`. */
  static multiplyScalarAndAdd: typeof mat2dFunctions.multiplyScalarAndAdd = mat2d.multiplyScalarAndAdd;

  /** `mat2d.exactEquals`. */
  static exactEquals: typeof mat2dFunctions.exactEquals = mat2d.exactEquals;

  /** `mat2d.equals`. */
  static equals: typeof mat2dFunctions.equals = mat2d.equals;
}
