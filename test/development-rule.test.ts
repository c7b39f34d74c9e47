/**
 * The development build's one rule (docs/debugging.md, issue 19), on every export:
 * - it throws only where production gives a meaningless result: an input array too short or
 *   not an array, a non-numeric value where a number is read, a typed-array out too short
 *   to hold the result, a required argument missing (each has its own test below, which
 *   shows production's meaningless result beside the development build's TypeError);
 * - it warns, once per call site, where production computes but the call is probably a
 *   mistake (a numeric string);
 * - everything else passes silently and gives production's outcome.
 * The proof: the oracle's inputs (test/harness/kinds.ts, in each container and with out
 * aliasing each input, as test/harness/oracle.ts runs them) and every out idiom of
 * test/types/idioms.generated.ts, run through the production and the development build;
 * the same outcome is required (the same bits, the same return identity, or the same
 * exception), except for the listed throws, counted by reason.
 * Also: reports name the namespace the caller used; a throw leaves no state behind; the
 * domain-check hook.
 */
import { execFileSync } from "node:child_process";
import { existsSync, readdirSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import vm from "node:vm";
import { transformSync } from "esbuild";
import fc from "fast-check";
import { afterEach, beforeAll, describe, expect, it, vi } from "vitest";
import { ARRAY_SIZES, argumentsFor, CONSISTENT_CALLS, type Kind, MODES } from "./harness/kinds.js";
import { type AnyFunction, aliasPairs, CONTAINERS, materialize } from "./harness/oracle.js";

const repo = fileURLToPath(new URL("..", import.meta.url));
const dist = join(repo, "dist");
const THIS_FILE = "test/development-rule.test.ts";
/** Oracle cases per export and mode (GLMX_RUNS overrides). */
const RUNS = Number(process.env.GLMX_RUNS ?? 15);

type Param = [string, string, 1?];
type Entry = [Param[], 1?];
type Module = Record<string, unknown>;
type Namespaces = Record<string, Record<string, AnyFunction>>;

if (!existsSync(join(dist, "esm/development/index.js"))) {
  execFileSync(process.execPath, ["scripts/build.mjs"], { cwd: repo, stdio: "pipe" });
}
const table: Record<string, Record<string, Entry>> = JSON.parse(
  readFileSync(join(dist, "esm/development/signatures.json"), "utf8"),
);
const production: Record<string, Module> = {};
const development: Record<string, Module> = {};
let prodRoot: Namespaces;
let devRoot: Namespaces;

beforeAll(async () => {
  for (const m of Object.keys(table)) {
    production[m] = await import(join(dist, "esm", `${m}.js`));
    development[m] = await import(join(dist, "esm/development", `${m}.js`));
  }
  prodRoot = production.index as unknown as Namespaces;
  devRoot = development.index as unknown as Namespaces;
});

const options = globalThis as { glmxDevelopment?: object };
afterEach(() => {
  delete options.glmxDevelopment;
  vi.restoreAllMocks();
});
/** Both builds' reports silenced, where a test compares outcomes only. */
const quiet = () => {
  options.glmxDevelopment = { nonFinite: "silent", suspicious: "silent" };
};

// --- outcomes ---

/** A value as the comparison sees it: numbers exactly (−0 apart), arrays by container, elements and identity. */
function show(v: unknown, ids: Map<object, number>, depth = 0): string {
  if (typeof v === "number") return Object.is(v, -0) ? "-0" : String(v);
  if (typeof v === "string") return JSON.stringify(v);
  if (typeof v !== "object" && typeof v !== "function") return String(v);
  if (v === null) return "null";
  let id = ids.get(v);
  if (id === undefined) {
    id = ids.size;
    ids.set(v, id);
  }
  if (typeof v === "function") return `#${id} function ${v.name}`;
  const a = v as ArrayLike<unknown>;
  if (typeof a.length !== "number" || depth > 2) return `#${id} ${v.constructor?.name}`;
  return `#${id} ${v.constructor?.name}[${Array.from(a, (x) => show(x, ids, depth + 1)).join(", ")}]`;
}

/** What happened: the log of every glmx call (its arguments after it, its result) and the exception, if any. */
interface Outcome {
  log: string[];
  threw?: unknown;
}

/** A glmx TypeError of the development build. */
const devThrow = (e: unknown): e is TypeError => e instanceof TypeError && e.message.startsWith("glmx: ");

/** The reason of the domain checks' throws on degenerate input. */
const DEGENERATE = "degenerate input (domain check)";

/** The listed reasons a development call may throw where production does not (issue 19). */
const REASONS: Array<[string, RegExp]> = [
  ["typed-array out too short", /: a typed array cannot grow/],
  ["input array too short", / has \d+ elements(, a \w+ needs|: the vector at|: six planes need 24)/],
  // src/development/domain/*.ts: degenerate input whose production result is meaningless (NaN
  // window coordinates from a zero-size viewport, no hit from a zero ray direction or a negative
  // radius); each check has its own test in test/domain-geometry.test.ts
  [
    DEGENERATE,
    /: (viewport \[.*\] has a zero (width|height)|direction is the zero vector|sphere radius \S+ is negative)/,
  ],
  ["not an array", / must be an array/],
  ["non-numeric element or value", / must be a number, got/],
  ["required argument missing", / is missing \(/],
];
function reasonOf(message: string): string {
  return REASONS.find(([, re]) => re.test(message))?.[0] ?? `UNLISTED: ${message}`;
}

/** Tally of a comparison run: calls, and development-only throws by reason. */
class Tally {
  calls = 0;
  same = 0;
  bothThrew = 0;
  devOnly: Record<string, number> = {};
  examples: Record<string, string> = {};
  devOnlyCases: string[] = [];
  /** Compares one case's outcomes; fails on any difference that is not a listed throw. */
  compare(label: string, prod: Outcome, dev: Outcome): void {
    this.calls++;
    if (devThrow(dev.threw) && prod.threw === undefined) {
      const reason = reasonOf(dev.threw.message);
      this.devOnly[reason] = (this.devOnly[reason] ?? 0) + 1;
      this.examples[reason] ??= `${label}: ${dev.threw.message}`;
      this.devOnlyCases.push(`${label}: ${dev.threw.message.replace(/, at .*$/, "")}`);
      // before the throw, the same calls with the same results (run() logs the throwing call itself last)
      const before = dev.log.at(-1)?.startsWith("threw |") ? dev.log.slice(0, -1) : dev.log;
      expect(before, label).toEqual(prod.log.slice(0, before.length));
      return;
    }
    expect(dev.log, label).toEqual(prod.log);
    if (prod.threw !== undefined || dev.threw !== undefined) {
      expect(String(dev.threw), label).toBe(String(prod.threw));
      this.bothThrew++;
      this.examples["the same exception"] ??= `${label}: ${String(prod.threw)}`;
    } else this.same++;
  }
  summary(): string {
    return `${this.calls} calls: ${this.same} the same result, ${this.bothThrew} the same exception, development-only throws ${JSON.stringify(this.devOnly)}`;
  }
}

/** Runs `fn` on its arguments, logging the call: its arguments (after it) and result, ids shared across the run. */
function run(fn: AnyFunction, self: unknown, args: unknown[]): Outcome {
  const ids = new Map<object, number>();
  args.forEach((a) => {
    show(a, ids);
  });
  const log: string[] = [];
  try {
    const r = fn.apply(self, args);
    log.push(`→ ${show(r, ids)} | ${args.map((a) => show(a, ids)).join("; ")}`);
    return { log };
  } catch (e) {
    log.push(`threw | ${args.map((a) => show(a, ids)).join("; ")}`);
    return { log, threw: e };
  }
}

// --- the oracle's inputs, over every export the oracle has kinds for ---

const NEEDS: Record<string, number> = ARRAY_SIZES;
const baseKind = (kind: string) => kind.replace(/^(out|in):/, "");
/** The oracle's kind for a table kind, or undefined where the oracle has none. */
function oracleKind(kind: string): Kind | undefined {
  if (baseKind(kind) in NEEDS) return kind as Kind;
  if (kind === "number") return "number";
  if (kind === "number|null") return "positive";
  if (kind === "string:xyz|xzy|yxz|yzx|zxy|zyx") return "order";
  return undefined;
}

const totals = { oracle: new Tally(), idioms: new Tally(), issue: new Tally() };

/** A fixed valid argument of a table kind (for the exports the oracle has no kinds for). */
function fixedArgument(kind: string, name: string): unknown {
  const base = baseKind(kind);
  const fill = (a: Float32Array | Float64Array) => a.map((_, i) => 0.5 + 0.25 * i - 0.0625 * i * i);
  if (base in NEEDS) return fill(new Float64Array(NEEDS[base]!));
  if (base === "numbers" || base.startsWith("strided:")) return fill(new Float64Array(24)); // 24: six planes
  if (base === "f32") return fill(new Float32Array(48));
  if (kind === "number|falsy") return 0;
  if (kind === "number" || kind === "number|null") return name === "count" ? 2 : 1;
  if (kind.startsWith("string:")) return kind.slice(7).split("|")[0];
  if (kind === "function") return (out: number[], a: number[]) => out.fill(a[0]! * 2, 0, 1);
  if (kind.startsWith("object:"))
    return Object.fromEntries(
      kind
        .slice(7)
        .split(",")
        .map((f) => [f, 30]),
    );
  if (kind === "object") return {};
  if (kind.startsWith("typed:")) {
    const type = kind.slice(6).split("|")[0]!;
    return new (globalThis as unknown as Record<string, new (n: number) => unknown>)[type]!(4);
  }
  return undefined;
}

describe("the rule over every export: the oracle's inputs through both builds", () => {
  const skipped: string[] = [];
  for (const m of Object.keys(table).filter((m) => Object.keys(table[m]!).length > 0)) {
    it(`${m}: every export the oracle has inputs for, in every mode, container and aliasing`, () => {
      quiet();
      const tally = totals.oracle;
      const before = tally.calls;
      let fed = 0;
      for (const [name, entry] of Object.entries(table[m]!)) {
        const kinds = entry[0].map((p) => oracleKind(p[1]));
        if (name === "random" || kinds.includes(undefined)) {
          skipped.push(`${m}.${name}`);
          continue;
        }
        fed++;
        const prodNs = production[m]!;
        const devNs = development[m]!;
        const sig = kinds as Kind[];
        const aliases: Array<[number, number] | undefined> = [undefined, ...aliasPairs(sig)];
        for (const mode of MODES) {
          fc.assert(
            fc.property(argumentsFor(sig, mode), (values) => {
              for (const container of CONTAINERS) {
                for (const alias of aliases) {
                  const make = () => {
                    const prepared = alias ? values.map((v, i) => (i === alias[0] ? values[alias[1]] : v)) : values;
                    const args = materialize(prepared, sig, container);
                    if (alias) args[alias[1]] = args[alias[0]];
                    return args;
                  };
                  const label = `${m}.${name} ${mode} ${container}${alias ? ` out=arg${alias[1]}` : ""}`;
                  tally.compare(
                    label,
                    run(prodNs[name] as AnyFunction, prodNs, make()),
                    run(devNs[name] as AnyFunction, devNs, make()),
                  );
                }
              }
            }),
            { numRuns: RUNS },
          );
        }
      }
      // every module with a function the oracle can feed ran it (glmx/animation has none: keyframe arrays)
      if (fed > 0) expect(tally.calls).toBeGreaterThan(before);
    });
  }

  it("runs the exports the oracle has no kinds for on fixed valid arguments, with the same outcome", () => {
    quiet();
    let calls = 0;
    for (const n of skipped) {
      const [m, name] = [n.slice(0, n.lastIndexOf(".")), n.slice(n.lastIndexOf(".") + 1)];
      if (/^(random|setMatrixArrayType|setBackend)$/.test(name)) continue; // Math.random; global state
      const entry = table[m]![name]!;
      const make = () => CONSISTENT_CALLS[n]?.() ?? entry[0].map(([pname, kind]) => fixedArgument(kind, pname));
      totals.oracle.compare(
        n,
        run(production[m]![name] as AnyFunction, production[m], make()),
        run(development[m]![name] as AnyFunction, development[m], make()),
      );
      calls++;
    }
    expect(calls).toBeGreaterThan(40);
  });

  it("covers every export but those whose parameters the oracle has no kinds for (run by the idioms and the named tests)", () => {
    // forEach (a callback), batch (Float32Array buffers), the Euler sequences, random, the
    // array-type setter, perspectiveFromFieldOfView, mat2.LDU (its D passes unchecked, as "any"), the
    // six-plane outs and the AABB and point arrays of picking (arrays of any length):
    // the idiom calls and the tests below run them
    const unexpected = skipped.filter(
      (n) =>
        !n.startsWith("batch.") &&
        !n.startsWith("animation.") && // keyframe arrays: CONSISTENT_CALLS, the idioms and test/animation.test.ts
        !n.startsWith("bvh.") && // trees: test/bvh-development.test.ts runs every export through both builds
        !/\.(forEach|random|setMatrixArrayType|perspectiveFromFieldOfView|getFrustumPlanes\w*|\w*AABB\w*|aabb\w*|boundingSphereFromPoints|\w*Euler\w*|\w*Padded\w*|EnableSwizzles|LDU)$/.test(
          n,
        ),
    );
    expect(unexpected).toEqual([]);
    expect(totals.oracle.calls).toBeGreaterThan(0); // run after the oracle's tests, not alone
    console.log(`oracle: no kinds for ${skipped.length} exports: ${skipped.join(", ")}`);
    console.log(`oracle through both builds: ${totals.oracle.summary()}`);
    // valid inputs, NaN and Infinity included: never a throw, but a domain check's on degenerate
    // geometry (the oracle's special values include zero-size viewports and zero directions)
    expect(Object.keys(totals.oracle.devOnly).filter((r) => r !== DEGENERATE)).toEqual([]);
  });
});

// --- every out idiom of issue 16 (test/types/idioms.generated.ts), run ---

/** The idiom module, compiled once, instantiated over a given glmx (a namespace recorder). */
function loadIdioms(): (glmx: Namespaces, sink: (...values: unknown[]) => void) => Record<string, () => void> {
  const source = readFileSync(join(repo, "test/types/idioms.generated.ts"), "utf8");
  const { code } = transformSync(source, { loader: "ts", format: "cjs", target: "es2020" });
  const factory = vm.runInThisContext(`(function (exports, require, module, sink) {\n${code}\n})`, {
    filename: "test/types/idioms.generated.ts",
  }) as (e: object, r: (id: string) => unknown, m: { exports: object }, s: unknown) => void;
  return (glmx, sink) => {
    const module = { exports: {} as Record<string, () => void> };
    factory(module.exports, (id) => (id === "glmx" ? glmx : createRequire(import.meta.url)(id)), module, sink);
    return module.exports;
  };
}

/** The root namespaces, each function logging its calls (arguments after it, result) into `state.log`. */
function recorder(root: Namespaces, state: { log: string[]; ids: Map<object, number> }): Namespaces {
  const out: Namespaces = {};
  for (const [ns, mod] of Object.entries(root)) {
    if (/^[A-Z]/.test(ns) || typeof mod !== "object") continue;
    out[ns] = {};
    for (const [name, fn] of Object.entries(mod)) {
      if (typeof fn !== "function") continue;
      out[ns]![name] = function (this: unknown, ...args: unknown[]) {
        // called through its namespace object, as the idiom's code does
        const r = fn.apply(mod, args);
        state.log.push(`${ns}.${name} → ${show(r, state.ids)} | ${args.map((a) => show(a, state.ids)).join("; ")}`);
        return r;
      };
    }
  }
  return out;
}

describe("the rule over every out idiom: test/types/idioms.generated.ts run through both builds", () => {
  it("gives the same outcome in both builds, or a listed development-only throw, for every idiom call", () => {
    quiet();
    const instantiate = loadIdioms();
    /** One instance of the idioms per build, logging into the current case's log. */
    const instanceOf = (root: Namespaces) => {
      const state = { log: [] as string[], ids: new Map<object, number>() };
      const idioms = instantiate(recorder(root, state), (...values) => {
        state.log.push(`sink ${values.map((v) => show(v, state.ids)).join("; ")}`);
      });
      return (name: string): Outcome => {
        state.log = [];
        state.ids = new Map();
        try {
          idioms[name]!();
          return { log: state.log };
        } catch (e) {
          return { log: state.log, threw: e };
        }
      };
    };
    const prodIdioms = instanceOf(prodRoot);
    const devIdioms = instanceOf(devRoot);
    const names = Object.keys(instantiate(recorder(prodRoot, { log: [], ids: new Map() }), () => undefined));
    expect(names.length).toBeGreaterThan(2000);
    const tally = totals.idioms;
    let calls = 0;
    /** random draws from Math.random, which glMatrix.RANDOM captured: its idioms compare all but the values. */
    const values = (o: Outcome): Outcome => ({
      ...o,
      log: o.log.map((l) => l.replace(/(?<![#\w.])-?\d+(\.\d+)?(e[+-]?\d+)?|NaN/g, "n")),
    });
    for (const name of names) {
      let prod = prodIdioms(name);
      let dev = devIdioms(name);
      if (/_random_/.test(name)) [prod, dev] = [values(prod), values(dev)];
      calls += prod.log.filter((l) => !l.startsWith("sink")).length;
      tally.compare(name, prod, dev);
    }
    console.log(
      `idioms through both builds: ${names.length} idiom functions, ${calls} glmx calls in production; ${tally.summary()}`,
    );
    for (const [reason, example] of Object.entries(tally.examples)) console.log(`  e.g. ${reason}: ${example}`);
    console.log(`  development-only throws:\n    ${tally.devOnlyCases.join("\n    ")}`);
    expect(Object.keys(tally.devOnly).filter((r) => r.startsWith("UNLISTED"))).toEqual([]);
    // the out idioms themselves ([] and new Array(n) included) never throw: only reads of holes
    // (forEach over new Array(n)) do, as listed
    expect(Object.keys(tally.devOnly)).toEqual(["non-numeric element or value"]);
    expect(tally.calls).toBe(names.length);
  });

  it("runs the issue's two calls verbatim, silently, with production's result", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const call = (glmx: Namespaces) => {
      const { vec4, mat4 } = glmx as Record<string, Record<string, AnyFunction>> & Namespaces;
      const invProj = mat4!.invert!(mat4!.create!(), mat4!.perspective!(mat4!.create!(), 1, 1.5, 0.1, 100));
      const point = [1, -1, 0.5, 1];
      const m = mat4!.fromTranslation!(mat4!.create!(), [1, 2, 3]);
      const v = [2, 3, 4];
      // biome-ignore lint/suspicious/noExplicitAny: the client's code, verbatim
      const transformed = vec4!.transformMat4!([], point, invProj) as any;
      const scaled = mat4!.scale!([], m, v);
      return [Array.from(transformed), Array.from(scaled as number[])];
    };
    const prod = call(prodRoot);
    const dev = call(devRoot);
    expect(dev).toEqual(prod);
    expect(prod[0]).toHaveLength(4);
    expect(prod[1]).toHaveLength(16);
    expect(warn).not.toHaveBeenCalled();
    totals.issue.calls += 2;
  });

  it("runs forEach with null stride, offset and count, as production and gl-matrix do", async () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const gl = (await import("gl-matrix")) as unknown as Namespaces;
    const a = () => [1, 2, 3, 4, 5, 6];
    const fn = (out: number[], x: number[]) => {
      out[0] = x[0]! * 2;
    };
    const results = [gl, prodRoot, devRoot].map((ns) => ns.vec3!.forEach!(a(), null, null, null, fn));
    expect(results[2]).toEqual(results[0]);
    expect(results[1]).toEqual(results[0]);
    expect(results[0]).toEqual([2, 2, 3, 8, 5, 6]); // the vectors at 0 and 3
    // undefined and 0 too, and no arg at all
    expect(devRoot.vec3!.forEach!(a(), undefined, 0, undefined, fn)).toEqual(results[0]);
    expect(devRoot.vec2!.forEach!([1, 2, 3, 4], 0, 0, 0, fn)).toEqual([2, 2, 6, 4]);
    expect(warn).not.toHaveBeenCalled();
  });

  it("summarizes", () => {
    console.log(
      `development rule, both builds: oracle ${totals.oracle.calls} calls, idioms ${totals.idioms.calls} idiom functions, issue ${totals.issue.calls}; development-only throws: ${JSON.stringify(totals.idioms.devOnly)} (oracle: ${JSON.stringify(totals.oracle.devOnly)})`,
    );
  });
});

// --- each listed throw, with production's meaningless result beside it ---

/** The TypeError a call throws in the development build (and that it throws one). */
function devError(call: () => unknown): string {
  try {
    call();
  } catch (e) {
    expect(devThrow(e), String(e)).toBe(true);
    return (e as Error).message;
  }
  throw new Error("no throw");
}

describe("the listed throws, each where production's result is meaningless", () => {
  it("an input array too short: production reads undefined and gives NaN", () => {
    const out = prodRoot.vec3!.add!([], [1, 2], [1, 2, 3]) as number[];
    expect(out[2]).toBeNaN();
    expect(devError(() => devRoot.vec3!.add!([], [1, 2], [1, 2, 3]))).toMatch(
      /^glmx: vec3\.add\(out, a, b\): a has 2 elements, a vec3 needs 3 \(a vec2\?\), at test\/development-rule\.test\.ts:\d+$/,
    );
    // forEach's selected vectors past the end of the array: production reads undefined there
    expect(prodRoot.vec3!.forEach!([1, 2, 3, 4], 3, 0, 2, (o: number[]) => o)).toHaveLength(6);
    expect(devError(() => devRoot.vec3!.forEach!([1, 2, 3, 4], 3, 0, 2, (o: number[]) => o))).toContain(
      "a has 4 elements: the vector at 3 reads a[3] … a[5], past its end",
    );
  });

  it("not an array: production reads undefined elements (or throws its own error)", () => {
    expect(prodRoot.vec3!.length!(5)).toBeNaN();
    expect(devError(() => devRoot.vec3!.length!(5))).toContain(
      "a must be an array or typed array of 3 numbers (a vec3), got 5",
    );
  });

  it("a non-numeric element or value: production computes NaN", () => {
    expect((prodRoot.vec3!.scale!([], [1, 2, 3], "two") as number[])[0]).toBeNaN();
    expect(devError(() => devRoot.vec3!.scale!([], [1, 2, 3], "two"))).toContain(
      'b must be a number, got the string "two"',
    );
    expect(prodRoot.vec3!.dot!([1, {}, 3], [1, 1, 1])).toBeNaN();
    expect(devError(() => devRoot.vec3!.dot!([1, {}, 3], [1, 1, 1]))).toContain("a[1] must be a number, got a object");
    // holes: forEach over new Array(n) reads undefined
    expect(devError(() => devRoot.vec3!.forEach!(new Array(6), 0, 0, 0, (o: number[]) => o))).toContain(
      "a[0] must be a number, got undefined",
    );
  });

  it("a typed-array out too short: production's writes past its end are lost", () => {
    const out = new Float32Array(3);
    prodRoot.vec4!.transformMat4!(out, [1, 2, 3, 4], prodRoot.mat4!.create!());
    expect(Array.from(out)).toEqual([1, 2, 3]); // w is gone
    expect(
      devError(() => devRoot.vec4!.transformMat4!(new Float32Array(3), [1, 2, 3, 4], devRoot.mat4!.create!())),
    ).toMatch(
      /out has 3 elements, a vec4 needs 4 \(a vec3\?\): a typed array cannot grow, so the writes past its end would be lost/,
    );
  });

  it("a required argument missing: production computes with undefined", () => {
    expect((prodRoot.vec3!.scale!([], [1, 2, 3]) as number[])[0]).toBeNaN();
    expect(devError(() => devRoot.vec3!.scale!([], [1, 2, 3]))).toContain("b is missing (2 arguments given, 3 needed)");
  });
});

describe("what passes silently, and what warns", () => {
  it("passes a plain Array out of any length, longer inputs, IndexedCollections and extra arguments", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { vec3, mat4 } = devRoot;
    const I = mat4!.create!();
    for (const out of [[], new Array(2), new Array(16), [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 9, 9]]) {
      const r = mat4!.multiply!(out, I, I) as number[];
      expect(r).toBe(out);
      expect(Array.from(r).slice(0, 16)).toEqual(Array.from(I as Float32Array));
    }
    expect(vec3!.add!([], [1, 2, 3, 99], new Float32Array([1, 1, 1, 1, 1]))).toEqual([2, 3, 4]);
    expect(vec3!.length!({ length: 3, 0: 3, 1: 4, 2: 0 })).toBe(5);
    expect(vec3!.add!([], [1, 2, 3], [1, 1, 1], "extra", 4)).toEqual([2, 3, 4]);
    // null, undefined or 0 where gl-matrix reads the parameter as optional
    expect(Array.from(mat4!.perspective!([], 1, 1, 0.1, null) as number[])).toEqual(
      Array.from(prodRoot.mat4!.perspective!([], 1, 1, 0.1, null) as number[]),
    );
    expect(vec3!.random!([])).toHaveLength(3);
    expect(Array.from(devRoot.quat!.fromEuler!([], 10, 20, 30, undefined) as number[])).toEqual(
      Array.from(prodRoot.quat!.fromEuler!([], 10, 20, 30, undefined) as number[]),
    );
    expect(warn).not.toHaveBeenCalled();
  });

  it("warns once per call site for a numeric string, and returns production's result", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { vec3 } = devRoot;
    const results: unknown[] = [];
    for (let i = 0; i < 3; i++) results.push(vec3!.scale!([], [1, 2, 3], "2")); /* site-s */
    expect(results[0]).toEqual(prodRoot.vec3!.scale!([], [1, 2, 3], "2"));
    expect(results[0]).toEqual([2, 4, 6]);
    const line =
      readFileSync(join(repo, THIS_FILE), "utf8")
        .split("\n")
        .findIndex((l) => l.includes("/* site-s */")) + 1;
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: vec3.scale(out, a, b): b is the string "2", not a number (production converts it, or joins it as text where it adds), at ${THIS_FILE}:${line}`,
    ]);
    options.glmxDevelopment = { suspicious: "throw" };
    expect(() => vec3!.scale!([], [1, 2, 3], "2")).toThrow(/b is the string "2"/);
  });
});

// --- report names: the namespace the caller used ---

describe("reports name the namespace the caller used, for every function shared by namespaces", () => {
  /** Each production function exported by two or more root namespaces, with those namespaces. */
  function shared(root: Namespaces): Array<{ fn: unknown; names: Array<[string, string]> }> {
    const byFn = new Map<unknown, Array<[string, string]>>();
    for (const [ns, mod] of Object.entries(root)) {
      if (/^[A-Z]/.test(ns) || typeof mod !== "object") continue;
      for (const [name, fn] of Object.entries(mod)) {
        if (typeof fn === "function") byFn.set(fn, [...(byFn.get(fn) ?? []), [ns, name]]);
      }
    }
    return [...byFn].filter(([, n]) => new Set(n.map(([ns]) => ns)).size > 1).map(([fn, names]) => ({ fn, names }));
  }

  /** The message of a call with no arguments (every shared function has a required parameter). */
  const failure = (call: () => unknown) => {
    try {
      call();
    } catch (e) {
      return (e as Error).message;
    }
    return "no error";
  };

  for (const format of ["esm", "cjs"] as const) {
    it(`${format}: each shared function, called through each namespace, is reported under that namespace`, () => {
      const root =
        format === "esm"
          ? devRoot
          : (createRequire(import.meta.url)(join(dist, "cjs/development/index.js")) as Namespaces);
      const list = shared(prodRoot);
      expect(list.length).toBeGreaterThanOrEqual(12); // quat and vec4 (add, dot, fromValues, …), with their aliases
      let checked = 0;
      for (const { names } of list) {
        for (const [ns, name] of names) {
          const message = failure(() => root[ns]![name]!());
          expect(message, `${ns}.${name}`).toMatch(new RegExp(`^glmx: ${ns}\\.\\w+\\(`));
          checked++;
        }
        // still one object, as in production
        const [first, ...rest] = names;
        for (const [ns, name] of rest) expect(root[ns]![name], `${ns}.${name}`).toBe(root[first![0]]![first![1]]);
      }
      // a class's static method that is the namespace's function (Quat.add: the classes' copy of quat.add) names the class
      let statics = 0;
      for (const [cls, C] of Object.entries(root)) {
        if (!/^[A-Z]/.test(cls) || typeof C !== "function") continue;
        const P = (prodRoot as unknown as Record<string, Record<string, unknown>>)[cls]!;
        for (const [name, fn] of Object.entries(prodRoot[cls.toLowerCase()] ?? {})) {
          if (typeof fn !== "function" || String(P[name]) !== String(fn) || fn.length === 0) continue;
          expect(
            failure(() => (C as unknown as Record<string, AnyFunction>)[name]!()),
            `${cls}.${name}`,
          ).toMatch(new RegExp(`^glmx: ${cls}\\.\\w+\\(`));
          statics++;
        }
      }
      expect(statics).toBeGreaterThan(100);
      console.log(
        `${format}: ${list.length} functions shared by namespaces, ${checked} namespace-qualified names and ${statics} class statics reported as called`,
      );
      expect(failure(() => root.vec4!.fromValues!(1, 2, 3))).toMatch(
        /^glmx: vec4\.fromValues\(x, y, z, w\): w is missing/,
      );
      expect(failure(() => root.quat!.fromValues!(1, 2, 3))).toMatch(
        /^glmx: quat\.fromValues\(x, y, z, w\): w is missing/,
      );
    });
  }

  it("names every namespace that shares the function where the call does not say (a bare imported function)", () => {
    const { fromValues } = devRoot.vec4!;
    let message = "";
    try {
      fromValues!(1, 2, 3);
    } catch (e) {
      message = (e as Error).message;
    }
    expect(message).toMatch(/^glmx: quat\.fromValues or vec4\.fromValues\(x, y, z, w\): w is missing/);
  });

  it("reports a NaN result under the namespace used too", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    devRoot.vec4!.fromValues!(1, 2, 3, Number.NaN);
    expect(warn.mock.calls[0]![0]).toMatch(/^glmx: vec4\.fromValues\(x, y, z, w\): NaN in argument `w`/);
  });
});

// --- no hang: a throw leaves nothing behind ---

describe("a throw leaves no state that makes later calls fail or wait", () => {
  const limit = (Error as { stackTraceLimit?: number }).stackTraceLimit;

  it("after a check's TypeError, valid calls run and report as before", () => {
    const { vec3 } = devRoot;
    for (let i = 0; i < 100; i++) expect(() => vec3!.add!([], [1], [1, 2, 3])).toThrow(TypeError);
    expect(vec3!.add!([], [1, 2, 3], [1, 1, 1])).toEqual([2, 3, 4]);
    expect((Error as { stackTraceLimit?: number }).stackTraceLimit).toBe(limit);
  });

  it("a throw inside forEach's callback reaches the caller unchanged, and the next forEach runs", () => {
    const { vec3 } = devRoot;
    const boom = new Error("boom");
    expect(() =>
      vec3!.forEach!([1, 2, 3, 4, 5, 6], 0, 0, 0, () => {
        throw boom;
      }),
    ).toThrow(boom);
    // the callback is glmx's own checked function, failing inside forEach
    expect(() => vec3!.forEach!([1, 2, 3], 0, 0, 0, vec3!.scale!)).toThrow(/vec3\.scale\(out, a, b\): b is missing/);
    // nonFinite "throw" inside the callback
    options.glmxDevelopment = { nonFinite: "throw" };
    expect(() => vec3!.forEach!([0, 0, 0], 0, 0, 0, vec3!.inverse!)).toThrow(/out\[0\] is Infinity/);
    delete options.glmxDevelopment;
    expect(vec3!.forEach!([1, 2, 3, 4, 5, 6], 0, 0, 0, (o: number[], a: number[]) => vec3!.scale!(o, a, 2))).toEqual([
      2, 4, 6, 8, 10, 12,
    ]);
    expect((Error as { stackTraceLimit?: number }).stackTraceLimit).toBe(limit);
  });

  it("a user's Error.prepareStackTrace that throws, or that calls glmx, neither breaks nor loops", () => {
    const E = Error as { prepareStackTrace?: unknown; stackTraceLimit?: number };
    const saved = E.prepareStackTrace;
    const { vec3 } = devRoot;
    try {
      E.prepareStackTrace = () => {
        throw new Error("broken source-map support");
      };
      expect(() => vec3!.add!([], [1], [1, 2, 3])).toThrow(
        /^glmx: vec3\.add\(out, a, b\): a has 1 elements, a vec3 needs 3$/,
      );
      expect(E.stackTraceLimit).toBe(limit);
      let depth = 0;
      E.prepareStackTrace = (_e: unknown, frames: unknown[]) => {
        depth++;
        try {
          vec3!.add!([], [1], [1, 2, 3]); // re-enters the check, which reads a stack again
        } catch {
          // expected
        }
        return `at ${frames.length}`;
      };
      expect(() => vec3!.add!([], [1], [1, 2, 3])).toThrow(TypeError);
      expect(depth).toBe(1);
    } finally {
      E.prepareStackTrace = saved;
    }
    expect(() => vec3!.add!([], [1], [1, 2, 3])).toThrow(/, at test\/development-rule\.test\.ts:\d+$/);
  });
});

// --- the domain-check hook ---

describe("domain checks (src/development/domain/*.ts)", () => {
  it("the generated domain.js lists every file of src/development/domain, and each module hands them over", () => {
    const folder = join(repo, "src/development/domain");
    const files = existsSync(folder)
      ? readdirSync(folder)
          .filter((f) => f.endsWith(".ts") && !f.endsWith(".d.ts"))
          .map((f) => f.slice(0, -3))
          .sort()
      : [];
    const esm = readFileSync(join(dist, "esm/development/domain.js"), "utf8");
    expect([...esm.matchAll(/from "\.\/domain\/([\w-]+)\.js"/g)].map((m) => m[1])).toEqual(files);
    const cjs = readFileSync(join(dist, "cjs/development/domain.js"), "utf8");
    expect([...cjs.matchAll(/require\("\.\/domain\/([\w-]+)\.js"\)/g)].map((m) => m[1])).toEqual(files);
    for (const m of ["vec3", "mat4", "batch", "classes/index"]) {
      expect(readFileSync(join(dist, "esm/development", `${m}.js`), "utf8"), m).toMatch(/, domains\)/);
    }
  });

  it("runs a registered check after the generic ones, keyed by the namespace used, and throws in the standard format", async () => {
    const { registerDomainChecks } = (await import(join(dist, "esm/development/check.js"))) as {
      registerDomainChecks(checks: Record<string, (args: readonly unknown[]) => string | undefined>): void;
    };
    // a fixture, as src/development/domain/<feature>.ts would export it; fires on a sentinel only
    const SENTINEL = 12345.5;
    registerDomainChecks({
      "vec4.scale": (args) => (args[2] === SENTINEL ? `b = ${SENTINEL} is the fixture's forbidden factor` : undefined),
    });
    const { vec4, quat } = devRoot;
    expect(devError(() => vec4!.scale!([], [1, 2, 3, 4], SENTINEL))).toMatch(
      /^glmx: vec4\.scale\(out, a, b\): b = 12345\.5 is the fixture's forbidden factor, at test\/development-rule\.test\.ts:\d+$/,
    );
    // quat.scale is the same function, but the check is vec4's
    expect(quat!.scale!([], [1, 2, 3, 4], SENTINEL)).toHaveLength(4);
    // the generic checks first
    expect(devError(() => vec4!.scale!([], [1, 2], SENTINEL))).toContain("a has 2 elements");
    expect(vec4!.scale!([], [1, 2, 3, 4], 2)).toEqual([2, 4, 6, 8]);
  });
});
