import { cofactorColumns } from "../internal.js";
// Types only: the statics are the kernels, declared as the public functions (src/mat3.ts).
import type * as mat3Functions from "../mat3.js";
import type { mat3 as Mat3Like, Out, ReadonlyMat3, ReadonlyMat4, ReadonlyVec2 } from "../types.js";
import * as mat3 from "./kernels/mat3.js";

/** The identity, copied by the constructor with no arguments. */
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/**
 * A 3×3 matrix, column-major, as gl-matrix 4's `Mat3` class: a Float32Array of 9 with static methods
 * (glmx's `mat3` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Mat3 extends Float32Array {
  /** Bytes in one Mat3: 9 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 9 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 9 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Mat3()` is the identity; 9 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 9 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyMat3 | ArrayBufferLike, number?] | number[]) {
    switch (values.length) {
      case 9:
        super(values as number[]);
        break;
      case 2:
        super(values[0] as ArrayBuffer, values[1] as number, 9);
        break;
      case 1: {
        const v = values[0];
        if (typeof v === "number") {
          super(9);
          this.fill(v);
        } else super(v as ArrayBuffer, 0, 9);
        break;
      }
      default:
        super(IDENTITY);
    }
  }

  /** `Mat3.str(this)`: `"Mat3(…)"`. */
  get str(): string {
    return Mat3.str(this);
  }

  /** Copies `a` into `this`: `mat3.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyMat3): this {
    mat3.copy(this, a);
    return this;
  }

  /** Sets `this` to the identity: `mat3.identity(this)`. @returns this */
  identity(): this {
    mat3.identity(this);
    return this;
  }

  /** `this = this · b`: `mat3.multiply(this, this, b)`. @param b the right operand @returns this */
  multiply(b: ReadonlyMat3): this {
    mat3.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Mat3#multiply | multiply}. @param b the right operand @returns this */
  mul(b: ReadonlyMat3): this {
    mat3.multiply(this, this, b);
    return this;
  }

  /** Transposes `this`: `mat3.transpose(this, this)`. @returns this */
  transpose(): this {
    mat3.transpose(this, this);
    return this;
  }

  /** Inverts `this`: `mat3.invert(this, this)`. @returns this, or null (and `this` unchanged) if it is singular at run time (declared `this`, as gl-matrix 4 declares it, so strict code written against it compiles) */
  invert(): this {
    // null (singular input) passes through; otherwise the result is this.
    return (mat3.invert(this, this) === null ? null : this) as this;
  }

  /** `this = this · T(v)`: `mat3.translate(this, this, v)`. @param v the translation @returns this */
  translate(v: ReadonlyVec2): this {
    mat3.translate(this, this, v);
    return this;
  }

  /** `this = this · R(rad)`: `mat3.rotate(this, this, rad)`. @param rad the angle in radians @returns this */
  rotate(rad: number): this {
    mat3.rotate(this, this, rad);
    return this;
  }

  /** `this = this · S(v)`: `mat3.scale(this, this, v)`. @param v the scale per axis @returns this */
  scale(v: ReadonlyVec2): this {
    mat3.scale(this, this, v);
    return this;
  }

  /** A new Mat3, the identity. @returns a new Mat3 */
  static create(): Mat3 {
    return new Mat3();
  }

  /** A new Mat3 with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Mat3 */
  static clone(a: ReadonlyMat3): Mat3 {
    return new Mat3(a);
  }

  /** A new Mat3 from values, as the constructor. @returns a new Mat3 */
  static fromValues(...values: number[]): Mat3 {
    return new Mat3(...values);
  }

  /** `"Mat3(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `mat3.str` gives `"mat3(…)"`). @param a the mat3 @returns the string */
  static str(a: ReadonlyMat3): string {
    return `Mat3(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `mat3.copy`. */
  static copy: typeof mat3Functions.copy = mat3.copy;

  /**
   * `mat3.set`, typed as gl-matrix 4 declares it (`...values: number[]`), so a spread array compiles.
   * @param out the receiving matrix
   * @param values the 9 values, column-major
   * @returns out
   */
  static set<T extends Mat3Like>(out: T, ...values: number[]): Out<T, Mat3Like> {
    return (mat3.set as (out: T, ...v: number[]) => Out<T, Mat3Like>)(out, ...values);
  }

  /** `mat3.identity`. */
  static identity: typeof mat3Functions.identity = mat3.identity;

  /** `mat3.transpose`. */
  static transpose: typeof mat3Functions.transpose = mat3.transpose;

  /** `mat3.invert`. */
  static invert: typeof mat3Functions.invert = mat3.invert;

  /** `mat3.adjoint`. */
  static adjoint: typeof mat3Functions.adjoint = mat3.adjoint;

  /** `mat3.determinant`. */
  static determinant: typeof mat3Functions.determinant = mat3.determinant;

  /** `mat3.add`. */
  static add: typeof mat3Functions.add = mat3.add;

  /** `mat3.subtract`. */
  static subtract: typeof mat3Functions.subtract = mat3.subtract;

  /** `mat3.sub`. */
  static sub: typeof mat3Functions.sub = mat3.sub;

  /** `mat3.multiply`. */
  static multiply: typeof mat3Functions.multiply = mat3.multiply;

  /** `mat3.mul`. */
  static mul: typeof mat3Functions.mul = mat3.mul;

  /** `mat3.translate`. */
  static translate: typeof mat3Functions.translate = mat3.translate;

  /** `mat3.rotate`. */
  static rotate: typeof mat3Functions.rotate = mat3.rotate;

  /** `mat3.scale`. */
  static scale: typeof mat3Functions.scale = mat3.scale;

  /** `mat3.fromTranslation`. */
  static fromTranslation: typeof mat3Functions.fromTranslation = mat3.fromTranslation;

  /** `mat3.fromRotation`. */
  static fromRotation: typeof mat3Functions.fromRotation = mat3.fromRotation;

  /** `mat3.fromScaling`. */
  static fromScaling: typeof mat3Functions.fromScaling = mat3.fromScaling;

  /** `mat3.fromMat2d`. */
  static fromMat2d: typeof mat3Functions.fromMat2d = mat3.fromMat2d;

  /** `mat3.fromQuat`. */
  static fromQuat: typeof mat3Functions.fromQuat = mat3.fromQuat;

  /** `mat3.fromMat4`. */
  static fromMat4: typeof mat3Functions.fromMat4 = mat3.fromMat4;

  /** `mat3.normalFromMat4`. */
  static normalFromMat4: typeof mat3Functions.normalFromMat4 = mat3.normalFromMat4;

  /** `mat3.projection`. */
  static projection: typeof mat3Functions.projection = mat3.projection;

  /** `mat3.frob`. */
  static frob: typeof mat3Functions.frob = mat3.frob;

  /** `mat3.multiplyScalar`. */
  static multiplyScalar: typeof mat3Functions.multiplyScalar = mat3.multiplyScalar;

  /** `mat3.multiplyScalarAndAdd`. */
  static multiplyScalarAndAdd: typeof mat3Functions.multiplyScalarAndAdd = mat3.multiplyScalarAndAdd;

  /** `mat3.exactEquals`. */
  static exactEquals: typeof mat3Functions.exactEquals = mat3.exactEquals;

  /**
   * The normal matrix of `a`'s upper-left 3×3 up to scale, without a division: its cofactor
   * matrix det · (A⁻¹)ᵀ (columns y × z, z × x, x × y). Normals it transforms need
   * renormalizing. gl-matrix 4 beta.2's first row is wrong (docs/compat.md).
   * @param out the receiving matrix
   * @param a the 4×4 matrix
   * @returns out
   */
  static normalFromMat4Fast<T extends Mat3Like>(out: T, a: ReadonlyMat4): Out<T, Mat3Like> {
    cofactorColumns(out, a, 4, 3);
    return out;
  }

  /** `mat3.equals`. */
  static equals: typeof mat3Functions.equals = mat3.equals;
}
