/**
 * Argument kinds of gl-matrix functions and the fast-check arbitraries that
 * generate them, in three modes: random values, structured values (unit
 * quaternions, rotations, affine and singular matrices, axes, zero), and
 * special values (0, −0, NaN, ±Infinity, 1e±30, subnormals).
 */
import fc from "fast-check";
import { buildBoxes, buildMesh } from "../../src/bvh.js";

export const ARRAY_SIZES = {
  vec2: 2,
  vec3: 3,
  vec4: 4,
  quat: 4,
  quat2: 8,
  mat2: 4,
  mat2d: 6,
  mat3: 9,
  mat4: 16,
} as const;

export type ArrayKind = keyof typeof ARRAY_SIZES;
/** An array the function writes (its `out`, or several outs such as decompose's). */
export type OutKind = `out:${ArrayKind}`;
/**
 * Scalars: `number` any value; `angle` radians; `degrees`; `t` an interpolation
 * parameter; `positive` a length, distance or ratio; `order` an Euler-angle order
 * string (or undefined, for the default).
 */
export type ScalarKind = "number" | "angle" | "degrees" | "t" | "positive" | "order";
export type Kind = ArrayKind | OutKind | ScalarKind;
export type Mode = "random" | "structured" | "special";
export const MODES: readonly Mode[] = ["random", "structured", "special"];

/** One generated argument: an array's float64 values, a number, or a string. */
export type Value = number[] | number | string | undefined;

export function isOut(kind: Kind): kind is OutKind {
  return kind.startsWith("out:");
}

export function arrayKindOf(kind: Kind): ArrayKind | undefined {
  const base = (isOut(kind) ? kind.slice(4) : kind) as ArrayKind;
  return base in ARRAY_SIZES ? base : undefined;
}

/** Values that break naive code: signed zeros, NaN, infinities, huge, tiny, subnormal. */
export const SPECIAL_VALUES: readonly number[] = [
  0,
  -0,
  Number.NaN,
  Number.POSITIVE_INFINITY,
  Number.NEGATIVE_INFINITY,
  1e30,
  -1e30,
  1e-30,
  -1e-30,
  1e-40, // float32 subnormal
  -1e-40,
  5e-324, // float64 subnormal
  1,
  -1,
  Number.MAX_VALUE,
  3.4028234663852886e38, // largest float32
];

const ORDERS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", undefined] as const;

const small = fc.double({ min: -10, max: 10, noNaN: true });
const wide = fc.double({ min: -1e4, max: 1e4, noNaN: true });
const anyFinite = fc.oneof(
  { weight: 4, arbitrary: small },
  { weight: 1, arbitrary: wide },
  { weight: 1, arbitrary: fc.integer({ min: -8, max: 8 }) },
);
const special = fc.oneof({ weight: 3, arbitrary: fc.constantFrom(...SPECIAL_VALUES) }, { weight: 1, arbitrary: small });
const unitInterval = fc.double({ min: -1, max: 1, noNaN: true });

/** A constant array (typed as a plain number[], not a readonly tuple). */
function fixed(values: number[]): fc.Arbitrary<number[]> {
  return fc.constant(values);
}

function vector(n: number, element: fc.Arbitrary<number>): fc.Arbitrary<number[]> {
  return fc.array(element, { minLength: n, maxLength: n });
}

function normalized(v: number[]): number[] {
  const len = Math.sqrt(v.reduce((s, x) => s + x * x, 0));
  return len > 1e-6 ? v.map((x) => x / len) : v.map((_, i) => (i === v.length - 1 ? 1 : 0));
}

/** A unit quaternion [x, y, z, w], uniformly spread over the sphere. */
export const unitQuat: fc.Arbitrary<number[]> = vector(4, unitInterval).map(normalized);

const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
const niceAngle = fc.integer({ min: -8, max: 8 }).map((k) => (k * Math.PI) / 4);

/** Column-major 3×3 rotation from a unit quaternion (same formula as the lecture's eq. 51). */
function rotation3(q: number[]): number[] {
  const [x, y, z, w] = q as [number, number, number, number];
  return [
    1 - 2 * (y * y + z * z),
    2 * (x * y + w * z),
    2 * (x * z - w * y),
    2 * (x * y - w * z),
    1 - 2 * (x * x + z * z),
    2 * (y * z + w * x),
    2 * (x * z + w * y),
    2 * (y * z - w * x),
    1 - 2 * (x * x + y * y),
  ];
}

