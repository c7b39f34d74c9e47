/**
 * Accuracy of the lecture's rotation extensions against a 40-digit reference (decimal.js,
 * test/harness/precise.ts), where a check of the lecture extensions found them off: rotationBetween
 * near antiparallel, fromLineToZAxis with subnormal b² + c², and the functions that promise any
 * non-zero length at large and small magnitudes.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import * as xmat4 from "../src/extensions/mat4.js";
import * as xquat from "../src/extensions/quat.js";
import { D, type Dec, dec } from "./harness/precise.js";
import { seeded } from "./harness/seeded.js";

const f64 = (n: number) => new Float64Array(n);

/** Distance in ulps of float64 x from the exact value, the ulp taken at the exact value. */
function ulps(x: number, exact: Dec): number {
  const e = exact.toNumber();
  const mag = Math.max(Math.abs(e), 2 ** -1022);
  const ulp = 2 ** (Math.floor(Math.log2(mag)) - 52);
  return dec(x).minus(exact).abs().div(ulp).toNumber();
}
function worstUlps(xs: ArrayLike<number>, exact: readonly Dec[]): number {
  let w = 0;
  for (let i = 0; i < exact.length; i++) w = Math.max(w, ulps(xs[i] as number, exact[i] as Dec));
  return w;
}

/** The exact rotationBetween: (a×b, a·b + |a||b|) normalized, at 40 digits. */
function exactRotationBetween(a: readonly number[], b: readonly number[]): Dec[] {
  const [ax, ay, az] = a.map(dec) as [Dec, Dec, Dec];
  const [bx, by, bz] = b.map(dec) as [Dec, Dec, Dec];
  const vx = ay.times(bz).minus(az.times(by));
  const vy = az.times(bx).minus(ax.times(bz));
  const vz = ax.times(by).minus(ay.times(bx));
  const la = D.sqrt(ax.pow(2).plus(ay.pow(2)).plus(az.pow(2)));
  const lb = D.sqrt(bx.pow(2).plus(by.pow(2)).plus(bz.pow(2)));
  const s = ax.times(bx).plus(ay.times(by)).plus(az.times(bz)).plus(la.times(lb));
  const n = D.sqrt(vx.pow(2).plus(vy.pow(2)).plus(vz.pow(2)).plus(s.pow(2)));
  return [vx.div(n), vy.div(n), vz.div(n), s.div(n)];
}

/** A unit vector and one at angle φ from −it (or from it), in a random orientation. */
function nearAntiparallel(rnd: () => number, phi: number, anti: boolean): [number[], number[]] {
  const u = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
  const lu = Math.hypot(...u);
  const a = u.map((x) => (x / lu) * (0.5 + 3 * rnd()));
  // a direction perpendicular to a
  const t = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
  const p = [a[1]! * t[2]! - a[2]! * t[1]!, a[2]! * t[0]! - a[0]! * t[2]!, a[0]! * t[1]! - a[1]! * t[0]!];
  const la = Math.hypot(...a);
  const lp = Math.hypot(...p);
  const sign = anti ? -1 : 1;
  const lb = 0.5 + 3 * rnd();
  const b = a.map((x, i) => lb * (sign * Math.cos(phi) * (x / la) + Math.sin(phi) * (p[i]! / lp)));
  return [a, b];
}

