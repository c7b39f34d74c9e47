/**
 * The lecture's transforms as playground steps: for each kind, its parameters,
 * its matrix (computed with glmx), the glmx code that computes the same matrix,
 * and the label the lecture would write. Pure: no DOM.
 */
import * as glMatrix from "../../../src/common.js";
import * as mat4 from "../../../src/mat4.js";
import * as quat from "../../../src/quat.js";
import type { EulerSequence, mat4 as Mat4, quat as Quat } from "../../../src/types.js";
import * as vec3 from "../../../src/vec3.js";

export interface ParamSpec {
  key: string;
  label: string;
  min: number;
  max: number;
  step: number;
  def: number;
  /** "°" for angles shown in degrees (converted with glMatrix.toRadian, except quat.fromEuler). */
  unit?: string;
  /** A choice instead of a number: the value is the index. */
  choices?: readonly string[];
}

export interface StepKind {
  id: string;
  title: string;
  /** Where the lecture derives it. */
  eq: string;
  params: readonly ParamSpec[];
  /** The factor as the lecture writes it, e.g. `Rz(30°)`. */
  label(v: readonly number[]): string;
  /** Writes the step's 4×4 matrix into `out`. */
  matrix(out: Mat4, v: readonly number[]): Mat4;
  /** glmx statements that write the same matrix into `S` (bit for bit). */
  code(v: readonly number[]): string[];
  /** The step's rotation as a quaternion, where it is one. */
  quaternion?(out: Quat, v: readonly number[]): Quat;
  /** A warning the step's parameters deserve, if any. */
  warning?(v: readonly number[]): string | null;
}

export interface Step {
  kind: string;
  values: number[];
}

/** A number as JavaScript source that reads back to the same double (keeps −0). */
export function num(n: number): string {
  return Object.is(n, -0) ? "-0" : String(n);
}

/** A number for people: at most `digits` decimals, no trailing zeros. */
export function fmt(n: number, digits = 3): string {
  const s = n.toFixed(digits).replace(/\.?0+$/, "");
  return s === "-0" ? "0" : s;
}

const deg = (a: number) => `${fmt(a, 1)}°`;
const rad = glMatrix.toRadian;
const vecCode = (a: number, b: number, c: number) => `[${num(a)}, ${num(b)}, ${num(c)}]`;

const angle = (key: string, label: string, def: number, min = -180, max = 180): ParamSpec => ({
  key,
  label,
  min,
  max,
  step: 1,
  def,
  unit: "°",
});
const coord = (key: string, label: string, def: number, min = -4, max = 4): ParamSpec => ({
  key,
  label,
  min,
  max,
  step: 0.1,
  def,
});

function axisRotation(id: "Rx" | "Ry" | "Rz"): StepKind {
  const fn = { Rx: "fromXRotation", Ry: "fromYRotation", Rz: "fromZRotation" } as const;
  const from = { Rx: mat4.fromXRotation, Ry: mat4.fromYRotation, Rz: mat4.fromZRotation }[id];
  const axis = { Rx: [1, 0, 0], Ry: [0, 1, 0], Rz: [0, 0, 1] } as const;
  const name = id[1];
  return {
    id,
    title: `Rotate about ${name}`,
    eq: "eqs. 4–7",
    params: [angle("a", "θ", 30)],
    label: (v) => `R${name}(${deg(v[0])})`,
    matrix: (out, v) => from(out, rad(v[0])),
    code: (v) => [`mat4.${fn[id]}(S, glMatrix.toRadian(${num(v[0])}));`],
    quaternion: (out, v) => quat.setAxisAngle(out, axis[id], rad(v[0])),
  };
}

const p1 = (v: readonly number[]): [number, number, number] => [v[0], v[1], v[2]];
const p2 = (v: readonly number[]): [number, number, number] => [v[3], v[4], v[5]];

/** The axis orders of the "Eu" step: 6 Tait–Bryan, then 6 proper Euler. */
export const EULER_ORDERS = [
  "xyz",
  "xzy",
  "yxz",
  "yzx",
  "zxy",
  "zyx",
  "xyx",
  "xzx",
  "yxy",
  "yzy",
  "zxz",
  "zyz",
] as const;
const EULER_FORMS = ["body axes: intrinsic, uppercase", "world axes: extrinsic, lowercase"] as const;

