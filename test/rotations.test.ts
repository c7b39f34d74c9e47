/**
 * Accuracy of the lecture's rotation extensions against a 40-digit reference (decimal.js,
 * test/harness/precise.ts), where a check of the lecture extensions found them off: rotationBetween
 * near antiparallel, fromLineToZAxis with subnormal b² + c², and the functions that promise any
 * non-zero length at large and small magnitudes; and the new decomposeWithMirror,
 * lookAtWithFallbackUp and targetToWithFallbackUp.
 */
import fc from "fast-check";
import * as gl from "gl-matrix";
import { Matrix4, Quaternion, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import * as xmat4 from "../src/extensions/mat4.js";
import * as xquat from "../src/extensions/quat.js";
import * as mat4 from "../src/mat4.js";
import { D, type Dec, dec, ulpError } from "./harness/precise.js";
import { seeded } from "./harness/seeded.js";

const f64 = (n: number) => new Float64Array(n);

/** Distance in ulps of float64 x from the exact value, the ulp taken at the exact value. */
const ulps = (x: number, exact: Dec) => ulpError(x, exact, "f64");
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

// ---------------------------------------------------------------------------------------------

const unitQuat = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => q.map((v) => v / Math.hypot(...q)));
const scaleFactor = fc
  .tuple(fc.boolean(), fc.double({ min: 0.01, max: 100, noNaN: true }))
  .map(([neg, s]) => (neg ? -s : s));
const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
const vec = fc.tuple(coordinate, coordinate, coordinate);
function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs((a[i] as number) - (b[i] as number)));
  return d;
}
const quatDistance = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.min(
    maxDiff(a, b),
    maxDiff(
      a,
      Array.from(b, (x) => -x),
    ),
  );

describe("mat4.decomposeWithMirror", () => {
  it("T·R·S with any signs of S: recomposes to m; sx < 0 exactly when det < 0, sy, sz > 0", () => {
    fc.assert(
      fc.property(unitQuat, scaleFactor, scaleFactor, scaleFactor, vec, (q, sx, sy, sz, t) => {
        const m = gl.mat4.fromRotationTranslationScale(f64(16), q, t, [sx, sy, sz]);
        const r = f64(4);
        const tt = f64(3);
        const s = f64(3);
        expect(xmat4.decomposeWithMirror(r, tt, s, m)).toBe(r);
        expect(Math.abs(Math.hypot(...r) - 1)).toBeLessThanOrEqual(4e-16);
        expect(s[1]! > 0 && s[2]! > 0).toBe(true);
        expect(s[0]! < 0).toBe(gl.mat4.determinant(m) < 0);
        const back = gl.mat4.fromRotationTranslationScale(f64(16), r, tt, s);
        expect(maxDiff(back, m)).toBeLessThanOrEqual(1e-13);
      }),
      { numRuns: 300 },
    );
  });
  it("agrees with three.js 0.187.0's Matrix4.decompose (which also negates sx), and with decompose for det > 0", () => {
    fc.assert(
      fc.property(unitQuat, scaleFactor, scaleFactor, scaleFactor, vec, (q, sx, sy, sz, t) => {
        const m = gl.mat4.fromRotationTranslationScale(f64(16), q, t, [sx, sy, sz]);
        const r = f64(4);
        const tt = f64(3);
        const s = f64(3);
        xmat4.decomposeWithMirror(r, tt, s, m);
        const p = new Vector3();
        const tq = new Quaternion();
        const ts = new Vector3();
        new Matrix4().fromArray(Array.from(m)).decompose(p, tq, ts);
        expect(maxDiff(tt, [p.x, p.y, p.z])).toBe(0);
        expect(maxDiff(s, [ts.x, ts.y, ts.z])).toBeLessThanOrEqual(1e-13);
        expect(quatDistance(r, [tq.x, tq.y, tq.z, tq.w])).toBeLessThanOrEqual(1e-13);
        if (gl.mat4.determinant(m) > 0) {
          const r2 = f64(4);
          const s2 = f64(3);
          mat4.decompose(r2, f64(3), s2, m);
          expect(quatDistance(r, r2)).toBeLessThanOrEqual(1e-13);
          expect(maxDiff(s, s2)).toBeLessThanOrEqual(1e-15 * Math.max(...Array.from(s2)));
        }
      }),
      { numRuns: 300 },
    );
  });
  it("gl-matrix 3.4.4's decompose of a mirror is not a decomposition (why this function exists)", () => {
    const m = gl.mat4.fromScaling(f64(16), [-2, 3, 4]);
    const r = f64(4);
    const t = f64(3);
    const s = f64(3);
    mat4.decompose(r, t, s, m);
    expect(maxDiff(gl.mat4.fromRotationTranslationScale(f64(16), r, t, s), m)).toBeGreaterThan(1);
    xmat4.decomposeWithMirror(r, t, s, m);
    expect(Array.from(s)).toEqual([-2, 3, 4]);
    expect(quatDistance(r, [0, 0, 0, 1])).toBe(0);
  });
  it("a zero column is completed to a rotation; two zero columns give the identity quaternion", () => {
    const m = gl.mat4.fromRotationTranslationScale(
      f64(16),
      [0.1, 0.7, -0.5, 0.5].map((v) => v / Math.hypot(0.1, 0.7, 0.5, 0.5)),
      [1, 2, 3],
      [2, 0, 5],
    );
    const r = f64(4);
    const s = f64(3);
    xmat4.decomposeWithMirror(r, f64(3), s, m);
    expect(s[1]).toBe(0);
    expect(Math.abs(Math.hypot(...r) - 1)).toBeLessThanOrEqual(4e-16);
    expect(maxDiff(gl.mat4.fromRotationTranslationScale(f64(16), r, [1, 2, 3], s), m)).toBeLessThanOrEqual(1e-14);
    xmat4.decomposeWithMirror(r, f64(3), s, gl.mat4.fromScaling(f64(16), [0, 0, 3]));
    expect(Array.from(r)).toEqual([0, 0, 0, 1]);
  });
  it("Float32Array, Float64Array and number[] containers: the float64 result, rounded once", () => {
    const m = gl.mat4.fromRotationTranslationScale(f64(16), [0.5, -0.5, 0.5, 0.5], [1, 2, 3], [-2, 3, 0.5]);
    const r64 = f64(4);
    const t64 = f64(3);
    const s64 = f64(3);
    xmat4.decomposeWithMirror(r64, t64, s64, m);
    const r32 = new Float32Array(4);
    const t32 = new Float32Array(3);
    const s32 = new Float32Array(3);
    xmat4.decomposeWithMirror(r32, t32, s32, m);
    expect(Array.from(r32)).toEqual(Array.from(r64, Math.fround));
    expect(Array.from(s32)).toEqual(Array.from(s64, Math.fround));
    const ra = [0, 0, 0, 0];
    xmat4.decomposeWithMirror(ra, [0, 0, 0], [0, 0, 0], Array.from(m));
    expect(ra).toEqual(Array.from(r64));
  });
});