function mat4FromParts(r: number[], s: number[], t: number[]): number[] {
  const out = new Array<number>(16).fill(0);
  for (let c = 0; c < 3; c++) {
    for (let row = 0; row < 3; row++) out[c * 4 + row] = (r[c * 3 + row] as number) * (s[c] as number);
  }
  out[12] = t[0] as number;
  out[13] = t[1] as number;
  out[14] = t[2] as number;
  out[15] = 1;
  return out;
}

const identity = (n: number): number[] => {
  const out = new Array<number>(n * n).fill(0);
  for (let i = 0; i < n; i++) out[i * n + i] = 1;
  return out;
};

const scaleVec = fc.oneof(
  vector(3, fc.double({ min: 0.1, max: 10, noNaN: true })),
  fc.double({ min: 0.1, max: 10, noNaN: true }).map((s) => [s, s, s]),
  fixed([1, 1, 1]),
  fixed([2, 0, 1]), // a zero scale: singular
  fixed([-1, 1, 1]), // a reflection
);

const unitVector = (n: number) => vector(n, unitInterval).map(normalized);
const axisVector = (n: number) =>
  fc
    .tuple(fc.integer({ min: 0, max: n - 1 }), fc.constantFrom(1, -1))
    .map(([i, s]) => Array.from({ length: n }, (_, j) => (j === i ? s : 0)));

const structuredVector = (n: number) =>
  fc.oneof(
    unitVector(n),
    axisVector(n),
    fc.constant(new Array<number>(n).fill(0)),
    vector(n, fc.integer({ min: -3, max: 3 })),
    vector(n, small),
    unitVector(n).map((v) => v.map((x) => x * 1e-20)),
  );

const structuredQuat = fc.oneof(
  unitQuat,
  fixed([0, 0, 0, 1]),
  fixed([0, 0, 0, -1]),
  axisVector(4),
  fc.tuple(fc.integer({ min: 0, max: 2 }), fc.oneof(angle, niceAngle)).map(([axis, a]) => {
    const q = [0, 0, 0, Math.cos(a / 2)];
    q[axis] = Math.sin(a / 2);
    return q;
  }),
  unitQuat.map((q) => q.map((x) => x * 1.001)), // nearly unit
  vector(4, small), // not unit
);

const structuredMat2 = fc.oneof(
  fc.constant(identity(2)),
  fixed([0, 0, 0, 0]),
  fixed([1, 2, 2, 4]), // singular
  angle.map((a) => [Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a)]),
  vector(2, fc.double({ min: 0.1, max: 10, noNaN: true })).map(([x, y]) => [x as number, 0, 0, y as number]),
  vector(4, small),
);

const structuredMat2d = fc.oneof(
  fixed([1, 0, 0, 1, 0, 0]),
  fixed([1, 2, 2, 4, 5, 6]), // singular linear part
  fc.tuple(angle, vector(2, small), vector(2, fc.double({ min: 0.1, max: 5, noNaN: true }))).map(([a, t, s]) => {
    const [sx, sy] = s as [number, number];
    return [Math.cos(a) * sx, Math.sin(a) * sx, -Math.sin(a) * sy, Math.cos(a) * sy, t[0] as number, t[1] as number];
  }),
  vector(6, small),
);

const structuredMat3 = fc.oneof(
  fc.constant(identity(3)),
  fc.constant(new Array<number>(9).fill(0)),
  unitQuat.map(rotation3),
  fc.tuple(unitQuat, scaleVec).map(([q, s]) => rotation3(q).map((x, i) => x * (s[Math.floor(i / 3)] as number))),
  structuredMat2d.map((m) => [m[0], m[1], 0, m[2], m[3], 0, m[4], m[5], 1] as number[]),
  fixed([1, 2, 3, 2, 4, 6, 0, 1, 1]), // singular
  vector(9, small),
);