/** The sequence of an "Eu" step's values: intrinsic (uppercase, docs/euler.md) unless form = 1. */
export function eulerSequence(v: readonly number[]): EulerSequence {
  const order = EULER_ORDERS[v[0]] ?? "xyz";
  return (v[1] === 1 ? order : order.toUpperCase()) as EulerSequence;
}

function isProperOrder(s: string): boolean {
  return s[0]?.toLowerCase() === s[2]?.toLowerCase();
}

/** How far (degrees) an "Eu" step's middle angle is from the gimbal lock: ±90° Tait–Bryan, 0°/180° proper. */
export function eulerLockDistance(v: readonly number[]): number {
  const offset = isProperOrder(eulerSequence(v)) ? 0 : 90;
  const m = ((((v[3] + offset) % 180) + 180) % 180) as number;
  return Math.min(m, 180 - m);
}

export const KINDS: readonly StepKind[] = [
  {
    id: "T",
    title: "Translate",
    eq: "eqs. 1–3",
    params: [coord("tx", "tx", 1.5), coord("ty", "ty", 0), coord("tz", "tz", 0)],
    label: (v) => `T(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})`,
    matrix: (out, v) => mat4.fromTranslation(out, [v[0], v[1], v[2]]),
    code: (v) => [`mat4.fromTranslation(S, ${vecCode(v[0], v[1], v[2])});`],
  },
  axisRotation("Rx"),
  axisRotation("Ry"),
  axisRotation("Rz"),
  {
    id: "Rp",
    title: "Rotate about an axis parallel to x, y or z",
    eq: "T⁻¹·R·T",
    params: [
      { key: "axis", label: "parallel to", min: 0, max: 2, step: 1, def: 1, choices: ["x", "y", "z"] },
      coord("px", "point x", 1.5),
      coord("py", "point y", 0),
      coord("pz", "point z", 0),
      angle("a", "θ", 45),
    ],
    label: (v) => `R${AXES[v[0]]?.name ?? "?"}(${deg(v[4])} about (${fmt(v[1])}, ${fmt(v[2])}, ${fmt(v[3])}))`,
    matrix: (out, v) => (AXES[v[0]] ?? AXES[0]).about(out, [v[1], v[2], v[3]], rad(v[4])),
    code: (v) => [
      `mat4.${(AXES[v[0]] ?? AXES[0]).fn}(S, ${vecCode(v[1], v[2], v[3])}, glMatrix.toRadian(${num(v[4])})); // T⁻¹·R·T`,
    ],
    quaternion: (out, v) => quat.setAxisAngle(out, (AXES[v[0]] ?? AXES[0]).axis, rad(v[4])),
  },
  {
    id: "Ra",
    title: "Rotate about the axis p1→p2",
    eq: "eq. 23",
    params: [
      coord("x1", "p1 x", -1),
      coord("y1", "p1 y", 0),
      coord("z1", "p1 z", 1),
      coord("x2", "p2 x", 1),
      coord("y2", "p2 y", 2),
      coord("z2", "p2 z", 1),
      angle("a", "θ", 60),
    ],
    label: (v) =>
      `R(${deg(v[6])} about (${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])})→(${fmt(v[3])}, ${fmt(v[4])}, ${fmt(v[5])}))`,
    // eq. 23; null (no axis) when p1 = p2, and then the step is the identity.
    matrix: (out, v) => mat4.fromRotationAboutLine(out, p1(v), p2(v), rad(v[6])) ?? mat4.identity(out),
    code: (v) => [
      `mat4.fromRotationAboutLine(S, ${vecCode(v[0], v[1], v[2])}, ${vecCode(v[3], v[4], v[5])}, glMatrix.toRadian(${num(v[6])}))`,
      "  ?? mat4.identity(S); // null when p1 = p2: no axis",
    ],
    quaternion: (out, v) => quat.fromRotationAboutLine(out, p1(v), p2(v), rad(v[6])) ?? quat.identity(out),
    warning: (v) =>
      vec3.distance(p1(v), p2(v)) < glMatrix.EPSILON
        ? "p1 = p2: there is no axis, so fromRotationAboutLine returns null and this step is the identity."
        : null,
  },
  {
    id: "Sf",
    title: "Scale about a fixed point",
    eq: "eq. 27",
    params: [
      coord("sx", "sx", 1.5, -2, 3),
      coord("sy", "sy", 1.5, -2, 3),
      coord("sz", "sz", 1.5, -2, 3),
      coord("xf", "f x", 1),
      coord("yf", "f y", 0),
      coord("zf", "f z", 1),
    ],
    label: (v) => `S(${fmt(v[0])}, ${fmt(v[1])}, ${fmt(v[2])}; f = (${fmt(v[3])}, ${fmt(v[4])}, ${fmt(v[5])}))`,
    // T(f)·S·T(−f): last column ((1−sx)xf, (1−sy)yf, (1−sz)zf).
    matrix: (out, v) => mat4.fromScalingAboutPoint(out, [v[3], v[4], v[5]], [v[0], v[1], v[2]]),
    code: (v) => [`mat4.fromScalingAboutPoint(S, ${vecCode(v[3], v[4], v[5])}, ${vecCode(v[0], v[1], v[2])});`],
    warning: (v) =>
      v[0] === 0 || v[1] === 0 || v[2] === 0 ? "A scale factor is 0: the matrix is singular (no inverse)." : null,
  },
  {
    id: "M",
    title: "Reflect in a plane",
    eq: "reflection",
    params: [{ key: "plane", label: "plane", min: 0, max: 2, step: 1, def: 1, choices: ["xy", "yz", "xz"] }],
    label: (v) => `M${["xy", "yz", "xz"][v[0]] ?? "?"}`,
    matrix: (out, v) => MIRRORS[v[0]]?.fn(out) ?? mat4.fromReflectionXY(out),
    code: (v) => {
      const m = MIRRORS[v[0]] ?? MIRRORS[0];
      return [`mat4.${m.name}(S); // ${m.diag}`];
    },
  },
  {
    id: "Hz",
    title: "Shear along z",
    eq: "shear",
    params: [coord("lx", "λx", 0.5, -2, 2), coord("ly", "λy", 0, -2, 2), coord("zref", "z ref", 0)],
    label: (v) => `Hz(λx ${fmt(v[0])}, λy ${fmt(v[1])}, zref ${fmt(v[2])})`,
    // Rows [[1,0,λx,−λx·zref],[0,1,λy,−λy·zref],[0,0,1,0],[0,0,0,1]].
    matrix: (out, v) => mat4.fromShearZ(out, v[0], v[1], v[2]),
    code: (v) => [
      `mat4.fromShearZ(S, ${num(v[0])}, ${num(v[1])}, ${num(v[2])}); // x += λx (z − zref), y += λy (z − zref)`,
    ],
  },
  {
    id: "E",
    title: "Euler heading, pitch, roll",
    eq: "eqs. 28–31",
    params: [angle("h", "heading h", 30), angle("p", "pitch p", 20, -90, 90), angle("r", "roll r", 10)],
    label: (v) => `E(h ${deg(v[0])}, p ${deg(v[1])}, r ${deg(v[2])})`,
    // Matrix (29); the same rotation as Rz(r)·Rx(−p)·Ry(−h) in the right-handed rotations of eqs. 4–7.
    matrix: (out, v) => mat4.fromHeadingPitchRoll(out, rad(v[0]), rad(v[1]), rad(v[2])),
    code: (v) => [
      `mat4.fromHeadingPitchRoll(S, glMatrix.toRadian(${num(v[0])}), glMatrix.toRadian(${num(v[1])}), glMatrix.toRadian(${num(v[2])}));`,
    ],
    quaternion: (out, v) => quat.fromHeadingPitchRoll(out, rad(v[0]), rad(v[1]), rad(v[2])),
    warning: (v) =>
      Math.abs(v[1]) >= 90
        ? `Gimbal lock (eq. 30): at pitch ${v[1] > 0 ? "+" : "−"}90° heading and roll turn about the same axis; ` +
          `only ${v[1] > 0 ? `r + h = ${deg(v[2] + v[0])}` : `r − h = ${deg(v[2] - v[0])}`} matters: one degree of freedom is lost.`
        : null,
  },
  {
    id: "Eu",
    title: "Euler angles, any of the 12 sequences",
    eq: "eqs. 28–31, every sequence",
    params: [
      { key: "order", label: "axes", min: 0, max: 11, step: 1, def: 5, choices: EULER_ORDERS },
      { key: "form", label: "turning about", min: 0, max: 1, step: 1, def: 0, choices: EULER_FORMS },
      angle("a1", "a1 (first)", 30),
      angle("a2", "a2 (middle)", 20),
      angle("a3", "a3 (third)", 10),
    ],
    label: (v) => `Euler ${eulerSequence(v)}(${deg(v[2])}, ${deg(v[3])}, ${deg(v[4])})`,
    // Intrinsic "ZYX" is Rz(a1)·Ry(a2)·Rx(a3); extrinsic "zyx" is Rx(a3)·Ry(a2)·Rz(a1).
    matrix: (out, v) => mat4.fromEulerAngles(out, rad(v[2]), rad(v[3]), rad(v[4]), eulerSequence(v)),
    code: (v) => [
      `mat4.fromEulerAngles(S, glMatrix.toRadian(${num(v[2])}), glMatrix.toRadian(${num(v[3])}), glMatrix.toRadian(${num(v[4])}), "${eulerSequence(v)}");`,
    ],
    quaternion: (out, v) => quat.fromEulerAngles(out, rad(v[2]), rad(v[3]), rad(v[4]), eulerSequence(v)),
    warning: (v) => {
      if (eulerLockDistance(v) !== 0) return null;
      const s = eulerSequence(v);
      const limit = isProperOrder(s) ? "0° or 180°" : "±90°";
      return (
        `Gimbal lock: with a2 at ${limit} the first axis (${s[0]}) and the third (${s[2]}) line up, so a1 and a3 turn ` +
        "about the same axis and only their sum or difference matters: one degree of freedom is lost. " +
        "Read back, a3 is 0 and a1 carries the whole turn."
      );
    },
  },
  {
    id: "Q",
    title: "Slerp or lerp between two orientations",
    eq: "interpolation",
    params: [
      { key: "mode", label: "method", min: 0, max: 1, step: 1, def: 0, choices: ["slerp", "lerp (normalized)"] },
      { key: "t", label: "t", min: 0, max: 1, step: 0.01, def: 0.3 },
      angle("ax", "q0 x", 0),
      angle("ay", "q0 y", -50),
      angle("az", "q0 z", 0),
      angle("bx", "q1 x", 30),
      angle("by", "q1 y", 120),
      angle("bz", "q1 z", 40),
    ],
    label: (v) => `${v[0] === 1 ? "lerp" : "slerp"}(q0, q1, ${fmt(v[1], 2)})`,
    matrix: (out, v) => mat4.fromQuat(out, interpolate(quat.create(), v[0], v[1], endpoints(v))),
    code: (v) => [
      `quat.fromEuler(q0, ${num(v[2])}, ${num(v[3])}, ${num(v[4])}); // degrees, order zyx`,
      `quat.fromEuler(q1, ${num(v[5])}, ${num(v[6])}, ${num(v[7])});`,
      ...(v[0] === 1 ? [`quat.nlerp(q, q0, q1, ${num(v[1])});`] : [`quat.slerp(q, q0, q1, ${num(v[1])});`]),
      "mat4.fromQuat(S, q);",
    ],
    quaternion: (out, v) => interpolate(out, v[0], v[1], endpoints(v)),
  },
];

