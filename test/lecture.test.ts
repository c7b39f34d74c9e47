/**
 * The lecture's transforms (docs/lecture.md, ../shared/lecture.md): every glmx extension
 * against an independent float64 construction — the lecture's own matrices multiplied out
 * with the tiny row-major helper below, or its closed form — plus the edge cases with their
 * documented results, and checks that docs/lecture.md lists every extension and that no
 * extension name collides with a gl-matrix export.
 */
import { readFileSync } from "node:fs";
import fc from "fast-check";
import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as xmat3 from "../src/extensions/mat3.js";
import * as xmat4 from "../src/extensions/mat4.js";
import * as xquat from "../src/extensions/quat.js";

// ---------------------------------------------------------------------------------------------
// Tolerances (all comparisons are float64 against float64 unless said otherwise)

/**
 * Two float64 constructions of the same matrix from unit-magnitude trig values and coordinates
 * up to 10: each differs from the exact value by a few ulps of 10 (≈ 1e-15); 1e-12 leaves three
 * orders of magnitude of margin while still catching any wrong sign or entry (errors ≥ 1e-3).
 */
const F64 = 1e-12;
/**
 * Recovered angles away from the gimbal lock (|cos p| ≥ 1e-3): the extraction's error is about
 * ε/|cos p| ≤ 2e-13 rad; 1e-10 is safe.
 */
const ANGLE = 1e-10;
/**
 * Matrix of recovered angles at or near the lock: the lock threshold (|cot p| ≤ 1e-9) bounds the
 * difference to ~1e-9 in the worst case; 1e-8 is safe and still far below a float32 ulp of 1.
 */
const LOCK = 1e-8;
/** gl-matrix's quat.getAngle uses acos(2d² − 1), which loses ~√ε ≈ 1.5e-8 near 0 and π. */
const GL_GET_ANGLE = 1e-6;
/** gl-matrix's rotationTo keeps a×b in a module-level Float32Array: float32 rounding, ~6e-8. */
const GL_F32_SCRATCH = 1e-7;
/** 300 runs per property; LECTURE_RUNS=5000 for a deeper search. */
const RUNS = { numRuns: Number(process.env.LECTURE_RUNS ?? 300) };

// ---------------------------------------------------------------------------------------------
// A tiny local float64 matrix helper, row-major 4×4 (rows as in the lecture).

type Rows = number[][];
const I4: Rows = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];
function mul(...ms: Rows[]): Rows {
  return ms.reduce((A, B) => A.map((row) => B[0].map((_, j) => row.reduce((s, aik, k) => s + aik * B[k][j], 0))));
}
function transpose(A: Rows): Rows {
  return A[0].map((_, j) => A.map((row) => row[j]));
}
/** eq. 2 / eq. 11 (with t = −p1) */
function T(x: number, y: number, z: number): Rows {
  return [
    [1, 0, 0, x],
    [0, 1, 0, y],
    [0, 0, 1, z],
    [0, 0, 0, 1],
  ];
}
/** eq. 5 / eq. 22 */
function Rz(t: number): Rows {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return [
    [c, -s, 0, 0],
    [s, c, 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ];
}
/** eq. 4 with x → y → z → x (eq. 7): x' = x, y' = y cos − z sin, z' = y sin + z cos */
function Rx(t: number): Rows {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return [
    [1, 0, 0, 0],
    [0, c, -s, 0],
    [0, s, c, 0],
    [0, 0, 0, 1],
  ];
}
/** eq. 7 applied twice: z' = z cos − x sin, x' = z sin + x cos */
function Ry(t: number): Rows {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return [
    [c, 0, s, 0],
    [0, 1, 0, 0],
    [-s, 0, c, 0],
    [0, 0, 0, 1],
  ];
}
function S(x: number, y: number, z: number): Rows {
  return [
    [x, 0, 0, 0],
    [0, y, 0, 0],
    [0, 0, z, 0],
    [0, 0, 0, 1],
  ];
}
const MZREFLECT: Rows = S(1, 1, -1);
/** Column-major 16 numbers of a row-major 4×4. */
function cm(A: Rows): number[] {
  const out: number[] = [];
  for (let j = 0; j < 4; j++) for (let i = 0; i < 4; i++) out.push(A[i][j]);
  return out;
}
/** Row-major 3×3 from column-major 9 numbers (a mat3), or the upper 3×3 of a mat4. */
function rows3(m: Iterable<number> & ArrayLike<number>): Rows {
  const n = m.length === 16 ? 4 : 3;
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => m[j * n + i]));
}
function cm3(A: Rows): number[] {
  const out: number[] = [];
  for (let j = 0; j < 3; j++) for (let i = 0; i < 3; i++) out.push(A[i][j]);
  return out;
}
function apply(m: ArrayLike<number>, p: readonly number[]): number[] {
  return [0, 1, 2].map((i) => m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i]);
}
function det3(A: Rows): number {
  return (
    A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
    A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
    A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0])
  );
}

/** Fails with the worst entry, both values and the allowed and actual difference. */
function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, tol: number, what = ""): void {
  expect(actual.length, `${what} length`).toBe(expected.length);
  let worst = -1;
  let diff = 0;
  for (let i = 0; i < expected.length; i++) {
    const d = Math.abs(actual[i] - expected[i]) / Math.max(1, Math.abs(expected[i]));
    if (!(d <= diff)) {
      diff = d;
      worst = i;
    }
  }
  if (!(diff <= tol)) {
    throw new Error(
      `${what}: entry ${worst}: got ${actual[worst]}, expected ${expected[worst]}; allowed ${tol}, diff ${diff}\n` +
        `got      [${Array.from(actual).join(", ")}]\nexpected [${Array.from(expected).join(", ")}]`,
    );
  }
}
function expectFinite(a: ArrayLike<number>, what: string): void {
  for (let i = 0; i < a.length; i++) expect(Number.isFinite(a[i]), `${what}[${i}] = ${a[i]}`).toBe(true);
}
/** |a − b| modulo 2π. */
function angleDiff(a: number, b: number): number {
  return Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));
}
const f64 = (n: number) => new Float64Array(n);
function sameRotation(q1: ArrayLike<number>, q2: ArrayLike<number>, tol: number, what: string): void {
  const m1 = gl.mat3.fromQuat(f64(9), q1 as gl.ReadonlyQuat);
  const m2 = gl.mat3.fromQuat(f64(9), q2 as gl.ReadonlyQuat);
  expectClose(m1, m2, tol, what);
}

// ---------------------------------------------------------------------------------------------
// Generators

/**
 * Coordinates in [−10, 10], with |x| < 1e-6 snapped to exactly 0: keeps the exact-zero edge cases
 * (d = 0, axis-aligned normals) while avoiding subnormal components, whose squares underflow and
 * make the test's own float64 construction (not the code under test) inaccurate.
 */
const coord = fc.double({ min: -10, max: 10, noNaN: true }).map((x) => (Math.abs(x) < 1e-6 ? 0 : x));
const point = fc.tuple(coord, coord, coord);
const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
const unit = fc.double({ min: -1, max: 1, noNaN: true });
/** Two points at least 0.1 apart, so that the axis direction is well-conditioned. */
const twoPoints = fc.tuple(point, point).filter(([a, b]) => Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) >= 0.1);
const nonZeroVec = fc
  .tuple(coord, coord, coord)
  .filter((v) => Math.hypot(v[0], v[1], v[2]) >= 1e-3)
  .map((v) => v as [number, number, number]);
const unitQuat = fc
  .tuple(unit, unit, unit, unit)
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => {
    const n = Math.hypot(...q);
    return q.map((x) => x / n) as [number, number, number, number];
  });
const heading = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const pitch = fc.double({ min: -Math.PI / 2, max: Math.PI / 2, noNaN: true });
const roll = heading;

// ---------------------------------------------------------------------------------------------
// Independent constructions from the lecture

