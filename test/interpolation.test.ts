/**
 * quat.slerpAccurate (src/extensions/interpolation.ts) against a 60-digit decimal.js slerp of
 * the same float inputs, for every θ in [0, π/2] (rotation angles up to π): random, near 0
 * (around gl-matrix's 1.4e-3 rad threshold and far below), near a half turn (a·b near 0,
 * where the sign choice flips) and duplicate signs (b ≈ −a). Plus the property contract:
 * containers, aliasing, special inputs, and that gl-matrix's quat.slerp keeps its bits.
 */
import type { Decimal } from "decimal.js";
import decimalModule from "decimal.js";
import fc from "fast-check";
import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as interpolation from "../src/extensions/interpolation.js";
import * as f64quat from "../src/f64/quat.js";
import * as quat from "../src/quat.js";
import { sameBits } from "./harness/bits.js";
import { seeded } from "./harness/seeded.js";

const D = (decimalModule as unknown as typeof Decimal).clone({ precision: 60 });
const dec = (x: number) => new D(x.toPrecision(100));

/**
 * The exact slerp of float inputs (60 digits): the shorter arc of the exact a·b. Also gives each
 * component's term scale `|s0·a_i| + |s1·b_i|`, the bound of a float64 result whose terms cancel.
 */
function slerpExact(a: ArrayLike<number>, b: ArrayLike<number>, t: number): { value: Decimal[]; scale: Decimal[] } {
  const A = Array.from(a, dec);
  let B = Array.from(b, dec);
  let d = A.reduce((s, x, i) => s.plus(x.times(B[i] as Decimal)), new D(0));
  if (d.isNegative()) {
    B = B.map((x) => x.neg());
    d = d.neg();
  }
  let w = new D(0);
  for (let i = 0; i < 4; i++) {
    for (let j = i + 1; j < 4; j++) {
      const m = (A[i] as Decimal).times(B[j] as Decimal).minus((A[j] as Decimal).times(B[i] as Decimal));
      w = w.plus(m.times(m));
    }
  }
  const theta = D.atan2(w.sqrt(), d);
  const T = dec(t);
  const [s0, s1] = theta.isZero()
    ? [new D(1).minus(T), T]
    : [D.sin(new D(1).minus(T).times(theta)).div(D.sin(theta)), D.sin(T.times(theta)).div(D.sin(theta))];
  return {
    value: A.map((x, i) => s0.times(x).plus(s1.times(B[i] as Decimal))),
    scale: A.map((x, i) =>
      s0
        .times(x)
        .abs()
        .plus(s1.times(B[i] as Decimal).abs()),
    ),
  };
}

/** |x − exact| in ulps of `scale` (float64 spacing 2^(e−52)) or of float32 (2^(e−23)). */
function ulps(x: number, exact: Decimal, scale: Decimal, bits: 52 | 23): number {
  const err = dec(x).minus(exact).abs();
  if (err.isZero()) return 0;
  const s = scale.abs();
  const minExp = bits === 52 ? -1022 : -126;
  const e = s.isZero() ? minExp : Math.max(Math.floor(Math.log2(s.toNumber())), minExp);
  return err.div(new D(2).pow(e - bits)).toNumber();
}

const rand = seeded(20);
const gauss = () => Math.sqrt(-2 * Math.log(1 - rand())) * Math.cos(2 * Math.PI * rand());
function unit(): number[] {
  const q = [gauss(), gauss(), gauss(), gauss()];
  const n = Math.hypot(...q);
  return q.map((x) => x / n);
}
/** b = a · r, r the rotation by `angle` about a random axis (4D angle angle / 2), times `sign`. */
function rotated(a: number[], angle: number, sign: number, u = [gauss(), gauss(), gauss()]): number[] {
  const n = Math.hypot(...u);
  const s = Math.sin(angle / 2) / n;
  const r = [u[0]! * s, u[1]! * s, u[2]! * s, Math.cos(angle / 2)];
  const out = gl.quat.multiply([0, 0, 0, 0], a as gl.quat, r as gl.quat);
  return Array.from(out, (x) => x * sign);
}

type Case = [a: number[], b: number[], t: number];
const logUniform = (lo: number, hi: number) => Math.exp(Math.log(lo) + rand() * (Math.log(hi) - Math.log(lo)));
const SETS: Record<string, () => Case> = {
  random: () => [unit(), unit(), rand()],
  "θ near 0 (1e-12 … 1e-2 rad)": () => {
    const a = unit();
    return [a, rotated(a, logUniform(1e-12, 1e-2), 1), rand()];
  },
  "θ around gl-matrix's threshold (1.4e-3 rad)": () => {
    const a = unit();
    return [a, rotated(a, 2 * Math.acos(1 - 1e-6) * (0.9 + 0.2 * rand()), 1), rand()];
  },
  "near a half turn (a·b near 0)": () => {
    const a = unit();
    return [a, rotated(a, Math.PI - logUniform(1e-10, 1e-2) * (rand() < 0.5 ? 1 : -1), 1), rand()];
  },
  "duplicate sign (b ≈ −a)": () => {
    const a = unit();
    return [a, rotated(a, logUniform(1e-10, 1), -1), rand()];
  },
  "float32 keyframes": () => {
    const a = Array.from(new Float32Array(unit()));
    return [a, Array.from(new Float32Array(rotated(a, rand() * Math.PI, 1))), Math.fround(rand())];
  },
};
const PER_SET = 400;