const AXES = [
  { name: "x", fn: "fromXRotationAboutPoint", about: mat4.fromXRotationAboutPoint, axis: [1, 0, 0] },
  { name: "y", fn: "fromYRotationAboutPoint", about: mat4.fromYRotationAboutPoint, axis: [0, 1, 0] },
  { name: "z", fn: "fromZRotationAboutPoint", about: mat4.fromZRotationAboutPoint, axis: [0, 0, 1] },
] as const;

const MIRRORS = [
  { name: "fromReflectionXY", fn: mat4.fromReflectionXY, diag: "diag(1, 1, −1, 1)" },
  { name: "fromReflectionYZ", fn: mat4.fromReflectionYZ, diag: "diag(−1, 1, 1, 1)" },
  { name: "fromReflectionXZ", fn: mat4.fromReflectionXZ, diag: "diag(1, −1, 1, 1)" },
] as const;

export const KIND_BY_ID: ReadonlyMap<string, StepKind> = new Map(KINDS.map((k) => [k.id, k]));

/** The two orientations of a slerp step, from gl-matrix's quat.fromEuler (degrees). */
export function endpoints(v: readonly number[], q0: Quat = quat.create(), q1: Quat = quat.create()): [Quat, Quat] {
  quat.fromEuler(q0, v[2], v[3], v[4]);
  quat.fromEuler(q1, v[5], v[6], v[7]);
  return [q0, q1];
}