/** eq. 23 from the lecture's matrices (11), (16), (21), (22); d = 0 → Rx(α) = I. */
function eq23(p1: readonly number[], p2: readonly number[], theta: number): Rows {
  const vx = p2[0] - p1[0];
  const vy = p2[1] - p1[1];
  const vz = p2[2] - p1[2];
  const len = Math.hypot(vx, vy, vz); // eqs. 8–9
  const [a, b, c] = [vx / len, vy / len, vz / len]; // eq. 10
  const { rx, ry } = eq16eq21(a, b, c);
  const t = T(-p1[0], -p1[1], -p1[2]); // eq. 11
  const tInv = T(p1[0], p1[1], p1[2]);
  return mul(tInv, transpose(rx), transpose(ry), Rz(theta), ry, rx, t);
}
function eq16eq21(a: number, b: number, c: number): { rx: Rows; ry: Rows } {
  const d = Math.hypot(b, c); // eq. 12
  const rx =
    d === 0
      ? I4
      : [
          [1, 0, 0, 0],
          [0, c / d, -b / d, 0],
          [0, b / d, c / d, 0],
          [0, 0, 0, 1],
        ]; // eq. 16
  const ry = [
    [d, 0, -a, 0],
    [0, 1, 0, 0],
    [a, 0, d, 0],
    [0, 0, 0, 1],
  ]; // eq. 21
  return { rx, ry };
}
/** Matrix (29), row by row as the lecture prints it. */
function eq29(h: number, p: number, r: number): Rows {
  const [ch, sh, cp, sp, cr, sr] = [Math.cos(h), Math.sin(h), Math.cos(p), Math.sin(p), Math.cos(r), Math.sin(r)];
  return [
    [cr * ch - sr * sp * sh, -sr * cp, -sh * cr - sr * sp * ch],
    [sr * ch + cr * sp * sh, cr * cp, -sr * sh + cr * sp * ch],
    [cp * sh, -sp, cp * ch],
  ];
}
function upper3(A: Rows): Rows {
  return A.slice(0, 3).map((row) => row.slice(0, 3));
}
/** Matrix (51) of quaternion (a, b, c, s) = gl-matrix [x, y, z, w]. */
function eq51(q: Iterable<number> & ArrayLike<number>): Rows {
  const [a, b, c, s] = q;
  return [
    [1 - 2 * b * b - 2 * c * c, 2 * a * b - 2 * s * c, 2 * a * c + 2 * s * b, 0],
    [2 * a * b + 2 * s * c, 1 - 2 * a * a - 2 * c * c, 2 * b * c - 2 * s * a, 0],
    [2 * a * c - 2 * s * b, 2 * b * c + 2 * s * a, 1 - 2 * a * a - 2 * b * b, 0],
    [0, 0, 0, 1],
  ];
}
/** eq. 38 with gl-matrix's storage [x, y, z, w] = (v, s). */
function qmul(q1: Iterable<number> & ArrayLike<number>, q2: Iterable<number> & ArrayLike<number>): number[] {
  const [x1, y1, z1, s1] = q1;
  const [x2, y2, z2, s2] = q2;
  return [
    s1 * x2 + s2 * x1 + (y1 * z2 - z1 * y2),
    s1 * y2 + s2 * y1 + (z1 * x2 - x1 * z2),
    s1 * z2 + s2 * z1 + (x1 * y2 - y1 * x2),
    s1 * s2 - (x1 * x2 + y1 * y2 + z1 * z2),
  ];
}
/** eq. 40 */
function qAxis(u: readonly number[], theta: number): number[] {
  const n = Math.hypot(u[0], u[1], u[2]);
  const s = Math.sin(theta / 2) / n;
  return [u[0] * s, u[1] * s, u[2] * s, Math.cos(theta / 2)];
}
/** eq. 45 */
function qinv(q: ArrayLike<number>): number[] {
  const n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return [-q[0] / n, -q[1] / n, -q[2] / n, q[3] / n];
}

// =============================================================================================

describe("rotation about the line through p1 and p2 (eq. 23, eq. 53)", () => {
  it("equals the seven-matrix product T⁻¹·Rx⁻¹(α)·Ry⁻¹(β)·Rz(θ)·Ry(β)·Rx(α)·T of (11), (16), (21), (22)", () => {
    fc.assert(
      fc.property(twoPoints, angle, ([p1, p2], theta) => {
        const m = xmat4.fromRotationAboutLine(f64(16), p1, p2, theta);
        expect(m).not.toBeNull();
        expectClose(m!, cm(eq23(p1, p2, theta)), F64, "eq. 23");
      }),
      RUNS,
    );
  });

  it("agrees with the quaternion route T⁻¹·MR·T (eq. 53) of quat.fromRotationAboutLine", () => {
    fc.assert(
      fc.property(twoPoints, angle, ([p1, p2], theta) => {
        const m = xmat4.fromRotationAboutLine(f64(16), p1, p2, theta)!;
        const q = xquat.fromRotationAboutLine(f64(4), p1, p2, theta)!;
        expectClose(q, qAxis([p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]], theta), F64, "eq. 40");
        expectClose(xmat4.fromQuatAboutPoint(f64(16), q, p1), m, F64, "eq. 53");
        const t = T(-p1[0], -p1[1], -p1[2]);
        expectClose(m, cm(mul(T(p1[0], p1[1], p1[2]), eq51(q), t)), F64, "T⁻¹·(51)·T");
      }),
      RUNS,
    );
  });

  it("keeps every point of the line fixed and turns counter-clockwise looking from p2 towards p1", () => {
    fc.assert(
      fc.property(twoPoints, angle, fc.double({ min: -2, max: 2, noNaN: true }), ([p1, p2], theta, s) => {
        const m = xmat4.fromRotationAboutLine(f64(16), p1, p2, theta)!;
        const onLine = [0, 1, 2].map((i) => p1[i] + s * (p2[i] - p1[i]));
        expectClose(apply(m, onLine), onLine, F64, "fixed point");
        // swapping the points reverses the sense
        expectClose(xmat4.fromRotationAboutLine(f64(16), p2, p1, -theta)!, m, F64, "swap ≡ −θ");
      }),
      RUNS,
    );
    // axis +z (looking from +z down): x̂ → ŷ at θ = π/2
    const m = xmat4.fromRotationAboutLine(f64(16), [0, 0, 0], [0, 0, 5], Math.PI / 2)!;
    expectClose(apply(m, [1, 0, 0]), [0, 1, 0], F64, "ccw");
  });

  it("handles d = 0 (axis along ±x): no NaN, equals the rotation about x through p1", () => {
    for (const dir of [1, -1]) {
      const p1 = [1, 2, 3];
      const p2 = [1 + 4 * dir, 2, 3];
      for (const theta of [0.3, -2, Math.PI]) {
        const m = xmat4.fromRotationAboutLine(f64(16), p1, p2, theta)!;
        expectFinite(m, "d = 0");
        expectClose(m, cm(eq23(p1, p2, theta)), F64, "eq. 23, d = 0");
        expectClose(m, xmat4.fromXRotationAboutPoint(f64(16), p1, dir * theta), F64, "Rx about p1");
        const align = xmat4.fromLineToZAxis(f64(16), p1, p2)!;
        expectFinite(align, "alignment, d = 0");
      }
    }
  });

  it("an axis with subnormal y, z (d² underflows to 0) still aligns and rotates correctly", () => {
    const p1 = [-0.1, 0, 0];
    const p2 = [0, 0, -5e-324];
    const m = xmat4.fromLineToZAxis(f64(16), p1, p2)!;
    expectFinite(m, "alignment");
    expectClose(apply(m, p1), [0, 0, 0], F64, "p1");
    expectClose(apply(m, p2), [0, 0, 0.1], F64, "p2");
    expectClose(cm3(mul(transpose(rows3(m)), rows3(m))), cm3(upper3(I4)), F64, "orthonormal");
    const r = xmat4.fromRotationAboutLine(f64(16), p1, p2, 1)!;
    expectClose(r, xmat4.fromXRotationAboutPoint(f64(16), p1, 1), F64, "≈ rotation about x");
  });

  it("returns null for coincident points (|p2 − p1| < glMatrix.EPSILON), and works just above", () => {
    const out = f64(16);
    expect(xmat4.fromRotationAboutLine(out, [1, 2, 3], [1, 2, 3], 1)).toBeNull();
    expect(xmat4.fromRotationAboutLine(out, [1, 2, 3], [1, 2, 3 + 5e-7], 1)).toBeNull();
    expect(xquat.fromRotationAboutLine(f64(4), [1, 2, 3], [1, 2, 3], 1)).toBeNull();
    expect(xmat4.fromLineToZAxis(out, [0, 0, 0], [0, 0, 0])).toBeNull();
    expect(xmat4.fromReflectionAboutLine(out, [4, 4, 4], [4, 4, 4])).toBeNull();
    const m = xmat4.fromRotationAboutLine(out, [1, 2, 3], [1, 2 + 2e-6, 3], 1);
    expect(m).toBe(out);
    expectFinite(out, "just above EPSILON");
    expectClose(out, cm(eq23([1, 2, 3], [1, 2 + 2e-6, 3], 1)), 1e-9, "tiny axis");
  });

  it("fromLineToZAxis is Ry(β)·Rx(α)·T of (11), (16), (21): p1 → origin, p2 → (0, 0, |v|), and R(θ) = M⁻¹·Rz(θ)·M", () => {
    fc.assert(
      fc.property(twoPoints, angle, ([p1, p2], theta) => {
        const m = xmat4.fromLineToZAxis(f64(16), p1, p2)!;
        const v = [p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]];
        const len = Math.hypot(v[0], v[1], v[2]);
        const { rx, ry } = eq16eq21(v[0] / len, v[1] / len, v[2] / len);
        expectClose(m, cm(mul(ry, rx, T(-p1[0], -p1[1], -p1[2]))), F64, "Ry·Rx·T");
        expectClose(apply(m, p1), [0, 0, 0], F64, "p1");
        expectClose(apply(m, p2), [0, 0, len], F64, "p2");
        const inv = gl.mat4.invert(f64(16), m)!;
        const r = gl.mat4.multiply(f64(16), gl.mat4.multiply(f64(16), inv, cm(Rz(theta)) as gl.mat4), m);
        expectClose(r, xmat4.fromRotationAboutLine(f64(16), p1, p2, theta)!, F64, "M⁻¹·Rz·M");
      }),
      RUNS,
    );
  });

  it("fromQuatAboutPoint: 3×3 bit for bit mat4.fromQuat, equals gl-matrix's fromRotationTranslationScaleOrigin", () => {
    fc.assert(
      fc.property(unitQuat, point, (q, p) => {
        const m = xmat4.fromQuatAboutPoint(f64(16), q, p);
        const g = gl.mat4.fromQuat(f64(16), q);
        for (const i of [0, 1, 2, 4, 5, 6, 8, 9, 10]) expect(Object.is(m[i], g[i]), `entry ${i}`).toBe(true);
        const o = gl.mat4.fromRotationTranslationScaleOrigin(f64(16), q, [0, 0, 0], [1, 1, 1], p);
        expectClose(m, o, F64, "RTSO");
        expectClose(apply(m, p), p, F64, "fixed point");
      }),
      RUNS,
    );
  });
});

