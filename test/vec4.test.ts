import fc from "fast-check";
import * as gl from "gl-matrix";
import { afterEach, describe, expect, it, vi } from "vitest";
import * as vec4 from "../src/vec4.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

// glmx's RANDOM is a read-only ESM binding: route it through a swappable source so
// that random() can be fed the same seeded sequence as gl-matrix's (writable, CJS) one.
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

const v = "vec4" as const;
const out = "out:vec4" as const;

const signatures: Signatures = {
  create: { args: [] },
  clone: { args: [v] },
  fromValues: { args: ["number", "number", "number", "number"] },
  copy: { args: [out, v] },
  set: { args: [out, "number", "number", "number", "number"] },
  add: { args: [out, v, v] },
  subtract: { args: [out, v, v] },
  sub: { args: [out, v, v] },
  multiply: { args: [out, v, v] },
  mul: { args: [out, v, v] },
  divide: { args: [out, v, v] },
  div: { args: [out, v, v] },
  ceil: { args: [out, v] },
  floor: { args: [out, v] },
  min: { args: [out, v, v] },
  max: { args: [out, v, v] },
  round: { args: [out, v] },
  scale: { args: [out, v, "number"] },
  scaleAndAdd: { args: [out, v, v, "number"] },
  distance: { args: [v, v] },
  dist: { args: [v, v] },
  squaredDistance: { args: [v, v] },
  sqrDist: { args: [v, v] },
  length: { args: [v] },
  len: { args: [v] },
  squaredLength: { args: [v] },
  sqrLen: { args: [v] },
  negate: { args: [out, v] },
  inverse: { args: [out, v] },
  normalize: { args: [out, v] },
  dot: { args: [v, v] },
  cross: { args: [out, v, v, v] },
  lerp: { args: [out, v, v, "t"] },
  transformMat4: { args: [out, v, "mat4"] },
  transformQuat: { args: [out, v, "quat"] },
  zero: { args: [out] },
  str: { args: [v] },
  exactEquals: { args: [v, v] },
  equals: { args: [v, v] },
};

writeSummaryAfterAll("vec4");
describeNamespace("vec4", vec4, gl.vec4, signatures, ["random", "forEach"]);

