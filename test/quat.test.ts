import fc from "fast-check";
import * as gl from "gl-matrix";
import { afterEach, describe, expect, it, vi } from "vitest";
import * as interpolation from "../src/extensions/interpolation.js";
import * as quatExtensions from "../src/extensions/quat.js";
import * as quat from "../src/quat.js";
import * as vec4 from "../src/vec4.js";
import { sameBits } from "./harness/bits.js";
import { unitQuat } from "./harness/kinds.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { seeded } from "./harness/seeded.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

// glmx's RANDOM is a read-only ESM binding: route it through a swappable source so
// that random() can be fed the same seeded sequence as gl-matrix's (writable) one.
const rng = vi.hoisted(() => ({ next: Math.random as () => number }));
vi.mock("../src/common.js", async (importOriginal) => {
  const original = await importOriginal<typeof import("../src/common.js")>();
  return {
    ...original,
    get ARRAY_TYPE() {
      return original.ARRAY_TYPE;
    },
    RANDOM: () => rng.next(),
  };
});

const q = "quat" as const;
const out = "out:quat" as const;

/** 3.4.4's getAngle returns NaN exactly when its acos argument `2 (a·b)² − 1` exceeds 1. */
function getAngleDeviates(args: unknown[]): boolean {
  const a = args[0] as ArrayLike<number>;
  const b = args[1] as ArrayLike<number>;
  const d = gl.quat.dot(a as gl.quat, b as gl.quat);
  return 2 * d * d - 1 > 1;
}

/** 3.4.4's getAxisAngle returns NaN exactly when `w` is outside [−1, 1]. */
function getAxisAngleDeviates(args: unknown[]): boolean {
  const w = (args[1] as ArrayLike<number>)[3] as number;
  return w > 1 || w < -1;
}

const signatures: Signatures = {
  create: { args: [] },
  identity: { args: [out] },
  setAxisAngle: { args: [out, "vec3", "angle"] },
  getAxisAngle: { args: ["out:vec3", q], deviatesOn: getAxisAngleDeviates },
  getAngle: { args: [q, q], deviatesOn: getAngleDeviates },
  multiply: { args: [out, q, q] },
  mul: { args: [out, q, q] },
  rotateX: { args: [out, q, "angle"] },
  rotateY: { args: [out, q, "angle"] },
  rotateZ: { args: [out, q, "angle"] },
  calculateW: { args: [out, q] },
  exp: { args: [out, q] },
  ln: { args: [out, q] },
  pow: { args: [out, q, "number"] },
  slerp: { args: [out, q, q, "t"] },
  invert: { args: [out, q] },
  conjugate: { args: [out, q] },
  fromMat3: { args: [out, "mat3"] },
  fromEuler: { args: [out, "degrees", "degrees", "degrees", "order"] },
  str: { args: [q] },
  clone: { args: [q] },
  fromValues: { args: ["number", "number", "number", "number"] },
  copy: { args: [out, q] },
  set: { args: [out, "number", "number", "number", "number"] },
  add: { args: [out, q, q] },
  scale: { args: [out, q, "number"] },
  dot: { args: [q, q] },
  lerp: { args: [out, q, q, "t"] },
  length: { args: [q] },
  len: { args: [q] },
  squaredLength: { args: [q] },
  sqrLen: { args: [q] },
  normalize: { args: [out, q] },
  exactEquals: { args: [q, q] },
  equals: { args: [q, q] },
  rotationTo: { args: [out, "vec3", "vec3"] },
  sqlerp: { args: [out, q, q, q, q, "t"] },
  setAxes: { args: [out, "vec3", "vec3", "vec3"] },
};

writeSummaryAfterAll("quat");
describeNamespace(
  "quat",
  quat,
  gl.quat,
  signatures,
  ["random"],
  [...Object.keys(quatExtensions), ...Object.keys(interpolation)],
);

const glRandom = gl.glMatrix.RANDOM;
const glm = gl.glMatrix as { RANDOM: () => number };