describe("rotation about an axis parallel to a coordinate axis, through a point", () => {
  it("equals T⁻¹·R(θ)·T with the lecture's rotations (eqs. 4–7) and the general line rotation", () => {
    fc.assert(
      fc.property(point, angle, (p, theta) => {
        const t = T(-p[0], -p[1], -p[2]);
        const ti = T(p[0], p[1], p[2]);
        const cases = [
          [xmat4.fromXRotationAboutPoint(f64(16), p, theta), Rx(theta), [1, 0, 0]],
          [xmat4.fromYRotationAboutPoint(f64(16), p, theta), Ry(theta), [0, 1, 0]],
          [xmat4.fromZRotationAboutPoint(f64(16), p, theta), Rz(theta), [0, 0, 1]],
        ] as const;
        for (const [m, r, axis] of cases) {
          expectClose(m, cm(mul(ti, r, t)), F64, "T⁻¹·R·T");
          const p2 = [p[0] + axis[0], p[1] + axis[1], p[2] + axis[2]];
          expectClose(m, xmat4.fromRotationAboutLine(f64(16), p, p2, theta)!, F64, "line");
        }
      }),
      RUNS,
    );
  });
});

describe("scaling about a fixed point (eq. 27) and its inverse", () => {
  const factor = fc.double({ min: -5, max: 5, noNaN: true }).map((x) => (Math.abs(x) < 1e-6 ? 0 : x));
  const scale = fc.tuple(factor, factor, factor);
  it("equals T(f)·S(s)·T(−f), keeps f fixed, and the inverse undoes it", () => {
    fc.assert(
      fc.property(point, scale, (f, s) => {
        const m = xmat4.fromScalingAboutPoint(f64(16), f, s);
        expectClose(m, cm(mul(T(f[0], f[1], f[2]), S(s[0], s[1], s[2]), T(-f[0], -f[1], -f[2]))), F64, "eq. 27");
        expectClose(apply(m, f), f, F64, "fixed point");
        const inv = xmat4.fromInverseScalingAboutPoint(f64(16), f, s);
        if (s.some((x) => x === 0)) {
          expect(inv).toBeNull();
          return;
        }
        expect(inv).not.toBeNull();
        const lit = cm(mul(T(f[0], f[1], f[2]), S(1 / s[0], 1 / s[1], 1 / s[2]), T(-f[0], -f[1], -f[2])));
        expectClose(inv!, lit, F64, "eq. 27 with 1/s");
        if (s.every((x) => Math.abs(x) > 1e-3)) {
          // |1/s| ≤ 1000 and |f| ≤ 10: the product's rounding grows with |1/s|·|f|
          expectClose(gl.mat4.multiply(f64(16), inv!, m), cm(I4), 1e4 * F64, "S⁻¹·S = I");
        }
      }),
      RUNS,
    );
  });
  it("a zero factor (0 or −0, in any slot) or one whose reciprocal overflows gives null for the inverse", () => {
    for (const z of [0, -0, 5e-324]) {
      for (const slot of [0, 1, 2]) {
        const s = [2, 3, 4];
        s[slot] = z;
        expect(xmat4.fromInverseScalingAboutPoint(f64(16), [1, 2, 3], s)).toBeNull();
        const m = xmat4.fromScalingAboutPoint(f64(16), [1, 2, 3], s);
        expectFinite(m, "singular forward scaling");
        expect(apply(m, [7, 8, 9])[slot]).toBeCloseTo([1, 2, 3][slot], 12); // flattened onto f's plane
      }
    }
  });
});

