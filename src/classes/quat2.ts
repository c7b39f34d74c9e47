// Types only: the statics are the kernels, declared as the public functions (src/quat2.ts).
import type * as quat2Functions from "../quat2.js";
import type { ReadonlyQuat2 } from "../types.js";
import * as quat2 from "./kernels/quat2.js";

/**
 * A dual quaternion `[x, y, z, w, dx, dy, dz, dw]`, as gl-matrix 4's `Quat2` class: a Float32Array of 8 with static methods
 * (glmx's `quat2` functions) and instance methods that change `this` and return it.
 * `subarray`, `slice`, `map` and `filter` give plain Float32Arrays (see docs/classes.md).
 */
export class Quat2 extends Float32Array {
  /** Bytes in one Quat2: 8 elements of this class's array type. */
  static readonly BYTE_LENGTH: number = 8 * Float32Array.BYTES_PER_ELEMENT;

  /** Derived arrays (`subarray`, `slice`, `map`, `filter`) are plain Float32Arrays: they need not hold 8 elements. */
  static get [Symbol.species](): Float32ArrayConstructor {
    return Float32Array;
  }

  /**
   * `new Quat2()` is the identity; 8 numbers are the values; one number fills every element;
   * one array is copied (all of it), one ArrayBuffer viewed; `(buffer, byteOffset)` views 8 elements.
   * Other argument counts give the default, as in gl-matrix 4.
   * @param values the values, a fill value, an array to copy, or a buffer and byte offset
   */
  constructor(...values: [ReadonlyQuat2 | ArrayBufferLike, number?] | number[]) {
    switch (values.length) {
      case 8:
        super(values as number[]);
        break;
      case 2:
        super(values[0] as ArrayBuffer, values[1] as number, 8);
        break;
      case 1: {
        const v = values[0];
        if (typeof v === "number") {
          super(8);
          this.fill(v);
        } else super(v as ArrayBuffer, 0, 8);
        break;
      }
      default:
        super(8);
        this[3] = 1;
    }
  }

  /** `Quat2.str(this)`: `"Quat2(…)"`. */
  get str(): string {
    return Quat2.str(this);
  }

  /** Copies `a` into `this`: `quat2.copy(this, a)`. @param a the source @returns this */
  copy(a: ReadonlyQuat2): this {
    quat2.copy(this, a);
    return this;
  }

  /** A new Quat2, the identity. @returns a new Quat2 */
  static create(): Quat2 {
    return new Quat2();
  }

  /** A new Quat2 with the values of `a` (a copy of all of `a`, as the constructor). @param a the source @returns a new Quat2 */
  static clone(a: ReadonlyQuat2): Quat2 {
    return new Quat2(a);
  }

  /** A new Quat2 from its components. @returns a new Quat2 */
  static fromValues(
    x1: number,
    y1: number,
    z1: number,
    w1: number,
    x2: number,
    y2: number,
    z2: number,
    w2: number,
  ): Quat2 {
    return new Quat2(x1, y1, z1, w1, x2, y2, z2, w2);
  }

  /** `"Quat2(v0, v1, …)"`: the values joined by ", " (gl-matrix 4's format; `quat2.str` gives `"quat2(…)"`). @param a the quat2 @returns the string */
  static str(a: ReadonlyQuat2): string {
    return `Quat2(${Array.prototype.join.call(a, ", ")})`;
  }

  /** `quat2.length`, as a static method (a static field may not be named `length`). @param a the input @returns its length */
  // @ts-expect-error TS2699: a class method may be named `length` (it is defined, not assigned,
  // so it replaces Function.length); TypeScript's check is for assigned static fields.
  static length(a: ReadonlyQuat2): number {
    return quat2.length(a);
  }

  /** The length, `quat2.length`. */
  static magnitude: typeof quat2Functions.length = quat2.length;

  /** Alias for {@link Quat2.magnitude}. */
  static mag: typeof quat2Functions.length = quat2.length;

  /**
   * A new Quat2 from a rotation's components and a translation's:
   * `quat2.fromRotationTranslationValues`, as a Quat2.
   * @param x1 rotation x
   * @param y1 rotation y
   * @param z1 rotation z
   * @param w1 rotation w
   * @param x2 translation x
   * @param y2 translation y
   * @param z2 translation z
   * @returns a new Quat2
   */
  static fromRotationTranslationValues(
    x1: number,
    y1: number,
    z1: number,
    w1: number,
    x2: number,
    y2: number,
    z2: number,
  ): Quat2 {
    return Quat2.fromRotationTranslation(new Quat2(), [x1, y1, z1, w1], [x2, y2, z2]);
  }

