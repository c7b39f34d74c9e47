/**
 * The development build's classes (gl-matrix 4's Mat2 … Vec4, in glmx/classes, the root and
 * glmx/f64/classes): checked subclasses of the production classes, from the same signature
 * table as the functions (dist/esm/development/classes.json) and under the same rule
 * (docs/debugging.md). Every static method, instance method and setter of every class is
 * in the table; each one's valid call gives production's bits and returns what production
 * returns (`this`, an argument, a new instance); each one with an array parameter throws a
 * TypeError naming class, method and parameter for an array that is too short; constructors
 * check their arguments; species, statics and aliases stay as in production.
 */
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterEach, beforeAll, describe, expect, it, vi } from "vitest";
import { ARRAY_SIZES } from "./harness/kinds.js";
import type { AnyFunction } from "./harness/oracle.js";

const repo = fileURLToPath(new URL("..", import.meta.url));
const dist = join(repo, "dist");
const THIS_FILE = "test/development-classes.test.ts";

type Param = [string, string, 1?];
type Entry = [Param[], 1?];
interface ClassEntry {
  name: string;
  kind: string;
  statics: Record<string, Entry>;
  methods: Record<string, Entry>;
  setters: Record<string, Entry>;
}
type Class = AnyFunction & { prototype: Record<string, unknown> } & Record<string | symbol, unknown>;
type Module = Record<string, unknown>;

if (!existsSync(join(dist, "esm/development/index.js"))) {
  execFileSync(process.execPath, ["scripts/build.mjs"], { cwd: repo, stdio: "pipe" });
}
const classTable: Record<string, Record<string, ClassEntry>> = JSON.parse(
  readFileSync(join(dist, "esm/development/classes.json"), "utf8"),
);
const MODULES = ["classes/index", "f64/classes/index", "index"];
const production: Record<string, Module> = {};
const development: Record<string, Module> = {};

beforeAll(async () => {
  for (const m of MODULES) {
    production[m] = await import(join(dist, "esm", `${m}.js`));
    development[m] = await import(join(dist, "esm/development", `${m}.js`));
  }
});
const options = globalThis as { glmxDevelopment?: object };
afterEach(() => {
  delete options.glmxDevelopment;
  vi.restoreAllMocks();
});

/** Each class of a module: its entry and both builds' class. */
function classes(m: string) {
  return Object.values(classTable[m] ?? {}).map((entry) => ({
    entry,
    prod: production[m]![entry.name] as Class,
    dev: development[m]![entry.name] as Class,
  }));
}

const NEEDS: Record<string, number> = ARRAY_SIZES;
const baseKind = (kind: string) => kind.replace(/^(out|in):/, "");

/** A valid argument of a kind, the same values each time it is made (a seeded fill). */
function validArgument(kind: string, ArrayType: Float32ArrayConstructor | Float64ArrayConstructor): unknown {
  const base = baseKind(kind);
  if (base in NEEDS) return new ArrayType(NEEDS[base]!).map((_, i) => 0.25 + 0.5 * i - 0.125 * i * i);
  if (kind.startsWith("strided:")) return new ArrayType(3 * Number(kind.slice(8))).map((_, i) => i - 2.5);
  if (kind === "number|falsy") return 0;
  if (kind === "number" || kind === "number|null") return 0.75;
  if (kind.startsWith("string:")) return kind.slice(7).split("|")[0];
  if (kind.startsWith("object:"))
    return Object.fromEntries(
      kind
        .slice(7)
        .split(",")
        .map((f) => [f, 30]),
    );
  if (kind === "function") return () => undefined;
  return undefined; // "any"
}
function validArguments(entry: Entry, ArrayType: Float32ArrayConstructor | Float64ArrayConstructor, need: number) {
  const args: unknown[] = [];
  for (const [, kind] of entry[0]) {
    if (kind === "rest:number") args.push(...Array.from({ length: need }, (_, i) => i + 0.5));
    else args.push(validArgument(kind, ArrayType));
  }
  return args;
}

