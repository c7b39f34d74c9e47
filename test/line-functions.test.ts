/**
 * The lecture's line functions (mat4.fromRotationAboutLine, fromReflectionAboutLine,
 * fromLineToZAxis, quat.fromRotationAboutLine) at every magnitude of p2 − p1, against a
 * 40-digit reference (decimal.js, test/harness/precise.ts) of the same formulas on the exact
 * float inputs: issue 22 found them overflowing above |p2 − p1| ≈ 1.3e154 (u = v/|v| with
 * |v|² = Infinity gave u = 0), although their docs promise any non-zero length.
 */
import fc from "fast-check";
import { afterAll, describe, expect, it } from "vitest";
import * as xmat4 from "../src/extensions/mat4.js";
import * as xquat from "../src/extensions/quat.js";
import { D, type Dec, dec } from "./harness/precise.js";

const f64 = (n: number) => new Float64Array(n);
type Point = readonly [number, number, number];

/**
 * Error bounds in units of ε = 2^-52 (float64 ulps of 1), from the worst seen over the
 * fixed cases and property runs below (numbers in the comments, from LINE_RUNS=3000 and 20000):
 * the 3×3 entries (|entry| ≤ 1) in ulps of 1, a translation in ulps of max|p1_i|, since it
 * is p1 − R·p1 and carries R's rounding times |p1| (its own magnitude can be far smaller).
 */
const LINEAR_EPS = 6; // worst seen: 3.95 (fromReflectionAboutLine's 2a² − 1 near a = ±1)
const TRANSLATION_EPS = 8; // worst seen: 3.54
/** The quaternion's components (|component| ≤ 1), in ulps of 1. */
const QUAT_EPS = 2; // worst seen: 0.69
const RUNS = { numRuns: Number(process.env.LINE_RUNS ?? 300) };

const ZERO = new D(0);
const ONE = new D(1);
const EPS = dec(2 ** -52);
const TINIEST = dec(2 ** -1074);
/** A row-major 3×3 and a translation, at 40 digits. */
interface Affine {
  readonly r: Dec[][];
  readonly t: Dec[];
}

/** u = (p2 − p1)/|p2 − p1| from the exact inputs (eqs. 8–10). */
function direction(p1: Point, p2: Point): [Dec, Dec, Dec] {
  const v = [0, 1, 2].map((i) => dec(p2[i]!).minus(dec(p1[i]!)));
  const len = D.sqrt(v[0]!.pow(2).plus(v[1]!.pow(2)).plus(v[2]!.pow(2)));
  return v.map((x) => x.div(len)) as [Dec, Dec, Dec];
}

/** The affine map with linear part r and translation p1 − r·p1 (T⁻¹·r·T, eq. 53). */
function aboutPoint(r: Dec[][], p1: Point): Affine {
  const p = p1.map(dec);
  const rp = r.map((row) => row.reduce((s, x, j) => s.plus(x.times(p[j]!)), ZERO));
  return { r, t: p.map((x, i) => x.minus(rp[i]!)) };
}

/** Eq. 52: cos θ·I + (1 − cos θ)·uuᵀ + sin θ·[u]×, about the line through p1 (eq. 23). */
function exactRotation(p1: Point, p2: Point, rad: number): Affine {
  const [a, b, c] = direction(p1, p2);
  const s = D.sin(dec(rad));
  const co = D.cos(dec(rad));
  const t = ONE.minus(co);
  const u = [a, b, c];
  const cross = [
    [ZERO, c.neg(), b],
    [c, ZERO, a.neg()],
    [b.neg(), a, ZERO],
  ];
  const r = [0, 1, 2].map((i) =>
    [0, 1, 2].map((j) =>
      u[i]!.times(u[j]!)
        .times(t)
        .plus(i === j ? co : ZERO)
        .plus(cross[i]![j]!.times(s)),
    ),
  );
  return aboutPoint(r, p1);
}