describe("reflections", () => {
  it("in the xy, yz and xz planes: diag(1, 1, −1, 1) etc., involutory", () => {
    expect(Array.from(xmat4.fromReflectionXY(f64(16)))).toEqual(cm(MZREFLECT));
    expect(Array.from(xmat4.fromReflectionYZ(f64(16)))).toEqual(cm(S(-1, 1, 1)));
    expect(Array.from(xmat4.fromReflectionXZ(f64(16)))).toEqual(cm(S(1, -1, 1)));
    for (const m of [xmat4.fromReflectionXY([]), xmat4.fromReflectionYZ([]), xmat4.fromReflectionXZ([])]) {
      expect(Array.from(gl.mat4.multiply(f64(16), m, m))).toEqual(cm(I4));
    }
  });

  it("in the plane through a point with a normal: T(p)·M⁻¹·Mzreflect·M·T(−p) with M turning n onto z (16, 21)", () => {
    fc.assert(
      fc.property(point, nonZeroVec, fc.double({ min: 0.01, max: 100, noNaN: true }), (p, n, k) => {
        const m = xmat4.fromReflectionInPlane(f64(16), p, n)!;
        const len = Math.hypot(n[0], n[1], n[2]);
        const { rx, ry } = eq16eq21(n[0] / len, n[1] / len, n[2] / len);
        const align = mul(ry, rx);
        const lit = mul(T(p[0], p[1], p[2]), transpose(align), MZREFLECT, align, T(-p[0], -p[1], -p[2]));
        expectClose(m, cm(lit), F64, "combined reflection");
        expectClose(gl.mat4.multiply(f64(16), m, m), cm(I4), F64, "involutory");
        expect(det3(rows3(m))).toBeCloseTo(-1, 12);
        // the normal's length does not matter
        expectClose(
          xmat4.fromReflectionInPlane(
            f64(16),
            p,
            n.map((x) => x * k),
          )!,
          m,
          F64,
          "scaled normal",
        );
      }),
      RUNS,
    );
    // the coordinate planes are special cases
    expectClose(xmat4.fromReflectionInPlane(f64(16), [0, 0, 0], [0, 0, 3])!, cm(MZREFLECT), 0, "xy");
    expectClose(
      xmat4.fromReflectionInPlane(f64(16), [5, 0, 0], [1, 0, 0])!,
      cm(mul(T(10, 0, 0), S(-1, 1, 1))),
      0,
      "x=5",
    );
  });

  it("in a plane: a zero (or shorter than glMatrix.EPSILON) normal gives null", () => {
    expect(xmat4.fromReflectionInPlane(f64(16), [1, 2, 3], [0, 0, 0])).toBeNull();
    expect(xmat4.fromReflectionInPlane(f64(16), [1, 2, 3], [1e-7, 0, 0])).toBeNull();
  });

  it("about a line: the 180° rotation about it, involutory, det +1, points of the line fixed", () => {
    fc.assert(
      fc.property(twoPoints, ([p1, p2]) => {
        const m = xmat4.fromReflectionAboutLine(f64(16), p1, p2)!;
        expectClose(m, xmat4.fromRotationAboutLine(f64(16), p1, p2, Math.PI)!, F64, "R(π)");
        expectClose(m, cm(eq23(p1, p2, Math.PI)), F64, "eq. 23 at π");
        expectClose(gl.mat4.multiply(f64(16), m, m), cm(I4), F64, "involutory");
        expect(det3(rows3(m))).toBeCloseTo(1, 12);
        expectClose(apply(m, p2), p2, F64, "p2 fixed");
      }),
      RUNS,
    );
  });
});

describe("shears", () => {
  const lam = fc.double({ min: -5, max: 5, noNaN: true });
  it("along z relative to zref: the lecture's Mzshear rows, and x' = x + λx(z − zref), y' = y + λy(z − zref)", () => {
    fc.assert(
      fc.property(lam, lam, coord, point, (lx, ly, zref, q) => {
        const m = xmat4.fromShearZ(f64(16), lx, ly, zref);
        const rows = [
          [1, 0, lx, -lx * zref],
          [0, 1, ly, -ly * zref],
          [0, 0, 1, 0],
          [0, 0, 0, 1],
        ];
        expect(Array.from(m)).toEqual(cm(rows));
        const d = q[2] - zref;
        expectClose(apply(m, q), [q[0] + lx * d, q[1] + ly * d, q[2]], F64, "shear z");
      }),
      RUNS,
    );
  });
  it("along x and y likewise (cyclic permutation, eq. 7); the reference plane stays fixed; det 1", () => {
    fc.assert(
      fc.property(lam, lam, coord, point, (l1, l2, ref, q) => {
        const mx = xmat4.fromShearX(f64(16), l1, l2, ref);
        const dx = q[0] - ref;
        expectClose(apply(mx, q), [q[0], q[1] + l1 * dx, q[2] + l2 * dx], F64, "shear x");
        expectClose(apply(mx, [ref, q[1], q[2]]), [ref, q[1], q[2]], F64, "x = xref fixed");
        const my = xmat4.fromShearY(f64(16), l1, l2, ref);
        const dy = q[1] - ref;
        expectClose(apply(my, q), [q[0] + l1 * dy, q[1], q[2] + l2 * dy], F64, "shear y");
        expectClose(apply(my, [q[0], ref, q[2]]), [q[0], ref, q[2]], F64, "y = yref fixed");
        for (const m of [mx, my, xmat4.fromShearZ(f64(16), l1, l2, ref)]) expect(det3(rows3(m))).toBe(1);
      }),
      RUNS,
    );
  });
});

