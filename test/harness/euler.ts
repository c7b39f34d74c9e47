/** The 24 Euler sequences and an independent float64 construction of their rotations. */
import * as gl from "gl-matrix";
import type { EulerSequence } from "../../src/types.js";

/** The 24 sequences: 6 Tait–Bryan and 6 proper, each extrinsic (lowercase) and intrinsic. */
export const TAIT_BRYAN = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"] as const;
export const PROPER = ["xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] as const;
export const SEQUENCES: readonly EulerSequence[] = [...TAIT_BRYAN, ...PROPER].flatMap((s) => [
  s,
  s.toUpperCase() as EulerSequence,
]);
export const isProper = (s: string): boolean => s[0]?.toLowerCase() === s[2]?.toLowerCase();

const AXES: Record<string, [number, number, number]> = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };

/** Intrinsic (uppercase) q1·q2·q3, extrinsic q3·q2·q1, qi the rotation by angle i about letter i. */
export function productOfAxisRotations(angles: readonly number[], sequence: string): Float64Array {
  const axes = sequence.toLowerCase();
  const q = [0, 1, 2].map((i) =>
    gl.quat.setAxisAngle(new Float64Array(4), AXES[axes[i] as string] as [number, number, number], angles[i] as number),
  );
  const [q1, q2, q3] = q as [Float64Array, Float64Array, Float64Array];
  const out = new Float64Array(4);
  if (sequence === axes) gl.quat.multiply(out, gl.quat.multiply(out, q3, q2), q1);
  else gl.quat.multiply(out, gl.quat.multiply(out, q1, q2), q3);
  return out;
}
