/**
 * Comparing floating-point results by their bits, and showing them (−0 and NaN visible).
 * The ulp functions are in ulp.ts.
 */

import type { Precision } from "./ulp.js";

/** The precision of a container's elements. */
export function precisionOf(container: unknown): Precision {
  return container instanceof Float32Array ? "f32" : "f64";
}

/** Human-readable form of a number that keeps −0 and NaN visible. */
export function show(x: unknown): string {
  if (typeof x === "number") return Object.is(x, -0) ? "-0" : String(x);
  if (x instanceof Float32Array || x instanceof Float64Array || Array.isArray(x)) {
    return `${x.constructor.name}[${Array.from(x as ArrayLike<unknown>, show).join(", ")}]`;
  }
  return String(x);
}

/** Whether two arrays hold the same values element by element (NaN equal to NaN, −0 not equal to 0). */
export function sameBits(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  return a.length === b.length && Array.from(a).every((x, i) => Object.is(x, b[i]));
}