describe("Euler heading–pitch–roll (eqs. 28–31)", () => {
  it("mat3/mat4.fromHeadingPitchRoll is matrix (29), = Rz(r)·Rx(−p)·Ry(−h), a rotation (Eᵀ E = I, det 1)", () => {
    fc.assert(
      fc.property(angle, angle, angle, (h, p, r) => {
        const m3 = xmat3.fromHeadingPitchRoll(f64(9), h, p, r);
        expectClose(m3, cm3(eq29(h, p, r)), F64, "(29)");
        expectClose(m3, cm3(upper3(mul(Rz(r), Rx(-p), Ry(-h)))), F64, "Rz(r)·Rx(−p)·Ry(−h)");
        const e = rows3(m3);
        expectClose(cm3(mul(transpose(e), e)), cm3(upper3(I4)), F64, "EᵀE");
        expect(det3(e)).toBeCloseTo(1, 12);
        const m4 = xmat4.fromHeadingPitchRoll(f64(16), h, p, r);
        expect(Array.from(rows3(m4).flat())).toEqual(e.flat());
        expect([m4[3], m4[7], m4[11], m4[12], m4[13], m4[14], m4[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
      }),
      RUNS,
    );
  });

  it("quat.fromHeadingPitchRoll has matrix (29): q = qz(r)·qx(−p)·qy(−h), unit", () => {
    fc.assert(
      fc.property(angle, angle, angle, (h, p, r) => {
        const q = xquat.fromHeadingPitchRoll(f64(4), h, p, r);
        expect(Math.hypot(...q)).toBeCloseTo(1, 14);
        expectClose(gl.mat3.fromQuat(f64(9), q), cm3(eq29(h, p, r)), F64, "matrix of q vs (29)");
        const prod = qmul(qmul(qAxis([0, 0, 1], r), qAxis([1, 0, 0], -p)), qAxis([0, 1, 0], -h));
        expectClose(q, prod, F64, "qz(r)·qx(−p)·qy(−h)");
      }),
      RUNS,
    );
  });

  it("the slide's expansion of qz(r)·qy(h)·qx(p) is gl-matrix's quat.fromEuler(p°, h°, r°), which is NOT matrix (29)", () => {
    const [h, p, r] = [0.7, -0.4, 2.1];
    const [cr, sr, ch, sh, cp, sp] = [r, r, h, h, p, p].map((x, i) => (i % 2 ? Math.sin(x / 2) : Math.cos(x / 2)));
    const slide = [
      cr * ch * sp - sr * sh * cp,
      cr * sh * cp + sr * ch * sp,
      sr * ch * cp - cr * sh * sp,
      cr * ch * cp + sr * sh * sp,
    ];
    const deg = 180 / Math.PI;
    expectClose(slide, gl.quat.fromEuler(f64(4), p * deg, h * deg, r * deg), F64, "fromEuler zyx");
    expectClose(slide, qmul(qmul(qAxis([0, 0, 1], r), qAxis([0, 1, 0], h)), qAxis([1, 0, 0], p)), F64, "qz·qy·qx");
    const diff = Math.max(
      ...Array.from(gl.mat3.fromQuat(f64(9), slide)).map((x, i) => Math.abs(x - cm3(eq29(h, p, r))[i])),
    );
    expect(diff).toBeGreaterThan(1);
  });

  it("extraction (eq. 31) round-trips over the lecture's ranges; angles back exactly away from the lock", () => {
    fc.assert(
      fc.property(heading, pitch, roll, (h, p, r) => {
        const m = xmat3.fromHeadingPitchRoll(f64(9), h, p, r);
        const hpr = xmat3.getHeadingPitchRoll(f64(3), m);
        expect(hpr[0] > -Math.PI && hpr[0] <= Math.PI, `h = ${hpr[0]}`).toBe(true);
        expect(hpr[1] >= -Math.PI / 2 && hpr[1] <= Math.PI / 2, `p = ${hpr[1]}`).toBe(true);
        expect(hpr[2] > -Math.PI && hpr[2] <= Math.PI, `r = ${hpr[2]}`).toBe(true);
        expectClose(xmat3.fromHeadingPitchRoll(f64(9), hpr[0], hpr[1], hpr[2]), m, LOCK, "E(extracted) = E");
        if (Math.abs(Math.cos(p)) >= 1e-3) {
          expect(angleDiff(hpr[0], h)).toBeLessThan(ANGLE);
          expect(Math.abs(hpr[1] - p)).toBeLessThan(ANGLE);
          expect(angleDiff(hpr[2], r)).toBeLessThan(ANGLE);
          // the lecture's own ratios (eq. 31)
          const e = rows3(m);
          expect(angleDiff(hpr[2], Math.atan2(-e[0][1], e[1][1]))).toBeLessThan(ANGLE);
          expect(angleDiff(hpr[0], Math.atan2(e[2][0], e[2][2]))).toBeLessThan(ANGLE);
          expect(Math.abs(hpr[1] - Math.asin(-e[2][1]))).toBeLessThan(1e-7); // asin is ill-conditioned near ±1
        }
        // mat4 (translation ignored, uniform scale ignored) and quat give the same angles
        // biome-ignore format: matrix layout
        const m4 = [
          3 * m[0], 3 * m[1], 3 * m[2], 0,
          3 * m[3], 3 * m[4], 3 * m[5], 0,
          3 * m[6], 3 * m[7], 3 * m[8], 0,
          5, -7, 2, 1,
        ];
        expectClose(xmat4.getHeadingPitchRoll(f64(3), m4), hpr, LOCK, "mat4");
        const q = xquat.fromHeadingPitchRoll(f64(4), h, p, r);
        const fromQ = xquat.getHeadingPitchRoll(f64(3), q);
        expectClose(xmat3.fromHeadingPitchRoll(f64(9), fromQ[0], fromQ[1], fromQ[2]), m, LOCK, "quat");
        const scaled = xquat.getHeadingPitchRoll(
          f64(3),
          q.map((x) => -2.5 * x),
        );
        expectClose(scaled, fromQ, 1e-9, "−2.5·q");
      }),
      RUNS,
    );
  });

  it("at the gimbal lock (cos p = 0, eq. 30): h = 0, p = ±π/2, r = r ± h; the matrix is unchanged", () => {
    fc.assert(
      fc.property(heading, roll, fc.constantFrom(1, -1), (h, r, sign) => {
        const p = (sign * Math.PI) / 2;
        for (const m of [
          xmat3.fromHeadingPitchRoll(f64(9), h, p, r),
          xmat3.fromHeadingPitchRoll(new Float32Array(9), h, p, r),
        ]) {
          const hpr = xmat3.getHeadingPitchRoll(f64(3), m);
          expect(hpr[0]).toBe(0);
          expect(hpr[1]).toBe(p);
          expect(angleDiff(hpr[2], r + sign * h)).toBeLessThan(m instanceof Float32Array ? 1e-6 : ANGLE);
          expectClose(
            xmat3.fromHeadingPitchRoll(f64(9), 0, p, hpr[2]),
            m,
            m instanceof Float32Array ? 1e-6 : LOCK,
            "E",
          );
        }
        // the lock through the quaternion too
        const q = xquat.fromHeadingPitchRoll(f64(4), h, p, r);
        const hq = xquat.getHeadingPitchRoll(f64(3), q);
        expect(hq[0]).toBe(0);
        expect(hq[1]).toBe(p);
        expect(angleDiff(hq[2], r + sign * h)).toBeLessThan(1e-7);
      }),
      RUNS,
    );
  });

  it("eq. 30 as corrected (+cos(r+h) in the middle row) is E(h, π/2, r); the slide's −cos(r+h) is not orthogonal", () => {
    const [h, r] = [0.4, -1.3];
    const c = Math.cos(r + h);
    const s = Math.sin(r + h);
    const corrected = [
      [c, 0, -s],
      [s, 0, c],
      [0, -1, 0],
    ];
    expectClose(xmat3.fromHeadingPitchRoll(f64(9), h, Math.PI / 2, r), cm3(corrected), F64, "eq. 30");
    const slide = [
      [c, 0, -s],
      [s, 0, -c],
      [0, -1, 0],
    ];
    expect(Math.abs(det3(slide) - 1)).toBeGreaterThan(0.5); // det −1: a reflection, not a rotation
    const hpr = xmat3.getHeadingPitchRoll(f64(3), cm3(corrected));
    expect(Array.from(hpr)).toEqual([0, Math.PI / 2, Math.atan2(s, c)]);
  });

  it("near the lock the matrix still round-trips (h and r stay consistent), in float64 and float32", () => {
    for (const dp of [1e-12, 1e-9, 1e-8, 1e-6, 1e-4]) {
      for (const sign of [1, -1]) {
        const p = sign * (Math.PI / 2 - dp);
        for (const [h, r] of [
          [0.3, 2.9],
          [-3, 1],
          [Math.PI, -0.5],
        ]) {
          const m = xmat3.fromHeadingPitchRoll(f64(9), h, p, r);
          const a = xmat3.getHeadingPitchRoll(f64(3), m);
          expectClose(xmat3.fromHeadingPitchRoll(f64(9), a[0], a[1], a[2]), m, LOCK, `dp=${dp}`);
          const m32 = xmat3.fromHeadingPitchRoll(new Float32Array(9), h, p, r);
          const a32 = xmat3.getHeadingPitchRoll(f64(3), m32);
          // float32 entries carry ~6e-8 absolute error; the reconstruction stays within a few of those
          expectClose(xmat3.fromHeadingPitchRoll(f64(9), a32[0], a32[1], a32[2]), m32, 5e-7, `f32 dp=${dp}`);
        }
      }
    }
  });

  it("degenerate input: the zero matrix and the zero quaternion give [0, 0, 0]; h = π and r = π stay π", () => {
    expect(Array.from(xmat3.getHeadingPitchRoll(f64(3), f64(9)))).toEqual([0, 0, 0]);
    expect(Array.from(xmat4.getHeadingPitchRoll(f64(3), f64(16)))).toEqual([0, 0, 0]);
    expect(Array.from(xquat.getHeadingPitchRoll(f64(3), [0, 0, 0, 0]))).toEqual([0, 0, 0]);
    const m = xmat3.fromHeadingPitchRoll(f64(9), Math.PI, 0, Math.PI);
    m[2] = -0; // e31 = cos p · sin h with sin π rounded to −0 would give atan2(−0, −1) = −π
    const hpr = xmat3.getHeadingPitchRoll(f64(3), m);
    expect(hpr[0]).toBe(Math.PI);
    expect(angleDiff(hpr[2], Math.PI)).toBeLessThan(ANGLE);
  });
});

describe("quaternion angular displacement d = b·a⁻¹ and the angle between orientations", () => {
  it("d·a = ±b, d = ±b·a⁻¹ (eqs. 38, 45), scalar part |a·b| ≥ 0, unit for unit a and b", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const d = xquat.angularDisplacement(f64(4), a, b)!;
        expect(d[3]).toBeGreaterThanOrEqual(0);
        expect(d[3]).toBeCloseTo(Math.abs(gl.quat.dot(a, b)), 14);
        expect(Math.hypot(...d)).toBeCloseTo(1, 14);
        const lit = qmul(b, qinv(a));
        expectClose(d, lit[3] < 0 ? lit.map((x) => -x) : lit, F64, "b·a⁻¹");
        sameRotation(qmul(d, a), b, F64, "d·a");
      }),
      RUNS,
    );
  });
  it("non-unit a uses the true inverse (eq. 45): d·a = ±b exactly as quaternions", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0.1, max: 10, noNaN: true }), (a0, b, k) => {
        const a = a0.map((x) => x * k);
        const d = xquat.angularDisplacement(f64(4), a, b)!;
        const da = qmul(d, a);
        expectClose(
          da[3] * b[3] + da[0] * b[0] + da[1] * b[1] + da[2] * b[2] < 0 ? da.map((x) => -x) : da,
          b,
          F64,
          "d·a",
        );
      }),
      RUNS,
    );
  });
  it("is the shortest path: 270° about x from the identity comes out as 90° the other way", () => {
    const a = [0, 0, 0, 1];
    const b = gl.quat.setAxisAngle(f64(4), [1, 0, 0], (3 * Math.PI) / 2);
    const d = xquat.angularDisplacement(f64(4), a, b)!;
    const axis = f64(3);
    expect(gl.quat.getAxisAngle(axis, d)).toBeCloseTo(Math.PI / 2, 12);
    expectClose(axis, [-1, 0, 0], F64, "axis");
    expect(xquat.orientationAngle(a, b)).toBeCloseTo(Math.PI / 2, 12);
  });
  it("a zero a gives null; out may alias a or b", () => {
    expect(xquat.angularDisplacement(f64(4), [0, 0, 0, 0], [0, 0, 0, 1])).toBeNull();
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const want = xquat.angularDisplacement(f64(4), a, b)!;
        const oa = Float64Array.from(a);
        expect(Array.from(xquat.angularDisplacement(oa, oa, b)!)).toEqual(Array.from(want));
        const ob = Float64Array.from(b);
        expect(Array.from(xquat.angularDisplacement(ob, a, ob)!)).toEqual(Array.from(want));
      }),
    );
  });

  it("orientationAngle is the 3D rotation angle: θ for b = (θ about u)·a, sign-blind, matches gl-matrix getAngle", () => {
    fc.assert(
      fc.property(unitQuat, nonZeroVec, fc.double({ min: 0, max: Math.PI, noNaN: true }), (a, u, theta) => {
        const b = qmul(qAxis(u, theta), a);
        expect(Math.abs(xquat.orientationAngle(a, b) - theta)).toBeLessThan(F64 * 10);
        expect(
          Math.abs(
            xquat.orientationAngle(
              a,
              b.map((x) => -x),
            ) - theta,
          ),
        ).toBeLessThan(F64 * 10);
        expect(
          Math.abs(
            xquat.orientationAngle(
              a.map((x) => 3 * x),
              b,
            ) - theta,
          ),
        ).toBeLessThan(F64 * 10);
        const g = gl.quat.getAngle(a, b);
        if (!Number.isNaN(g)) expect(Math.abs(g - theta)).toBeLessThan(GL_GET_ANGLE); // NaN: see next test
      }),
      RUNS,
    );
  });
  it("orientationAngle: accurate for tiny angles and never NaN where gl-matrix's getAngle is; zero → 0", () => {
    const a = gl.quat.normalize(f64(4), [0.1, 0.2, 0.3, 0.4]);
    const b = qmul(qAxis([0, 1, 0], 1e-9), a);
    // b's components carry ~1e-17 rounding, so ~1e-8 relative is the best any formula can do here
    expect(Math.abs(xquat.orientationAngle(a, b) - 1e-9)).toBeLessThan(1e-15);
    expect(Math.abs(gl.quat.getAngle(a, b) - 1e-9)).toBeGreaterThan(1e-10); // acos(2d² − 1) loses it
    const c = [0.6, 0.8, 0, 1e-17].map((x) => x * (1 + 2 ** -52)); // a·a slightly above 1
    expect(Number.isNaN(gl.quat.getAngle(c, c))).toBe(true);
    expect(xquat.orientationAngle(c, c)).toBe(0);
    expect(xquat.orientationAngle([0, 0, 0, 0], a)).toBe(0);
  });
});