describe("quat.rotationBetween against the exact (s̃, ṽ)/‖·‖", () => {
  it("the issue's cases, a = [1, 0, 0]: b = [−1, 1e-7, 0], [−1, 1e-3, 0], [−1, 0.1, 0] within 2 ulp", () => {
    for (const b of [
      [-1, 1e-7, 0],
      [-1, 1e-3, 0],
      [-1, 0.1, 0],
    ]) {
      const q = xquat.rotationBetween(f64(4), [1, 0, 0], b)!;
      const exact = exactRotationBetween([1, 0, 0], b);
      expect(worstUlps(q, exact), `b = ${b}`).toBeLessThanOrEqual(2);
    }
    // w of b = [−1, 1e-7, 0]: 5.0e-8 (was 4.88498e-8)
    expect(xquat.rotationBetween(f64(4), [1, 0, 0], [-1, 1e-7, 0])![3]).toBeCloseTo(5e-8, 20);
  });
  it("any orientation, 1e-7.5 to 1 rad from antiparallel or parallel: within 8 ulp per component (measured 6.3)", () => {
    const rnd = seeded(2024);
    let worst = 0;
    for (let i = 0; i < 400; i++) {
      const phi = 10 ** (-7.5 + 7.5 * rnd());
      const [a, b] = nearAntiparallel(rnd, phi, i % 2 === 0);
      const q = xquat.rotationBetween(f64(4), a, b)!;
      worst = Math.max(worst, worstUlps(q, exactRotationBetween(a, b)));
    }
    expect(worst).toBeLessThanOrEqual(8);
  });
  it("random vectors of any length from 1e-300 to 1e300 (not within the 180° fallback): within 8 ulp per component", () => {
    const len = fc.double({ min: -300, max: 300, noNaN: true }).map((e) => 10 ** e);
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    const v = fc.tuple(unit, unit, unit);
    fc.assert(
      fc.property(v, v, len, len, (u, w, la, lb) => {
        fc.pre(Math.hypot(...u) > 0.1 && Math.hypot(...w) > 0.1);
        const a = u.map((x) => x * la);
        const b = w.map((x) => x * lb);
        fc.pre([...a, ...b].every((x) => x === 0 || Math.abs(x) > 1e-305));
        const q = xquat.rotationBetween(f64(4), a, b)!;
        const exact = exactRotationBetween(a, b);
        // the fallback zone, ~1.5e-8 rad from antiparallel, has its own rule
        const cosine = a.reduce((t, x, i) => t + (x / Math.hypot(...a)) * (b[i]! / Math.hypot(...b)), 0);
        fc.pre(!(cosine < -0.999999999999));
        // components far below 1 carry the rounding of the others: compare in ulps of 1 there
        const err = exact.map((e, i) =>
          e.abs().lt(1e-8) ? dec(q[i]!).minus(e).abs().toNumber() / 2 ** -52 : ulps(q[i]!, e),
        );
        expect(Math.max(...err)).toBeLessThanOrEqual(8);
      }),
      { numRuns: 200 },
    );
  });
  it("large and small lengths: [1e200, 0, 0] → [0, 1, 0] is the 90° turn about z; 1e-200 too (not null)", () => {
    // 1/√2 from 1/fl(√2) is 0.7071067811865475, 1 ulp below Math.SQRT1_2, at every scale
    const unitCase = Array.from(xquat.rotationBetween(f64(4), [1, 0, 0], [0, 1, 0])!);
    expect(Math.abs(unitCase[2]! - Math.SQRT1_2)).toBeLessThanOrEqual(2 ** -53);
    for (const k of [1e200, 1e-200, 1e300, 5e-324]) {
      expect(Array.from(xquat.rotationBetween(f64(4), [k, 0, 0], [0, 1, 0])!)).toEqual(unitCase);
      const back = Array.from(xquat.rotationBetween(f64(4), [0, k, 0], [k, 0, 0])!);
      expect(back).toEqual([0, 0, -unitCase[2]!, unitCase[3]]);
    }
  });
});

describe("mat4.fromLineToZAxis with b² + c² subnormal", () => {
  it("[1, 1e-160, 1e-160]: cos α = sin α = 0.7071067811865475 and LᵀL = I to 1 ulp", () => {
    const m = xmat4.fromLineToZAxis(f64(16), [0, 0, 0], [1, 1e-160, 1e-160])!;
    // rows [0, c/d, −b/d]: entries m[5] = c/d, m[9] = −b/d
    expect(m[5]).toBe(0.7071067811865475);
    expect(m[9]).toBe(-0.7071067811865475);
    let worst = 0;
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        let s = 0;
        for (let k = 0; k < 3; k++) s += m[4 * i + k]! * m[4 * j + k]!;
        worst = Math.max(worst, Math.abs(s - (i === j ? 1 : 0)));
      }
    }
    expect(worst).toBeLessThanOrEqual(2 ** -52);
  });
  it("b, c from 1e-170 to 1e-150: an exact rotation taking the direction to +z", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -170, max: -150, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (e, angle) => {
          const b = 10 ** e * Math.sin(angle);
          const c = 10 ** e * Math.cos(angle);
          const m = xmat4.fromLineToZAxis(f64(16), [0, 0, 0], [1, b, c])!;
          const ca = m[5]!;
          const sa = -m[9]!;
          expect(Math.abs(ca * ca + sa * sa - 1)).toBeLessThanOrEqual(4 * 2 ** -52);
          expect(Math.abs(Math.atan2(sa, ca) - Math.atan2(b, c))).toBeLessThanOrEqual(4 * 2 ** -52);
        },
      ),
      { numRuns: 100 },
    );
  });
});