  /** `quat2.fromRotationTranslation`. */
  static fromRotationTranslation: typeof quat2Functions.fromRotationTranslation = quat2.fromRotationTranslation;

  /** `quat2.fromTranslation`. */
  static fromTranslation: typeof quat2Functions.fromTranslation = quat2.fromTranslation;

  /** `quat2.fromRotation`. */
  static fromRotation: typeof quat2Functions.fromRotation = quat2.fromRotation;

  /** `quat2.fromMat4`. */
  static fromMat4: typeof quat2Functions.fromMat4 = quat2.fromMat4;

  /** `quat2.copy`. */
  static copy: typeof quat2Functions.copy = quat2.copy;

  /** `quat2.identity`. */
  static identity: typeof quat2Functions.identity = quat2.identity;

  /** `quat2.set`. */
  static set: typeof quat2Functions.set = quat2.set;

  /** `quat2.getReal`. */
  static getReal: typeof quat2Functions.getReal = quat2.getReal;

  /** `quat2.getDual`. */
  static getDual: typeof quat2Functions.getDual = quat2.getDual;

  /** `quat2.setReal`. */
  static setReal: typeof quat2Functions.setReal = quat2.setReal;

  /** `quat2.setDual`. */
  static setDual: typeof quat2Functions.setDual = quat2.setDual;

  /** `quat2.getTranslation`. */
  static getTranslation: typeof quat2Functions.getTranslation = quat2.getTranslation;

  /** `quat2.translate`. */
  static translate: typeof quat2Functions.translate = quat2.translate;

  /** `quat2.rotateX`. */
  static rotateX: typeof quat2Functions.rotateX = quat2.rotateX;

  /** `quat2.rotateY`. */
  static rotateY: typeof quat2Functions.rotateY = quat2.rotateY;

  /** `quat2.rotateZ`. */
  static rotateZ: typeof quat2Functions.rotateZ = quat2.rotateZ;

  /** `quat2.rotateByQuatAppend`. */
  static rotateByQuatAppend: typeof quat2Functions.rotateByQuatAppend = quat2.rotateByQuatAppend;

  /** `quat2.rotateByQuatPrepend`. */
  static rotateByQuatPrepend: typeof quat2Functions.rotateByQuatPrepend = quat2.rotateByQuatPrepend;

  /** `quat2.rotateAroundAxis`. */
  static rotateAroundAxis: typeof quat2Functions.rotateAroundAxis = quat2.rotateAroundAxis;

  /** `quat2.add`. */
  static add: typeof quat2Functions.add = quat2.add;

  /** `quat2.multiply`. */
  static multiply: typeof quat2Functions.multiply = quat2.multiply;

  /** `quat2.mul`. */
  static mul: typeof quat2Functions.mul = quat2.mul;

  /** `quat2.scale`. */
  static scale: typeof quat2Functions.scale = quat2.scale;

  /** `quat2.dot`. */
  static dot: typeof quat2Functions.dot = quat2.dot;

  /** `quat2.lerp`. */
  static lerp: typeof quat2Functions.lerp = quat2.lerp;

  /** `quat2.invert`. */
  static invert: typeof quat2Functions.invert = quat2.invert;

  /** `quat2.conjugate`. */
  static conjugate: typeof quat2Functions.conjugate = quat2.conjugate;

  /** `quat2.len`. */
  static len: typeof quat2Functions.len = quat2.len;

  /** `quat2.squaredLength`. */
  static squaredLength: typeof quat2Functions.squaredLength = quat2.squaredLength;

  /** `quat2.sqrLen`. */
  static sqrLen: typeof quat2Functions.sqrLen = quat2.sqrLen;

  /** `quat2.normalize`. */
  static normalize: typeof quat2Functions.normalize = quat2.normalize;

  /** `quat2.exactEquals`. */
  static exactEquals: typeof quat2Functions.exactEquals = quat2.exactEquals;

  /** `quat2.equals`. */
  static equals: typeof quat2Functions.equals = quat2.equals;
}