describe("quaternion from vector a to vector b (ṽ = a×b, s̃ = a·b + |a||b|)", () => {
  /** The lecture's formula literally, on the raw (non-unit) vectors. */
  function lecture(a: readonly number[], b: readonly number[]): number[] {
    const v = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + Math.hypot(...a) * Math.hypot(...b);
    const n = Math.hypot(s, ...v);
    return [v[0] / n, v[1] / n, v[2] / n, s / n];
  }
  function rotate(q: ArrayLike<number>, v: readonly number[]): number[] {
    return Array.from(gl.vec3.transformQuat(f64(3), v, q as gl.ReadonlyQuat));
  }
  it("takes a/|a| to b/|b| by the shortest rotation, equals the lecture's formula and, for unit vectors, gl-matrix's rotationTo", () => {
    fc.assert(
      fc.property(nonZeroVec, nonZeroVec, (a, b) => {
        const na = Math.hypot(...a);
        const nb = Math.hypot(...b);
        const ua = a.map((x) => x / na);
        const ub = b.map((x) => x / nb);
        const cos = ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2];
        fc.pre(cos > -0.99);
        const q = xquat.rotationBetween(f64(4), a, b)!;
        expect(Math.hypot(...q)).toBeCloseTo(1, 14);
        expectClose(rotate(q, ua), ub, 1e-10, "a → b");
        expectClose(q, lecture(a, b), 1e-10, "lecture's formula");
        // shortest: the angle is the angle between a and b, the axis ⟂ both
        expect(Math.abs(2 * Math.acos(Math.min(1, q[3])) - Math.acos(Math.min(1, cos)))).toBeLessThan(1e-6);
        if (cos < 0.99) expectClose(q, gl.quat.rotationTo(f64(4), ua, ub), GL_F32_SCRATCH, "rotationTo");
      }),
      RUNS,
    );
  });
  it("antiparallel (and non-unit) vectors: the 180° rotation (u, 0) about a stated axis ⟂ a", () => {
    fc.assert(
      fc.property(nonZeroVec, fc.double({ min: 0.01, max: 100, noNaN: true }), (a, k) => {
        const q = xquat.rotationBetween(
          f64(4),
          a,
          a.map((x) => -k * x),
        )!;
        expect(q[3]).toBe(0);
        expect(Math.hypot(...q)).toBeCloseTo(1, 14);
        expect(Math.abs(q[0] * a[0] + q[1] * a[1] + q[2] * a[2]) / Math.hypot(...a)).toBeLessThan(1e-14);
        const na = Math.hypot(...a);
        expectClose(
          rotate(
            q,
            a.map((x) => x / na),
          ),
          a.map((x) => -x / na),
          1e-14,
          "a → −a",
        );
      }),
      RUNS,
    );
    // the axis: a × (the coordinate axis least aligned with a)
    expectClose(xquat.rotationBetween(f64(4), [1, 0, 0], [-1, 0, 0])!, [0, 0, 1, 0], 0, "x: a × ŷ");
    expectClose(xquat.rotationBetween(f64(4), [0, 2, 0], [0, -3, 0])!, [0, 0, -1, 0], 0, "y: a × x̂");
    expectClose(xquat.rotationBetween(f64(4), [0, 0, 1], [0, 0, -1])!, [0, 1, 0, 0], 0, "z: a × x̂");
  });
  it("near-antiparallel vectors keep full accuracy (gl-matrix's rotationTo snaps within ~1.4e-3 rad)", () => {
    for (const delta of [1e-3, 1e-5, 1e-7, 1e-9]) {
      const a = [1, 0, 0];
      const b = [-Math.cos(delta), Math.sin(delta), 0];
      const q = xquat.rotationBetween(f64(4), a, b)!;
      const err = Math.max(...rotate(q, a).map((x, i) => Math.abs(x - b[i])));
      expect(err, `δ = ${delta}`).toBeLessThan(2e-8);
    }
  });
  it("parallel vectors give the identity; a zero vector gives null", () => {
    expectClose(xquat.rotationBetween(f64(4), [1, 2, 3], [2, 4, 6])!, [0, 0, 0, 1], 1e-15, "parallel");
    expect(xquat.rotationBetween(f64(4), [0, 0, 0], [1, 0, 0])).toBeNull();
    expect(xquat.rotationBetween(f64(4), [1, 0, 0], [0, 0, 0])).toBeNull();
  });
});

