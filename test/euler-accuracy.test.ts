/**
 * Accuracy of the Euler angles against a 40-digit reference (test/harness/precise.ts), per
 * sequence, and agreement with three.js: the figures of docs/euler.md. Prints one table
 * (`npx vitest run test/euler-accuracy.test.ts`; EULER_SAMPLES=n for more samples) and asserts
 * the bounds the doc comments and docs/euler.md state.
 *
 * Columns (errors in units of ε = 2^-52 ≈ 2.2e-16 unless marked rad):
 * - from q / from m: getEulerAngles of a random unit quaternion q (of mat3.fromQuat(q)) against
 *   the exact angles of q, middle angle ≥ 0.1 from its limit; worst angle error.
 * - trip q / trip m: angles → quat (mat3) → angles, middle ≥ 0.1 from its limit; worst angle
 *   error against the input angles.
 * - near: the middle angle 1e-9 to 1e-7 from its limit; the rotation of the returned angles
 *   against the exact rotation of the float64 input quaternion (rotation angle).
 * - lock (rad): the middle angle within 1e-9 of its limit, or exactly ±π/2 / 0 / π; the same
 *   rotation error, in radians; the third angle is checked to be 0.
 * - three q / three m (rad): largest difference from three.js's Euler.setFromQuaternion /
 *   setFromRotationMatrix, middle ≥ 1e-3 from the lock; the extrinsic rows compare with three's
 *   intrinsic order of the reversed letters and reversed angles.
 */
import * as gl from "gl-matrix";
import { Euler, Matrix4, Quaternion } from "three";
import { describe, expect, it } from "vitest";
import * as xmat3 from "../src/extensions/mat3.js";
import * as xquat from "../src/extensions/quat.js";
import type { EulerSequence } from "../src/types.js";
import { isProper, SEQUENCES } from "./harness/euler.js";
import {
  angleError,
  anglesOfMatrix,
  type DQuat,
  dec,
  matrixOfQuat,
  quatFromEuler,
  rotationError,
} from "./harness/precise.js";
import { seeded } from "./harness/seeded.js";

const EPS = 2 ** -52;
const N = Number(process.env.EULER_SAMPLES ?? 60);
const f64 = (n: number) => new Float64Array(n);

/** Bounds asserted below (and stated in docs/euler.md), with the measured worst in the table. */
const BOUND = {
  /** getEulerAngles against the exact angles, middle ≥ 0.1 from the lock (conditioning ≤ 10). */
  fromQuat: 16,
  fromMatrix: 32,
  /** round trip angles → rotation → angles, same band */
  trip: 32,
  /** the rotation reproduced, middle 1e-9 to 1e-7 from the lock */
  near: 8,
  /** the rotation reproduced at the lock, in radians */
  lock: 5e-9,
  /** three.js, middle ≥ 1e-3 from the lock, radians */
  three: 1e-11,
};

function middleDistance(a2: number, s: string): number {
  return isProper(s) ? Math.min(a2, Math.PI - a2) : Math.PI / 2 - Math.abs(a2);
}
function angleDiff(a: number, b: number): number {
  const d = Math.abs(a - b) % (2 * Math.PI);
  return Math.min(d, 2 * Math.PI - d);
}

interface Row {
  sequence: string;
  fromQuat: number;
  fromMatrix: number;
  tripQuat: number;
  tripMatrix: number;
  near: number;
  lock: number;
  threeQuat: number | null;
  threeMatrix: number | null;
}

