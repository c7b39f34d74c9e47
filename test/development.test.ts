/**
 * The development build (dist/…/development/, docs/debugging.md), as built: its exports
 * mirror production's, with every function and class checked; the signature table covers
 * every export; each export rejects three bad calls by name; NaN and ±Infinity results are
 * reported once per call site, at the right file:line. test/development-rule.test.ts holds
 * the rule (what throws, what warns, what passes) and runs the oracle's inputs and every
 * out idiom through both builds; test/development-classes.test.ts checks the classes.
 */
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import vm from "node:vm";
import { afterEach, beforeAll, describe, expect, it, vi } from "vitest";
import { ARRAY_SIZES, CONSISTENT_CALLS } from "./harness/kinds.js";
import type { AnyFunction } from "./harness/oracle.js";
import { extentOf, READS } from "./harness/reads.js";

const repo = fileURLToPath(new URL("..", import.meta.url));
const dist = join(repo, "dist");
const THIS_FILE = "test/development.test.ts";

/** One parameter of the table: name, kind, 1 if optional (see src/development/check.ts). */
type Param = [string, string, 1?];
type Entry = [Param[], 1?];
type Module = Record<string, unknown>;

if (!existsSync(join(dist, "esm/development/index.js"))) {
  execFileSync(process.execPath, ["scripts/build.mjs"], { cwd: repo, stdio: "pipe" });
}
const pkg = JSON.parse(readFileSync(join(repo, "package.json"), "utf8"));
const table: Record<string, Record<string, Entry>> = JSON.parse(
  readFileSync(join(dist, "esm/development/signatures.json"), "utf8"),
);
/** The entry points' module paths, from the exports map ("index", "mat4", …). */
const ENTRY_MODULES = Object.entries(pkg.exports as Record<string, { import?: { default?: string } }>)
  .filter(([key, v]) => !key.startsWith("./development") && typeof v === "object")
  .map(([, v]) => (v.import?.default ?? "").slice("./dist/esm/".length, -".js".length));

const production: Record<string, Module> = {};
const development: Record<string, Module> = {};
/** Every export name ("mul", "multiply", "normalize", …) under which each production function is exported, in any module. */
const namesOf = new Map<unknown, Set<string>>();

beforeAll(async () => {
  const modules = new Set([...ENTRY_MODULES, ...Object.keys(table)]);
  for (const m of modules) {
    production[m] = await import(join(dist, "esm", `${m}.js`));
    development[m] = await import(join(dist, "esm/development", `${m}.js`));
  }
  for (const mod of Object.values(production)) {
    for (const [name, fn] of Object.entries(mod)) {
      // xNO may be named by its alias x (perspectiveNO as perspective), or by itself where it has none
      if (typeof fn === "function")
        namesOf.set(fn, (namesOf.get(fn) ?? new Set()).add(name).add(name.replace(/NO$/, "")));
    }
  }
});

const options = globalThis as { glmxDevelopment?: object };
afterEach(() => {
  delete options.glmxDevelopment;
  vi.restoreAllMocks();
});

/** Each function of the table once: its module, name, entry, and both builds' function. */
function everyExport() {
  return Object.entries(table).flatMap(([m, fns]) =>
    Object.entries(fns).map(([name, entry]) => ({
      m,
      name,
      entry,
      prod: production[m]![name] as AnyFunction,
      // called through its namespace, as users call it (reports name the namespace called through)
      dev: ((...args: unknown[]) => (development[m] as Record<string, AnyFunction>)[name]!(...args)) as AnyFunction,
    })),
  );
}

/** The elements each array kind needs, by kind name. */
const NEEDS: Record<string, number> = ARRAY_SIZES;
const baseKind = (kind: string) => kind.replace(/^(out|in):/, "");

