/** The oracle must be able to fail: each kind of mismatch it claims to catch is caught here. */
import { describe, expect, it } from "vitest";
import { exact, ulpError as exactUlpError, mul } from "./harness/exact.js";
import { type AnyFunction, runCase, type Signature } from "./harness/oracle.js";
import { dec, ulpError as preciseUlpError } from "./harness/precise.js";
import { binade, ulp, ulpDistance, ulpExponent, ulpsApart } from "./harness/ulp.js";

type Arr = Float32Array | Float64Array | number[];
const sig: Signature = { args: ["out:vec3", "vec3", "vec3"] };
const add: AnyFunction = (out: Arr, a: Arr, b: Arr) => {
  const x = (a[0] as number) + (b[0] as number);
  const y = (a[1] as number) + (b[1] as number);
  const z = (a[2] as number) + (b[2] as number);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
};
/** The next float64 above a positive finite x. */
function nextUp(x: number): number {
  const bits = new BigInt64Array(new Float64Array([x]).buffer);
  bits[0] = (bits[0] as bigint) + 1n;
  return new Float64Array(bits.buffer)[0] as number;
}

const values = [
  [9, 9, 9],
  [1, 2, 3],
  [0.1, 0.2, 0.3],
];

describe("oracle harness", () => {
  it("measures ulps in the stored precision, and tells -0 from 0 and NaN from numbers", () => {
    expect(ulpDistance(1, 1 + 2 ** -52, "f64")).toBe(1);
    expect(ulpDistance(1, 1 + 2 ** -23, "f32")).toBe(1);
    expect(ulpDistance(Number.NaN, Number.NaN, "f64")).toBe(0);
    expect(ulpDistance(0, -0, "f64")).toBe(Number.POSITIVE_INFINITY);
    expect(ulpDistance(1, Number.NaN, "f32")).toBe(Number.POSITIVE_INFINITY);
    expect(ulpDistance(-1, 1, "f64")).toBeGreaterThan(1e9);
  });

  it("passes a function identical to the reference, in every container and aliasing", () => {
    for (const c of ["Float32Array", "Float64Array", "Array"] as const) {
      for (const alias of [undefined, [0, 1], [0, 2]] as Array<[number, number] | undefined>) {
        expect(runCase(add, add, sig, values, c, alias)).toBe("identical");
      }
    }
  });

  it("fails a result one ulp off", () => {
    const off: AnyFunction = (out: Arr, a: Arr, b: Arr) => {
      add(out, a, b);
      out[2] = nextUp(out[2] as number);
      return out;
    };
    expect(() => runCase(off, add, sig, values, "Float64Array", undefined)).toThrow(/ulp/);
    expect(runCase(off, add, { ...sig, ulps: 1 }, values, "Float64Array", undefined)).toBe("within");
  });

  it("fails a sign of zero that differs", () => {
    const negZero: AnyFunction = (out: Arr) => {
      out[0] = -0;
      out[1] = 0;
      out[2] = 0;
      return out;
    };
    const posZero: AnyFunction = (out: Arr) => {
      out[0] = 0;
      out[1] = 0;
      out[2] = 0;
      return out;
    };
    expect(() => runCase(negZero, posZero, sig, values, "Array", undefined)).toThrow(/-0/);
  });

  it("fails a function that modifies an input", () => {
    const mutating: AnyFunction = (out: Arr, a: Arr, b: Arr) => {
      add(out, a, b);
      a[0] = 42;
      return out;
    };
    expect(() => runCase(mutating, add, sig, values, "Float32Array", undefined)).toThrow(/modified input/);
  });

  it("fails a function that returns a new array where the reference returns out", () => {
    const fresh: AnyFunction = (out: Arr, a: Arr, b: Arr) => add(out, a, b) && Array.from(out);
    expect(() => runCase(fresh, add, sig, values, "Float32Array", undefined)).toThrow(/returns argument 0/);
  });

  it("fails a function that breaks when out aliases an input", () => {
    const unsafe: AnyFunction = (out: Arr, a: Arr, b: Arr) => {
      out[0] = (a[0] as number) + (b[0] as number);
      out[1] = (a[1] as number) + (b[1] as number) + (a[0] as number);
      out[2] = (a[2] as number) + (b[2] as number);
      return out;
    };
    const safe: AnyFunction = (out: Arr, a: Arr, b: Arr) => {
      const a0 = a[0] as number;
      out[0] = a0 + (b[0] as number);
      out[1] = (a[1] as number) + (b[1] as number) + a0;
      out[2] = (a[2] as number) + (b[2] as number);
      return out;
    };
    expect(runCase(unsafe, safe, sig, values, "Array", undefined)).toBe("identical");
    expect(() => runCase(unsafe, safe, sig, values, "Array", [0, 1])).toThrow(/arg0/);
  });

  it("fails a function that throws where the reference does not", () => {
    const throwing: AnyFunction = () => {
      throw new Error("no");
    };
    expect(() => runCase(throwing, add, sig, values, "Array", undefined)).toThrow(/threw/);
  });
});