describe("nlerp", () => {
  it("is normalize(lerp(a, ±b, t)) bit for bit (sign chosen so that a·b ≥ 0), and unit", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const q = xquat.nlerp(f64(4), a, b, t);
        const bb = gl.quat.dot(a, b) < 0 ? gl.quat.scale(f64(4), b, -1) : Float64Array.from(b);
        const want = gl.quat.normalize(f64(4), gl.quat.lerp(f64(4), a, bb, t));
        expect(Array.from(q)).toEqual(Array.from(want));
        expect(Math.hypot(...q)).toBeCloseTo(1, 14);
      }),
      RUNS,
    );
  });
  it("follows slerp's arc but not its speed; t = 0 and 1 are a and ±b", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const total = xquat.orientationAngle(a, b);
        fc.pre(total > 0.5 && total < 3);
        const q = xquat.nlerp(f64(4), a, b, t);
        // on the great arc: the angles to the ends add up
        expect(xquat.orientationAngle(a, q) + xquat.orientationAngle(q, b)).toBeCloseTo(total, 10);
        const s = gl.quat.slerp(f64(4), a, b, t);
        expect(xquat.orientationAngle(a, s)).toBeCloseTo(t * total, 10);
      }),
      RUNS,
    );
    const a = [0, 0, 0, 1];
    const b = Array.from(gl.quat.setAxisAngle(f64(4), [0, 0, 1], 2.5));
    expect(xquat.orientationAngle(a, xquat.nlerp(f64(4), a, b, 0.25))).toBeLessThan(0.25 * 2.5 - 0.05);
    expectClose(xquat.nlerp(f64(4), a, b, 0), a, 0, "t = 0");
    sameRotation(xquat.nlerp(f64(4), a, b, 1), b, 1e-15, "t = 1");
    sameRotation(
      xquat.nlerp(
        f64(4),
        a,
        b.map((x) => -x),
        1,
      ),
      b,
      1e-15,
      "t = 1, −b",
    );
  });
  it("zero interpolant gives the zero quaternion (as quat.normalize), never NaN; out may alias", () => {
    expect(Array.from(xquat.nlerp(f64(4), [0, 0, 0, 0], [0, 0, 0, 0], 0.5))).toEqual([0, 0, 0, 0]);
    expect(Array.from(xquat.nlerp(f64(4), [0, 0, 0, 1], [0, 0, 0, 0.5], 2))).toEqual([0, 0, 0, 0]);
    const a = Float64Array.from([0.5, 0.5, 0.5, 0.5]);
    const b = [0, 0, 0, 1];
    const want = xquat.nlerp(f64(4), a, b, 0.3);
    expect(Array.from(xquat.nlerp(a, a, b, 0.3))).toEqual(Array.from(want));
  });
});

describe("the lecture's quaternion algebra with gl-matrix's functions (eqs. 33–52)", () => {
  const q4 = fc.tuple(unit, unit, unit, unit);
  const mulq = (x: readonly number[], y: readonly number[]) => Array.from(gl.quat.multiply(f64(4), x, y));
  it("(33), (34): the multiplication table of i, j, k", () => {
    const [one, i, j, k] = [
      [0, 0, 0, 1],
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
    ];
    const neg = (q: number[]) => q.map((x) => -x);
    for (const e of [i, j, k]) expectClose(mulq(e, e), neg(one), 0, "square");
    expectClose(mulq(i, j), k, 0, "ij");
    expectClose(mulq(j, i), neg(k), 0, "ji");
    expectClose(mulq(j, k), i, 0, "jk");
    expectClose(mulq(k, j), neg(i), 0, "kj");
    expectClose(mulq(k, i), j, 0, "ki");
    expectClose(mulq(i, k), neg(j), 0, "ik");
  });
  it("(38), (39), (43), (46): product as eq. 38, associative, not commutative, norm multiplicative, (ab)⁻¹ = b⁻¹a⁻¹", () => {
    fc.assert(
      fc.property(q4, q4, q4, (a, b, c) => {
        expectClose(mulq(a, b), qmul(a, b), F64, "eq. 38");
        expectClose(mulq(mulq(a, b), c), mulq(a, mulq(b, c)), F64, "associative");
        expect(gl.quat.length(mulq(a, b))).toBeCloseTo(gl.quat.length(a) * gl.quat.length(b), 12);
        fc.pre(gl.quat.length(a) > 0.1 && gl.quat.length(b) > 0.1);
        const inv = (q: readonly number[]) => Array.from(gl.quat.invert(f64(4), q));
        expectClose(inv(mulq(a, b)), mulq(inv(b), inv(a)), 1e-9, "(ab)⁻¹");
      }),
      RUNS,
    );
    expect(mulq([1, 0, 0, 0], [0, 1, 0, 0])).not.toEqual(mulq([0, 1, 0, 0], [1, 0, 0, 0]));
  });
  it("(40): rotations about one axis compose by adding angles", () => {
    fc.assert(
      fc.property(nonZeroVec, angle, angle, (u, t1, t2) => {
        expectClose(mulq(qAxis(u, t1), qAxis(u, t2)), qAxis(u, t1 + t2), F64, "angles add");
      }),
      RUNS,
    );
  });
  it("(48)–(50): vec3.transformQuat is q·P·q⁻¹ and s²p + v(p·v) + 2s(v×p) + v×(v×p)", () => {
    fc.assert(
      fc.property(unitQuat, point, (q, p) => {
        const [x, y, z, w] = q;
        const vp = [y * p[2] - z * p[1], z * p[0] - x * p[2], x * p[1] - y * p[0]];
        const vvp = [y * vp[2] - z * vp[1], z * vp[0] - x * vp[2], x * vp[1] - y * vp[0]];
        const pv = p[0] * x + p[1] * y + p[2] * z;
        const eq50 = [0, 1, 2].map((i) => w * w * p[i] + q[i] * pv + 2 * w * vp[i] + vvp[i]);
        const got = Array.from(gl.vec3.transformQuat(f64(3), p, q));
        expectClose(got, eq50, F64, "eq. 50");
        const P = qmul(qmul(q, [p[0], p[1], p[2], 0]), qinv(q));
        expectClose(got, P.slice(0, 3), F64, "eq. 48");
        expect(Math.abs(P[3])).toBeLessThan(F64 * 10); // eq. 49: scalar part 0
      }),
      RUNS,
    );
  });
  it("(51), (52): the matrix of q is the axis–angle matrix and equals Rx⁻¹(α)·Ry⁻¹(β)·Rz(θ)·Ry(β)·Rx(α)", () => {
    fc.assert(
      fc.property(nonZeroVec, angle, (u, theta) => {
        const q = qAxis(u, theta);
        const n = Math.hypot(...u);
        const { rx, ry } = eq16eq21(u[0] / n, u[1] / n, u[2] / n);
        const prod = mul(transpose(rx), transpose(ry), Rz(theta), ry, rx);
        expectClose(cm(eq51(q)), cm(prod), F64, "(51) = product");
        expectClose(gl.mat4.fromQuat(f64(16), q), cm(prod), F64, "mat4.fromQuat");
        expectClose(gl.mat4.fromRotation(f64(16), theta, u)!, cm(prod), F64, "(52): mat4.fromRotation");
      }),
      RUNS,
    );
  });
});

