/**
 * glmx/f64/classes: gl-matrix 4 beta.2's class surface over Float64Array. beta.2's own f64
 * build is missing from its tarball, so the references are beta.2's instance methods and
 * accessors run on a Float64Array receiver (its methods only use `this[i]` and its statics),
 * and, for the statics, the float64 functions themselves (the static fields are them) or the
 * float32 classes' statics on the same containers (the generated code is the same code).
 */
import { createRequire } from "node:module";
import * as beta from "gl-matrix-4";
import { describe, expect, it } from "vitest";
import * as classes32 from "../src/classes/index.js";
import * as classes64 from "../src/f64/classes/index.js";
import * as f64 from "../src/f64/index.js";
import { type AnyFunction, compareAll } from "./classes/differential.js";
import { argumentKinds, CLASS_NAMES, SIZES, surfaceOf } from "./classes/surface.js";
import type { Kind } from "./harness/kinds.js";

type Namespace = Record<string, AnyFunction>;
type Ctor = (new (...values: unknown[]) => Float64Array & Record<string, unknown>) & Namespace;
const ours = classes64 as unknown as Record<string, Ctor>;
const ours32 = classes32 as unknown as Record<string, Ctor>;
const betaClasses = beta as unknown as Record<string, Ctor>;
const functions = f64 as unknown as Record<string, Namespace>;
const gl = createRequire(import.meta.url)("gl-matrix") as Record<string, Namespace>;

/** Runs instance member `name` (a method, or a getter when `getter`) of `cls` on a receiver made by `make`. */
function onReceiver(member: (receiver: Float64Array, args: unknown[]) => unknown, make: (v: number[]) => Float64Array) {
  return (self: ArrayLike<number>, ...args: unknown[]) => {
    const receiver = make(Array.from(self));
    const returned = member(receiver, args);
    return [returned === receiver ? "this" : returned, Array.from(receiver)];
  };
}

/** beta.2's member on a plain Float64Array (what its f64 build would compute). */
function betaOnFloat64(cls: string, alias: string): AnyFunction {
  // beta.2's alias getters read `this.magnitude`, which a plain Float64Array lacks: take the original.
  const name = ({ mag: "magnitude", sqrMag: "squaredMagnitude" } as Record<string, string>)[alias] ?? alias;
  const d = Object.getOwnPropertyDescriptor((betaClasses[cls] as Ctor).prototype, name) as PropertyDescriptor;
  const member = d.get
    ? (r: Float64Array) => d.get?.call(r)
    : (r: Float64Array, args: unknown[]) => (d.value as AnyFunction).apply(r, args);
  return onReceiver(member, (v) => new Float64Array(v));
}

function glmxMember(cls: string, name: string): AnyFunction {
  const C = ours[cls] as Ctor;
  return onReceiver(
    (r, args) => {
      const value = (r as unknown as Record<string, unknown>)[name];
      return typeof value === "function" ? (value as AnyFunction).apply(r, args) : value;
    },
    (v) => new C(v),
  );
}

/** Where beta.2's float32 classes differ (docs/compat.md), the float64 reference is the float64 function. */
function viaFunction(fn: AnyFunction): AnyFunction {
  return onReceiver(
    (r, args) => fn(r, ...args),
    (v) => new Float64Array(v),
  );
}
const INSTANCE_EXCEPTIONS: Record<string, AnyFunction> = {
  "Mat2d#mul": betaOnFloat64("Mat2d", "multiply"),
  "Vec2#distance": viaFunction(functions.vec2?.distance as AnyFunction),
  "Vec2#dist": viaFunction(functions.vec2?.distance as AnyFunction),
  "Vec4#distance": viaFunction(functions.vec4?.distance as AnyFunction),
  "Vec4#dist": viaFunction(functions.vec4?.distance as AnyFunction),
  "Vec2#magnitude": viaFunction(functions.vec2?.length as AnyFunction),
  "Vec2#mag": viaFunction(functions.vec2?.length as AnyFunction),
};

/** Statics that make a new instance of the class. */
const MAKERS = ["create", "clone", "fromValues", "fromRotationTranslationValues"];

