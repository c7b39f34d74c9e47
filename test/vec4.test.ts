import fc from "fast-check";
import * as gl from "gl-matrix";
import { afterEach, describe, expect, it, vi } from "vitest";
import * as vec4 from "../src/vec4.js";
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

const glRandom = gl.glMatrix.RANDOM;
const glm = gl.glMatrix as { RANDOM: () => number };

afterEach(() => {
  rng.next = Math.random;
  glm.RANDOM = glRandom;
});

const F32_TOLERANCE = 4 * 2 ** -24;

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
          expect(sameBits(ours, theirs), `${Array.from(ours)} vs ${Array.from(theirs)}`).toBe(true);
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
      expect(sameBits(ours, gl.vec4.random(new Float64Array(4), 2))).toBe(true);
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

describeForEach("vec4", 4, vec4, gl.vec4);