afterEach(() => {
  rng.next = Math.random;
  glm.RANDOM = glRandom;
});

/** Four float32 roundings of a value near 1. */
const F32_TOLERANCE = 4 * 2 ** -24;

describe("quat: shared with vec4", () => {
  it("re-uses vec4's functions as the same objects, as gl-matrix does", () => {
    const ours: Record<string, unknown> = quat;
    const shared: Record<string, unknown> = vec4;
    for (const name of [
      "clone",
      "fromValues",
      "copy",
      "set",
      "add",
      "scale",
      "dot",
      "lerp",
      "length",
      "squaredLength",
      "normalize",
      "exactEquals",
    ] as const) {
      expect(gl.quat[name], name).toBe(gl.vec4[name]);
      expect(ours[name], name).toBe(shared[name]);
    }
  });
});

describe("quat.random", () => {
  it("uses glMatrix.RANDOM: matches gl-matrix bit for bit when fed the same sequence", () => {
    fc.assert(
      fc.property(fc.integer(), (seed) => {
        rng.next = seeded(seed);
        glm.RANDOM = seeded(seed);
        for (const make of [() => new Float32Array(4), () => new Float64Array(4), () => [0, 0, 0, 0]]) {
          const ours = make();
          const theirs = make();
          expect(quat.random(ours)).toBe(ours);
          gl.quat.random(theirs as gl.quat);
          expect(sameBits(ours, theirs), `${Array.from(ours)} vs ${Array.from(theirs)}`).toBe(true);
        }
      }),
    );
  });

  it("calls RANDOM three times per quaternion", () => {
    let calls = 0;
    rng.next = () => {
      calls++;
      return 0.25;
    };
    quat.random(new Float64Array(4));
    expect(calls).toBe(3);
  });

  it("gives unit quaternions, within float32 rounding", () => {
    rng.next = seeded(3);
    for (let k = 0; k < 1000; k++) {
      const o = quat.random(new Float32Array(4));
      expect(Math.abs(quat.length(o) - 1)).toBeLessThanOrEqual(F32_TOLERANCE);
    }
  });

  it("is uniform on the sphere: each component has mean 0 and mean square 1/4", () => {
    rng.next = seeded(11);
    const n = 20000;
    const sum = [0, 0, 0, 0];
    const sq = [0, 0, 0, 0];
    const o = new Float64Array(4);
    for (let k = 0; k < n; k++) {
      quat.random(o);
      for (let i = 0; i < 4; i++) {
        sum[i] = (sum[i] as number) + (o[i] as number);
        sq[i] = (sq[i] as number) + (o[i] as number) ** 2;
      }
    }
    for (let i = 0; i < 4; i++) {
      expect(Math.abs((sum[i] as number) / n)).toBeLessThan(0.02);
      expect(Math.abs((sq[i] as number) / n - 0.25)).toBeLessThan(0.02);
    }
  });
});