/** A valid argument of a kind. */
function validArgument(kind: string, name = ""): unknown {
  if (name === "type") return Float32Array; // setMatrixArrayType
  const base = baseKind(kind);
  if (base in NEEDS) return new Float64Array(NEEDS[base]!).fill(0.5);
  if (base === "numbers" || base.startsWith("strided:")) return new Float64Array(24).fill(0.5); // 24: six planes
  if (base === "f32") return new Float32Array(12).fill(0.5);
  if (kind === "number" || kind === "number|null" || kind === "number|falsy") return 1;
  if (kind.startsWith("string:")) return kind.slice(7).split("|")[0];
  if (kind === "string") return "xyz";
  if (kind === "function") return () => undefined;
  if (kind.startsWith("object:"))
    return Object.fromEntries(
      kind
        .slice(7)
        .split(",")
        .map((f) => [f, 30]),
    );
  if (kind === "object") return {};
  if (kind === "boolean") return true;
  if (kind.startsWith("typed:")) {
    const name = kind.slice(6).split("|")[0]!;
    return new (globalThis as unknown as Record<string, new (n: number) => unknown>)[name]!(16);
  }
  return undefined;
}

describe("development build: exports and signature table", () => {
  it("has a development condition in import and require of every entry point, types first and default last", () => {
    const keys = Object.keys(pkg.exports).filter((k) => k !== "./package.json" && !k.startsWith("./development"));
    expect(keys.length).toBeGreaterThanOrEqual(12);
    for (const key of keys) {
      for (const [format, condition] of Object.entries(pkg.exports[key] as Record<string, Record<string, string>>)) {
        expect(Object.keys(condition), `${key} ${format}`).toEqual(["types", "development", "default"]);
        expect(existsSync(join(repo, condition.development!)), condition.development).toBe(true);
        expect(condition.development).toBe(condition.default!.replace(/dist\/(esm|cjs)\//, "dist/$1/development/"));
      }
      const explicit = pkg.exports[key === "." ? "./development" : `./development/${key.slice(2)}`];
      expect(explicit?.import?.default, `explicit development subpath of ${key}`).toBe(
        pkg.exports[key].import.development,
      );
      expect(explicit?.require?.default).toBe(pkg.exports[key].require.development);
    }
  });

  it("mirrors every production module's exports, each function checked and of the same length", () => {
    let functions = 0;
    for (const m of Object.keys(development)) {
      const prod = production[m]!;
      const dev = development[m]!;
      expect(Object.keys(dev).sort(), m).toEqual(Object.keys(prod).sort());
      for (const [name, value] of Object.entries(prod)) {
        const devValue = dev[name];
        if (typeof value === "function" && table[m]?.[name]) {
          functions++;
          expect(devValue, `${m}.${name} is wrapped`).not.toBe(value);
          expect((devValue as AnyFunction).length, `${m}.${name}.length`).toBe(value.length);
          // Function.length counts the parameters before the first default (an optional `far?` counts)
          const params = table[m]![name]![0];
          expect(value.length, `${m}.${name}: parameters in the table`).toBeLessThanOrEqual(params.length);
          expect(value.length, `${m}.${name}: required parameters`).toBeGreaterThanOrEqual(
            params.filter((p) => p[2] !== 1).length,
          );
        } else if (typeof value === "object" && value !== null && Object.getPrototypeOf(value) === null) {
          expect(typeof devValue, `${m}.${name} is a namespace`).toBe("object"); // module namespaces
        } else if (typeof value === "function" && /^class\b/.test(Function.prototype.toString.call(value))) {
          // a class: its checked subclass (test/development-classes.test.ts)
          expect(Object.getPrototypeOf(devValue), `${m}.${name} extends the production class`).toBe(value);
          expect((devValue as AnyFunction).name).toBe(value.name.replace(/^_/, ""));
        } else {
          expect(devValue, `${m}.${name} passes through`).toBe(value);
        }
      }
    }
    expect(functions).toBeGreaterThan(390);
  });

  it("has a table entry for every function and class the production modules export (a new export without one fails)", () => {
    const classTable: Record<string, Record<string, unknown>> = JSON.parse(
      readFileSync(join(dist, "esm/development/classes.json"), "utf8"),
    );
    const missing: string[] = [];
    let classes = 0;
    for (const m of Object.keys(production)) {
      for (const [name, value] of Object.entries(production[m]!)) {
        if (typeof value !== "function" || name in (table[m] ?? {})) continue;
        if (/^class\b/.test(Function.prototype.toString.call(value))) {
          classes++;
          // the class's entry, under its own name or the class it aliases (mat4 → Mat4)
          const own = Object.values(classTable[m] ?? {}).some(
            (e) => (e as { name: string }).name === value.name.replace(/^_/, ""),
          );
          if (!own) missing.push(`${m}.${name}`);
        } else missing.push(`${m}.${name}`);
      }
    }
    expect(classes).toBeGreaterThanOrEqual(36); // 9 classes, capitalized and lowercase, f32 and f64
    // the two values that are functions but not glmx's: the array constructor and Math.random
    expect(missing).toEqual(["common.ARRAY_TYPE", "common.RANDOM"]);
  });

  it("has a check for every parameter's type (the build lists those without one in unchecked.json)", () => {
    const unchecked = JSON.parse(readFileSync(join(dist, "esm/development/unchecked.json"), "utf8"));
    expect(unchecked).toEqual([]);
    const kinds = new Set(
      Object.values(table).flatMap((fns) => Object.values(fns).flatMap((e) => e[0].map((p) => p[1]))),
    );
    expect([...kinds].filter((k) => k === "any")).toEqual(["any"]); // forEach's `arg`, declared as an unconstrained U
  });

  it("keeps aliases and shared functions one object, as production does", async () => {
    const prodRoot = production.index as Record<string, Module>;
    const devRoot = development.index as Record<string, Module>;
    const byProd = new Map<unknown, unknown>();
    let shared = 0;
    for (const [ns, mod] of Object.entries(prodRoot)) {
      // The namespaces of functions (the classes: test/development-classes.test.ts).
      if (/^[A-Z]/.test(ns)) continue;
      for (const [name, fn] of Object.entries(mod)) {
        if (typeof fn !== "function") continue;
        const dev = devRoot[ns]![name];
        if (byProd.has(fn)) {
          shared++;
          expect(dev, `${ns}.${name}`).toBe(byProd.get(fn));
        } else byProd.set(fn, dev);
      }
    }
    expect(shared).toBeGreaterThan(50);
    expect(devRoot.mat4!.mul).toBe(devRoot.mat4!.multiply);
    expect(devRoot.quat!.normalize).toBe(devRoot.vec4!.normalize);
    // the subpath module is the root's namespace, so identity holds across entry points too
    expect(development.mat4!.multiply).toBe(devRoot.mat4!.multiply);
    // one ARRAY_TYPE: the production module's live binding
    const devCommon = development.common as { ARRAY_TYPE: unknown; setMatrixArrayType(t: unknown): void };
    devCommon.setMatrixArrayType(Array);
    expect(devCommon.ARRAY_TYPE).toBe(Array);
    expect((production.common as { ARRAY_TYPE: unknown }).ARRAY_TYPE).toBe(Array);
    expect(Array.isArray((devRoot.vec3 as { create(): unknown }).create())).toBe(true);
    devCommon.setMatrixArrayType(Float32Array);
    expect((production.common as { ARRAY_TYPE: unknown }).ARRAY_TYPE).toBe(Float32Array);
  });
});

describe("development build: three bad calls for every export", () => {
  /** The message must name one of the function's names and the parameter. */
  function expectNamed(fn: () => unknown, prod: unknown, m: string, name: string, param: string): void {
    let error: unknown;
    try {
      fn();
    } catch (e) {
      error = e;
    }
    const names = [...(namesOf.get(prod) ?? [])];
    expect(error, `${m}.${name}: ${param}`).toBeInstanceOf(TypeError);
    const message = (error as Error).message;
    // "glmx: <namespace>.<one of the function's names>(": quat.normalize may be named vec4.normalize
    const named = /^glmx: \w+\.(\w+)\(/.exec(message)?.[1];
    expect(names, `${message} names ${m}.${name} or an alias`).toContain(named);
    expect(message).toContain(param);
    expect(message).toContain(`at ${THIS_FILE}:`);
  }

  it("throws a TypeError naming function and parameter for a too-short array, a missing argument, a non-numeric string for a number", () => {
    options.glmxDevelopment = { nonFinite: "silent" };
    const applied = { short: 0, missing: 0, string: 0 };
    const none: string[] = [];
    for (const { m, name, entry, prod, dev } of everyExport()) {
      const params = entry[0];
      const args = CONSISTENT_CALLS[`${m}.${name}`]?.() ?? params.map((p) => validArgument(p[1], p[0]));
      expect(() => dev(...args), `${m}.${name} with valid arguments`).not.toThrow();
      const reads = READS.functions[m]?.[name];
      const short = params.findIndex((p) => baseKind(p[1]) in NEEDS);
      if (short >= 0) {
        applied.short++;
        const bad = args.slice();
        // one element short of the last the call reads (or, an out, writes): mat2.LDU writes L[2] only
        const extent = extentOf(params[short]![1], reads?.[params[short]![0]])!;
        bad[short] = new Float32Array(extent.at(-1)!);
        expectNamed(() => dev(...bad), prod, m, name, `${params[short]![0]} has`);
      }
      const required = params.filter((p) => p[2] !== 1).length;
      if (required > 0) {
        applied.missing++;
        const missing = params[required - 1]![0];
        expectNamed(() => dev(...args.slice(0, required - 1)), prod, m, name, `${missing} is missing`);
      }
      // a string for a number: for a number parameter, else for an element of an array the function reads
      const numeric = params.findIndex((p) => p[1] === "number" || p[1] === "number|null");
      // (an out that is only written, as mat4.getFrustumPlanesNO's, is not read)
      const element = params.findIndex(
        (p) => (p[1] in NEEDS || baseKind(p[1]) === "numbers") && reads?.[p[0]]?.reads !== "",
      );
      if (numeric >= 0 || element >= 0) {
        applied.string++;
        const bad = args.slice();
        const at = numeric >= 0 ? numeric : element;
        // the first element the call reads (mat4.getTranslation reads 12 to 14)
        const first = numeric >= 0 ? 0 : (extentOf(params[at]![1], reads?.[params[at]![0]])?.[0] ?? 0);
        const values: unknown[] = numeric >= 0 ? [] : Array.from(args[at] as Float64Array);
        values[first] = "one";
        bad[at] = numeric >= 0 ? "one" : values;
        const expected =
          numeric >= 0 ? `${params[at]![0]} must be a number` : `${params[at]![0]}[${first}] must be a number`;
        expectNamed(() => dev(...bad), prod, m, name, expected);
      }
      if (short < 0 && required === 0 && numeric < 0 && element < 0) none.push(`${m}.${name}`);
    }
    console.log(`development bad calls: ${JSON.stringify(applied)}; no parameters to get wrong: ${none.join(", ")}`);
    // only functions without parameters escape all three
    for (const n of none) {
      const [m, name] = n.split(".") as [string, string];
      expect(table[m]![name]![0], n).toEqual([]);
    }
    expect(applied.missing).toBeGreaterThan(370);
  });

  it("names a plain array holding a non-number, and a non-array, by element", () => {
    const vec3 = (development.index as Record<string, Module>).vec3 as Record<string, AnyFunction>;
    expect(() => vec3.add!(vec3.create!(), [1, 2, "three"], [1, 2, 3])).toThrow(
      /^glmx: vec3\.add\(out, a, b\): a\[2\] must be a number, got the string "three", at test\/development\.test\.ts:\d+$/,
    );
    expect(() => vec3.add!(vec3.create!(), { 0: 1 }, [1, 2, 3])).toThrow(/a must be an array or typed array of 3/);
  });

  it("accepts any indexed collection that the types accept (an object with length and number elements)", () => {
    const ns = (root: Module, name: string) => (root as Record<string, Module>)[name] as Record<string, AnyFunction>;
    const [devMat4, devVec3] = [ns(development.index!, "mat4"), ns(development.index!, "vec3")];
    const [prodMat4, prodVec3] = [ns(production.index!, "mat4"), ns(production.index!, "vec3")];
    /** An IndexedCollection that is neither an Array nor a typed array. */
    class Collection implements Iterable<number> {
      [index: number]: number;
      constructor(
        readonly length: number,
        values: number[],
      ) {
        values.forEach((v, i) => {
          this[i] = v;
        });
      }
      *[Symbol.iterator]() {
        for (let i = 0; i < this.length; i++) yield this[i]!;
      }
    }
    const eye = new Collection(3, [3, 4, 5]);
    const up = new Collection(3, [0, 1, 0]);
    const viaDev = devMat4.lookAt!(new Float32Array(16), eye, [0, 0, 0], up);
    const viaProd = prodMat4.lookAt!(new Float32Array(16), eye, [0, 0, 0], up);
    expect(Array.from(viaDev as Float32Array)).toEqual(Array.from(viaProd as Float32Array));
    expect(devVec3.length!(eye)).toBe(prodVec3.length!(eye));
    const holdingString = new Collection(3, [1, 2, 3]);
    (holdingString as unknown as unknown[])[1] = "two";
    expect(() => devVec3.length!(holdingString)).toThrow(/a\[1\] must be a number, got the string "two"/);
  });
});

describe("development build: NaN and Infinity results", () => {
  /** The line in this file that carries `marker` (a comment on the call's line). */
  const lineOf = (marker: string) =>
    readFileSync(join(repo, THIS_FILE), "utf8")
      .split("\n")
      .findIndex((l) => l.includes(`${marker} */`)) + 1;
  const root = () => development.index as Record<string, Record<string, AnyFunction>>;

  it("warns once per call site for finite inputs that give NaN or Infinity, with the caller's file:line", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { mat4 } = root();
    for (let i = 0; i < 3; i++) mat4!.perspective!(mat4!.create!(), 0, 1, 0.1, 100); /* site-a */
    mat4!.perspective!(mat4!.create!(), 0, 1, 0.1, 100); /* site-b */
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: mat4.perspective(out, fovy, aspect, near, far): out[0] is Infinity from finite arguments, at ${THIS_FILE}:${lineOf("site-a")}`,
      `glmx: mat4.perspective(out, fovy, aspect, near, far): out[0] is Infinity from finite arguments, at ${THIS_FILE}:${lineOf("site-b")}`,
    ]);
    expect(lineOf("site-b")).toBe(lineOf("site-a") + 1);
  });

  it("names an input that already held NaN, by argument and index", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { vec3 } = root();
    vec3!.normalize!(vec3!.create!(), [1, Number.NaN, 0]); /* site-c */
    expect(warn).toHaveBeenCalledTimes(1);
    expect(warn.mock.calls[0]![0]).toBe(
      `glmx: vec3.normalize(out, a): NaN in argument \`a\`[1], so out[0] is NaN, at ${THIS_FILE}:${lineOf("site-c")}`,
    );
  });

  it("reports a returned NaN, and an Infinity input by name", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { vec3, mat4 } = root();
    expect(vec3!.dot!([1, 2, Number.POSITIVE_INFINITY], [0, 0, 0])).toBeNaN(); /* site-d */
    mat4!.translate!(mat4!.create!(), mat4!.create!(), [0, 0, 0]); // finite: no report
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: vec3.dot(a, b): Infinity in argument \`a\`[2], so the result is NaN, at ${THIS_FILE}:${lineOf("site-d")}`,
    ]);
  });

  it("throws instead when glmxDevelopment.nonFinite is 'throw', says nothing when 'silent'", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { mat4 } = root();
    options.glmxDevelopment = { nonFinite: "throw" };
    expect(() => mat4!.perspective!(mat4!.create!(), 0, 1, 0.1, 100)).toThrow(/out\[0\] is Infinity/);
    options.glmxDevelopment = { nonFinite: "silent" };
    mat4!.perspective!(mat4!.create!(), 0, 1, 0.1, 100);
    expect(warn).not.toHaveBeenCalled();
  });

  it("reports the documented null returns only when reportNull is set", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { mat4 } = root();
    expect(mat4!.invert!(mat4!.create!(), new Float32Array(16))).toBeNull();
    expect(warn).not.toHaveBeenCalled();
    options.glmxDevelopment = { reportNull: true };
    expect(mat4!.invert!(mat4!.create!(), new Float32Array(16))).toBeNull(); /* site-e */
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: mat4.invert(out, a): returned null, at ${THIS_FILE}:${lineOf("site-e")}`,
    ]);
  });

  it("names the caller's line in a TypeError too, and does not write out", () => {
    const { mat4, mat3 } = root();
    const out = mat4!.create!();
    const call = () => mat4!.multiply!(out, mat4!.create!(), mat3!.create!()); /* site-f */
    expect(call).toThrow(
      `glmx: mat4.multiply(out, a, b): b has 9 elements, a mat4 needs 16 (a mat3?), at ${THIS_FILE}:${lineOf("site-f")}`,
    );
    expect(Array.from(out as Float32Array)).toEqual(Array.from(mat4!.create!() as Float32Array));
  });
});

describe("development build: the script-tag files", () => {
  it("define glMatrix (and glMatrix.batch) as the production ones do, checked", () => {
    const context = vm.createContext({ console, Float32Array, Float64Array, WebAssembly });
    vm.runInContext(readFileSync(join(dist, "glmx.development.js"), "utf8"), context, {
      filename: "glmx.development.js",
    });
    vm.runInContext(readFileSync(join(dist, "glmx-batch.development.js"), "utf8"), context);
    const prod = vm.createContext({ Float32Array, Float64Array, WebAssembly });
    vm.runInContext(readFileSync(join(dist, "glmx.min.js"), "utf8"), prod);
    vm.runInContext(readFileSync(join(dist, "glmx-batch.min.js"), "utf8"), prod);
    const keys = (g: Record<string, object>) => Object.keys(g).map((ns) => `${ns}: ${Object.keys(g[ns]!).sort()}`);
    const glMatrix = context.glMatrix as Record<string, Record<string, AnyFunction>>;
    expect(keys(glMatrix)).toEqual(keys(prod.glMatrix));
    const page = vm.runInContext(
      `(() => { try { glMatrix.mat4.multiply(glMatrix.mat4.create(), glMatrix.mat4.create(), glMatrix.mat3.create()); }
      catch (e) { return e.message; } })()`,
      context,
      { filename: "page.js" },
    );
    expect(page).toBe("glmx: mat4.multiply(out, a, b): b has 9 elements, a mat4 needs 16 (a mat3?), at page.js:1");
    // a plain array of points computes in production too; a non-number in it does not
    expect(
      Array.from(
        glMatrix.batch!.transformPoints!(new Float32Array(3), [1, 2, 3], glMatrix.mat4!.create!()) as Float32Array,
      ),
    ).toEqual([1, 2, 3]);
    expect(() => glMatrix.batch!.transformPoints!(new Float32Array(3), [1, 2, "z"], glMatrix.mat4!.create!())).toThrow(
      /batch\.transformPoints\(out, points, m(, count)?\): points\[2\] must be a number, got the string "z"/,
    );
  });
});
