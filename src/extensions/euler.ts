/**
 * Internal kernels shared by `mat3`, `mat4` and `quat` (not re-exported): the extraction of
 * eq. 31 from seven entries of E for `getHeadingPitchRoll`, and the Euler angles of every
 * sequence for `fromEulerAngles` / `getEulerAngles` (convention: docs/euler.md).
 * @module
 * @internal
 */
import type { EulerSequence, Out, quat, ReadonlyQuat, vec3 } from "../types.js";

/**
 * `|cot p|` at or below which the extraction applies the gimbal-lock rule of eq. 30: pitch
 * within about 1e-9 rad of ±π/2, which includes `p = ±Math.PI / 2` (whose float64 cosine is
 * 6e-17, not 0). Reporting the lock there changes the rotation of the returned angles by about
 * 2e-9 rad (measured at most 1.8e-9, tested within 5e-9), far below float32 resolution;
 * relative to |e32|, so a uniform scale does not matter.
 */
const GIMBAL_LOCK_COT = 1e-9;

/**
 * Heading, pitch and roll of E = (eij) (eq. 31), written to `out` as `[h, p, r]`, from
 * seven of its entries (row i, column j; e12 and e22 enter through their cofactors).
 * `e32 = −sin p`, `e31/e33 = tan h`, and `r` from `−e12/e22 = tan r`, the latter computed
 * through the cofactors `e21·e33 − e23·e31 = −e12`, `e11·e33 − e13·e31 = e22`, which keep
 * h and r consistent near the lock. At the lock (`cos p ≈ 0`, eq. 30): `h = 0`,
 * `r = atan2(e21, e11)`, `p = ±π/2` (0 if `e32` is 0 too, as for a zero matrix).
 * Invariant under a uniform positive scale of E. Ranges: `h, r ∈ (−π, π]`, `p ∈ [−π/2, π/2]`.
 * @internal
 */
