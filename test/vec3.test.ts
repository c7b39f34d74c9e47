import fc from "fast-check";
import * as gl from "gl-matrix";
import { afterEach, describe, expect, it, vi } from "vitest";
import * as projection from "../src/extensions/projection.js";
import * as vec3 from "../src/vec3.js";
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

const v = "vec3" as const;
const out = "out:vec3" as const;

const signatures: Signatures = {
  create: { args: [] },
  clone: { args: [v] },
  fromValues: { args: ["number", "number", "number"] },
  copy: { args: [out, v] },
  set: { args: [out, "number", "number", "number"] },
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
  cross: { args: [out, v, v] },
  lerp: { args: [out, v, v, "t"] },
  slerp: { args: [out, v, v, "t"] },
  hermite: { args: [out, v, v, v, v, "t"] },
  bezier: { args: [out, v, v, v, v, "t"] },
  transformMat4: { args: [out, v, "mat4"] },
  transformMat3: { args: [out, v, "mat3"] },
  transformQuat: { args: [out, v, "quat"] },
  rotateX: { args: [out, v, v, "angle"] },
  rotateY: { args: [out, v, v, "angle"] },
  rotateZ: { args: [out, v, v, "angle"] },
  angle: { args: [v, v] },
  zero: { args: [out] },
  str: { args: [v] },
  exactEquals: { args: [v, v] },
  equals: { args: [v, v] },
};

writeSummaryAfterAll("vec3");
describeNamespace("vec3", vec3, gl.vec3, signatures, ["random", "forEach"], Object.keys(projection));

const glRandom = gl.glMatrix.RANDOM;
const glm = gl.glMatrix as { RANDOM: () => number };

afterEach(() => {
  rng.next = Math.random;
  glm.RANDOM = glRandom;
});

const F32_TOLERANCE = 4 * 2 ** -24;

describe("vec3.random", () => {
  it("matches gl-matrix bit for bit when fed the same random sequence", () => {
    fc.assert(
      fc.property(fc.integer(), fc.option(fc.double({ min: -100, max: 100, noNaN: true })), (seed, scale) => {
        rng.next = seeded(seed);
        glm.RANDOM = seeded(seed);
        for (const make of [() => new Float32Array(3), () => new Float64Array(3), () => [0, 0, 0]]) {
          const ours = make();
          const theirs = make();
          const r = scale === null ? vec3.random(ours) : vec3.random(ours, scale);
          const t = scale === null ? gl.vec3.random(theirs as gl.vec3) : gl.vec3.random(theirs as gl.vec3, scale);
          expect(r).toBe(ours);
          expect(t).toBe(theirs);
          expect(sameBits(ours, theirs), `${Array.from(ours)} vs ${Array.from(theirs)}`).toBe(true);
        }
      }),
    );
  });

  it("matches gl-matrix at the ends of RANDOM's range", () => {
    for (const [r1, r2] of [
      [0, 0],
      [0, 0.5],
      [0.5, 0.999999999],
      [0.25, 0.75],
    ] as const) {
      const seq = () => {
        let i = 0;
        return () => (i++ % 2 === 0 ? r1 : r2);
      };
      rng.next = seq();
      glm.RANDOM = seq();
      expect(sameBits(vec3.random(new Float64Array(3), 2), gl.vec3.random(new Float64Array(3), 2))).toBe(true);
    }
  });

  it("has length |scale|, 1 by default, within float32 rounding", () => {
    rng.next = seeded(1);
    for (const scale of [undefined, 1, 0.5, 3, 1e-3, 1e3, -2, 0]) {
      for (let k = 0; k < 200; k++) {
        const o = scale === undefined ? vec3.random(new Float32Array(3)) : vec3.random(new Float32Array(3), scale);
        const expected = Math.abs(scale ?? 1);
        expect(Math.abs(vec3.length(o) - expected)).toBeLessThanOrEqual(F32_TOLERANCE * expected);
      }
    }
  });

  it("is spread evenly over the sphere (component means ≈ 0, mean squares ≈ 1/3)", () => {
    rng.next = seeded(7);
    const n = 20000;
    const sum = [0, 0, 0];
    const sq = [0, 0, 0];
    const o = vec3.create();
    for (let k = 0; k < n; k++) {
      vec3.random(o);
      for (let i = 0; i < 3; i++) {
        sum[i] = (sum[i] as number) + (o[i] as number);
        sq[i] = (sq[i] as number) + (o[i] as number) ** 2;
      }
    }
    for (let i = 0; i < 3; i++) {
      expect(Math.abs((sum[i] as number) / n)).toBeLessThan(0.02);
      expect(Math.abs((sq[i] as number) / n - 1 / 3)).toBeLessThan(0.02);
    }
  });

  it("keeps gl-matrix's arity: scale is optional", () => {
    expect(vec3.random.length).toBe(gl.vec3.random.length);
  });
});

describeForEach("vec3", 3, vec3, gl.vec3);