/** A value as compared: numbers exactly, arrays by elements; instances by elements and whether they are class instances. */
const bits = (v: unknown): unknown =>
  ArrayBuffer.isView(v) || Array.isArray(v)
    ? Array.from(v as ArrayLike<number>, (x) => (Object.is(x, -0) ? "-0" : x))
    : v;

describe("development classes: coverage of the table", () => {
  for (const m of ["classes/index", "f64/classes/index"]) {
    it(`${m}: every static, instance method and setter of every class is in the table`, () => {
      const list = classes(m);
      expect(list.map((c) => c.entry.name).sort()).toEqual(
        ["Mat2", "Mat2d", "Mat3", "Mat4", "Quat", "Quat2", "Vec2", "Vec3", "Vec4"].sort(),
      );
      let members = 0;
      for (const { entry, prod } of list) {
        const statics = Object.getOwnPropertyNames(prod).filter(
          (k) =>
            !["prototype", "name"].includes(k) && typeof Object.getOwnPropertyDescriptor(prod, k)?.value === "function",
        );
        expect(
          statics.filter((k) => !(k in entry.statics)),
          `${entry.name} statics`,
        ).toEqual([]);
        const proto = prod.prototype;
        const own = Object.getOwnPropertyNames(proto).filter((k) => k !== "constructor");
        const methods = own.filter((k) => typeof Object.getOwnPropertyDescriptor(proto, k)?.value === "function");
        const setters = own.filter((k) => Object.getOwnPropertyDescriptor(proto, k)?.set !== undefined);
        expect(
          methods.filter((k) => !(k in entry.methods)),
          `${entry.name} methods`,
        ).toEqual([]);
        expect(
          setters.filter((k) => !(k in entry.setters)),
          `${entry.name} setters`,
        ).toEqual([]);
        members += statics.length + methods.length + setters.length;
      }
      console.log(`${m}: ${list.length} classes, ${members} checked members`);
      expect(members).toBeGreaterThan(450);
    });
  }
});

