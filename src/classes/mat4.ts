import { cofactorColumns } from "../internal.js";
// Types only: the statics are the kernels, declared as the public functions (src/mat4.ts).
import type * as mat4Functions from "../mat4.js";
import type { mat4 as Mat4Like, Out, ReadonlyMat4, ReadonlyVec3 } from "../types.js";
import * as mat3 from "./kernels/mat3.js";
import * as mat4 from "./kernels/mat4.js";

/** normalFromMat4's float64 3×3, created on first use: one rounding, at the store into `out`. */
let normal3: Float64Array | undefined;

/** Writes the 3×3 `m` (column-major) into `out`'s upper-left, and zero translation and last row. */
function setUpper3<T extends Mat4Like>(out: T, m: { readonly [i: number]: number }): T {
  for (let c = 0; c < 3; c++) {
    out[4 * c] = m[3 * c] as number;
    out[4 * c + 1] = m[3 * c + 1] as number;
    out[4 * c + 2] = m[3 * c + 2] as number;
    out[4 * c + 3] = 0;
  }
  out[12] = 0;
  out[13] = 0;
  out[14] = 0;
  out[15] = 1;
  return out;
}

/** The identity, copied by the constructor with no arguments. */
const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * A 4×4 matrix, column-major, as gl-matrix 4's `Mat4` class: a Float32Array of 16 with static methods
 * (glmx's `mat4` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Mat4 extends Float32Array {
  /** Bytes in one Mat4: 16 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 16 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 16 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Mat4()` is the identity; 16 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 16 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyMat4 | ArrayBufferLike, number?] | number[]) {
    switch (values.length) {
      case 16:
        super(values as number[]);
        break;
      case 2:
        super(values[0] as ArrayBuffer, values[1] as number, 16);
        break;
      case 1: {
        const v = values[0];
        if (typeof v === "number") {
          super(16);
          this.fill(v);
        } else super(v as ArrayBuffer, 0, 16);
        break;
      }
      default:
        super(IDENTITY);
    }
  }

  /** `Mat4.str(this)`: `"Mat4(…)"`. */
  get str(): string {
    return Mat4.str(this);
  }

  /** Copies `a` into `this`: `mat4.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyMat4): this {
    mat4.copy(this, a);
    return this;
  }

  /** Sets `this` to the identity: `mat4.identity(this)`. @returns this */
  identity(): this {
    mat4.identity(this);
    return this;
  }

  /** `this = this · b`: `mat4.multiply(this, this, b)`. @param b the right operand @returns this */
  multiply(b: ReadonlyMat4): this {
    mat4.multiply(this, this, b);
    return this;
  }

  /** Alias for {@link Mat4#multiply | multiply}. @param b the right operand @returns this */
  mul(b: ReadonlyMat4): this {
    mat4.multiply(this, this, b);
    return this;
  }

  /** Transposes `this`: `mat4.transpose(this, this)`. @returns this */
  transpose(): this {
    mat4.transpose(this, this);
    return this;
  }

  /** Inverts `this`: `mat4.invert(this, this)`. @returns this, or null (and `this` unchanged) if it is singular at run time (declared `this`, as gl-matrix 4 declares it, so strict code written against it compiles) */
  invert(): this {
    // null (singular input) passes through; otherwise the result is this.
    return (mat4.invert(this, this) === null ? null : this) as this;
  }

  /** `this = this · T(v)`: `mat4.translate(this, this, v)`. @param v the translation @returns this */
  translate(v: ReadonlyVec3): this {
    mat4.translate(this, this, v);
    return this;
  }

  /** `this = this · R(rad, axis)`: `mat4.rotate(this, this, rad, axis)`. @param rad the angle in radians @param axis the axis @returns this, or null (and `this` unchanged) if the axis is shorter than EPSILON at run time (declared `this`, as gl-matrix 4 declares it, so strict code written against it compiles) */
  rotate(rad: number, axis: ReadonlyVec3): this {
    // null (singular input) passes through; otherwise the result is this.
    return (mat4.rotate(this, this, rad, axis) === null ? null : this) as this;
  }

  /** `this = this · S(v)`: `mat4.scale(this, this, v)`. @param v the scale per axis @returns this */
  scale(v: ReadonlyVec3): this {
    mat4.scale(this, this, v);
    return this;
  }

  /** Rotates `this` about x: `mat4.rotateX(this, this, rad)`. @param rad the angle in radians @returns this */
  rotateX(rad: number): this {
    mat4.rotateX(this, this, rad);
    return this;
  }

  /** Rotates `this` about y: `mat4.rotateY(this, this, rad)`. @param rad the angle in radians @returns this */
  rotateY(rad: number): this {
    mat4.rotateY(this, this, rad);
    return this;
  }

  /** Rotates `this` about z: `mat4.rotateZ(this, this, rad)`. @param rad the angle in radians @returns this */
  rotateZ(rad: number): this {
    mat4.rotateZ(this, this, rad);
    return this;
  }

  /** Sets `this` to `mat4.perspectiveNO(this, …)` (far null, undefined or Infinity: the infinite projection). @param fovy vertical field of view in radians @param aspect width / height @param near near plane distance @param far far plane distance @returns this */
  perspectiveNO(fovy: number, aspect: number, near: number, far?: number): this {
    mat4.perspectiveNO(this, fovy, aspect, near, far as number);
    return this;
  }

  /** Sets `this` to `mat4.perspectiveZO(this, …)` (far null, undefined or Infinity: the infinite projection). @param fovy vertical field of view in radians @param aspect width / height @param near near plane distance @param far far plane distance @returns this */
  perspectiveZO(fovy: number, aspect: number, near: number, far?: number): this {
    mat4.perspectiveZO(this, fovy, aspect, near, far as number);
    return this;
  }

  /** Sets `this` to `mat4.orthoNO(this, …)`. @param left left plane @param right right plane @param bottom bottom plane @param top top plane @param near near plane @param far far plane @returns this */
  orthoNO(left: number, right: number, bottom: number, top: number, near: number, far: number): this {
    mat4.orthoNO(this, left, right, bottom, top, near, far);
    return this;
  }

  /** Sets `this` to `mat4.orthoZO(this, …)`. @param left left plane @param right right plane @param bottom bottom plane @param top top plane @param near near plane @param far far plane @returns this */
  orthoZO(left: number, right: number, bottom: number, top: number, near: number, far: number): this {
    mat4.orthoZO(this, left, right, bottom, top, near, far);
    return this;
  }

  /** A new Mat4, the identity. @returns a new Mat4 */
  static create(): Mat4 {
    return new Mat4();
  }

  /** A new Mat4 with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Mat4 */
  static clone(a: ReadonlyMat4): Mat4 {
    return new Mat4(a);
  }

  /** A new Mat4 from values, as the constructor. @returns a new Mat4 */
  static fromValues(...values: number[]): Mat4 {
    return new Mat4(...values);
  }

  /** `"Mat4(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `mat4.str` gives `"mat4(…)"`). @param a the mat4 @returns the string */
  static str(a: ReadonlyMat4): string {
    return `Mat4(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `mat4.copy`. */
  static copy: typeof mat4Functions.copy = mat4.copy;

  /**
   * `mat4.set`, typed as gl-matrix 4 declares it (`...values: number[]`), so a spread array compiles.
   * @param out the receiving matrix
   * @param values the 16 values, column-major
   * @returns out
   */
  static set<T extends Mat4Like>(out: T, ...values: number[]): Out<T, Mat4Like> {
    return (mat4.set as (out: T, ...v: number[]) => Out<T, Mat4Like>)(out, ...values);
  }

  /** `mat4.identity`. */
  static identity: typeof mat4Functions.identity = mat4.identity;

  /** `mat4.transpose`. */
  static transpose: typeof mat4Functions.transpose = mat4.transpose;

  /** `mat4.invert`. */
  static invert: typeof mat4Functions.invert = mat4.invert;

  /** `mat4.adjoint`. */
  static adjoint: typeof mat4Functions.adjoint = mat4.adjoint;

  /** `mat4.determinant`. */
  static determinant: typeof mat4Functions.determinant = mat4.determinant;

  /** `mat4.multiply`. */
  static multiply: typeof mat4Functions.multiply = mat4.multiply;

  /** `mat4.mul`. */
  static mul: typeof mat4Functions.mul = mat4.mul;

  /** `mat4.translate`. */
  static translate: typeof mat4Functions.translate = mat4.translate;

  /** `mat4.scale`. */
  static scale: typeof mat4Functions.scale = mat4.scale;

  /** `mat4.rotate`. */
  static rotate: typeof mat4Functions.rotate = mat4.rotate;

  /** `mat4.rotateX`. */
  static rotateX: typeof mat4Functions.rotateX = mat4.rotateX;

  /** `mat4.rotateY`. */
  static rotateY: typeof mat4Functions.rotateY = mat4.rotateY;

  /** `mat4.rotateZ`. */
  static rotateZ: typeof mat4Functions.rotateZ = mat4.rotateZ;

  /** `mat4.fromTranslation`. */
  static fromTranslation: typeof mat4Functions.fromTranslation = mat4.fromTranslation;

  /** `mat4.fromScaling`. */
  static fromScaling: typeof mat4Functions.fromScaling = mat4.fromScaling;

  /** `mat4.fromRotation`. */
  static fromRotation: typeof mat4Functions.fromRotation = mat4.fromRotation;

  /** `mat4.fromXRotation`. */
  static fromXRotation: typeof mat4Functions.fromXRotation = mat4.fromXRotation;

  /** `mat4.fromYRotation`. */
  static fromYRotation: typeof mat4Functions.fromYRotation = mat4.fromYRotation;

  /** `mat4.fromZRotation`. */
  static fromZRotation: typeof mat4Functions.fromZRotation = mat4.fromZRotation;

  /** `mat4.fromRotationTranslation`. */
  static fromRotationTranslation: typeof mat4Functions.fromRotationTranslation = mat4.fromRotationTranslation;

  /** `mat4.fromQuat2`. */
  static fromQuat2: typeof mat4Functions.fromQuat2 = mat4.fromQuat2;

  /**
   * The normal matrix of `a` as a 4×4: `mat3.normalFromMat4` (the inverse transpose of the
   * upper-left 3×3) in the upper-left, zero translation, last row (0, 0, 0, 1).
   * @param out the receiving matrix
   * @param a the matrix
   * @returns out, or null (and `out` unchanged) if `a` is singular
   */
  static normalFromMat4<T extends Mat4Like>(out: T, a: ReadonlyMat4): Out<T, Mat4Like> | null {
    if (normal3 === undefined) normal3 = new Float64Array(9);
    return mat3.normalFromMat4(normal3, a) === null ? null : setUpper3(out, normal3);
  }

  /**
   * {@link Mat3.normalFromMat4Fast} as a 4×4: the cofactor matrix of the upper-left 3×3
   * (det · (A⁻¹)ᵀ, no division), zero translation, last row (0, 0, 0, 1).
   * @param out the receiving matrix
   * @param a the matrix
   * @returns out
   */
  static normalFromMat4Fast<T extends Mat4Like>(out: T, a: ReadonlyMat4): Out<T, Mat4Like> {
    cofactorColumns(out, a, 4, 4);
    out[3] = 0;
    out[7] = 0;
    out[11] = 0;
    out[12] = 0;
    out[13] = 0;
    out[14] = 0;
    out[15] = 1;
    return out;
  }

  /** `mat4.getTranslation`. */
  static getTranslation: typeof mat4Functions.getTranslation = mat4.getTranslation;

  /** `mat4.getScaling`. */
  static getScaling: typeof mat4Functions.getScaling = mat4.getScaling;

  /** `mat4.getRotation`. */
  static getRotation: typeof mat4Functions.getRotation = mat4.getRotation;

  /** `mat4.decompose`. */
  static decompose: typeof mat4Functions.decompose = mat4.decompose;

  /** `mat4.fromRotationTranslationScale`. */
  static fromRotationTranslationScale: typeof mat4Functions.fromRotationTranslationScale =
    mat4.fromRotationTranslationScale;

  /** `mat4.fromRotationTranslationScaleOrigin`. */
  static fromRotationTranslationScaleOrigin: typeof mat4Functions.fromRotationTranslationScaleOrigin =
    mat4.fromRotationTranslationScaleOrigin;

  /** `mat4.fromQuat`. */
  static fromQuat: typeof mat4Functions.fromQuat = mat4.fromQuat;

  /** `mat4.frustum` (3.4.4's: `far` has no default; gl-matrix 4 defaults it to Infinity). */
  static frustum: typeof mat4Functions.frustum = mat4.frustum;

  /** Alias for {@link Mat4.frustum}: depth to NDC z ∈ [−1, 1]. */
  static frustumNO: typeof mat4Functions.frustum = mat4.frustum;

  /**
   * `mat4.frustumZO` (NDC z ∈ [0, 1], for WebGPU/Vulkan/Metal/DirectX) with gl-matrix 4's
   * default: `far` null or undefined means Infinity, the infinite projection
   * (`out[10] = −1`, `out[14] = −near`, for a finite near).
   * @param out the receiving matrix
   * @param left left plane at the near distance
   * @param right right plane at the near distance
   * @param bottom bottom plane at the near distance
   * @param top top plane at the near distance
   * @param near near plane distance
   * @param far far plane distance
   * @returns out
   */
  static frustumZO<T extends Mat4Like>(
    out: T,
    left: number,
    right: number,
    bottom: number,
    top: number,
    near: number,
    far: number = Number.POSITIVE_INFINITY,
  ): Out<T, Mat4Like> {
    return mat4.frustumZO(out, left, right, bottom, top, near, far ?? Number.POSITIVE_INFINITY);
  }

  /** `mat4.perspectiveNO`. */
  static perspectiveNO: typeof mat4Functions.perspectiveNO = mat4.perspectiveNO;

  /** `mat4.perspective`. */
  static perspective: typeof mat4Functions.perspective = mat4.perspective;

  /** `mat4.perspectiveZO`. */
  static perspectiveZO: typeof mat4Functions.perspectiveZO = mat4.perspectiveZO;

  /** `mat4.perspectiveFromFieldOfView`. */
  static perspectiveFromFieldOfView: typeof mat4Functions.perspectiveFromFieldOfView = mat4.perspectiveFromFieldOfView;

  /** `mat4.orthoNO`. */
  static orthoNO: typeof mat4Functions.orthoNO = mat4.orthoNO;

  /** `mat4.ortho`. */
  static ortho: typeof mat4Functions.ortho = mat4.ortho;

  /** `mat4.orthoZO`. */
  static orthoZO: typeof mat4Functions.orthoZO = mat4.orthoZO;

  /** `mat4.lookAt`. */
  static lookAt: typeof mat4Functions.lookAt = mat4.lookAt;

  /** `mat4.targetTo`. */
  static targetTo: typeof mat4Functions.targetTo = mat4.targetTo;

  /** `mat4.frob`. */
  static frob: typeof mat4Functions.frob = mat4.frob;

  /** `mat4.add`. */
  static add: typeof mat4Functions.add = mat4.add;

  /** `mat4.subtract`. */
  static subtract: typeof mat4Functions.subtract = mat4.subtract;

  /** `mat4.sub`. */
  static sub: typeof mat4Functions.sub = mat4.sub;

  /** `mat4.multiplyScalar`. */
  static multiplyScalar: typeof mat4Functions.multiplyScalar = mat4.multiplyScalar;

  /** `mat4.multiplyScalarAndAdd`. */
  static multiplyScalarAndAdd: typeof mat4Functions.multiplyScalarAndAdd = mat4.multiplyScalarAndAdd;

  /** `mat4.exactEquals`. */
  static exactEquals: typeof mat4Functions.exactEquals = mat4.exactEquals;

  /** `mat4.equals`. */
  static equals: typeof mat4Functions.equals = mat4.equals;
}