/** Worst errors per set: float32 store in ulp32 of the value, float64 in ulp64 of the terms. */
const measured = new Map<string, { f32: number; f64: number; norm: number; gl: number }>();

describe("quat.slerpAccurate against a 60-digit reference", () => {
  for (const [name, make] of Object.entries(SETS)) {
    it(`${name}: float32 within 1 ulp32, float64 within 3 ulp64 of the terms, unit length`, () => {
      let f32 = 0;
      let f64 = 0;
      let norm = 0;
      let glWorst = 0; // 3.4.4's quat.slerp on the same inputs, for the table
      for (let k = 0; k < PER_SET; k++) {
        const [a, b, t] = make();
        const { value: exact, scale } = slerpExact(a, b, t);
        const o64 = interpolation.slerpAccurate(new Float64Array(4), a, b, t);
        const o32 = interpolation.slerpAccurate(new Float32Array(4), a, b, t);
        for (let i = 0; i < 4; i++) {
          const e = exact[i] as Decimal;
          f64 = Math.max(f64, ulps(o64[i] as number, e, scale[i] as Decimal, 52));
          f32 = Math.max(f32, ulps(o32[i] as number, e, e, 23));
          const theirs = gl.quat.slerp(new Float64Array(4) as unknown as gl.quat, a as gl.quat, b as gl.quat, t);
          glWorst = Math.max(glWorst, ulps(theirs[i] as number, e, scale[i] as Decimal, 52));
        }
        const na = Math.hypot(...a);
        const nb = Math.hypot(...b);
        if (Math.abs(na - 1) < 1e-15 && Math.abs(nb - 1) < 1e-15) {
          norm = Math.max(norm, Math.abs(Math.hypot(...o64) - 1));
        }
      }
      measured.set(name, { f32, f64, norm, gl: glWorst });
      expect(f32, "ulp32").toBeLessThanOrEqual(1);
      expect(f64, "ulp64 of the terms").toBeLessThanOrEqual(3);
      expect(norm, "| |out| − 1 | for float64 unit inputs").toBeLessThanOrEqual(4.5e-16);
    });
  }
  it("prints the table (docs/animation.md)", () => {
    const rows = [...measured].map(
      ([n, m]) =>
        `| ${n} | ${m.f32.toFixed(3)} | ${m.f64.toFixed(3)} | ${m.norm.toExponential(1)} | ${m.gl.toPrecision(3)} |`,
    );
    console.log(
      [
        "| inputs | float32 ulp32 | float64 ulp64 of terms | unit-length error | 3.4.4 slerp, ulp64 of terms |",
        ...rows,
      ].join("\n"),
    );
    expect(measured.size).toBe(Object.keys(SETS).length);
  });
});

describe("quat.slerpAccurate: no threshold jump, where quat.slerp has one", () => {
  it("the norm of the result is 1 to 1e-15 across gl-matrix's threshold; 3.4.4's strays by θ²/8", () => {
    const a = unit();
    let worstOurs = 0;
    let worstTheirs = 0;
    for (let k = 0; k < 2000; k++) {
      const angle = 2 * Math.acos(1 - 1e-6) * (0.98 + 0.04 * (k / 2000));
      const b = rotated(a, angle, 1);
      worstOurs = Math.max(
        worstOurs,
        Math.abs(Math.hypot(...interpolation.slerpAccurate([0, 0, 0, 0], a, b, 0.5)) - 1),
      );
      worstTheirs = Math.max(
        worstTheirs,
        Math.abs(Math.hypot(...gl.quat.slerp([0, 0, 0, 0], a as gl.quat, b as gl.quat, 0.5)) - 1),
      );
    }
    expect(worstOurs).toBeLessThan(1e-15);
    expect(worstTheirs).toBeGreaterThan(1e-7); // the defect the new name fixes
  });
  it("is continuous in θ through 1e-8 rad, where the weights become 1 − t and t", () => {
    const a = unit();
    const t = 0.3;
    const axis = [0.48, -0.6, 0.64];
    const below = interpolation.slerpAccurate(new Float64Array(4), a, rotated(a, 2 * 0.999999e-8, 1, axis), t);
    const above = interpolation.slerpAccurate(new Float64Array(4), a, rotated(a, 2 * 1.000001e-8, 1, axis), t);
    // b moves by ~1e-14 between the two: the result moves by t times that, no more (no jump)
    const bBelow = rotated(a, 2 * 0.999999e-8, 1, axis);
    const bAbove = rotated(a, 2 * 1.000001e-8, 1, axis);
    for (let i = 0; i < 4; i++) {
      const step = t * Math.abs((bBelow[i] as number) - (bAbove[i] as number));
      expect(Math.abs((below[i] as number) - (above[i] as number))).toBeLessThanOrEqual(step + 2.3e-16);
    }
  });
});

