/**
 * Comparing floating-point results by their bits, with an optional tolerance in
 * ulps (units in the last place) of the precision the value is stored in.
 */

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

export type Precision = "f32" | "f64";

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

/** The spacing of float32 values at |x| (the smallest subnormal at 0; Infinity beyond the float32 range). */
export function ulp32(x: number): number {
  f32[0] = Math.abs(x);
  if (!Number.isFinite(f32[0]!)) return Number.POSITIVE_INFINITY;
  const v = f32[0]!;
  f32Bits[0] = f32Bits[0]! + 1; // |x| ≥ 0: the next float32 up
  return f32[0]! - v;
}
