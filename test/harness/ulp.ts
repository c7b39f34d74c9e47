/**
 * Units in the last place, one family for every test, float32 and float64 alike:
 * - `ulp(x, precision)`: the spacing of that precision's floats at |x|;
 * - `ulpDistance(a, b, precision)`: how many floats of that precision lie from a to b;
 * - `ulpsApart(a, b, precision)`: |a − b| in ulps of the larger magnitude;
 * - `ulpExponent(e, precision)`: the k of ulp = 2^k in the binade 2^e ≤ |v| < 2^(e+1), which
 *   the errors against a reference build on: exact.ts's `ulpError` (BigInt rationals) and
 *   precise.ts's `ulpError` (decimal.js) take the ulp at the reference value the same way.
 */

export type Precision = "f32" | "f64";

/** Explicit mantissa bits: the ulp of 1 is 2^-MANTISSA_BITS. */
export const MANTISSA_BITS = { f32: 23, f64: 52 } as const;
/** The exponent of the smallest normal float; below it the spacing stays that of this binade. */
export const MIN_NORMAL_EXPONENT = { f32: -126, f64: -1022 } as const;

/**
 * The exponent k with ulp = 2^k for values in the binade `2^e ≤ |v| < 2^(e+1)`; for `e` below
 * the normal range (subnormals, and −Infinity for 0) the subnormal spacing, 2^-149 or 2^-1074.
 */
export function ulpExponent(e: number, precision: Precision): number {
  return Math.max(e, MIN_NORMAL_EXPONENT[precision]) - MANTISSA_BITS[precision];
}

const view = new DataView(new ArrayBuffer(8));

/** floor(log2 |x|) of a finite float64, exactly (from its exponent bits, not Math.log2); −Infinity for 0. */
export function binade(x: number): number {
  if (x === 0) return Number.NEGATIVE_INFINITY;
  view.setFloat64(0, x);
  const biased = (view.getUint32(0) >>> 20) & 0x7ff;
  if (biased !== 0) return biased - 1023;
  return binade(x * 2 ** 64) - 64; // a float64 subnormal: scaled exactly into the normal range
}

/**
 * The spacing of `precision`'s floats at |x| (x rounded to that precision first): 2^-149 or
 * 2^-1074 at 0 and below the normal range, Infinity for ±Infinity, NaN and float32 overflow.
 */
export function ulp(x: number, precision: Precision): number {
  const v = Math.abs(precision === "f32" ? Math.fround(x) : x);
  if (!Number.isFinite(v)) return Number.POSITIVE_INFINITY;
  return 2 ** ulpExponent(binade(v), precision);
}

const f64 = new Float64Array(1);
const f64Bits = new BigInt64Array(f64.buffer);
const f32 = new Float32Array(1);
const f32Bits = new Int32Array(f32.buffer);

/** Maps a float64 to an integer whose order matches the float's order. */
function orderedBits64(x: number): bigint {
  f64[0] = x;
  const bits = f64Bits[0] as bigint;
  return bits < 0n ? -(bits & 0x7fffffffffffffffn) : bits;
}

/** Maps a float32 to an integer whose order matches the float's order. */
function orderedBits32(x: number): number {
  f32[0] = x;
  const bits = f32Bits[0] as number;
  return bits < 0 ? -(bits & 0x7fffffff) : bits;
}

/**
 * Distance in ulps between two values of the given precision: 0 when they are
 * the same value (every NaN is the same value; +0 and −0 are not), Infinity when
 * exactly one is NaN or their signs differ on nonzero values.
 */
export function ulpDistance(a: number, b: number, precision: Precision): number {
  if (Object.is(a, b)) return 0;
  if (Number.isNaN(a) || Number.isNaN(b)) return Number.POSITIVE_INFINITY;
  if (a === b) return Number.POSITIVE_INFINITY; // +0 against −0: a sign, not an ulp
  if (!Number.isFinite(a) || !Number.isFinite(b)) return Number.POSITIVE_INFINITY;
  if (precision === "f32") return Math.abs(orderedBits32(a) - orderedBits32(b));
  const d = orderedBits64(a) - orderedBits64(b);
  return Number(d < 0n ? -d : d);
}

/** |a − b| in ulps (of `precision`) of the larger of |a| and |b|: 0 when a === b, NaN when either is NaN or infinite and they differ. */
export function ulpsApart(a: number, b: number, precision: Precision): number {
  if (a === b) return 0;
  return Math.abs(a - b) / ulp(Math.max(Math.abs(a), Math.abs(b)), precision);
}