describe("quat.fromEuler", () => {
  it("takes degrees and the default order zyx, like gl-matrix", () => {
    const a = quat.fromEuler(new Float64Array(4), 90, 0, 0);
    expect(Array.from(a)).toEqual(Array.from(gl.quat.fromEuler(new Float64Array(4), 90, 0, 0)));
    expect(a[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(
      sameBits(quat.fromEuler(new Float64Array(4), 10, 20, 30), quat.fromEuler(new Float64Array(4), 10, 20, 30, "zyx")),
    ).toBe(true);
  });

  it('order "abc" is the product qa · qb · qc of the single-axis rotations', () => {
    const orders = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"] as const;
    const deg = fc.double({ min: -360, max: 360, noNaN: true });
    fc.assert(
      fc.property(deg, deg, deg, fc.constantFrom(...orders), (x, y, z, order) => {
        const toRad = Math.PI / 180;
        const single = {
          x: quat.setAxisAngle(new Float64Array(4), [1, 0, 0], x * toRad),
          y: quat.setAxisAngle(new Float64Array(4), [0, 1, 0], y * toRad),
          z: quat.setAxisAngle(new Float64Array(4), [0, 0, 1], z * toRad),
        };
        const [p, r, s] = [...order].map((c) => single[c as "x" | "y" | "z"]) as [
          Float64Array,
          Float64Array,
          Float64Array,
        ];
        const expected = quat.multiply(new Float64Array(4), quat.multiply(new Float64Array(4), p, r), s);
        const ours = quat.fromEuler(new Float64Array(4), x, y, z, order);
        for (let i = 0; i < 4; i++) expect(Math.abs((ours[i] as number) - (expected[i] as number))).toBeLessThan(1e-12);
      }),
    );
  });

  it("throws gl-matrix's Error for an unknown order", () => {
    let ours: unknown;
    let theirs: unknown;
    try {
      quat.fromEuler(new Float32Array(4), 1, 2, 3, "abc" as "xyz");
    } catch (e) {
      ours = e;
    }
    try {
      gl.quat.fromEuler(new Float32Array(4), 1, 2, 3, "abc" as "xyz");
    } catch (e) {
      theirs = e;
    }
    expect(ours).toBeInstanceOf(Error);
    expect(String(ours)).toBe(String(theirs));
    expect(String(ours)).toBe("Error: Unknown angle order abc");
  });
});

describe("quat.getAngle: deviation (upstream PR #499)", () => {
  it("gives 0 for getAngle(q, q) where 3.4.4 gives NaN", () => {
    const a = quat.setAxisAngle(quat.create(), [0, 0, 1], 0.7);
    expect(Number.isNaN(gl.quat.getAngle(a, a))).toBe(true);
    expect(quat.getAngle(a, a)).toBe(0);
    expect(getAngleDeviates([a, a])).toBe(true);
  });

  it("gives 0 for unit quaternions a nanoradian apart where 3.4.4 gives NaN, and is unchanged elsewhere", () => {
    let deviations = 0;
    fc.assert(
      fc.property(unitQuat, fc.double({ min: -1e-9, max: 1e-9, noNaN: true }), (u, rad) => {
        const a = new Float64Array(u);
        const b = quat.rotateX(new Float64Array(4), a, rad);
        const theirs = gl.quat.getAngle(a, b);
        const ours = quat.getAngle(a, b);
        if (getAngleDeviates([a, b])) {
          deviations++;
          expect(Number.isNaN(theirs)).toBe(true);
          expect(ours).toBe(0);
        } else {
          expect(Object.is(ours, theirs)).toBe(true);
        }
      }),
      { numRuns: 500 },
    );
    expect(deviations).toBeGreaterThan(0);
  });
});

describe("quat.getAxisAngle: deviation (upstream PR #502)", () => {
  it("gives angle 0 and axis x where w rounds above 1 and 3.4.4 gives NaN", () => {
    const w = 1 + 2 ** -52;
    const theirAxis = new Float64Array(3);
    const ourAxis = new Float64Array(3);
    expect(Number.isNaN(gl.quat.getAxisAngle(theirAxis, [0, 0, 0, w]))).toBe(true);
    expect(quat.getAxisAngle(ourAxis, [0, 0, 0, w])).toBe(0);
    expect(Array.from(ourAxis)).toEqual([1, 0, 0]);
    expect(Array.from(theirAxis)).toEqual([1, 0, 0]);
    expect(quat.getAxisAngle(ourAxis, [0, 0, 0, -w])).toBe(2 * Math.PI);
  });

  it("gives 0 for a rotation composed with its own conjugate wherever 3.4.4 gives NaN", () => {
    let deviations = 0;
    fc.assert(
      fc.property(unitQuat, (u) => {
        const a = new Float64Array(u);
        const p = quat.multiply(new Float64Array(4), a, quat.conjugate(new Float64Array(4), a));
        const theirs = gl.quat.getAxisAngle(new Float64Array(3), p);
        const ours = quat.getAxisAngle(new Float64Array(3), p);
        if (getAxisAngleDeviates([undefined, p])) {
          deviations++;
          expect(Number.isNaN(theirs)).toBe(true);
          expect(ours).toBe(0);
        } else {
          expect(Object.is(ours, theirs)).toBe(true);
        }
      }),
      { numRuns: 1000 },
    );
    expect(deviations).toBeGreaterThan(0);
  });
});

describe("quat: where gl-matrix rounds through float32 scratch", () => {
  it("rotationTo of antiparallel float64 vectors matches gl-matrix's float32 axis", () => {
    for (const v of [
      [0.6, 0.8, 0],
      [1, 0, 0],
      [0.1, 0.2, Math.sqrt(0.95)],
      [1, 1e-8, 0],
    ]) {
      const a = new Float64Array(v);
      const b = new Float64Array(v.map((x) => -x));
      const ours = quat.rotationTo(new Float64Array(4), a, b);
      const theirs = gl.quat.rotationTo(new Float64Array(4), a, b);
      expect(sameBits(ours, theirs), `${Array.from(ours)} vs ${Array.from(theirs)}`).toBe(true);
      // a half turn about an axis perpendicular to a
      expect(Math.abs(ours[3] as number)).toBeLessThan(1e-15);
      expect(
        Math.abs((ours[0] as number) * v[0]! + (ours[1] as number) * v[1]! + (ours[2] as number) * v[2]!),
      ).toBeLessThan(1e-6);
    }
  });

  it("sqlerp of float64 inputs keeps gl-matrix's float32 intermediate results", () => {
    fc.assert(
      fc.property(
        unitQuat,
        unitQuat,
        unitQuat,
        unitQuat,
        fc.double({ min: 0, max: 1, noNaN: true }),
        (a, b, c, d, t) => {
          const args = [a, b, c, d].map((x) => new Float64Array(x));
          const ours = quat.sqlerp(new Float64Array(4), args[0]!, args[1]!, args[2]!, args[3]!, t);
          const theirs = gl.quat.sqlerp(new Float64Array(4), args[0]!, args[1]!, args[2]!, args[3]!, t);
          expect(sameBits(ours, theirs)).toBe(true);
        },
      ),
    );
  });
});

describe("quat: properties", () => {
  it("rotationTo takes a to b (within gl-matrix's 1e-6 parallel/antiparallel cut-off near ±b)", () => {
    const unit3 = fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
      )
      .filter(([x, y, z]) => x * x + y * y + z * z > 0.01)
      .map(([x, y, z]) => {
        const l = Math.hypot(x, y, z);
        return [x / l, y / l, z / l];
      });
    fc.assert(
      fc.property(unit3, unit3, (a, b) => {
        const r = quat.rotationTo(new Float64Array(4), a, b);
        const v = gl.vec3.transformQuat(new Float64Array(3), a, r);
        const d = Math.abs(gl.vec3.dot(a, b));
        // past the cut-off gl-matrix snaps to the identity or a half turn: |a ∓ b| ≤ √(2 · 1e-6)
        const tolerance = d > 0.999999 ? 1.5e-3 : 1e-5;
        for (let i = 0; i < 3; i++) expect(Math.abs((v[i] as number) - (b[i] as number))).toBeLessThan(tolerance);
      }),
    );
  });

  it("getAngle(a, b) is the angle of the rotation b · a⁻¹, and 0 for q against itself", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (ua, ub) => {
        const a = new Float64Array(ua);
        const b = new Float64Array(ub);
        const d = quat.multiply(new Float64Array(4), b, quat.conjugate(new Float64Array(4), a));
        const angle = quat.getAxisAngle(new Float64Array(3), d);
        const expected = angle > Math.PI ? 2 * Math.PI - angle : angle;
        expect(Math.abs(quat.getAngle(a, b) - expected)).toBeLessThan(1e-6);
        expect(Number.isNaN(quat.getAngle(a, a))).toBe(false);
        expect(quat.getAngle(a, a)).toBeLessThan(1e-7);
      }),
    );
  });
});