describe("development classes: the same class, checked", () => {
  it("extends the production class, keeps its name, statics, species and aliases, and is one class across entry points", () => {
    for (const m of ["classes/index", "f64/classes/index"]) {
      for (const { entry, prod, dev } of classes(m)) {
        expect(Object.getPrototypeOf(dev)).toBe(prod);
        expect(dev.name).toBe(entry.name);
        expect(dev.BYTE_LENGTH).toBe(prod.BYTE_LENGTH);
        expect(dev[Symbol.species]).toBe(prod[Symbol.species]);
        const d = new (dev as unknown as new () => Float32Array)();
        expect(d).toBeInstanceOf(prod as unknown as AnyFunction);
        expect(d.subarray(0, 1).constructor).toBe(
          new (prod as unknown as new () => Float32Array)().subarray(0, 1).constructor,
        );
        expect(Array.from(d)).toEqual(Array.from(new (prod as unknown as new () => Float32Array)()));
        // the lowercase alias is the same class
        expect(development[m]![entry.name.toLowerCase()]).toBe(dev);
      }
    }
    expect(development.index!.Mat4).toBe(development["classes/index"]!.Mat4);
  });

  it("gives instances made by production statics (create, clone, fromValues) the checked prototype", () => {
    const { Mat4, Vec3 } = development["classes/index"] as Record<string, Class & Record<string, AnyFunction>>;
    const made = [Mat4.create!(), Mat4.clone!(new Float32Array(16)), Vec3.fromValues!(1, 2, 3)] as object[];
    for (const x of made)
      expect(Object.getPrototypeOf(Object.getPrototypeOf(x)).constructor.name).not.toBe("Float32Array");
    expect(made[0]).toBeInstanceOf(Mat4 as unknown as AnyFunction);
    expect(() => (made[0] as unknown as { multiply(b: unknown): void }).multiply(new Float32Array(9))).toThrow(
      /^glmx: Mat4#multiply\(b\): b has 9 elements, a Mat4 needs 16 \(a Mat3\?\), at test\/development-classes\.test\.ts:\d+$/,
    );
  });

  it("checks swizzle results too (EnableSwizzles)", () => {
    const { Vec3, EnableSwizzles } = development["classes/index"] as Record<string, Class>;
    (EnableSwizzles as AnyFunction)();
    const v = new (Vec3 as unknown as new (...a: number[]) => Record<string, unknown>)(1, 2, 3);
    const zyx = v.zyx as Float32Array & { add(b: unknown): unknown };
    expect(Array.from(zyx)).toEqual([3, 2, 1]);
    expect(zyx).toBeInstanceOf(Vec3 as unknown as AnyFunction);
    expect(() => zyx.add([1, 2])).toThrow(/^glmx: Vec3#add\(b\): b has 2 elements, a Vec3 needs 3 \(a Vec2\?\)/);
  });
});

describe("development classes: every member, valid and invalid", () => {
  for (const m of ["classes/index", "f64/classes/index"]) {
    it(`${m}: each instance method's valid call gives production's bits and return; a short array throws naming Class#method(param)`, () => {
      options.glmxDevelopment = { nonFinite: "silent", suspicious: "silent" };
      const ArrayType = m.startsWith("f64") ? Float64Array : Float32Array;
      let valid = 0;
      let invalid = 0;
      for (const { entry, prod, dev } of classes(m)) {
        const need = NEEDS[entry.kind]!;
        const init = Array.from({ length: need }, (_, i) => 0.5 + i * 0.25 - (i % 3) * 0.375);
        for (const [name, e] of Object.entries(entry.methods)) {
          const p = new (prod as unknown as new (...v: number[]) => Record<string, AnyFunction>)(...init);
          const d = new (dev as unknown as new (...v: number[]) => Record<string, AnyFunction>)(...init);
          const pr = p[name]!(...validArguments(e, ArrayType, need));
          const dr = d[name]!(...validArguments(e, ArrayType, need));
          expect(bits(d), `${entry.name}#${name} this`).toEqual(bits(p));
          expect(dr === d, `${entry.name}#${name} returns this`).toBe(pr === p);
          if (pr !== p) expect(bits(dr), `${entry.name}#${name} result`).toEqual(bits(pr));
          valid++;
          const at = e[0].findIndex(([, k]) => baseKind(k) in NEEDS);
          if (at >= 0) {
            const args = validArguments(e, ArrayType, need);
            const [param, kind] = e[0][at]!;
            args[at] = new ArrayType(NEEDS[baseKind(kind)]! - 1);
            expect(() => d[name]!(...args), `${entry.name}#${name}`).toThrow(
              new RegExp(
                `^glmx: ${entry.name}#${name}\\(.*\\): ${param} has \\d+ elements, a \\w+ needs \\d+.*, at ${THIS_FILE}:\\d+$`,
              ),
            );
            invalid++;
          }
        }
        for (const [name, e] of Object.entries(entry.statics)) {
          if (name === "random") continue; // Math.random
          const pr = (prod[name] as AnyFunction)(...validArguments(e, ArrayType, need));
          const dr = (dev[name] as AnyFunction)(...validArguments(e, ArrayType, need));
          expect(bits(dr), `${entry.name}.${name}`).toEqual(bits(pr));
          valid++;
          const at = e[0].findIndex(([, k]) => baseKind(k) in NEEDS && !k.startsWith("out:"));
          if (at >= 0) {
            const args = validArguments(e, ArrayType, need);
            args[at] = [];
            expect(() => (dev[name] as AnyFunction)(...args), `${entry.name}.${name}`).toThrow(
              new RegExp(`^glmx: ${entry.name}\\.\\w+\\(.*\\): ${e[0][at]![0]} has 0 elements`),
            );
            invalid++;
          }
        }
        for (const [name, e] of Object.entries(entry.setters)) {
          const p = new (prod as unknown as new () => Record<string, unknown>)();
          const d = new (dev as unknown as new () => Record<string, unknown>)();
          p[name] = 2.5;
          d[name] = 2.5;
          expect(bits(d), `${entry.name}#${name} =`).toEqual(bits(p));
          expect(() => {
            d[name] = "two";
          }).toThrow(
            new RegExp(
              `^glmx: ${entry.name}#${name} = ${e[0][0]![0]}: ${e[0][0]![0]} must be a number, got the string "two"`,
            ),
          );
          valid++;
          invalid++;
        }
      }
      console.log(`${m}: ${valid} valid member calls as production, ${invalid} invalid ones named`);
      expect(valid).toBeGreaterThan(450);
    });
  }

  it("reports a NaN or Infinity that an instance method writes into this, once per call site", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { Mat4 } = development["classes/index"] as Record<
      string,
      new () => { perspectiveNO(...a: number[]): unknown }
    >;
    const m = new Mat4!();
    expect(m.perspectiveNO(0, 1, 0.1, 100)).toBe(m);
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      expect.stringMatching(
        /^glmx: Mat4#perspectiveNO\(fovy, aspect, near, far\): this\[0\] is Infinity from finite arguments, at test\/development-classes\.test\.ts:\d+$/,
      ),
    ]);
  });

  it("the issue's example: Mat4#multiply with a Float32Array of 9", () => {
    const { Mat4 } = development["classes/index"] as Record<string, new () => { multiply(b: unknown): unknown }>;
    const call = () => new Mat4!().multiply(new Float32Array(9)); /* site-m */
    const line =
      readFileSync(join(repo, THIS_FILE), "utf8")
        .split("\n")
        .findIndex((l) => l.includes("/* site-m */")) + 1;
    expect(call).toThrow(
      `glmx: Mat4#multiply(b): b has 9 elements, a Mat4 needs 16 (a Mat3?), at ${THIS_FILE}:${line}`,
    );
  });
});