/** The 180° rotation about the line: 2uuᵀ − I. */
function exactReflection(p1: Point, p2: Point): Affine {
  const u = direction(p1, p2);
  const r = [0, 1, 2].map((i) =>
    [0, 1, 2].map((j) =>
      u[i]!.times(u[j]!)
        .times(2)
        .minus(i === j ? ONE : ZERO),
    ),
  );
  return aboutPoint(r, p1);
}

/** Ry(β)·Rx(α)·T (eqs. 11, 16, 21): rows [d, −ab/d, −ac/d], [0, c/d, −b/d], [a, b, c]; Rx = I at d = 0. */
function exactLineToZAxis(p1: Point, p2: Point): Affine {
  const [a, b, c] = direction(p1, p2);
  const d = D.sqrt(b.pow(2).plus(c.pow(2)));
  const r = d.isZero()
    ? [
        [ZERO, ZERO, a.neg()],
        [ZERO, ONE, ZERO],
        [a, ZERO, ZERO],
      ]
    : [
        [d, a.times(b).div(d).neg(), a.times(c).div(d).neg()],
        [ZERO, c.div(d), b.div(d).neg()],
        [a, b, c],
      ];
  const p = p1.map(dec);
  return { r, t: r.map((row) => row.reduce((s, x, j) => s.minus(x.times(p[j]!)), ZERO)) };
}

/** Eq. 40: (sin(θ/2)·u, cos(θ/2)). */
function exactQuat(p1: Point, p2: Point, rad: number): Dec[] {
  const half = dec(rad).div(2);
  const s = D.sin(half);
  return [...direction(p1, p2).map((x) => x.times(s)), D.cos(half)];
}

/**
 * |x − ref| in units of ε·scale (at least the subnormal spacing 2^-1074, the floor of any
 * float result's rounding); 0 for the ±Infinity that belongs where ref rounds beyond
 * float64 (a translation whose exact value exceeds ~1.8e308).
 */
function epsError(x: number, ref: Dec, scale: number): number {
  const rounded = ref.toNumber();
  if (!Number.isFinite(rounded)) return x === rounded ? 0 : Number.POSITIVE_INFINITY;
  if (!Number.isFinite(x)) return Number.POSITIVE_INFINITY;
  return dec(x)
    .minus(ref)
    .abs()
    .div(D.max(dec(scale).times(EPS), TINIEST))
    .toNumber();
}

/** The worst errors of a column-major mat4 against an exact affine map: [3×3, translation]. */
function affineErrors(m: ArrayLike<number>, exact: Affine, p1: Point): [number, number] {
  let linear = 0;
  let translation = 0;
  const scale = Math.max(Math.abs(p1[0]), Math.abs(p1[1]), Math.abs(p1[2]));
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) linear = Math.max(linear, epsError(m[4 * j + i]!, exact.r[i]![j]!, 1));
    const t = m[12 + i]!;
    translation = Math.max(translation, scale === 0 ? (t === 0 ? 0 : Infinity) : epsError(t, exact.t[i]!, scale));
  }
  for (const i of [3, 7, 11]) if (m[i] !== 0) linear = Infinity;
  if (m[15] !== 1) linear = Infinity;
  return [linear, translation];
}

/** The four functions, each with its exact reference and error measure: [worst error, its bound]. */
const lineFunctions = {
  "mat4.fromRotationAboutLine": (p1: Point, p2: Point, rad: number) => {
    const m = xmat4.fromRotationAboutLine(f64(16), p1, p2, rad);
    return m ? affineErrors(m, exactRotation(p1, p2, rad), p1) : null;
  },
  "mat4.fromReflectionAboutLine": (p1: Point, p2: Point) => {
    const m = xmat4.fromReflectionAboutLine(f64(16), p1, p2);
    return m ? affineErrors(m, exactReflection(p1, p2), p1) : null;
  },
  "mat4.fromLineToZAxis": (p1: Point, p2: Point) => {
    const m = xmat4.fromLineToZAxis(f64(16), p1, p2);
    return m ? affineErrors(m, exactLineToZAxis(p1, p2), p1) : null;
  },
  "quat.fromRotationAboutLine": (p1: Point, p2: Point, rad: number) => {
    const q = xquat.fromRotationAboutLine(f64(4), p1, p2, rad);
    if (!q) return null;
    const exact = exactQuat(p1, p2, rad);
    return [Math.max(...exact.map((e, i) => epsError(q[i]!, e, 1))), 0] as [number, number];
  },
} as const;
const NAMES = Object.keys(lineFunctions) as (keyof typeof lineFunctions)[];