export function headingPitchRollFromEntries<V extends vec3>(
  out: V,
  e11: number,
  e21: number,
  e31: number,
  e32: number,
  e13: number,
  e23: number,
  e33: number,
): Out<V, vec3> {
  const cp = Math.sqrt(e31 * e31 + e33 * e33);
  let h: number;
  let p: number;
  let r: number;
  if (cp <= GIMBAL_LOCK_COT * Math.abs(e32)) {
    h = 0;
    p = e32 < 0 ? Math.PI / 2 : e32 > 0 ? -Math.PI / 2 : 0;
    r = Math.atan2(e21, e11);
  } else {
    h = Math.atan2(e31, e33);
    p = Math.atan2(-e32, cp);
    r = Math.atan2(e21 * e33 - e23 * e31, e11 * e33 - e13 * e31);
  }
  // atan2 gives −π only for a −0 numerator; the lecture's ranges are (−π, π].
  out[0] = h === -Math.PI ? Math.PI : h;
  out[1] = p;
  out[2] = r === -Math.PI ? Math.PI : r;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Euler angles of any of the 24 sequences. Every sequence is handled in its intrinsic form
// R = R_I(a)·R_J(b)·R_K(c): extrinsic "ijk" with angles (a1, a2, a3) is intrinsic "KJI" with
// (a3, a2, a1). With σ = +1 when (I, J, K) is cyclic (xyz, yzx, zxy), −1 otherwise, the basis
// (e_I, e_J, σ·e_K) is right-handed, so every sequence is the xyz (Tait–Bryan) or xyx (proper)
// case written in that basis: entries with exactly one K index change sign by σ, and for
// Tait–Bryan the third angle does too. For proper sequences K is the axis not used.

/** One sequence in intrinsic form. */
interface Sequence {
  /** Axis indices (0 = x, 1 = y, 2 = z) of the first, second and third intrinsic rotation. */
  readonly i: number;
  readonly j: number;
  /** The third axis for Tait–Bryan; the axis not used for proper Euler. */
  readonly k: number;
  /** +1 if (i, j, k) is cyclic, −1 if not. */
  readonly sigma: number;
  /** First and third axes the same. */
  readonly proper: boolean;
  /** Lowercase: the user's angles are (c, b, a) of the intrinsic form. */
  readonly extrinsic: boolean;
}

function sequence(name: string): Sequence {
  const axes = name.toLowerCase();
  const i = AXIS[axes[0] as keyof typeof AXIS];
  const j = AXIS[axes[1] as keyof typeof AXIS];
  const l = AXIS[axes[2] as keyof typeof AXIS];
  const extrinsic = axes === name;
  const first = extrinsic ? l : i;
  const third = extrinsic ? i : l;
  const k = first === third ? 3 - first - j : third;
  return {
    i: first,
    j,
    k,
    sigma: (j - first + 3) % 3 === 1 ? 1 : -1,
    proper: first === third,
    extrinsic,
  };
}
const AXIS = { x: 0, y: 1, z: 2 } as const;
/** The 24 sequences: 6 Tait–Bryan and 6 proper orders, each extrinsic and intrinsic. */
function sequenceTable(): ReadonlyMap<string, Sequence> {
  const orders = "xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz".split(" ");
  return new Map(orders.flatMap((o) => [o, o.toUpperCase()]).map((n) => [n, sequence(n)]));
}
const SEQUENCES = /*@__PURE__*/ sequenceTable();

/** The parsed sequence; a string that is none of the 24 throws (as gl-matrix's fromEuler does). */
function parse(name: EulerSequence): Sequence {
  const s = SEQUENCES.get(name);
  if (s === undefined) {
    throw new RangeError(`Unknown Euler sequence ${String(name)}: 3 axis letters, see docs/euler.md`);
  }
  return s;
}

/**
 * `cos β ≤ GIMBAL_LOCK_COT·|sin β|` (Tait–Bryan) or `sin β ≤ GIMBAL_LOCK_COT·|cos β|` (proper)
 * is the gimbal lock: the middle angle within about 1e-9 rad of its limit, as for
 * getHeadingPitchRoll. Relative, so a uniform scale does not matter.
 */
const EULER_LOCK = GIMBAL_LOCK_COT;

/** −π (which atan2 gives for a −0 numerator, and negation gives from π) as π: ranges are (−π, π]. */
function halfOpen(a: number): number {
  return a === -Math.PI ? Math.PI : a;
}

/**
 * The quaternion of the angles in `s` (Hamilton product q_I(a)·q_J(b)·q_K(c)). Tait–Bryan
 * components are written as gl-matrix's quat.fromEuler writes them, products in x, y, z order,
 * so that its six orders give the same bits.
 */
export function quatFromEulerAngles<T extends quat>(
  out: T,
  a1: number,
  a2: number,
  a3: number,
  name: EulerSequence,
): Out<T, quat> {
  const s = parse(name);
  const a = (s.extrinsic ? a3 : a1) * 0.5;
  const b = a2 * 0.5;
  const c = (s.extrinsic ? a1 : a3) * 0.5;
  const sigma = s.sigma;
  if (s.proper) {
    const sa = Math.sin(a);
    const ca = Math.cos(a);
    const sb = Math.sin(b);
    const cb = Math.cos(b);
    const sc = Math.sin(c);
    const cc = Math.cos(c);
    const qI = ca * cb * sc + sa * cb * cc;
    const qJ = ca * sb * cc + sa * sb * sc;
    const qK = sigma * (sa * sb * cc - ca * sb * sc);
    const w = ca * cb * cc - sa * cb * sc;
    out[s.i] = qI;
    out[s.j] = qJ;
    out[s.k] = qK;
    out[3] = w;
    return out;
  }
  // Half angle about each coordinate axis.
  const hx = s.i === 0 ? a : s.j === 0 ? b : c;
  const hy = s.i === 1 ? a : s.j === 1 ? b : c;
  const hz = s.i === 2 ? a : s.j === 2 ? b : c;
  const sx = Math.sin(hx);
  const cx = Math.cos(hx);
  const sy = Math.sin(hy);
  const cy = Math.cos(hy);
  const sz = Math.sin(hz);
  const cz = Math.cos(hz);
  // The component about axis I and K takes +σ·(second term), J takes −σ, w takes −σ.
  const signX = s.j === 0 ? -sigma : sigma;
  const signY = s.j === 1 ? -sigma : sigma;
  const signZ = s.j === 2 ? -sigma : sigma;
  const x = sx * cy * cz + signX * (cx * sy * sz);
  const y = cx * sy * cz + signY * (sx * cy * sz);
  const z = cx * cy * sz + signZ * (sx * sy * cz);
  const w = cx * cy * cz - sigma * (sx * sy * sz);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/**
 * Writes the rotation matrix of the angles into the 3×3 block of `out` whose entry (row r,
 * column c) is `out[stride·c + r]` (stride 3: mat3, 4: mat4). Other entries are left alone.
 */
export function matrixFromEulerAngles(
  out: { [index: number]: number },
  stride: number,
  a1: number,
  a2: number,
  a3: number,
  name: EulerSequence,
): void {
  const s = parse(name);
  const a = s.extrinsic ? a3 : a1;
  const c = s.extrinsic ? a1 : a3;
  const sigma = s.sigma;
  const sa = Math.sin(a);
  const ca = Math.cos(a);
  const sb = Math.sin(a2);
  const cb = Math.cos(a2);
  const sc = Math.sin(c);
  const cc = Math.cos(c);
  // Entries by position (0, 1, 2 = I, J, K), already in the real basis (σ applied).
  let m00: number;
  let m01: number;
  let m02: number;
  let m10: number;
  let m11: number;
  let m12: number;
  let m20: number;
  let m21: number;
  let m22: number;
  if (s.proper) {
    // R_x(a)·R_y(b)·R_x(c)
    m00 = cb;
    m01 = sb * sc;
    m02 = sigma * (sb * cc);
    m10 = sa * sb;
    m11 = ca * cc - sa * cb * sc;
    m12 = sigma * (-ca * sc - sa * cb * cc);
    m20 = sigma * (-ca * sb);
    m21 = sigma * (sa * cc + ca * cb * sc);
    m22 = -sa * sc + ca * cb * cc;
  } else {
    // R_x(a)·R_y(b)·R_z(σc), then σ on the entries with one K index
    const s3 = sigma * sc;
    m00 = cb * cc;
    m01 = -cb * s3;
    m02 = sigma * sb;
    m10 = ca * s3 + sa * sb * cc;
    m11 = ca * cc - sa * sb * s3;
    m12 = sigma * (-sa * cb);
    m20 = sigma * (sa * s3 - ca * sb * cc);
    m21 = sigma * (sa * cc + ca * sb * s3);
    m22 = ca * cb;
  }
  const I = s.i;
  const J = s.j;
  const K = s.k;
  out[stride * I + I] = m00;
  out[stride * J + I] = m01;
  out[stride * K + I] = m02;
  out[stride * I + J] = m10;
  out[stride * J + J] = m11;
  out[stride * K + J] = m12;
  out[stride * I + K] = m20;
  out[stride * J + K] = m21;
  out[stride * K + K] = m22;
}

/** Writes the angles in the user's order: (a, b, c) intrinsic, (c, b, a) extrinsic. */
function writeAngles<V extends vec3>(out: V, s: Sequence, a: number, b: number, c: number): Out<V, vec3> {
  out[0] = halfOpen(s.extrinsic ? c : a);
  out[1] = b;
  out[2] = halfOpen(s.extrinsic ? a : c);
  return out;
}

/**
 * The angles of the 3×3 block of m (entry (row r, column c) at `m[stride·c + r]`); see
 * getEulerAngles for ranges and the gimbal-lock rule. Of the first and third angle, the third
 * (in the user's order) is read from its own pair of entries and the first from the matrix
 * turned back by the third, so that the angles reproduce m also near the lock, where the third
 * is ill-conditioned; at the lock the third is 0.
 */
export function eulerAnglesFromMatrix<V extends vec3>(
  out: V,
  m: { readonly [index: number]: number },
  stride: number,
  name: EulerSequence,
): Out<V, vec3> {
  const s = parse(name);
  const sigma = s.sigma;
  const I = s.i;
  const J = s.j;
  const K = s.k;
  const m00 = m[stride * I + I];
  const m01 = m[stride * J + I];
  const m02 = sigma * m[stride * K + I];
  const m10 = m[stride * I + J];
  const m11 = m[stride * J + J];
  const m12 = sigma * m[stride * K + J];
  const m20 = sigma * m[stride * I + K];
  const m21 = sigma * m[stride * J + K];
  const m22 = m[stride * K + K];
  let a: number;
  let b: number;
  let c: number;
  if (s.proper) {
    // R_x(a)·R_y(b)·R_x(c): m00 = cb, (m01, m02) = sb·(sc, cc), (m10, −m20) = sb·(sa, ca)
    if (s.extrinsic) {
      const sb = Math.hypot(m10, m20);
      b = Math.atan2(sb, m00);
      if (sb <= EULER_LOCK * Math.abs(m00)) {
        a = 0;
        c = Math.atan2(-m12, m11);
      } else {
        a = Math.atan2(m10, -m20);
        const sa = m10 / sb;
        const ca = -m20 / sb;
        // R_x(−a)·m = R_y(b)·R_x(c), whose row 1 is (0, cc, −sc)
        c = Math.atan2(-(ca * m12 + sa * m22), ca * m11 + sa * m21);
      }
    } else {
      const sb = Math.hypot(m01, m02);
      b = Math.atan2(sb, m00);
      if (sb <= EULER_LOCK * Math.abs(m00)) {
        c = 0;
        a = Math.atan2(m21, m11);
      } else {
        c = Math.atan2(m01, m02);
        const sc = m01 / sb;
        const cc = m02 / sb;
        // m·R_x(−c) = R_x(a)·R_y(b), whose column 1 is (0, ca, sa)
        a = Math.atan2(m21 * cc - m22 * sc, m11 * cc - m12 * sc);
      }
    }
  } else {
    // R_x(a)·R_y(b)·R_z(c'), c' = σc: m02 = sb, (m00, −m01) = cb·(cc', sc'), (m22, −m12) = cb·(ca, sa)
    if (s.extrinsic) {
      const cb = Math.hypot(m12, m22);
      b = Math.atan2(m02, cb);
      if (cb <= EULER_LOCK * Math.abs(m02)) {
        a = 0;
        c = sigma * Math.atan2(m10, m11);
      } else {
        a = Math.atan2(-m12, m22);
        const sa = -m12 / cb;
        const ca = m22 / cb;
        // R_x(−a)·m = R_y(b)·R_z(c'), whose row 1 is (sc', cc', 0)
        c = sigma * Math.atan2(ca * m10 + sa * m20, ca * m11 + sa * m21);
      }
    } else {
      const cb = Math.hypot(m00, m01);
      b = Math.atan2(m02, cb);
      if (cb <= EULER_LOCK * Math.abs(m02)) {
        c = 0;
        a = Math.atan2(m21, m11);
      } else {
        const c3 = Math.atan2(-m01, m00);
        c = sigma * c3;
        const sc = -m01 / cb; // sin c3
        const cc = m00 / cb;
        // m·R_z(−c') = R_x(a)·R_y(b), whose column 1 is (0, ca, sa)
        a = Math.atan2(m20 * sc + m21 * cc, m10 * sc + m11 * cc);
      }
    }
  }
  return writeAngles(out, s, a, b, c);
}

/**
 * The angles of quaternion q, read from q directly (no matrix). In the intrinsic form, a proper
 * sequence has `q = (cb·sin(A+C) e_I + sb·cos(A−C) e_J + σ·sb·sin(A−C) e_K, cb·cos(A+C))`
 * with half angles A, B, C; a Tait–Bryan one becomes proper by `q·(e_J + 1)` (a quarter turn
 * about J, which takes K to ∓I): middle angle `2B − π/2`, third `−σ·c`. Scale-free: atan2 and
 * hypot of sums of q's components, so any non-zero length works.
 */
export function eulerAnglesFromQuat<V extends vec3>(out: V, q: ReadonlyQuat, name: EulerSequence): Out<V, vec3> {
  const s = parse(name);
  const sigma = s.sigma;
  let qI = q[s.i];
  let qJ = q[s.j];
  let qK = q[s.k];
  let w = q[3];
  if (!s.proper) {
    const x = qI - sigma * qK;
    const z = qK + sigma * qI;
    const y = qJ + w;
    w -= qJ;
    qI = x;
    qJ = y;
    qK = z;
  }
  const n1 = Math.hypot(qI, w); // |q|·|cos B|
  const n2 = Math.hypot(qJ, qK); // |q|·sin B
  if (n1 === 0 && n2 === 0) return writeAngles(out, s, 0, 0, 0); // the zero quaternion
  let b = 2 * Math.atan2(n2, n1);
  const sum = Math.atan2(qI, w); // A + C (mod π)
  const diff = Math.atan2(sigma * qK, qJ); // A − C (mod π)
  let a: number;
  let c: number;
  if (n2 <= 0.5 * EULER_LOCK * n1) {
    // b = 0: only a + c is defined
    a = s.extrinsic ? 0 : 2 * sum;
    c = s.extrinsic ? 2 * sum : 0;
  } else if (n1 <= 0.5 * EULER_LOCK * n2) {
    // b = π: only a − c is defined
    a = s.extrinsic ? 0 : 2 * diff;
    c = s.extrinsic ? -2 * diff : 0;
  } else {
    a = sum + diff;
    c = sum - diff;
  }
  a = wrap(a);
  c = wrap(c);
  if (!s.proper) {
    b -= Math.PI / 2;
    if (c !== 0) c = -sigma * c; // keeps the lock's third angle +0
  }
  return writeAngles(out, s, a, b, c);
}

/** An angle in [−2π, 2π] brought into (−π, π]. */
function wrap(a: number): number {
  return a > Math.PI ? a - 2 * Math.PI : a <= -Math.PI ? a + 2 * Math.PI : a;
}