/** mulberry32: a small seeded generator of floats in [0, 1). */
function seeded(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const glRandom = gl.glMatrix.RANDOM;
const glm = gl.glMatrix as { RANDOM: () => number };

afterEach(() => {
  rng.next = Math.random;
  glm.RANDOM = glRandom;
});

const F32_TOLERANCE = 4 * 2 ** -24;

function same(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  return a.length === b.length && Array.from(a).every((x, i) => Object.is(x, b[i]));
}

describe("vec4.random", () => {
  it("matches gl-matrix bit for bit when fed the same random sequence", () => {
    fc.assert(
      fc.property(fc.integer(), fc.option(fc.double({ min: -100, max: 100, noNaN: true })), (seed, scale) => {
        rng.next = seeded(seed);
        glm.RANDOM = seeded(seed);
        for (const make of [() => new Float32Array(4), () => new Float64Array(4), () => [0, 0, 0, 0]]) {
          const ours = make();
          const theirs = make();
          const r = scale === null ? vec4.random(ours) : vec4.random(ours, scale);
          const t = scale === null ? gl.vec4.random(theirs as gl.vec4) : gl.vec4.random(theirs as gl.vec4, scale);
          expect(r).toBe(ours);
          expect(t).toBe(theirs);
          expect(same(ours, theirs), `${Array.from(ours)} vs ${Array.from(theirs)}`).toBe(true);
        }
      }),
    );
  });

  it("matches gl-matrix at the ends of RANDOM's range, including the documented NaN case", () => {
    for (const draws of [
      [0, 0, 0, 0],
      [0, 0.5, 0.25, 0.999999999],
      [0.999999999, 0.999999999, 0.5, 0.75],
      [0.3, 0.7, 0.5, 0.5], // second disk point at the centre: z and w are NaN
    ]) {
      const seq = () => {
        let i = 0;
        return () => draws[i++ % 4] as number;
      };
      rng.next = seq();
      glm.RANDOM = seq();
      const ours = vec4.random(new Float64Array(4), 2);
      expect(same(ours, gl.vec4.random(new Float64Array(4), 2))).toBe(true);
      if (draws[2] === 0.5 && draws[3] === 0.5) {
        expect(Number.isNaN(ours[2]) && Number.isNaN(ours[3])).toBe(true);
      }
    }
  });

  it("has length |scale|, 1 by default, within float32 rounding", () => {
    rng.next = seeded(1);
    for (const scale of [undefined, 1, 0.5, 3, 1e-3, 1e3, -2, 0]) {
      for (let k = 0; k < 200; k++) {
        const o = scale === undefined ? vec4.random(new Float32Array(4)) : vec4.random(new Float32Array(4), scale);
        const expected = Math.abs(scale ?? 1);
        expect(Math.abs(vec4.length(o) - expected)).toBeLessThanOrEqual(F32_TOLERANCE * expected);
      }
    }
  });

  it("has the documented distribution: centred, x uniform in [-1, 1] (mean x² = 1/3)", () => {
    rng.next = seeded(7);
    const n = 20000;
    const sum = [0, 0, 0, 0];
    let sqx = 0;
    const o = vec4.create();
    for (let k = 0; k < n; k++) {
      vec4.random(o);
      for (let i = 0; i < 4; i++) sum[i] = (sum[i] as number) + (o[i] as number);
      sqx += (o[0] as number) ** 2;
    }
    for (let i = 0; i < 4; i++) expect(Math.abs((sum[i] as number) / n)).toBeLessThan(0.02);
    expect(Math.abs(sqx / n - 1 / 3)).toBeLessThan(0.02);
  });

  it("keeps gl-matrix's arity: scale is optional", () => {
    expect(vec4.random.length).toBe(gl.vec4.random.length);
  });
});

type Flat = Float32Array | Float64Array | number[];
type Call = { values: number[]; sameObject: boolean; float32: boolean; arg: unknown };

const containers: Array<[string, (xs: number[]) => Flat]> = [
  ["Float32Array", (xs) => new Float32Array(xs)],
  ["Float64Array", (xs) => new Float64Array(xs)],
  ["Array", (xs) => xs.slice()],
];

const element = fc.oneof(
  { weight: 8, arbitrary: fc.double({ min: -100, max: 100, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, -0, Number.NaN, Number.POSITIVE_INFINITY, 1e-40) },
);

const layout = fc.record({
  data: fc.array(element, { maxLength: 40 }),
  stride: fc.constantFrom(0, 4, 5, 6, 9),
  offset: fc.constantFrom(0, 1, 2, 5, 50),
  count: fc.constantFrom(0, 1, 2, 3, 100),
});

describe("vec4.forEach", () => {
  it("applies transformMat4 with a mat4 argument like gl-matrix", () => {
    const m = fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 16, maxLength: 16 });
    fc.assert(
      fc.property(layout, m, ({ data, stride, offset, count }, mat) => {
        for (const [, make] of containers) {
          const ours = make(data);
          const theirs = make(data);
          expect(vec4.forEach(ours, stride, offset, count, vec4.transformMat4, mat)).toBe(ours);
          expect(gl.vec4.forEach(theirs, stride, offset, count, gl.vec4.transformMat4, mat)).toBe(theirs);
          expect(same(ours, theirs)).toBe(true);
        }
      }),
    );
  });

  it("applies normalize like gl-matrix (no arg)", () => {
    fc.assert(
      fc.property(layout, ({ data, stride, offset, count }) => {
        for (const [, make] of containers) {
          const ours = make(data);
          const theirs = make(data);
          expect(vec4.forEach(ours, stride, offset, count, vec4.normalize)).toBe(ours);
          expect(gl.vec4.forEach(theirs, stride, offset, count, gl.vec4.normalize, undefined)).toBe(theirs);
          expect(same(ours, theirs)).toBe(true);
        }
      }),
    );
  });

  it("calls a user function with the same values, scratch vector and arg as gl-matrix", () => {
    const recorder = (calls: Call[]) => (o: ArrayLike<number>, a: ArrayLike<number>, arg: unknown) => {
      calls.push({ values: Array.from(a), sameObject: o === a, float32: o instanceof Float32Array, arg });
      (o as number[])[1] = (a[0] as number) * 2 + 1;
    };
    const token = { token: true };
    fc.assert(
      fc.property(layout, ({ data, stride, offset, count }) => {
        for (const [, make] of containers) {
          const ourCalls: Call[] = [];
          const theirCalls: Call[] = [];
          const ours = make(data);
          const theirs = make(data);
          vec4.forEach(ours, stride, offset, count, recorder(ourCalls), token);
          gl.vec4.forEach(theirs, stride, offset, count, recorder(theirCalls), token);
          expect(ourCalls.length).toBe(theirCalls.length);
          ourCalls.forEach((c, i) => {
            const t = theirCalls[i] as Call;
            expect(same(c.values, t.values)).toBe(true);
            expect(c.sameObject && t.sameObject && c.float32 && t.float32).toBe(true);
            expect(c.arg).toBe(token);
          });
          expect(same(ours, theirs)).toBe(true);
        }
      }),
    );
  });

  it("treats stride 0 as tightly packed and count 0 as the whole array", () => {
    const a = new Float64Array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]);
    vec4.forEach(a, 0, 0, 0, vec4.scale, 2);
    expect(Array.from(a)).toEqual([2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24]);
    vec4.forEach(a, 0, 4, 1, vec4.negate);
    expect(Array.from(a)).toEqual([2, 4, 6, 8, -10, -12, -14, -16, 18, 20, 22, 24]);
  });

  it("rounds values through a float32 scratch vector, like gl-matrix", () => {
    const a = [0.1, 0.2, 0.3, 0.4];
    vec4.forEach(a, 0, 0, 0, () => {});
    expect(a).toEqual([Math.fround(0.1), Math.fround(0.2), Math.fround(0.3), Math.fround(0.4)]);
  });

  it("keeps gl-matrix's arity", () => {
    expect(vec4.forEach.length).toBe(gl.vec4.forEach.length);
  });
});
