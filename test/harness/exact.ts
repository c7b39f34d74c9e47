/**
 * Exact rational arithmetic on BigInt, for measuring a float result against the exact value
 * of the same formula on the same float inputs: every float is a rational m · 2^e, and
 * + − × ÷ of rationals are exact.
 */
import { type Precision, ulpExponent } from "./ulp.js";

/** A rational n / d with d > 0 (not necessarily reduced). */
export interface Rational {
  readonly n: bigint;
  readonly d: bigint;
}

const view = new DataView(new ArrayBuffer(8));

/** The exact value of a finite float. */
export function exact(x: number): Rational {
  if (!Number.isFinite(x)) throw new RangeError(`exact: ${x} is not finite`);
  view.setFloat64(0, x);
  const hi = view.getUint32(0);
  const lo = view.getUint32(4);
  const sign = hi >>> 31 ? -1n : 1n;
  const biased = (hi >>> 20) & 0x7ff;
  let m = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let e: number;
  if (biased === 0) e = -1074;
  else {
    m |= 1n << 52n;
    e = biased - 1075;
  }
  return e >= 0 ? { n: sign * (m << BigInt(e)), d: 1n } : { n: sign * m, d: 1n << BigInt(-e) };
}

export const add = (a: Rational, b: Rational): Rational => ({ n: a.n * b.d + b.n * a.d, d: a.d * b.d });
export const sub = (a: Rational, b: Rational): Rational => ({ n: a.n * b.d - b.n * a.d, d: a.d * b.d });
export const mul = (a: Rational, b: Rational): Rational => ({ n: a.n * b.n, d: a.d * b.d });
export function div(a: Rational, b: Rational): Rational {
  if (b.n === 0n) throw new RangeError("div: by zero");
  return b.n < 0n ? { n: -a.n * b.d, d: a.d * -b.n } : { n: a.n * b.d, d: a.d * b.n };
}

const abs = (x: bigint) => (x < 0n ? -x : x);
const bitLength = (x: bigint) => x.toString(2).length;

/** floor(log2 |q|) for q ≠ 0. */
function exponent(q: Rational): number {
  const n = abs(q.n);
  let e = bitLength(n) - bitLength(q.d);
  const below = e >= 0 ? n < q.d << BigInt(e) : n << BigInt(-e) < q.d;
  if (below) e--;
  return e;
}

/**
 * |err| in ulps of `ref` in the given precision: the spacing of that precision's floats at
 * |ref| (subnormal spacing below the normal range; ulp.ts's `ulpExponent`), to 1e-9.
 */
export function inUlpsOf(err: Rational, ref: Rational, precision: Precision): number {
  if (err.n === 0n) return 0;
  const ulpExp = ulpExponent(ref.n === 0n ? Number.NEGATIVE_INFINITY : exponent(ref), precision);
  let num = abs(err.n) * 1_000_000_000n;
  let den = err.d;
  if (ulpExp >= 0) den <<= BigInt(ulpExp);
  else num <<= BigInt(-ulpExp);
  return Number(num / den) / 1e9;
}

/**
 * The error of the float `x` from the exact value `q`, in ulps of `q` in the given precision.
 * A correctly rounded result is at most 0.5.
 */
export function ulpError(x: number, q: Rational, precision: Precision): number {
  if (!Number.isFinite(x)) return Number.POSITIVE_INFINITY;
  return inUlpsOf(sub(exact(x), q), q, precision);
}

/** Fixed-point bits for the series below: 2⁻³⁰⁰, far below any float64 ulp of interest. */
const FIXED = 300n;

/**
 * cot(x) for a finite float 0 < |x| < 2, to about 2⁻²⁹⁰ relative: the Taylor series of cos and
 * sin summed in fixed point on BigInt (each term truncated: error below 2⁻²⁹⁰ in all).
 */
export function cotangent(x: number): Rational {
  const q = exact(x);
  const X = (q.n << FIXED) / q.d; // x · 2^300, truncated
  let sin = 0n;
  let cos = 0n;
  let term = 1n << FIXED; // x^k / k!, k = 0
  for (let k = 0n; term !== 0n; k++) {
    const sign = k % 4n < 2n ? 1n : -1n; // + + − − for k = 0, 1, 2, 3 (cos, sin, cos, sin)
    if (k % 2n === 0n) cos += sign * term;
    else sin += sign * term;
    term = (term * X) / ((k + 1n) << FIXED);
  }
  return sin < 0n ? { n: -cos, d: -sin } : { n: cos, d: sin };
}