const structuredMat4 = fc.oneof(
  fc.constant(identity(4)),
  fc.constant(new Array<number>(16).fill(0)),
  unitQuat.map((q) => mat4FromParts(rotation3(q), [1, 1, 1], [0, 0, 0])),
  fc.tuple(unitQuat, vector(3, small)).map(([q, t]) => mat4FromParts(rotation3(q), [1, 1, 1], t)),
  fc.tuple(unitQuat, scaleVec, vector(3, small)).map(([q, s, t]) => mat4FromParts(rotation3(q), s, t)),
  fc
    .tuple(fc.double({ min: 0.2, max: 2.5, noNaN: true }), fc.double({ min: 0.5, max: 2, noNaN: true }))
    .map(([fovy, aspect]) => {
      const f = 1 / Math.tan(fovy / 2);
      return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, -1.0002, -1, 0, 0, -0.20002, 0];
    }),
  fixed([1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 0, 0, 0, 1, 1]), // singular: column 1 = 2 · column 0
  vector(16, small),
);

const structuredQuat2 = fc.oneof(
  fixed([0, 0, 0, 1, 0, 0, 0, 0]),
  fc.tuple(unitQuat, vector(3, small)).map(([q, t]) => {
    const [x, y, z, w] = q as [number, number, number, number];
    const [tx, ty, tz] = t as [number, number, number];
    // dual part = ½ · (0, t) · q
    return [
      x,
      y,
      z,
      w,
      0.5 * (tx * w + ty * z - tz * y),
      0.5 * (ty * w + tz * x - tx * z),
      0.5 * (tz * w + tx * y - ty * x),
      -0.5 * (tx * x + ty * y + tz * z),
    ];
  }),
  vector(8, small),
);

const STRUCTURED_ARRAYS: Record<ArrayKind, fc.Arbitrary<number[]>> = {
  vec2: structuredVector(2),
  vec3: structuredVector(3),
  vec4: fc.oneof(
    structuredVector(4),
    vector(3, small).map((v) => [...v, 1]),
  ),
  quat: structuredQuat,
  quat2: structuredQuat2,
  mat2: structuredMat2,
  mat2d: structuredMat2d,
  mat3: structuredMat3,
  mat4: structuredMat4,
};

const SCALARS: Record<Exclude<ScalarKind, "order">, Record<Mode, fc.Arbitrary<number>>> = {
  number: {
    random: anyFinite,
    structured: fc.constantFrom(0, 1, -1, 2, 0.5, -0.5, 10),
    special,
  },
  angle: {
    random: angle,
    structured: fc.oneof(niceAngle, fc.constantFrom(1e-8, -1e-8, Math.PI / 2 - 1e-9)),
    special,
  },
  degrees: {
    random: fc.double({ min: -360, max: 360, noNaN: true }),
    structured: fc.integer({ min: -8, max: 8 }).map((k) => k * 45),
    special,
  },
  t: {
    random: fc.oneof(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -0.5, max: 1.5, noNaN: true })),
    structured: fc.constantFrom(0, 0.25, 0.5, 0.75, 1),
    special,
  },
  positive: {
    random: fc.double({ min: 0.01, max: 1000, noNaN: true }),
    structured: fc.constantFrom(0.1, 1, 100, 1000, Number.POSITIVE_INFINITY),
    special,
  },
};

/** The arbitrary for one argument of the given kind, in the given mode. */
export function arbitraryFor(kind: Kind, mode: Mode): fc.Arbitrary<Value> {
  if (kind === "order") return fc.constantFrom(...ORDERS);
  const arrayKind = arrayKindOf(kind);
  if (arrayKind === undefined) return SCALARS[kind as Exclude<ScalarKind, "order">][mode];
  const n = ARRAY_SIZES[arrayKind];
  // An out array starts with arbitrary contents: a function must not depend on them.
  if (isOut(kind)) return vector(n, mode === "special" ? special : small);
  if (mode === "random") return vector(n, anyFinite);
  if (mode === "special") return vector(n, special);
  return STRUCTURED_ARRAYS[arrayKind];
}

/**
 * Arguments for a signature. In structured mode a later input of the same kind
 * as an earlier one is sometimes made equal to it, its negation (antiparallel
 * vectors, the same rotation as −q) or a multiple of it (parallel).
 */
export function argumentsFor(kinds: readonly Kind[], mode: Mode): fc.Arbitrary<Value[]> {
  const base = fc.tuple(...kinds.map((k) => arbitraryFor(k, mode)));
  if (mode !== "structured") return base;
  const relate = fc.array(fc.constantFrom("none", "none", "equal", "negated", "scaled"), {
    minLength: kinds.length,
    maxLength: kinds.length,
  });
  return fc.tuple(base, relate).map(([values, relations]) => {
    const out = values.slice();
    for (let j = 1; j < kinds.length; j++) {
      const kind = kinds[j] as Kind;
      if (isOut(kind) || arrayKindOf(kind) === undefined || relations[j] === "none") continue;
      const i = kinds.findIndex((k, idx) => idx < j && k === kind);
      if (i < 0) continue;
      const src = out[i] as number[];
      out[j] = relations[j] === "equal" ? src.slice() : src.map((x) => (relations[j] === "negated" ? -x : 2.5 * x));
    }
    return out;
  });
}