/** slerp (mode 0) or normalized lerp, nlerp (mode 1), between `q[0]` and `q[1]`. */
export function interpolate(out: Quat, mode: number, t: number, q: readonly [Quat, Quat]): Quat {
  if (mode === 1) return quat.nlerp(out, q[0], q[1], t);
  return quat.slerp(out, q[0], q[1], t);
}

/** M = Sₙ · … · S₂ · S₁: the first step is the rightmost factor, applied first. */
export function compose(steps: readonly Step[], out: Mat4 = mat4.create()): Mat4 {
  const S = mat4.create();
  mat4.identity(out);
  for (const step of steps) {
    const kind = KIND_BY_ID.get(step.kind);
    if (!kind) continue;
    kind.matrix(S, step.values);
    mat4.multiply(out, S, out);
  }
  return out;
}

/** A complete glmx program that computes the same M as {@link compose}. */
export function program(steps: readonly Step[]): string {
  const usesQ = steps.some((s) => s.kind === "Q");
  const lines = [
    'import { glMatrix, mat4, quat } from "glmx";',
    "",
    "const M = mat4.create(); // identity",
    "const S = mat4.create(); // one step",
  ];
  if (usesQ) lines.push("const q0 = quat.create(), q1 = quat.create(), q = quat.create();");
  steps.forEach((step, i) => {
    const kind = KIND_BY_ID.get(step.kind);
    if (!kind) return;
    lines.push("", `// ${i + 1}. ${kind.label(step.values)}`, ...kind.code(step.values));
    lines.push(i === 0 ? "mat4.multiply(M, S, M); // M = S₁" : `mat4.multiply(M, S, M); // M = S${sub(i + 1)} · M`);
  });
  if (!steps.length) lines.push("", "// no steps: M is the identity");
  return lines.join("\n");
}