describe("contract: out returned, float32 stored once, all containers, inputs untouched, no silent NaN", () => {
  const p1 = [1, -2, 0.5];
  const p2 = [-3, 4, 2];
  const q = [0.1, 0.7, -0.5, 0.5];
  const calls: [string, (out: Float32Array | Float64Array | number[]) => unknown, number][] = [
    ["mat4.fromRotationAboutLine", (o) => xmat4.fromRotationAboutLine(o, p1, p2, 0.7), 16],
    ["mat4.fromLineToZAxis", (o) => xmat4.fromLineToZAxis(o, p1, p2), 16],
    ["mat4.fromQuatAboutPoint", (o) => xmat4.fromQuatAboutPoint(o, q, p1), 16],
    ["mat4.fromXRotationAboutPoint", (o) => xmat4.fromXRotationAboutPoint(o, p1, 0.7), 16],
    ["mat4.fromYRotationAboutPoint", (o) => xmat4.fromYRotationAboutPoint(o, p1, 0.7), 16],
    ["mat4.fromZRotationAboutPoint", (o) => xmat4.fromZRotationAboutPoint(o, p1, 0.7), 16],
    ["mat4.fromScalingAboutPoint", (o) => xmat4.fromScalingAboutPoint(o, p1, p2), 16],
    ["mat4.fromInverseScalingAboutPoint", (o) => xmat4.fromInverseScalingAboutPoint(o, p1, p2), 16],
    ["mat4.fromReflectionXY", (o) => xmat4.fromReflectionXY(o), 16],
    ["mat4.fromReflectionYZ", (o) => xmat4.fromReflectionYZ(o), 16],
    ["mat4.fromReflectionXZ", (o) => xmat4.fromReflectionXZ(o), 16],
    ["mat4.fromReflectionInPlane", (o) => xmat4.fromReflectionInPlane(o, p1, p2), 16],
    ["mat4.fromReflectionAboutLine", (o) => xmat4.fromReflectionAboutLine(o, p1, p2), 16],
    ["mat4.fromShearX", (o) => xmat4.fromShearX(o, 0.3, -2, 1.5), 16],
    ["mat4.fromShearY", (o) => xmat4.fromShearY(o, 0.3, -2, 1.5), 16],
    ["mat4.fromShearZ", (o) => xmat4.fromShearZ(o, 0.3, -2, 1.5), 16],
    ["mat4.fromHeadingPitchRoll", (o) => xmat4.fromHeadingPitchRoll(o, 0.3, -1, 2), 16],
    [
      "mat4.getHeadingPitchRoll",
      (o) => xmat4.getHeadingPitchRoll(o, xmat4.fromHeadingPitchRoll(f64(16), 0.3, -1, 2)),
      3,
    ],
    ["mat3.fromHeadingPitchRoll", (o) => xmat3.fromHeadingPitchRoll(o, 0.3, -1, 2), 9],
    [
      "mat3.getHeadingPitchRoll",
      (o) => xmat3.getHeadingPitchRoll(o, xmat3.fromHeadingPitchRoll(f64(9), 0.3, -1, 2)),
      3,
    ],
    ["quat.fromRotationAboutLine", (o) => xquat.fromRotationAboutLine(o, p1, p2, 0.7), 4],
    ["quat.fromHeadingPitchRoll", (o) => xquat.fromHeadingPitchRoll(o, 0.3, -1, 2), 4],
    ["quat.getHeadingPitchRoll", (o) => xquat.getHeadingPitchRoll(o, q), 3],
    ["quat.angularDisplacement", (o) => xquat.angularDisplacement(o, q, [0, 0, 0.6, 0.8]), 4],
    ["quat.rotationBetween", (o) => xquat.rotationBetween(o, p1, p2), 4],
    ["quat.nlerp", (o) => xquat.nlerp(o, q, [0, 0, 0.6, 0.8], 0.4), 4],
    // Euler angles: every sequence in test/euler.test.ts
    ["mat4.fromEulerAngles", (o) => xmat4.fromEulerAngles(o, 0.3, -1, 2, "zxz"), 16],
    [
      "mat4.getEulerAngles",
      (o) => xmat4.getEulerAngles(o, xmat4.fromEulerAngles(f64(16), 0.3, -1, 2, "XYZ"), "XYZ"),
      3,
    ],
    ["mat3.fromEulerAngles", (o) => xmat3.fromEulerAngles(o, 0.3, -1, 2, "YXY"), 9],
    ["mat3.getEulerAngles", (o) => xmat3.getEulerAngles(o, xmat3.fromEulerAngles(f64(9), 0.3, -1, 2, "zyx"), "zyx"), 3],
    ["quat.fromEulerAngles", (o) => xquat.fromEulerAngles(o, 0.3, -1, 2, "ZYX"), 4],
    ["quat.getEulerAngles", (o) => xquat.getEulerAngles(o, q, "xzx"), 3],
    // rigid transforms: test/rotations.test.ts
    ["mat4.lookAtWithFallbackUp", (o) => xmat4.lookAtWithFallbackUp(o, p1, p2, [0, 1, 0]), 16],
    ["mat4.targetToWithFallbackUp", (o) => xmat4.targetToWithFallbackUp(o, p1, p2, [0, 1, 0]), 16],
    [
      "mat4.decomposeWithMirror",
      (o) => xmat4.decomposeWithMirror(o, f64(3), f64(3), xmat4.fromScalingAboutPoint(f64(16), p1, [-2, 3, 0.5])),
      4,
    ],
  ];
  it.each(calls)("%s", (_name, call, n) => {
    const o64 = f64(n);
    expect(call(o64)).toBe(o64);
    expectFinite(o64, "float64");
    const o32 = new Float32Array(n);
    expect(call(o32)).toBe(o32);
    for (let i = 0; i < n; i++) expect(o32[i]).toBe(Math.fround(o64[i]));
    const arr = new Array<number>(n).fill(0);
    expect(call(arr)).toBe(arr);
    expect(arr).toEqual(Array.from(o64));
    expect([p1, p2, q]).toEqual([
      [1, -2, 0.5],
      [-3, 4, 2],
      [0.1, 0.7, -0.5, 0.5],
    ]);
  });
  it("every extension is covered by this table", () => {
    const named = new Set(calls.map(([name]) => name));
    const all = [
      ...Object.keys(xmat4).map((k) => `mat4.${k}`),
      ...Object.keys(xmat3).map((k) => `mat3.${k}`),
      ...Object.keys(xquat)
        .filter((k) => k !== "orientationAngle") // returns a number, tested above
        .map((k) => `quat.${k}`),
    ];
    expect(all.filter((k) => !named.has(k))).toEqual([]);
  });
  it("edge cases give null or a finite stated value, never NaN", () => {
    const z = [0, 0, 0];
    const results: unknown[] = [
      xmat4.fromRotationAboutLine(f64(16), z, z, 1),
      xmat4.fromLineToZAxis(f64(16), z, z),
      xmat4.fromReflectionAboutLine(f64(16), z, z),
      xmat4.fromReflectionInPlane(f64(16), z, z),
      xmat4.fromInverseScalingAboutPoint(f64(16), z, z),
      xquat.fromRotationAboutLine(f64(4), z, z, 1),
      xquat.angularDisplacement(f64(4), [0, 0, 0, 0], [0, 0, 0, 1]),
      xquat.rotationBetween(f64(4), z, [1, 0, 0]),
    ];
    for (const r of results) expect(r).toBeNull();
    const finite = [
      xmat4.fromScalingAboutPoint(f64(16), [1, 2, 3], z),
      xmat4.fromRotationAboutLine(f64(16), [0, 0, 0], [3, 0, 0], 1)!, // d = 0
      xmat4.fromLineToZAxis(f64(16), [0, 0, 0], [-3, 0, 0])!,
      xmat3.getHeadingPitchRoll(f64(3), f64(9)),
      xquat.getHeadingPitchRoll(f64(3), [0, 0, 0, 0]),
      xquat.rotationBetween(f64(4), [1, 1, 1], [-1, -1, -1])!,
      xquat.nlerp(f64(4), [0, 0, 0, 0], [0, 0, 0, 0], 0.5),
      [xquat.orientationAngle([0, 0, 0, 0], [0, 0, 0, 0])],
    ];
    for (const [i, r] of finite.entries()) expectFinite(r, `case ${i}`);
  });
});

describe("documentation and names", () => {
  const doc = readFileSync(new URL("../docs/lecture.md", import.meta.url), "utf8");
  const modules = { mat4: xmat4, mat3: xmat3, quat: xquat } as const;
  it("docs/lecture.md names every export of src/extensions/*.ts", async () => {
    for (const [ns, mod] of Object.entries(modules)) {
      for (const name of Object.keys(mod)) expect(doc, `${ns}.${name}`).toContain(`${ns}.${name}`);
    }
    const euler = await import("../src/extensions/euler.js");
    for (const name of Object.keys(euler)) expect(doc, name).toContain(name);
  });
  it("no extension name collides with any gl-matrix 3.4.4 export, in any namespace", () => {
    const glNames = new Set<string>();
    for (const ns of Object.values(gl)) for (const k of Object.keys(ns)) glNames.add(k);
    for (const ns of Object.keys(gl)) glNames.add(ns);
    const mine = Object.values(modules).flatMap((m) => Object.keys(m));
    expect(mine.filter((k) => glNames.has(k))).toEqual([]);
  });
  it("docs/lecture.md maps every equation (1) to (53)", () => {
    const missing: number[] = [];
    for (let n = 1; n <= 53; n++) if (!new RegExp(`^\\| \\(${n}\\) `, "m").test(doc)) missing.push(n);
    expect(missing).toEqual([]);
  });
});