describe("development classes: constructors", () => {
  const dev = () => development["classes/index"] as Record<string, new (...a: unknown[]) => Float32Array>;
  const prod = () => production["classes/index"] as Record<string, new (...a: unknown[]) => Float32Array>;

  it("accepts every form production reads meaningfully, with production's bits", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const buffer = new ArrayBuffer(128);
    new Float32Array(buffer).forEach((_, i, a) => {
      a[i] = i;
    });
    const forms: unknown[][] = [
      [],
      [2],
      [Array.from({ length: 16 }, (_, i) => i)],
      [new Float64Array(20).fill(3)], // longer: copied whole, as production does
      Array.from({ length: 16 }, (_, i) => i * 0.5),
      [buffer],
      [buffer, 16],
    ];
    for (const args of forms) {
      expect(Array.from(new (dev().Mat4!)(...args)), JSON.stringify(args)).toEqual(
        Array.from(new (prod().Mat4!)(...args)),
      );
    }
    expect(Array.from(new (dev().Vec2!)(1, 2))).toEqual([1, 2]);
    expect(Array.from(new (dev().Vec2!)(buffer, 8))).toEqual([2, 3]);
    expect(warn).not.toHaveBeenCalled();
  });

  it("throws for an array too short or holding a non-number, and for a non-numeric value", () => {
    expect(() => new (dev().Mat4!)(new Float32Array(9))).toThrow(
      /^glmx: new Mat4\(\.\.\.values\): values\[0\] has 9 elements, a Mat4 needs 16 \(a Mat3\?\), at test\/development-classes\.test\.ts:\d+$/,
    );
    // production makes a Mat4 of 9 elements
    expect(new (prod().Mat4!)(new Float32Array(9))).toHaveLength(9);
    expect(() => new (dev().Vec3!)([1, "y", 3])).toThrow(/values\[0\]\[1\] must be a number, got the string "y"/);
    expect(() => new (dev().Vec3!)(1, 2, "z")).toThrow(/values\[2\] must be a number, got the string "z"/);
    expect(() => new (dev().Vec3!)({})).toThrow(
      /values\[0\] must be a number, an array of 3 numbers or an ArrayBuffer/,
    );
  });

  it("warns for an argument count production ignores (it gives the default)", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const v = new (dev().Vec3!)(1, 2, 3, 4);
    expect(Array.from(v)).toEqual(Array.from(new (prod().Vec3!)(1, 2, 3, 4)));
    expect(warn.mock.calls[0]![0]).toMatch(
      /^glmx: new Vec3\(\.\.\.values\): 4 arguments: a Vec3 takes none, 1, 2 or 3, so these give the default/,
    );
  });
});
