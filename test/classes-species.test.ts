/**
 * Symbol.species of the classes: arrays derived from a class instance are plain
 * Float32Arrays (subarray a view on the same buffer, slice/map/filter copies), because a
 * derived array need not have the class's length. gl-matrix 4 beta.2 does not define
 * Symbol.species, so its derived arrays call the class constructor with the wrong
 * arguments; the first tests run beta.2 and show that.
 */
import * as beta from "gl-matrix-4";
import { describe, expect, it } from "vitest";
import * as classes from "../src/classes/index.js";
import { CLASS_NAMES, SIZES } from "./classes/surface.js";

type Ctor = new (...values: unknown[]) => Float32Array;
const B = beta as unknown as Record<string, Ctor>;
const C = classes as unknown as Record<string, Ctor>;

describe("beta.2 without Symbol.species (run)", () => {
  it("new Vec3(1, 2, 3).slice(0, 2) gives [1, 2, 2]", () => {
    expect(Array.from(new (B.Vec3 as Ctor)(1, 2, 3).slice(0, 2))).toEqual([1, 2, 2]);
  });
  it("a Mat4's subarray(0, 4) is a new 16-element identity, not a view", () => {
    const m = new (B.Mat4 as Ctor)();
    const sub = m.subarray(0, 4);
    expect(sub.length).toBe(16);
    expect(sub.buffer).not.toBe(m.buffer);
  });
});

describe("glmx: derived arrays are plain Float32Arrays", () => {
  for (const name of CLASS_NAMES) {
    const n = SIZES[name];
    const make = () => new (C[name] as Ctor)(...Array.from({ length: n }, (_, i) => i + 1));
    it(`${name}#subarray is a Float32Array view of the same memory`, () => {
      const v = make();
      const sub = v.subarray(1, n);
      expect(sub.constructor).toBe(Float32Array);
      expect(sub.buffer).toBe(v.buffer);
      expect([sub.length, sub.byteOffset]).toEqual([n - 1, 4]);
      sub[0] = 42;
      expect(v[1]).toBe(42);
    });
    it(`${name}#slice, #map and #filter are Float32Array copies with the selected elements`, () => {
      const v = make();
      const values = Array.from(v);
      const derived = [
        [v.slice(0, 2), values.slice(0, 2)],
        [v.slice(), values],
        [v.map((x) => x * 2), values.map((x) => x * 2)],
        [v.filter((x) => x % 2 === 1), values.filter((x) => x % 2 === 1)],
      ] as const;
      for (const [got, want] of derived) {
        expect(got.constructor).toBe(Float32Array);
        expect(got.buffer).not.toBe(v.buffer);
        expect(Array.from(got)).toEqual(want);
      }
    });
    it(`${name}: Symbol.species is Float32Array, and instances stay ${name}s`, () => {
      expect((C[name] as unknown as { [Symbol.species]: unknown })[Symbol.species]).toBe(Float32Array);
      expect(make()).toBeInstanceOf(C[name] as Ctor);
      expect(make()).toBeInstanceOf(Float32Array);
    });
  }
});