for (const name of CLASS_NAMES) {
  const surface = surfaceOf(beta as unknown as Record<string, unknown>, name);
  const C = ours[name] as Ctor;
  const ns = name.toLowerCase();
  describe(`f64 ${name}`, () => {
    it("extends Float64Array, derives plain Float64Arrays, and has beta.2's surface", () => {
      expect(new C()).toBeInstanceOf(Float64Array);
      expect((C as unknown as Record<string, unknown>).BYTE_LENGTH).toBe(SIZES[name] * 8);
      const sub = new C().subarray(0, 1);
      expect([sub.constructor, sub.length]).toEqual([Float64Array, 1]);
      for (const m of surface.statics) expect(typeof C[m.name], `${name}.${m.name}`).toBe("function");
      for (const m of surface.instance) expect(typeof C.prototype[m.name], `${name}#${m.name}`).toBe("function");
      for (const a of surface.accessors) {
        expect(Object.getOwnPropertyDescriptor(C.prototype, a.name)?.get, `${name}#${a.name}`).toBeTypeOf("function");
      }
    });
    it("statics: the float64 functions themselves, or the float32 classes' code on the same containers", () => {
      for (const m of surface.statics) {
        if (MAKERS.includes(m.name)) continue;
        const fn = functions[ns]?.[m.name];
        if (C[m.name] === fn) continue;
        compareAll(C[m.name] as AnyFunction, (ours32[name] as Ctor)[m.name] as AnyFunction, argumentKinds(name, m), 10);
      }
    });
    it("create, clone, fromValues make instances that keep float64 values", () => {
      const values = Array.from({ length: SIZES[name] }, (_, i) => 0.1 * (i + 1));
      for (const made of [C.create?.(), C.clone?.(values), C.fromValues?.(...values)]) expect(made).toBeInstanceOf(C);
      expect(Array.from(C.fromValues?.(...values) as Float64Array)).toEqual(values);
      expect(Array.from(C.clone?.(values) as Float64Array)).toEqual(values);
      expect(Array.from(C.create?.() as Float64Array)).toEqual(Array.from(new (ours32[name] as Ctor)()));
    });
    it("the constructor forms of the float32 class, over Float64Array", () => {
      const n = SIZES[name];
      const values = Array.from({ length: n }, (_, i) => i * 0.5 - 2);
      const buffer = new Float64Array([9, ...values, 9]).buffer;
      const forms: unknown[][] = [
        [],
        values,
        [0.75],
        [values],
        [[...values, 5]],
        [new Float32Array(values)],
        [values, 1],
      ];
      for (const args of forms) {
        const a = new C(...args);
        const b = new (ours32[name] as Ctor)(...args);
        expect([Array.from(a), a.length], JSON.stringify(args)).toEqual([Array.from(b), b.length]);
      }
      const view = new C(buffer, 8);
      expect([view.buffer === buffer, Array.from(view)]).toEqual([true, values]);
    });
    for (const m of surface.instance) {
      it(`#${m.name}: beta.2's method on a Float64Array, bit for bit`, () => {
        const key = `${name}#${m.name}`;
        const kinds = [ns as Kind, ...argumentKinds(name, m)];
        compareAll(glmxMember(name, m.name), INSTANCE_EXCEPTIONS[key] ?? betaOnFloat64(name, m.name), kinds, 10);
      });
    }
    for (const a of surface.accessors) {
      it(`#${a.name}: beta.2's getter on a Float64Array, bit for bit`, () => {
        const key = `${name}#${a.name}`;
        compareAll(glmxMember(name, a.name), INSTANCE_EXCEPTIONS[key] ?? betaOnFloat64(name, a.name), [ns as Kind], 10);
      });
    }
  });
}

it("f64 Vec2#magnitude is 3.4.4's vec2.length (Math.sqrt), not beta.2's Math.hypot", () => {
  const v = new (ours.Vec2 as Ctor)(-2, 3);
  expect(v.magnitude).toBe(gl.vec2?.length?.(new Float64Array([-2, 3])));
});
