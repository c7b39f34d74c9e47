/**
 * A 40-digit reference for rotations (decimal.js): float64 inputs are taken as exact, every
 * step is carried at 40 significant digits, and only the final comparison with a float64 result
 * rounds. Used to measure the accuracy of Euler angles, rotationBetween and the other lecture
 * extensions against something other than another float64 formula.
 */

import type { Decimal } from "decimal.js";
import decimalModule from "decimal.js";
import { binade, type Precision, ulpExponent } from "./ulp.js";

/** decimal.js at 40 significant digits (float64 has ~16; the reference error is ~1e-40). */
// decimal.js's typings describe its CommonJS build; its ES module's default export is the class.
export const D = (decimalModule as unknown as typeof Decimal).clone({ precision: 40 });
export type Dec = Decimal;

export const PI = D.acos(-1);
const TWO_PI = PI.times(2);
const HALF_PI = PI.div(2);
const ZERO = new D(0);
const ONE = new D(1);

/** A quaternion [x, y, z, w] at 40 digits. */
export type DQuat = [Dec, Dec, Dec, Dec];

/**
 * The exact value of float64 x (to 100 significant digits, from toPrecision, which rounds the
 * exact binary value; `new Decimal(x)` would take x's shortest decimal string instead, up to
 * half an ulp away).
 */
export function dec(x: number): Dec {
  return new D(Number.isFinite(x) ? x.toPrecision(100) : x);
}

/**
 * The error of the float `x` from the reference `ref`, in ulps of `ref` in the given precision
 * (ulp.ts's `ulpExponent` at |ref|'s binade, as exact.ts's `ulpError` takes it): a correctly
 * rounded result is at most 0.5 (to the reference's 40 digits); Infinity for a non-finite `x`.
 */
export function ulpError(x: number, ref: Dec, precision: Precision): number {
  if (!Number.isFinite(x)) return Number.POSITIVE_INFINITY;
  const r = ref.abs();
  let e = binade(r.toNumber());
  if (Number.isFinite(e) && new D(2).pow(e).gt(r)) e--; // |ref| just below 2^e rounded up to it
  return dec(x)
    .minus(ref)
    .abs()
    .div(new D(2).pow(ulpExponent(e, precision)))
    .toNumber();
}

/** The Hamilton product a·b. */
export function qmul(a: DQuat, b: DQuat): DQuat {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw.times(bx).plus(ax.times(bw)).plus(ay.times(bz)).minus(az.times(by)),
    aw.times(by).minus(ax.times(bz)).plus(ay.times(bw)).plus(az.times(bx)),
    aw.times(bz).plus(ax.times(by)).minus(ay.times(bx)).plus(az.times(bw)),
    aw.times(bw).minus(ax.times(bx)).minus(ay.times(by)).minus(az.times(bz)),
  ];
}

/** The rotation by `rad` about coordinate axis `axis` (0, 1, 2). */
export function qaxis(axis: number, rad: Dec): DQuat {
  const h = rad.div(2);
  const q: DQuat = [ZERO, ZERO, ZERO, D.cos(h)];
  q[axis] = D.sin(h);
  return q;
}

const AXIS: Record<string, number> = { x: 0, y: 1, z: 2 };

/**
 * The quaternion of Euler angles in `sequence` by the convention of docs/euler.md, built as
 * the plain product of three axis rotations: uppercase (intrinsic) `q1·q2·q3`, lowercase
 * (extrinsic) `q3·q2·q1`, where qi is the rotation by angle i about letter i.
 */
export function quatFromEuler(angles: readonly number[], sequence: string): DQuat {
  const axes = sequence.toLowerCase();
  const q = [0, 1, 2].map((i) => qaxis(AXIS[axes[i] as string] as number, dec(angles[i] as number)));
  const [q1, q2, q3] = q as [DQuat, DQuat, DQuat];
  return sequence === axes ? qmul(qmul(q3, q2), q1) : qmul(qmul(q1, q2), q3);
}

/** The rotation matrix (row-major rows) of quaternion q, in the homogeneous form `|q|²·R`. */
export function matrixOfQuat(q: DQuat): Dec[][] {
  const [x, y, z, w] = q;
  const xx = x.times(x);
  const yy = y.times(y);
  const zz = z.times(z);
  const ww = w.times(w);
  const two = new D(2);
  return [
    [ww.plus(xx).minus(yy).minus(zz), two.times(x.times(y).minus(w.times(z))), two.times(x.times(z).plus(w.times(y)))],
    [two.times(x.times(y).plus(w.times(z))), ww.minus(xx).plus(yy).minus(zz), two.times(y.times(z).minus(w.times(x)))],
    [two.times(x.times(z).minus(w.times(y))), two.times(y.times(z).plus(w.times(x))), ww.minus(xx).minus(yy).plus(zz)],
  ];
}

/** A float64 column-major 3×3 (stride 3 or 4) as 40-digit rows. */
export function rowsOf(m: ArrayLike<number>, stride: number): Dec[][] {
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => dec(m[stride * c + r] as number)));
}

