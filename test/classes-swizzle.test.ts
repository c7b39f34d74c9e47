/**
 * EnableSwizzles against gl-matrix 4 beta.2's: after both are enabled, the same swizzle
 * getters exist on Vec2, Vec3 and Vec4 (compared by name, from the prototypes), and each
 * returns the same components in the same class. (Its own file: enabling changes the
 * prototypes, which the surface enumeration of test/classes.test.ts must not see.)
 */
import * as beta from "gl-matrix-4";
import { describe, expect, it } from "vitest";
import * as classes from "../src/classes/index.js";

type Ctor = new (...v: number[]) => Float32Array & Record<string, unknown>;
const names = (cls: unknown) => Object.getOwnPropertyNames((cls as { prototype: object }).prototype);

describe("EnableSwizzles", () => {
  const before = Object.fromEntries(
    ["Vec2", "Vec3", "Vec4"].map((n) => [n, names((classes as Record<string, unknown>)[n])]),
  );
  classes.EnableSwizzles();
  classes.EnableSwizzles(); // a second call does nothing
  (beta as unknown as { EnableSwizzles: () => void }).EnableSwizzles();
  for (const [name, size] of [
    ["Vec2", 2],
    ["Vec3", 3],
    ["Vec4", 4],
  ] as const) {
    it(`${name}: the same swizzles as beta.2, each giving the same values and class`, () => {
      const ours = (classes as unknown as Record<string, Ctor>)[name] as Ctor;
      const theirs = (beta as unknown as Record<string, Ctor>)[name] as Ctor;
      const added = names(ours).filter((n) => !before[name]?.includes(n));
      const theirAdded = names(theirs).filter((n) => /^[xyzwrgba]{2,4}$/.test(n));
      expect(added.sort()).toEqual(theirAdded.sort());
      expect(added.length).toBeGreaterThan(0);
      const values = Array.from({ length: size }, (_, i) => i + 0.5);
      const o = new ours(...values);
      const t = new theirs(...values);
      for (const s of added) {
        const a = o[s] as Float32Array;
        const b = t[s] as Float32Array;
        expect([a.constructor.name, Array.from(a)], s).toEqual([b.constructor.name, Array.from(b)]);
      }
    });
  }
});