describe("any non-zero length at large and small magnitudes (the issue's cases)", () => {
  it("fromReflectionInPlane([0,0,0], [1e155, 0, 0]) is the reflection x → −x, also at 1e300", () => {
    for (const k of [1e155, 1e300, -1e200]) {
      const m = xmat4.fromReflectionInPlane(f64(16), [0, 0, 0], [k, 0, 0])!;
      expect(Array.from(m, (v) => v + 0)).toEqual(Array.from(xmat4.fromReflectionYZ(f64(16)), (v) => v + 0));
    }
    expect(xmat4.fromReflectionInPlane(f64(16), [0, 0, 0], [1e-7, 0, 0])).toBeNull(); // below EPSILON, as before
  });
  it("quat.getHeadingPitchRoll([1e200, 0, 0, 0]) is that of [1, 0, 0, 0] (was r = NaN); 1e-200 too", () => {
    const want = Array.from(xquat.getHeadingPitchRoll(f64(3), [1, 0, 0, 0]));
    for (const k of [1e200, 1e-200, 1e300, 1e-300]) {
      expect(Array.from(xquat.getHeadingPitchRoll(f64(3), [k, 0, 0, 0]))).toEqual(want);
      const q = [0.1 * k, -0.7 * k, 0.5 * k, 0.5 * k];
      const got = xquat.getHeadingPitchRoll(f64(3), q);
      const ref = xquat.getHeadingPitchRoll(f64(3), [0.1, -0.7, 0.5, 0.5]);
      for (let i = 0; i < 3; i++) expect(Math.abs(got[i]! - ref[i]!)).toBeLessThanOrEqual(1e-15);
    }
  });
  it("angularDisplacement([1e-170, 0, 0, 0], [0, 0, 0, 1]) is a⁻¹·… = 1e170·(−1, 0, 0, 0) up to sign (was null)", () => {
    const d = xquat.angularDisplacement(f64(4), [1e-170, 0, 0, 0], [0, 0, 0, 1])!;
    expect(d).not.toBeNull();
    // b·a⁻¹ = (0,0,0,1)·(−1e170, 0, 0, 0) = (−1e170, 0, 0, 0); w = 0, so no sign flip
    expect(Math.abs(d[0]! / -1e170 - 1)).toBeLessThanOrEqual(2 ** -52);
    expect([d[1], d[2], d[3]].map(Math.abs)).toEqual([0, 0, 0]);
    // large a: the exact 1/|a| scale, not 0
    const big = xquat.angularDisplacement(f64(4), [0, 0, 0, 1e200], [0, 0, 0, 1])!;
    expect(Math.abs(big[3]! / 1e-200 - 1)).toBeLessThanOrEqual(2 ** -52);
    // both huge: unit
    const both = xquat.angularDisplacement(f64(4), [0, 0, 1e300, 0], [0, 1e300, 0, 0])!;
    expect(Math.hypot(...both)).toBeCloseTo(1, 15);
  });
  it("orientationAngle of quaternions near 5e159 (and 1e-200) is their angle (was NaN)", () => {
    const a = [0.1, 0.7, -0.5, 0.5];
    const b = [0.3, 0.1, 0.6, -0.2];
    const want = xquat.orientationAngle(a, b);
    for (const k of [5e159, 1e300, 1e-200]) {
      const got = xquat.orientationAngle(
        a.map((x) => x * k),
        b.map((x) => x * k),
      );
      expect(Math.abs(got - want)).toBeLessThanOrEqual(4e-16);
    }
  });
  it("nlerp([1e200, 0, 0, 0], [0, 0, 0.6, 0.8], 0.5) is the normalized (5e199, 0, 0.3, 0.4) (was the zero quaternion)", () => {
    const q = xquat.nlerp(f64(4), [1e200, 0, 0, 0], [0, 0, 0.6, 0.8], 0.5);
    expect(q[0]).toBe(1);
    expect(Math.abs(q[2]! / 6e-201 - 1)).toBeLessThanOrEqual(1e-15);
    expect(Math.abs(q[3]! / 8e-201 - 1)).toBeLessThanOrEqual(1e-15);
    const tiny = xquat.nlerp(f64(4), [1e-200, 0, 0, 0], [0, 1e-200, 0, 0], 0.5);
    expect(Array.from(tiny)).toEqual(Array.from(xquat.nlerp(f64(4), [1, 0, 0, 0], [0, 1, 0, 0], 0.5)));
  });
});