/**
 * The exact Euler angles (away from the lock) of the rotation with rows R (any uniform
 * positive scale), by the closed forms of the xyz / xyx case in the permuted basis.
 */
export function anglesOfMatrix(R: Dec[][], sequence: string): [Dec, Dec, Dec] {
  const axes = sequence.toLowerCase();
  const extrinsic = axes === sequence;
  const letters = extrinsic ? [...axes].reverse() : [...axes];
  const i = AXIS[letters[0] as string] as number;
  const j = AXIS[letters[1] as string] as number;
  const proper = letters[0] === letters[2];
  const k = proper ? 3 - i - j : (AXIS[letters[2] as string] as number);
  const sigma = (j - i + 3) % 3 === 1 ? 1 : -1;
  const idx = [i, j, k];
  const m = (p: number, q: number) => {
    const v = (R[idx[p] as number] as Dec[])[idx[q] as number] as Dec;
    return (p === 2) !== (q === 2) && sigma < 0 ? v.neg() : v;
  };
  let a: Dec;
  let b: Dec;
  let c: Dec;
  if (proper) {
    b = D.atan2(D.sqrt(m(0, 1).pow(2).plus(m(0, 2).pow(2))), m(0, 0));
    a = D.atan2(m(1, 0), m(2, 0).neg());
    c = D.atan2(m(0, 1), m(0, 2));
  } else {
    b = D.atan2(m(0, 2), D.sqrt(m(0, 0).pow(2).plus(m(0, 1).pow(2))));
    a = D.atan2(m(1, 2).neg(), m(2, 2));
    c = D.atan2(m(0, 1).neg(), m(0, 0)).times(sigma);
  }
  return extrinsic ? [c, b, a] : [a, b, c];
}

/** |x − ref| as an angle difference, modulo 2π, in radians (a float64). */
export function angleError(x: number, ref: Dec): number {
  let d = dec(x).minus(ref).mod(TWO_PI);
  if (d.gt(PI)) d = d.minus(TWO_PI);
  if (d.lt(PI.neg())) d = d.plus(TWO_PI);
  return d.abs().toNumber();
}

/** The angle of the rotation between (unit or not) quaternions a and b: 2·atan2(|vec(b·a*)|, |w|). */
export function rotationError(a: DQuat, b: readonly number[] | DQuat): number {
  const bq = b.map((v) => (typeof v === "number" ? dec(v) : v)) as DQuat;
  const conj: DQuat = [a[0].neg(), a[1].neg(), a[2].neg(), a[3]];
  const d = qmul(bq, conj);
  const v = D.sqrt(d[0].pow(2).plus(d[1].pow(2)).plus(d[2].pow(2)));
  return D.atan2(v, d[3].abs()).times(2).toNumber();
}

/** The unit quaternion of a rotation matrix with rows R (Shepperd's method at 40 digits). */
export function quatOfMatrix(R: Dec[][]): DQuat {
  const r = (i: number, j: number) => (R[i] as Dec[])[j] as Dec;
  const scale = D.cbrt(
    r(0, 0)
      .times(
        r(1, 1)
          .times(r(2, 2))
          .minus(r(1, 2).times(r(2, 1))),
      )
      .minus(
        r(0, 1).times(
          r(1, 0)
            .times(r(2, 2))
            .minus(r(1, 2).times(r(2, 0))),
        ),
      )
      .plus(
        r(0, 2).times(
          r(1, 0)
            .times(r(2, 1))
            .minus(r(1, 1).times(r(2, 0))),
        ),
      ),
  );
  const t = r(0, 0).plus(r(1, 1)).plus(r(2, 2)).div(scale);
  const m = (i: number, j: number) => r(i, j).div(scale);
  const cands = [
    t,
    m(0, 0).minus(m(1, 1)).minus(m(2, 2)),
    m(1, 1).minus(m(0, 0)).minus(m(2, 2)),
    m(2, 2).minus(m(0, 0)).minus(m(1, 1)),
  ];
  let best = 0;
  for (let n = 1; n < 4; n++) if ((cands[n] as Dec).gt(cands[best] as Dec)) best = n;
  const s = D.sqrt((cands[best] as Dec).plus(ONE)).times(2);
  if (best === 0)
    return [m(2, 1).minus(m(1, 2)).div(s), m(0, 2).minus(m(2, 0)).div(s), m(1, 0).minus(m(0, 1)).div(s), s.div(4)];
  if (best === 1)
    return [s.div(4), m(0, 1).plus(m(1, 0)).div(s), m(0, 2).plus(m(2, 0)).div(s), m(2, 1).minus(m(1, 2)).div(s)];
  if (best === 2)
    return [m(0, 1).plus(m(1, 0)).div(s), s.div(4), m(1, 2).plus(m(2, 1)).div(s), m(0, 2).minus(m(2, 0)).div(s)];
  return [m(0, 2).plus(m(2, 0)).div(s), m(1, 2).plus(m(2, 1)).div(s), s.div(4), m(1, 0).minus(m(0, 1)).div(s)];
}

export { HALF_PI };