/** Subscript digits, for S₁₂. */
export function sub(n: number): string {
  return String(n).replace(/\d/g, (d) => "₀₁₂₃₄₅₆₇₈₉"[Number(d)]);
}

/** The product as the lecture writes it: the last step leftmost. */
export function formula(steps: readonly Step[]): string {
  if (!steps.length) return "M = I";
  const factors = steps.map((s) => KIND_BY_ID.get(s.kind)?.label(s.values) ?? "?");
  return `M = ${factors.reverse().join(" · ")}`;
}

/** Default values of a kind. */
export function defaults(kind: StepKind): number[] {
  return kind.params.map((p) => p.def);
}

/** `T:1.5,0,0/Ry:30`: the steps in the URL hash. */
export function encode(steps: readonly Step[]): string {
  return steps.map((s) => `${s.kind}:${s.values.map(num).join(",")}`).join("/");
}

/** Reads {@link encode}'s format; unknown kinds are dropped, missing values take defaults. */
export function decode(text: string): Step[] {
  const steps: Step[] = [];
  for (const part of decodeURIComponent(text.replace(/^#/, "")).split("/")) {
    const [id, list = ""] = part.split(":");
    const kind = KIND_BY_ID.get(id.trim());
    if (!kind) continue;
    const given = list.split(",").map((s) => Number(s));
    const values = kind.params.map((p, i) => {
      const x = given[i];
      if (!Number.isFinite(x) || list === "") return p.def;
      return p.choices ? Math.min(p.choices.length - 1, Math.max(0, Math.round(x))) : x;
    });
    steps.push({ kind: kind.id, values });
  }
  return steps;
}

export interface Preset {
  name: string;
  hash: string;
}

export const PRESETS: readonly Preset[] = [
  { name: "Order matters: translate, then rotate", hash: "T:2,0,0/Ry:90" },
  { name: "Order matters: rotate, then translate", hash: "Ry:90/T:2,0,0" },
  { name: "Rotation about an axis parallel to y, through a point", hash: "Rp:1,1.5,0,0,45" },
  { name: "Rotation about the axis through p1, p2 (eq. 23)", hash: "Ra:-1,0,1,1,2,1,60" },
  { name: "Scaling about a fixed point (eq. 27)", hash: "Sf:1.5,1.5,1.5,1,0,1" },
  { name: "Reflection in the yz plane", hash: "M:1" },
  { name: "Shear along z", hash: "Hz:0.5,0.3,0" },
  { name: "Gimbal lock at pitch 90° (eq. 30)", hash: "E:40,90,20" },
  { name: "Gimbal lock in a proper Euler sequence: ZXZ at a2 = 0°", hash: "Eu:10,0,40,0,30" },
  { name: "Slerp against lerp", hash: "Q:0,0.3,0,-50,0,30,120,40" },
];
