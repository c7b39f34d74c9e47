/** The oracle must be able to fail: each kind of mismatch it claims to catch is caught here. */
import { describe, expect, it } from "vitest";
import { ulpDistance } from "./harness/bits.js";
import { type AnyFunction, runCase, type Signature } from "./harness/oracle.js";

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