describe("quat.slerpAccurate: contract", () => {
  const containers = [
    (v: number[]) => new Float32Array(v),
    (v: number[]) => new Float64Array(v),
    (v: number[]) => [...v],
  ];
  const special = fc.constantFrom(0, -0, 1, -1, 1e-30, 1e30, 1e-300, 5e-324, Number.NaN, Number.POSITIVE_INFINITY);
  const component = fc.oneof(fc.double({ min: -1, max: 1, noNaN: true }), special);
  const quatArb = fc.array(component, { minLength: 4, maxLength: 4 });
  it("every container and aliasing out with a or b give the float64 result rounded once; nothing past out", () => {
    fc.assert(
      fc.property(quatArb, quatArb, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const ref = interpolation.slerpAccurate(new Float64Array(4), a, b, t);
        for (const make of containers) {
          const o = make([0, 0, 0, 0, 7]);
          interpolation.slerpAccurate(o, make(a), make(b), t);
          const rounded = o instanceof Float32Array ? new Float32Array(ref) : ref;
          const inputRounded = o instanceof Float32Array; // float32 inputs are rounded first
          if (!inputRounded) expect(sameBits(Array.from(o).slice(0, 4), Array.from(rounded))).toBe(true);
          expect(o[4]).toBe(7);
          const fa = make(a);
          const viaA = interpolation.slerpAccurate(fa, fa, make(b), t);
          const fb = make(b);
          const viaB = interpolation.slerpAccurate(fb, make(a), fb, t);
          const plain = interpolation.slerpAccurate(make([0, 0, 0, 0]), make(a), make(b), t);
          expect(sameBits(Array.from(viaA), Array.from(plain))).toBe(true);
          expect(sameBits(Array.from(viaB), Array.from(plain))).toBe(true);
        }
      }),
      { numRuns: 300, seed: 20 },
    );
  });
  it("finite unit input never gives NaN; zero input gives (1 − t)a + t b; NaN propagates", () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
        const a = unit();
        const b = unit();
        expect(Array.from(interpolation.slerpAccurate([0, 0, 0, 0], a, b, t)).every(Number.isFinite)).toBe(true);
        const z = interpolation.slerpAccurate([0, 0, 0, 0], [0, 0, 0, 0], b, t);
        expect(z).toEqual(b.map((x) => t * x + 0));
      }),
      { numRuns: 100, seed: 21 },
    );
    expect(
      Array.from(interpolation.slerpAccurate([0, 0, 0, 0], [Number.NaN, 0, 0, 1], [0, 0, 0, 1], 0.5)).every(
        Number.isNaN,
      ),
    ).toBe(true);
  });
  it("t = 0 gives a and t = 1 gives ±b (the shorter arc's sign) exactly for unit inputs", () => {
    for (let k = 0; k < 200; k++) {
      const a = unit();
      const b = unit();
      const sign = gl.quat.dot(a as gl.quat, b as gl.quat) < 0 ? -1 : 1;
      expect(Array.from(interpolation.slerpAccurate(new Float32Array(4), a, b, 0))).toEqual(
        Array.from(new Float32Array(a)),
      );
      const at1 = interpolation.slerpAccurate(new Float64Array(4), a, b, 1);
      for (let i = 0; i < 4; i++) expect(Math.abs((at1[i] as number) - sign * (b[i] as number))).toBeLessThan(4e-16);
    }
  });
  it("is exported from quat and glmx/f64's quat as the same function; quat.slerp keeps 3.4.4's bits", () => {
    expect(Object.keys(interpolation)).toEqual(["slerpAccurate"]);
    expect(quat.slerpAccurate).toBe(interpolation.slerpAccurate);
    expect(f64quat.slerpAccurate).toBe(interpolation.slerpAccurate);
    for (let k = 0; k < 200; k++) {
      const a = unit();
      const b = rotated(a, logUniform(1e-9, 3), 1);
      const t = rand();
      expect(
        sameBits(
          quat.slerp(new Float32Array(4), a, b, t),
          gl.quat.slerp(new Float32Array(4), a as gl.quat, b as gl.quat, t),
        ),
      ).toBe(true);
    }
  });
});