describe("the ulp family (harness/ulp.ts) and its two references", () => {
  const f32Next = (x: number) => {
    const a = new Float32Array([x]);
    const bits = new Int32Array(a.buffer);
    bits[0] = (bits[0] as number) + 1;
    return a[0] as number;
  };

  it("ulp is the spacing to the next float, in either precision, at every scale", () => {
    for (const x of [1, 1.5, 2 - 2 ** -52, 3, 1e-300, 1e300, 2 ** -1022, 5e-324, 1e-310, 7.25e-200]) {
      expect(ulp(x, "f64"), `f64 ${x}`).toBe(nextUp(x) - x);
    }
    for (const x of [1, 1.5, 3, 1e-30, 1e30, 2 ** -126, 1e-40, 1e-45, 3.4e38]) {
      const v = Math.fround(x);
      expect(ulp(x, "f32"), `f32 ${x}`).toBe(f32Next(v) - v);
    }
    expect(ulp(0, "f32")).toBe(2 ** -149);
    expect(ulp(-0, "f64")).toBe(2 ** -1074);
    expect(ulp(1e39, "f32")).toBe(Number.POSITIVE_INFINITY);
    expect(ulp(Number.NaN, "f64")).toBe(Number.POSITIVE_INFINITY);
  });

  it("binade reads the exponent exactly where Math.log2 rounds (just below a power of two)", () => {
    const below = 2 ** 100 * (1 - 2 ** -53); // the float64 just below 2^100
    expect(Math.floor(Math.log2(below))).toBe(100);
    expect(binade(below)).toBe(99);
    expect(ulp(below, "f64")).toBe(2 ** 47);
    expect(binade(2)).toBe(1);
    expect(binade(5e-324)).toBe(-1074);
    expect(binade(-3e-310)).toBe(Math.floor(Math.log2(3e-310)));
    expect(ulpExponent(binade(1), "f32")).toBe(-23);
    expect(ulpExponent(Number.NEGATIVE_INFINITY, "f64")).toBe(-1074);
  });

  it("ulpsApart counts |a − b| in ulps of the larger", () => {
    expect(ulpsApart(1, 1 + 2 ** -52, "f64")).toBe(1);
    expect(ulpsApart(1, 1 - 2 ** -53, "f64")).toBe(0.5);
    expect(ulpsApart(3, 3, "f32")).toBe(0);
    expect(ulpsApart(1, 1 + 2 ** -22, "f32")).toBe(2);
  });

  it("exact.ts (BigInt rationals) and precise.ts (decimal.js) measure the same error in ulps", () => {
    let seed = 7;
    const random = () => {
      seed = (seed * 16807) % 2147483647;
      return seed / 2147483647;
    };
    for (let i = 0; i < 200; i++) {
      const a = (random() - 0.5) * 10 ** Math.floor(random() * 40 - 20);
      const b = (random() - 0.5) * 10 ** Math.floor(random() * 40 - 20);
      const x = a * b; // one rounding: at most 0.5 ulp of the exact product
      for (const precision of ["f64", "f32"] as const) {
        const stored = precision === "f32" ? Math.fround(x) : x;
        const rational = exactUlpError(stored, mul(exact(a), exact(b)), precision);
        const decimal = preciseUlpError(stored, dec(a).times(dec(b)), precision);
        expect(Math.abs(rational - decimal), `${a} · ${b} (${precision})`).toBeLessThan(1e-8);
        if (precision === "f64") expect(rational).toBeLessThanOrEqual(0.5);
      }
    }
    expect(exactUlpError(1 + 2 ** -52, exact(1), "f64")).toBe(1);
    expect(preciseUlpError(1 + 2 ** -52, dec(1), "f64")).toBe(1);
    expect(preciseUlpError(2 - 2 ** -52, dec(2), "f64")).toBe(0.5); // the ulp of 2, not of 2 − 2^-52
  });
});