/** The worst errors seen per function, [3×3 or quaternion, translation], printed after the run. */
const worstSeen = Object.fromEntries(NAMES.map((n) => [n, [0, 0]])) as Record<(typeof NAMES)[number], number[]>;
afterAll(() => {
  for (const name of NAMES) {
    const [linear, translation] = worstSeen[name];
    console.log(`${name}: worst ${linear!.toFixed(2)} ε (entries), ${translation!.toFixed(2)} ε·max|p1| (translation)`);
  }
});

/** Asserts the errors of every line function at (p1, p2, rad) are within the bounds. */
function expectAccurate(p1: Point, p2: Point, rad: number, what: string): void {
  for (const name of NAMES) {
    const errors = lineFunctions[name](p1, p2, rad);
    expect(errors, `${name} ${what}: null`).not.toBeNull();
    const [linear, translation] = errors!;
    const bound = name.startsWith("quat") ? QUAT_EPS : LINEAR_EPS;
    expect(linear, `${name} ${what}: 3×3 (or quaternion) error in ε`).toBeLessThanOrEqual(bound);
    expect(translation, `${name} ${what}: translation error in ε·max|p1|`).toBeLessThanOrEqual(TRANSLATION_EPS);
    const worst = worstSeen[name];
    worst[0] = Math.max(worst[0]!, linear);
    worst[1] = Math.max(worst[1]!, translation);
  }
}