describe("mat4.lookAtWithFallbackUp / targetToWithFallbackUp: never NaN, never degenerate", () => {
  const isRigid = (m: ArrayLike<number>) => {
    const rows = [0, 1, 2].map((c) => [m[4 * c]!, m[4 * c + 1]!, m[4 * c + 2]!]);
    let worst = 0;
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        const d = rows[i]!.reduce((t, v, k) => t + v * rows[j]![k]!, 0);
        worst = Math.max(worst, Math.abs(d - (i === j ? 1 : 0)));
      }
    }
    // det of the 3×3 alone: the 4×4 formula multiplies the translation in, which overflows near 1e308.
    const det3 = gl.mat3.determinant(gl.mat3.fromMat4(new Float64Array(9), m as Float64Array));
    return worst <= 1e-15 && det3 > 0 && Array.from(m).every(Number.isFinite);
  };
  it("up well away from the view direction (and not so short that gl-matrix's squares underflow): gl-matrix's lookAt and targetTo to 1e-12", () => {
    fc.assert(
      fc.property(vec, vec, vec, (eye, center, up) => {
        const z = eye.map((v, i) => v - center[i]!);
        const cross = Math.hypot(
          up[1]! * z[2]! - up[2]! * z[1]!,
          up[2]! * z[0]! - up[0]! * z[2]!,
          up[0]! * z[1]! - up[1]! * z[0]!,
        );
        fc.pre(
          Math.hypot(...z) > 1e-3 && Math.hypot(...up) > 1e-100 && cross > 1e-3 * Math.hypot(...z) * Math.hypot(...up),
        );
        const scale = 1 + Math.max(...eye.map(Math.abs));
        expect(
          maxDiff(xmat4.lookAtWithFallbackUp(f64(16), eye, center, up), gl.mat4.lookAt(f64(16), eye, center, up)),
        ).toBeLessThanOrEqual(1e-12 * scale);
        expect(
          maxDiff(xmat4.targetToWithFallbackUp(f64(16), eye, center, up), gl.mat4.targetTo(f64(16), eye, center, up)),
        ).toBeLessThanOrEqual(1e-12 * scale);
      }),
      { numRuns: 300 },
    );
  });
  it("targetTo is the inverse of lookAt, also in the fallback and identity cases", () => {
    const special = fc.constantFrom([0, 1, 0], [0, -3, 0], [0, 0, 0], [1e-300, 0, 0], [1e200, 0, 0]);
    fc.assert(
      fc.property(vec, vec, fc.oneof(vec, special), (eye, center, up) => {
        const view = xmat4.lookAtWithFallbackUp(f64(16), eye, center, up);
        const model = xmat4.targetToWithFallbackUp(f64(16), eye, center, up);
        const scale = 1 + Math.max(...eye.map(Math.abs));
        expect(maxDiff(gl.mat4.multiply(f64(16), view, model), gl.mat4.create())).toBeLessThanOrEqual(1e-13 * scale);
        expect(isRigid(view) && isRigid(model)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
  it("up parallel to the view direction (gl-matrix #466): the least aligned axis is up; gl-matrix gives zero axes", () => {
    // looking straight down with up = +y: the fallback up is +x
    const model = xmat4.targetToWithFallbackUp(f64(16), [0, 5, 0], [0, 0, 0], [0, 1, 0]);
    expect(isRigid(model)).toBe(true);
    expect(Array.from(model.subarray(4, 7), (v) => v + 0)).toEqual([1, 0, 0]); // camera y = +x
    expect(Array.from(model.subarray(8, 11), (v) => v + 0)).toEqual([0, 1, 0]); // camera +z away from the target
    const view = xmat4.lookAtWithFallbackUp(f64(16), [0, 5, 0], [0, 0, 0], [0, 1, 0]);
    expect(maxDiff(gl.mat4.multiply(f64(16), view, model), gl.mat4.create())).toBe(0);
    expect(Array.from(gl.mat4.lookAt(f64(16), [0, 5, 0], [0, 0, 0], [0, 1, 0])).slice(0, 3)).toEqual([0, 0, 0]);
    // up a multiple of the view direction in any orientation, and a zero up
    fc.assert(
      fc.property(vec, vec, fc.double({ min: -10, max: 10, noNaN: true }), (eye, center, k) => {
        const z = eye.map((v, i) => v - center[i]!);
        fc.pre(Math.hypot(...z) > 1e-3);
        for (const up of [z.map((v) => v * k), [0, 0, 0]]) {
          const m = xmat4.targetToWithFallbackUp(f64(16), eye, center, up);
          expect(isRigid(m)).toBe(true);
          // −z of the model points at the target
          const dir = z.map((v) => -v / Math.hypot(...z));
          expect(maxDiff([-m[8]!, -m[9]!, -m[10]!], dir)).toBeLessThanOrEqual(1e-15);
        }
      }),
      { numRuns: 200 },
    );
    // Found by fast-check: a subnormal multiple of z rounds to an up a little off z, whose
    // cross product with z was orthogonal to z only to 5 ε before the Gram–Schmidt step.
    const eye = [-0.05058697693384155, 0, 0];
    const center = [0, 24.81730346417003, -16.774857987177608];
    const up = eye.map((v, i) => (v - center[i]!) * 9.4e-323);
    expect(isRigid(xmat4.targetToWithFallbackUp(f64(16), eye, center, up))).toBe(true);
  });
  it("eye = target (within EPSILON on every axis): the identity, both forms", () => {
    for (const [eye, target] of [
      [
        [1, 2, 3],
        [1, 2, 3],
      ],
      [
        [1, 2, 3],
        [1 + 5e-7, 2, 3 - 5e-7],
      ],
    ] as const) {
      expect(Array.from(xmat4.lookAtWithFallbackUp(f64(16), eye, target, [0, 1, 0]))).toEqual(
        Array.from(gl.mat4.create()),
      );
      expect(Array.from(xmat4.targetToWithFallbackUp(f64(16), eye, target, [0, 1, 0]))).toEqual(
        Array.from(gl.mat4.create()),
      );
    }
  });
  it("finite and rigid for any finite input, from subnormal to 1.7e308, also where eye − target overflows", () => {
    const wild = fc.oneof(
      coordinate,
      fc.constantFrom(0, -0, 1e300, -1e300, 1.7e308, -1.7e308, 1e-300, 5e-324, 1e150, -1e-160),
    );
    const wildVec = fc.tuple(wild, wild, wild);
    fc.assert(
      fc.property(wildVec, wildVec, wildVec, (eye, target, up) => {
        const m = xmat4.targetToWithFallbackUp(f64(16), eye, target, up);
        expect(Array.from(m).every(Number.isFinite)).toBe(true);
        const r = xmat4.lookAtWithFallbackUp(f64(16), eye, target, up);
        expect(Array.from(r.subarray(0, 12)).every(Number.isFinite)).toBe(true); // translation −Rᵀ·eye may overflow at 1e300·3
        expect(isRigid(m)).toBe(true);
      }),
      { numRuns: 500 },
    );
    // 1e308 − (−1e308) overflows to Infinity; the rotation is still the one for a direction of +x.
    for (const f of [xmat4.targetToWithFallbackUp, xmat4.lookAtWithFallbackUp]) {
      const huge = f(f64(16), [1e308, 0, 0], [-1e308, 0, 0], [0, 1, 0]);
      const unit = f(f64(16), [1, 0, 0], [-1, 0, 0], [0, 1, 0]);
      expect(Array.from(huge.subarray(0, 12))).toEqual(Array.from(unit.subarray(0, 12)));
    }
  });
});