function measure(s: EulerSequence): Row {
  const rnd = seeded(12345 + SEQUENCES.indexOf(s));
  const angle = () => (rnd() * 2 - 1) * Math.PI;
  const middle = (minDelta: number, maxDelta = Infinity) => {
    const span = Math.min(maxDelta, Math.PI / 2) - minDelta;
    const d = minDelta + rnd() * span;
    const upper = rnd() < 0.5;
    if (isProper(s)) return upper ? Math.PI - d : d;
    return upper ? Math.PI / 2 - d : -Math.PI / 2 + d;
  };
  const row: Row = {
    sequence: s,
    fromQuat: 0,
    fromMatrix: 0,
    tripQuat: 0,
    tripMatrix: 0,
    near: 0,
    lock: 0,
    threeQuat: null,
    threeMatrix: null,
  };
  // exact angles of random unit quaternions
  let n = 0;
  while (n < N) {
    const q = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
    const l = Math.hypot(...q);
    if (l < 0.1) continue;
    for (let i = 0; i < 4; i++) q[i] = (q[i] as number) / l;
    const exact = anglesOfMatrix(matrixOfQuat(q.map(dec) as DQuat), s);
    if (middleDistance(exact[1].toNumber(), s) < 0.1) continue;
    n++;
    const fq = xquat.getEulerAngles(f64(3), q, s);
    const fm = xmat3.getEulerAngles(f64(3), gl.mat3.fromQuat(f64(9), q), s);
    for (let i = 0; i < 3; i++) {
      row.fromQuat = Math.max(row.fromQuat, angleError(fq[i] as number, exact[i]) / EPS);
      row.fromMatrix = Math.max(row.fromMatrix, angleError(fm[i] as number, exact[i]) / EPS);
    }
  }
  // round trips from angles
  for (let t = 0; t < N; t++) {
    const a = [angle(), middle(0.1), angle()] as [number, number, number];
    const q = xquat.fromEulerAngles(f64(4), ...a, s);
    const m = xmat3.fromEulerAngles(f64(9), ...a, s);
    const bq = xquat.getEulerAngles(f64(3), q, s);
    const bm = xmat3.getEulerAngles(f64(3), m, s);
    for (let i = 0; i < 3; i++) {
      row.tripQuat = Math.max(row.tripQuat, angleDiff(bq[i] as number, a[i]) / EPS);
      row.tripMatrix = Math.max(row.tripMatrix, angleDiff(bm[i] as number, a[i]) / EPS);
    }
  }
  // near the lock and at it: the rotation reproduced, from q and from its matrix
  const reproduce = (q: Float64Array, lock: boolean) => {
    const exact = q.map((v) => v) as unknown as number[];
    const Dq = Array.from(exact, dec) as DQuat;
    for (const back of [
      xquat.getEulerAngles(f64(3), q, s),
      xmat3.getEulerAngles(f64(3), gl.mat3.fromQuat(f64(9), q), s),
    ]) {
      const err = rotationError(Dq, quatFromEuler(Array.from(back), s));
      if (lock) {
        expect(back[2], `${s} third angle at the lock`).toBe(0);
        row.lock = Math.max(row.lock, err);
      } else row.near = Math.max(row.near, err / EPS);
    }
  };
  for (let t = 0; t < N; t++) {
    const near = [angle(), middle(1e-9, 1e-7), angle()] as [number, number, number];
    reproduce(xquat.fromEulerAngles(f64(4), ...near, s), false);
    const limit = isProper(s) ? [0, Math.PI][t % 2] : [-Math.PI / 2, Math.PI / 2][t % 2];
    const lockAngle = t % 3 === 0 ? (limit as number) : middle(0, 0.9e-9);
    reproduce(xquat.fromEulerAngles(f64(4), angle(), lockAngle, angle(), s), true);
  }
  // three.js, Tait–Bryan only
  if (!isProper(s)) {
    const intrinsic = s === s.toUpperCase();
    const order = (intrinsic ? s : [...s].reverse().join("").toUpperCase()) as "XYZ";
    row.threeQuat = 0;
    row.threeMatrix = 0;
    for (let t = 0; t < N; t++) {
      const a = [angle(), middle(1e-3), angle()] as [number, number, number];
      const q = xquat.fromEulerAngles(f64(4), ...a, s);
      const m = gl.mat4.fromQuat(f64(16), q);
      const mine = xquat.getEulerAngles(f64(3), q, s);
      const mineM = xmat3.getEulerAngles(f64(3), gl.mat3.fromQuat(f64(9), q), s);
      const byAxis = (e: Euler) => {
        const inOrder = [...order.toLowerCase()].map((l) => e[l as "x" | "y" | "z"]);
        return intrinsic ? inOrder : inOrder.reverse();
      };
      const tq = byAxis(new Euler().setFromQuaternion(new Quaternion(q[0], q[1], q[2], q[3]), order));
      const tm = byAxis(new Euler().setFromRotationMatrix(new Matrix4().fromArray(Array.from(m)), order));
      for (let i = 0; i < 3; i++) {
        row.threeQuat = Math.max(row.threeQuat, angleDiff(mine[i] as number, tq[i] as number));
        row.threeMatrix = Math.max(row.threeMatrix, angleDiff(mineM[i] as number, tm[i] as number));
      }
    }
  }
  return row;
}

describe("Euler angles against a 40-digit reference, per sequence (the table of docs/euler.md)", () => {
  it(`all 24 sequences, ${N} samples per column`, () => {
    const rows = SEQUENCES.map(measure);
    const e = (x: number) => x.toFixed(1).padStart(6);
    const r = (x: number | null) => (x === null ? "—".padStart(8) : x.toExponential(1).padStart(8));
    const lines = [
      "| seq | from q (ε) | from m (ε) | trip q (ε) | trip m (ε) | near (ε) | lock (rad) | three q (rad) | three m (rad) |",
      "| --- | --: | --: | --: | --: | --: | --: | --: | --: |",
      ...rows.map(
        (w) =>
          `| ${w.sequence} | ${e(w.fromQuat)} | ${e(w.fromMatrix)} | ${e(w.tripQuat)} | ${e(w.tripMatrix)} | ${e(w.near)} | ${r(w.lock)} | ${r(w.threeQuat)} | ${r(w.threeMatrix)} |`,
      ),
    ];
    console.log(lines.join("\n"));
    for (const w of rows) {
      expect(w.fromQuat, w.sequence).toBeLessThanOrEqual(BOUND.fromQuat);
      expect(w.fromMatrix, w.sequence).toBeLessThanOrEqual(BOUND.fromMatrix);
      expect(Math.max(w.tripQuat, w.tripMatrix), w.sequence).toBeLessThanOrEqual(BOUND.trip);
      expect(w.near, w.sequence).toBeLessThanOrEqual(BOUND.near);
      expect(w.lock, w.sequence).toBeLessThanOrEqual(BOUND.lock);
      if (w.threeQuat !== null) expect(w.threeQuat, w.sequence).toBeLessThanOrEqual(BOUND.three);
      if (w.threeMatrix !== null) expect(w.threeMatrix, w.sequence).toBeLessThanOrEqual(BOUND.three);
    }
  }, 120_000);
});