describe("the line functions at any |p2 − p1| against the 40-digit reference", () => {
  it("the issue's cases: [0,0,0]→[1e200,0,0] and [1e300,0,0]→[−1e300,0,0] give the values that belong", () => {
    const m = xmat4.fromRotationAboutLine(f64(16), [0, 0, 0], [1e200, 0, 0], 1)!;
    // rotation about +x by 1 rad: m[6] = sin 1 (was 0), m[0] = 1 (was cos 1)
    expect(m[6]).toBe(Math.sin(1));
    expect(m[9]).toBe(-Math.sin(1));
    expect(m[0]).toBe(1);
    const r = xmat4.fromReflectionAboutLine(f64(16), [0, 0, 0], [1e200, 0, 0])!;
    expect([r[0], r[5], r[10]]).toEqual([1, -1, -1]); // was [−1, −1, −1]
    const q = xquat.fromRotationAboutLine(f64(4), [0, 0, 0], [1e200, 0, 0], 1)!;
    expect(Array.from(q)).toEqual([Math.sin(0.5), 0, 0, Math.cos(0.5)]); // was [0, 0, 0, cos ½]
    const z = xmat4.fromLineToZAxis(f64(16), [1e300, 0, 0], [-1e300, 0, 0])!;
    expect(z[14]).toBe(1e300); // was −0
    for (const [p1, p2] of [
      [
        [0, 0, 0],
        [1e200, 0, 0],
      ],
      [
        [1e300, 0, 0],
        [-1e300, 0, 0],
      ],
    ] as [Point, Point][]) {
      expectAccurate(p1, p2, 1, `${p1} → ${p2}`);
    }
  });

  it("directions at ±1e200, ±1e300, coordinates 1.7e308 apart (the difference overflows), and at 1, 10, 1e-3", () => {
    const directions: Point[] = [
      [1, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
      [1, 2, 3],
      [-0.3, 0.9, -0.2],
      [1, 1e-160, 1e-160], // b² + c² underflows even at k = 1
    ];
    const offsets: Point[] = [
      [0, 0, 0],
      [1, -2, 0.5],
      [0.7, 0.1, -0.4], // scaled with k: p1 of the same magnitude as p2 − p1
    ];
    for (const k of [1, 10, 1e-3, 1e200, -1e200, 1e300, -1e300]) {
      for (const d of directions) {
        for (const [n, o] of offsets.entries()) {
          const p1 = (n === 2 ? o.map((x) => x * k) : o) as unknown as Point;
          const p2 = [0, 1, 2].map((i) => p1[i]! + d[i]! * k) as unknown as Point;
          for (const rad of [1, -2.5, Math.PI]) expectAccurate(p1, p2, rad, `k = ${k}, d = ${d}, p1 = ${p1}`);
        }
      }
    }
    // p2 − p1 beyond float64: computed from halves
    for (const [p1, p2] of [
      [
        [1.7e308, 0, 0],
        [-1.7e308, 0, 0],
      ],
      [
        [-1e308, 1e308, 5],
        [1e308, -1e308, -5],
      ],
      [
        [1.5e308, -1.2e308, 1e300],
        [-1.5e308, 1.2e308, 1e-300],
      ],
    ] as [Point, Point][]) {
      expectAccurate(p1, p2, 0.4, `${p1} → ${p2}`);
    }
  });

  it("property: random p1, p2 with coordinates from 1e-300 to 1e308 in magnitude, any angle", () => {
    const magnitude = fc.double({ min: -300, max: 308, noNaN: true }).map((e) => 10 ** e);
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    const coordinate = fc.tuple(unit, magnitude).map(([u, m]) => u * m);
    const point = fc.tuple(coordinate, coordinate, coordinate);
    fc.assert(
      fc.property(point, point, fc.double({ min: -7, max: 7, noNaN: true }), (p1, p2, rad) => {
        const v = [0, 1, 2].map((i) => dec(p2[i]).minus(dec(p1[i])));
        fc.pre(v.some((x) => x.abs().gt(1e-5)) && [...p1, ...p2].every(Number.isFinite));
        expectAccurate(p1, p2, rad, `${p1} → ${p2}`);
      }),
      RUNS,
    );
  });

  it("property: a huge direction from a huge or small p1 (|p2 − p1| from 1e100 to 1e308)", () => {
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    const dir = fc.tuple(unit, unit, unit).filter((d) => Math.hypot(...d) > 0.01);
    fc.assert(
      fc.property(
        dir,
        fc.double({ min: 100, max: 307.5, noNaN: true }),
        fc.tuple(unit, unit, unit),
        fc.double({ min: -300, max: 307, noNaN: true }),
        fc.double({ min: -7, max: 7, noNaN: true }),
        (d, e, o, f, rad) => {
          const k = 10 ** e;
          const p1 = o.map((x) => x * 10 ** f) as unknown as Point;
          const p2 = [0, 1, 2].map((i) => p1[i]! + d[i]! * k) as unknown as Point;
          // p1 of 1e307 absorbs a direction of 1e100: keep p2 − p1 above glMatrix.EPSILON
          fc.pre(p2.every(Number.isFinite) && p2.some((x, i) => Math.abs(x - p1[i]!) > 1e-5));
          expectAccurate(p1, p2, rad, `${p1} → ${p2}`);
        },
      ),
      RUNS,
    );
  });
});

describe("the line functions at tiny |p2 − p1|", () => {
  it("below glMatrix.EPSILON, subnormal differences included, every one gives null (no axis)", () => {
    const pairs: [Point, Point][] = [
      [
        [0, 0, 0],
        [5e-324, 0, 0],
      ],
      [
        [1e-310, -2e-310, 0],
        [-1e-310, 3e-310, 5e-324],
      ],
      [
        [1, 2, 3],
        [1, 2, 3 + 4.440892098500626e-16],
      ],
      [
        [0, 0, 0],
        [9e-7, 0, 0],
      ],
    ];
    for (const [p1, p2] of pairs) {
      expect(xmat4.fromRotationAboutLine(f64(16), p1, p2, 1), `${p1} → ${p2}`).toBeNull();
      expect(xmat4.fromReflectionAboutLine(f64(16), p1, p2)).toBeNull();
      expect(xmat4.fromLineToZAxis(f64(16), p1, p2)).toBeNull();
      expect(xquat.fromRotationAboutLine(f64(4), p1, p2, 1)).toBeNull();
    }
    fc.assert(
      fc.property(
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
        fc.double({ min: -323, max: -6.3, noNaN: true }),
        ([u, w], e) => {
          const p1: Point = [u, w, 0];
          const p2: Point = [u + 0.5 * 10 ** e, w, -0.5 * 10 ** e];
          expect(xmat4.fromRotationAboutLine(f64(16), p1, p2, 1)).toBeNull();
          expect(xmat4.fromReflectionAboutLine(f64(16), p1, p2)).toBeNull();
          expect(xmat4.fromLineToZAxis(f64(16), p1, p2)).toBeNull();
          expect(xquat.fromRotationAboutLine(f64(4), p1, p2, 1)).toBeNull();
        },
      ),
      RUNS,
    );
  });

  it("just above glMatrix.EPSILON, and with components far below the length (1e-300 beside 1e-5), they are accurate", () => {
    for (const d of [
      [2e-6, 0, 0],
      [1e-6, -1e-6, 1e-6],
      [1e-5, 1e-300, -1e-300],
      [1e-5, 5e-324, 0],
    ] as Point[]) {
      for (const p1 of [
        [0, 0, 0],
        [0.5, -0.25, 1],
      ] as Point[]) {
        const p2 = [0, 1, 2].map((i) => p1[i]! + d[i]!) as unknown as Point;
        // the difference p2 − p1 of the floats, which is what the functions see, is the axis
        expectAccurate(p1, p2, 0.9, `${p1} + ${d}`);
      }
    }
  });
});

describe("the line functions at any magnitude: containers, aliasing, non-finite input", () => {
  const p1: Point = [3e200, -1e250, 2e300];
  const p2: Point = [-1e300, 1e299, -7e299];
  it("a Float32Array out holds the float64 result rounded once; number[] the float64 result", () => {
    const calls: [string, (o: Float32Array | Float64Array | number[]) => unknown, number][] = [
      ["rotation", (o) => xmat4.fromRotationAboutLine(o, p1, p2, 0.3), 16],
      ["reflection", (o) => xmat4.fromReflectionAboutLine(o, p1, p2), 16],
      ["to z", (o) => xmat4.fromLineToZAxis(o, [0, 1, 2], p2), 16],
      ["quat", (o) => xquat.fromRotationAboutLine(o, p1, p2, 0.3), 4],
    ];
    for (const [name, call, n] of calls) {
      const o64 = f64(n);
      expect(call(o64), name).toBe(o64);
      const o32 = new Float32Array(n);
      expect(call(o32)).toBe(o32);
      // the 3×3 of a huge-magnitude matrix fits a float32; its 1e300 translation does not
      expect(Array.from(o32)).toEqual(Array.from(o64, Math.fround));
      const arr = new Array<number>(n).fill(0);
      expect(call(arr)).toBe(arr);
      expect(arr).toEqual(Array.from(o64));
    }
    expect([p1, p2]).toEqual([
      [3e200, -1e250, 2e300],
      [-1e300, 1e299, -7e299],
    ]);
  });

  it("out may alias p1 or p2 (every input is read before the first write)", () => {
    const cases: [(o: Float64Array, a: Point, b: Point) => unknown, number][] = [
      [(o, a, b) => xmat4.fromRotationAboutLine(o, a, b, 0.3), 16],
      [(o, a, b) => xmat4.fromReflectionAboutLine(o, a, b), 16],
      [(o, a, b) => xmat4.fromLineToZAxis(o, a, b), 16],
      [(o, a, b) => xquat.fromRotationAboutLine(o, a, b, 0.3), 4],
    ];
    for (const [call, n] of cases) {
      const want = f64(n);
      call(want, p1, p2);
      const a = f64(n);
      a.set(p1);
      call(a, a as unknown as Point, p2);
      expect(Array.from(a)).toEqual(Array.from(want));
      const b = f64(n);
      b.set(p2);
      call(b, p1, b as unknown as Point);
      expect(Array.from(b)).toEqual(Array.from(want));
    }
  });

  it("NaN or infinite coordinates give NaN entries, not null and not a finite guess (as before)", () => {
    for (const bad of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
      const p: Point = [1, bad, 0];
      for (const m of [
        xmat4.fromRotationAboutLine(f64(16), [0, 0, 0], p, 1)!,
        xmat4.fromReflectionAboutLine(f64(16), [0, 0, 0], p)!,
        xmat4.fromLineToZAxis(f64(16), p, [0, 0, 0])!,
        xquat.fromRotationAboutLine(f64(4), p, [0, 0, 0], 1)!,
      ]) {
        expect(m).not.toBeNull();
        expect(Array.from(m).some(Number.isNaN), `${bad}`).toBe(true);
      }
    }
  });
});

describe("the line functions keep their bits where |p2 − p1|² is within [2^-900, 2^900]", () => {
  /** The formulas as they were before the rescaling (u = v/√(v·v)), for bit-for-bit comparison. */
  function plainDirection(p1: Point, p2: Point): [number, number, number, number] {
    const a = p2[0] - p1[0];
    const b = p2[1] - p1[1];
    const c = p2[2] - p1[2];
    return [a, b, c, Math.sqrt(a * a + b * b + c * c)];
  }
  it("u = v/|v| and the quaternion's sin(θ/2)/|v|·v are the plain formula bit for bit", () => {
    const coordinate = fc.double({ min: -1e120, max: 1e120, noNaN: true });
    const point = fc.tuple(coordinate, coordinate, coordinate);
    fc.assert(
      fc.property(point, point, fc.double({ min: -7, max: 7, noNaN: true }), (p1, p2, rad) => {
        const [a, b, c, len] = plainDirection(p1, p2);
        fc.pre(len >= 1e-6);
        // the reflection's linear part 2uuᵀ − I and the quaternion are closed forms of u
        const u = [a / len, b / len, c / len];
        const r = xmat4.fromReflectionAboutLine(f64(16), p1, p2)!;
        expect([r[0], r[4], r[8], r[5], r[9], r[10]]).toEqual([
          2 * u[0]! * u[0]! - 1,
          2 * u[0]! * u[1]!,
          2 * u[0]! * u[2]!,
          2 * u[1]! * u[1]! - 1,
          2 * u[1]! * u[2]!,
          2 * u[2]! * u[2]! - 1,
        ]);
        const z = xmat4.fromLineToZAxis(f64(16), p1, p2)!;
        expect([z[2], z[6], z[10]]).toEqual(u); // the row [a, b, c]
        const s = Math.sin(rad * 0.5) / len;
        expect(Array.from(xquat.fromRotationAboutLine(f64(4), p1, p2, rad)!)).toEqual([
          s * a,
          s * b,
          s * c,
          Math.cos(rad * 0.5),
        ]);
        const m = xmat4.fromRotationAboutLine(f64(16), p1, p2, rad)!;
        const t = 1 - Math.cos(rad);
        expect(m[0]).toBe(u[0]! * u[0]! * t + Math.cos(rad));
        expect(m[1]).toBe(u[1]! * u[0]! * t + u[2]! * Math.sin(rad));
      }),
      RUNS,
    );
  });
});
