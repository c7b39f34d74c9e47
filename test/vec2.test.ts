import fc from "fast-check";
import * as gl from "gl-matrix";
import { afterEach, describe, expect, it, vi } from "vitest";
import * as vec2 from "../src/vec2.js";
import { sameBits } from "./harness/bits.js";
import { describeForEach } from "./harness/for-each.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { seeded } from "./harness/seeded.js";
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

const v = "vec2" as const;
const out = "out:vec2" as const;

const signatures: Signatures = {
  create: { args: [] },
  clone: { args: [v] },
  fromValues: { args: ["number", "number"] },
  copy: { args: [out, v] },
  set: { args: [out, "number", "number"] },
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
  cross: { args: ["out:vec2", v, v] },
  lerp: { args: [out, v, v, "t"] },
  transformMat2: { args: [out, v, "mat2"] },
  transformMat2d: { args: [out, v, "mat2d"] },
  transformMat3: { args: [out, v, "mat3"] },
  transformMat4: { args: [out, v, "mat4"] },
  rotate: { args: [out, v, v, "angle"] },
  angle: { args: [v, v] },
  signedAngle: { args: [v, v] },
  zero: { args: [out] },
  str: { args: [v] },
  exactEquals: { args: [v, v] },
  equals: { args: [v, v] },
};

writeSummaryAfterAll("vec2");
describeNamespace("vec2", vec2, gl.vec2, signatures, ["random", "forEach"]);

const glRandom = gl.glMatrix.RANDOM;
const glm = gl.glMatrix as { RANDOM: () => number };

afterEach(() => {
  rng.next = Math.random;
  glm.RANDOM = glRandom;
});

const F32_TOLERANCE = 4 * 2 ** -24;

describe("vec2.random", () => {
  it("matches gl-matrix bit for bit when fed the same random sequence", () => {
    fc.assert(
      fc.property(fc.integer(), fc.option(fc.double({ min: -100, max: 100, noNaN: true })), (seed, scale) => {
        rng.next = seeded(seed);
        glm.RANDOM = seeded(seed);
        for (const make of [() => new Float32Array(2), () => new Float64Array(2), () => [0, 0]]) {
          const ours = make();
          const theirs = make();
          const r = scale === null ? vec2.random(ours) : vec2.random(ours, scale);
          const t = scale === null ? gl.vec2.random(theirs as gl.vec2) : gl.vec2.random(theirs as gl.vec2, scale);
          expect(r).toBe(ours);
          expect(t).toBe(theirs);
          expect(sameBits(ours, theirs), `${Array.from(ours)} vs ${Array.from(theirs)}`).toBe(true);
        }
      }),
    );
  });

  it("matches gl-matrix at the ends of RANDOM's range", () => {
    for (const r of [0, 0.25, 0.5, 0.999999999]) {
      rng.next = () => r;
      glm.RANDOM = () => r;
      expect(sameBits(vec2.random(new Float64Array(2), 2), gl.vec2.random(new Float64Array(2), 2))).toBe(true);
    }
  });

  it("has length |scale|, 1 by default, within float32 rounding", () => {
    rng.next = seeded(1);
    for (const scale of [undefined, 1, 0.5, 3, 1e-3, 1e3, -2, 0]) {
      for (let k = 0; k < 200; k++) {
        const o = scale === undefined ? vec2.random(new Float32Array(2)) : vec2.random(new Float32Array(2), scale);
        const expected = Math.abs(scale ?? 1);
        expect(Math.abs(vec2.length(o) - expected)).toBeLessThanOrEqual(F32_TOLERANCE * expected);
      }
    }
  });

  it("is spread evenly over the circle (component means ≈ 0, mean squares ≈ 1/2)", () => {
    rng.next = seeded(7);
    const n = 20000;
    const sum = [0, 0];
    const sq = [0, 0];
    const o = vec2.create();
    for (let k = 0; k < n; k++) {
      vec2.random(o);
      for (let i = 0; i < 2; i++) {
        sum[i] = (sum[i] as number) + (o[i] as number);
        sq[i] = (sq[i] as number) + (o[i] as number) ** 2;
      }
    }
    for (let i = 0; i < 2; i++) {
      expect(Math.abs((sum[i] as number) / n)).toBeLessThan(0.02);
      expect(Math.abs((sq[i] as number) / n - 1 / 2)).toBeLessThan(0.02);
    }
  });

  it("keeps gl-matrix's arity: scale is optional", () => {
    expect(vec2.random.length).toBe(gl.vec2.random.length);
  });
});

describeForEach("vec2", 2, vec2, gl.vec2);