/**
 * Valid calls of the exports whose arguments must agree with each other beyond their types
 * (keyframe times strictly increasing, values matching them; a bvh tree built over the positions
 * or boxes it is queried with: the development build's domain checks reject anything else), by
 * `"<module>.<function>"`; each call gets fresh arrays.
 */
export const CONSISTENT_CALLS: Readonly<Record<string, () => unknown[]>> = {
  "animation.sampleVec3": () => [
    new Float32Array(3),
    new Float32Array([0, 0.5, 1]),
    new Float32Array(9).fill(0.5),
    0.25,
    "LINEAR",
  ],
  "animation.sampleQuat": () => [
    new Float32Array(4),
    new Float32Array([0, 0.5, 1]),
    new Float32Array([0, 0, 0, 1, 0, 0.6, 0, 0.8, 0.6, 0, 0, 0.8]),
    0.25,
    "LINEAR",
  ],
  "animation.sampleScalars": () => [
    new Float32Array(2),
    new Float32Array([0, 0.5, 1]),
    new Float32Array(6).fill(0.5),
    2,
    0.25,
    "LINEAR",
  ],
  ...bvhCalls(),
};

/** A tetrahedron and its tree, and six boxes and theirs, for the bvh queries' consistent calls. */
function bvhCalls(): Record<string, () => unknown[]> {
  const mesh = () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const indices = new Uint32Array([0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3]);
    return { positions, indices, tree: buildMesh(positions, indices) };
  };
  const boxes = () => {
    const b = new Float32Array([
      0, 0, 0, 1, 1, 1, 3, 0, 0, 0.5, 0.5, 0.5, 0, 3, 0, 1, 1, 1, 0, 0, 3, 1, 2, 1, 5, 5, 5, 1, 1, 1, -3, 0, 0, 1, 1, 1,
    ]);
    return { b, tree: buildBoxes(b) };
  };
  const planes = () => new Float64Array([1, 0, 0, 4, -1, 0, 0, 4, 0, 1, 0, 4, 0, -1, 0, 4, 0, 0, 1, 4, 0, 0, -1, 4]);
  return {
    "bvh.raycast": () => {
      const m = mesh();
      return [new Float64Array(4), [0.2, 0.2, 2], [0, 0, -1], m.tree, m.positions, m.indices, 10];
    },
    "bvh.raycastAny": () => {
      const m = mesh();
      return [[0.2, 0.2, 2], [0, 0, -1], m.tree, m.positions, m.indices, 10];
    },
    "bvh.raycastMany": () => {
      const m = mesh();
      return [
        new Float64Array(8),
        new Int32Array(2),
        new Float64Array([0.2, 0.2, 2, 5, 5, 5]),
        new Float64Array([0, 0, -1, 1, 0, 0]),
        m.tree,
        m.positions,
        m.indices,
      ];
    },
    "bvh.closestPoint": () => {
      const m = mesh();
      return [new Float64Array(4), [1, 1, 1], m.tree, m.positions, m.indices, 5];
    },
    "bvh.refit": () => {
      const m = mesh();
      return [m.tree, m.positions.map((x) => 2 * x), m.indices];
    },
    "bvh.refitBoxes": () => {
      const x = boxes();
      return [x.tree, x.b.map((v) => v + 1)];
    },
    "bvh.cullBoxes": () => {
      const x = boxes();
      return [new Uint8Array(6), x.tree, x.b, planes()];
    },
    "bvh.raycastBoxes": () => {
      const x = boxes();
      return [new Float64Array(4), [0.5, 0.5, 9], [0, 0, -1], x.tree, x.b];
    },
    "bvh.wgslArrays": () => {
      const m = mesh();
      return [m.tree, m.positions, m.indices];
    },
    "bvh.placeMesh": () => {
      const m = mesh();
      return [m.tree, m.positions, m.indices, { leafTriangles: true }];
    },
    "bvh.placeBoxes": () => {
      const x = boxes();
      return [x.tree, x.b];
    },
  };
}
