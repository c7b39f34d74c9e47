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
import { BATCH_WITHOUT_ARRAYS, type BatchPacking, batchCalls } from "./harness/batch-calls.js";
import { ARRAY_SIZES, argumentsFor, CONSISTENT_CALLS, type Kind, MODES } from "./harness/kinds.js";
import { type AnyFunction, aliasPairs, CONTAINERS, materialize } from "./harness/oracle.js";
import { indices, type ParamReads, READS } from "./harness/reads.js";
import { seeded } from "./harness/seeded.js";

const repo = fileURLToPath(new URL("..", import.meta.url));
const dist = join(repo, "dist");
const THIS_FILE = "test/development-rule.test.ts";
/** Oracle cases per export and mode (GLMX_RUNS overrides). */
const RUNS = Number(process.env.GLMX_RUNS ?? 15);

type Param = [string, string, 1?];
type Entry = [Param[], 1?];
type Module = Record<string, unknown>;
type Namespaces = Record<string, Record<string, AnyFunction>>;
type BatchModule = BatchPacking & Record<string, unknown> & { hasWasmSimd(): boolean; setBackend(b: string): void };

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
/** The line of this file that holds `marker` (a call site's comment). */
const lineOf = (marker: string) =>
  readFileSync(join(repo, THIS_FILE), "utf8")
    .split("\n")
    .findIndex((l) => l.includes(marker)) + 1;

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
  ["input array too short", / has \d+ elements(, a \w+ needs|: six planes need 24)/],
  // src/development/domain/*.ts: degenerate input whose production result is meaningless (NaN
  // window coordinates from a zero-size viewport, no hit from a zero ray direction or a negative
  // radius); each check has its own test in test/domain-geometry.test.ts
  [
    DEGENERATE,
    /: (viewport \[.*\] has a zero (width|height)|direction is the zero vector|sphere radius \S+ is negative)/,
  ],
  // batch: an index the backends read differently (js as it is, wasm as its integer array holds it)
  ["index not a finite number", /: \w+\[\d+\] is (NaN|-?Infinity): the js backend reads it as /],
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
      if (/^(random|setMatrixArrayType|setBackend|setRelaxedSimd)$/.test(name)) continue; // Math.random; global state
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

/** An idiom module (test/types/*.generated.ts), compiled once, instantiated over a given glmx (a namespace recorder). */
function loadIdioms(
  file = "test/types/idioms.generated.ts",
): (glmx: Namespaces, sink: (...values: unknown[]) => void) => Record<string, () => void> {
  const source = readFileSync(join(repo, file), "utf8");
  const { code } = transformSync(source, { loader: "ts", format: "cjs", target: "es2020" });
  const factory = vm.runInThisContext(`(function (exports, require, module, sink) {\n${code}\n})`, {
    filename: file,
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

/** One instance of an idiom module over a build's root, each idiom run logging into its own outcome. */
function idiomRunner(instantiate: ReturnType<typeof loadIdioms>, root: Namespaces): (name: string) => Outcome {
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
}

describe("the rule over every out idiom: test/types/idioms.generated.ts run through both builds", () => {
  it("gives the same outcome in both builds, or a listed development-only throw, for every idiom call", () => {
    quiet();
    const instantiate = loadIdioms();
    const prodIdioms = idiomRunner(instantiate, prodRoot);
    const devIdioms = idiomRunner(instantiate, devRoot);
    const names = Object.keys(instantiate(recorder(prodRoot, { log: [], ids: new Map() }), () => undefined));
    expect(names.length).toBeGreaterThan(2000);
    // issue 26: forEach over buffers that are not a whole number of vectors (3 vecN × 2 layouts × 3 containers)
    expect(names.filter((n) => n.includes("_forEach_partial_"))).toHaveLength(18);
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

  it("batch's idioms (test/types/out-types.generated.ts: untyped plain arrays, as JavaScript passes them), on js and wasm: the same outcome, never a throw", () => {
    quiet();
    const instantiate = loadIdioms("test/types/out-types.generated.ts");
    const prodIdioms = idiomRunner(instantiate, prodRoot);
    const devIdioms = idiomRunner(instantiate, devRoot);
    const names = Object.keys(instantiate(recorder(prodRoot, { log: [], ids: new Map() }), () => undefined)).filter(
      (n) => n.startsWith("batch_"),
    );
    expect(names.filter((n) => /_untyped(Empty|Literal|NewArray|All)$/.test(n)).length).toBeGreaterThanOrEqual(4 * 20);
    const tally = new Tally();
    const batch = prodRoot.batch as unknown as { setBackend(b: string): void; hasWasmSimd(): boolean };
    try {
      for (const backend of batch.hasWasmSimd() ? ["js", "wasm"] : ["js"]) {
        batch.setBackend(backend);
        for (const name of names) {
          const prod = prodIdioms(name);
          expect(prod.threw, `${name} ${backend}`).toBeUndefined();
          tally.compare(`${name} ${backend}`, prod, devIdioms(name));
        }
      }
    } finally {
      batch.setBackend("auto");
    }
    console.log(`batch idioms through both builds: ${tally.summary()}`);
    // the idiom's own call gives production's result (compared above); only the follow-up
    // transformPoints(r, r, m) of a new Array(n) out reads the holes production left in it
    expect(Object.keys(tally.devOnly)).toEqual(["non-numeric element or value"]);
    for (const c of tally.devOnlyCases) {
      expect(c).toMatch(
        /^batch_\w+_untypedNewArray (js|wasm): glmx: batch\.transformPoints\(.*\): points\[\d+\] must be a number, got undefined$/,
      );
    }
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

  it("a batch index that is not a finite number, where the backends read it differently: production's result depends on the backend", () => {
    const prod = production.batch as unknown as BatchModule & Record<string, AnyFunction>;
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    const local = Float32Array.from({ length: 48 }, (_, i) => 1 + (i % 5));
    const parents = () => new Float64Array([-1, 0, Number.NaN]);
    const mats = Float32Array.from({ length: 32 }, (_, i) => (i % 5 === 0 ? 2 : 0.5));
    const joints = () => new Float64Array([Number.NaN, 1, 0, 0]);
    const skin = () =>
      prod.skinPoints!(new Float32Array(3), new Float32Array([1, 2, 3]), mats, joints(), [0.5, 0.5, 0, 0]);
    const world: Record<string, Float32Array> = {};
    const skinned: Record<string, Float32Array> = {};
    try {
      for (const backend of ["js", "wasm"]) {
        prod.setBackend(backend);
        world[backend] = prod.worldMatrices!(new Float32Array(48), local, parents()) as Float32Array;
        skinned[backend] = skin() as Float32Array;
      }
    } finally {
      prod.setBackend("auto");
    }
    // js: node 2 a root (its local matrix); wasm: the child of node 0 (an Int32Array holds NaN as 0)
    expect(Array.from(world.js!.subarray(32))).toEqual(Array.from(local.subarray(32)));
    expect(Array.from(world.wasm!.subarray(32))).not.toEqual(Array.from(local.subarray(32)));
    // js: no joint matrix, NaN; wasm: joint 0
    expect(skinned.js![0]).toBeNaN();
    expect(Number.isFinite(skinned.wasm![0])).toBe(true);
    expect(devError(() => dev.worldMatrices!(new Float32Array(48), local, parents()))).toContain(
      "parents[2] is NaN: the js backend reads it as no parent (node 2 a root), the wasm backend as node 0 (an Int32Array holds 0); an index must be a finite number",
    );
    expect(
      devError(() =>
        dev.skinPoints!(new Float32Array(3), new Float32Array([1, 2, 3]), mats, joints(), [0.5, 0.5, 0, 0]),
      ),
    ).toContain(
      "joints[0] is NaN: the js backend reads it as no joint matrix (NaN), the wasm backend as joint 0 (a Uint16Array holds 0)",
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
    const line = lineOf("/* site-s */");
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: vec3.scale(out, a, b): b is the string "2", not a number (production converts it, or joins it as text where it adds), at ${THIS_FILE}:${line}`,
    ]);
    options.glmxDevelopment = { suspicious: "throw" };
    expect(() => vec3!.scale!([], [1, 2, 3], "2")).toThrow(/b is the string "2"/);
  });
});

// --- batch: any array of numbers in every array parameter (issue 26) ---

describe("batch functions given plain Arrays and indexed collections: the same outcome in both builds, on both backends", () => {
  it("every batch function that takes arrays, each array and all at once, on js and wasm: no throw, no warning, production's result", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const prod = production.batch as unknown as BatchModule;
    const dev = development.batch as unknown as BatchModule;
    const names = Object.keys(batchCalls(prod, seeded(1), 1));
    const exported = Object.keys(table.batch!).filter((k) => !BATCH_WITHOUT_ARRAYS.includes(k));
    expect(names.sort()).toEqual(exported.sort());
    const tally = new Tally();
    const containers: Array<[string, (a: ArrayLike<number>) => unknown]> = [
      ["number[]", (a) => Array.from(a)],
      ["an indexed collection", (a) => Object.assign({ length: a.length }, Array.from(a))],
    ];
    const backends = prod.hasWasmSimd() ? ["js", "wasm"] : ["js"];
    try {
      for (const backend of backends) {
        prod.setBackend(backend);
        for (const name of names) {
          for (const [n, seed] of [
            [5, 1],
            [37, 2],
          ] as const) {
            const make = (b: BatchModule) => batchCalls(b, seeded(seed), n)[name]!();
            const { arrays } = make(prod);
            for (const [cname, container] of containers) {
              for (const which of [...arrays.map((i) => [i]), arrays]) {
                const args = (b: BatchModule) =>
                  make(b).args.map((a, i) => (which.includes(i) ? container(a as ArrayLike<number>) : a));
                const label = `batch.${name} ${backend} n=${n} ${cname} in ${which}`;
                const p = run(prod[name] as AnyFunction, prod, args(prod));
                expect(p.threw, label).toBeUndefined();
                tally.compare(label, p, run(dev[name] as AnyFunction, dev, args(dev)));
              }
            }
          }
        }
      }
    } finally {
      prod.setBackend("auto");
    }
    console.log(`batch with plain arrays through both builds: ${tally.summary()}`);
    expect(tally.devOnly).toEqual({});
    expect(tally.bothThrew).toBe(0);
    expect(tally.calls).toBeGreaterThan(500);
    expect(warn).not.toHaveBeenCalled();
  });
});

// --- batch: a plain Array checked where the call reads it, not past (src/development/domain/batch-reads.ts) ---

describe("batch: an array is checked where the call reads it (its read extent), not past it", () => {
  /** Every batch parameter of any length that the call reads (a buffer declared Float32Array, culling's planes), from the table. */
  const bufferParams = () =>
    Object.entries(table.batch!).flatMap(([name, entry]) =>
      entry[0].flatMap(([pname, kind], at) =>
        kind === "f32" || kind === "in:numbers" ? [[name, at, pname] as const] : [],
      ),
    );
  const backends = () => ((production.batch as unknown as BatchModule).hasWasmSimd() ? ["js", "wasm"] : ["js"]);
  /** Values tried at an element to see whether production's result depends on it (a hole: undefined). */
  const PROBES: unknown[] = [undefined, Number.NaN, 1e30, -1e30];
  /** `args` with element k of the array at `at` set to `v` (undefined: a hole). */
  const probed = (args: unknown[], at: number, k: number, v: unknown) => {
    const a = (args[at] as unknown[]).slice();
    if (v === undefined) delete a[k];
    else a[k] = v;
    args[at] = a;
    return args;
  };
  /**
   * Production's results: the return value and every argument after the call, the probed array's
   * element k shown as `*` where the call left it as given (not written: its value is the probe's).
   */
  const resultOf = (b: BatchModule, name: string, args: unknown[], at: number, k: number, given: unknown) => {
    const r = run(b[name] as AnyFunction, b, args);
    if (r.threw !== undefined) return `threw ${String(r.threw)}`;
    const a = args[at] as unknown[];
    const kept = k in a ? Object.is(a[k], given) : given === undefined;
    const shown = args.map((x, i) => (i === at && kept ? Array.from(a, (e, j) => (j === k ? "*" : e)) : x));
    return `${show(r.log[0]!.split(" | ")[0], new Map())} ${shown.map((x) => show(x, new Map())).join("; ")}`;
  };

  it("every such parameter's function has read extents (60 parameters of 34 functions, from the table), and a call here", async () => {
    const params = bufferParams();
    const prod = production.batch as unknown as BatchModule;
    expect(params).toHaveLength(60);
    const names = [...new Set(params.map(([name]) => `batch.${name}`))].sort();
    expect(names).toHaveLength(34);
    const { readExtents } = (await import(join(dist, "esm/development/domain/batch-reads.js"))) as {
      readExtents: Record<string, unknown>;
    };
    expect(Object.keys(readExtents).sort()).toEqual(names);
    const calls = batchCalls(prod, seeded(1), 5);
    for (const [name] of params) expect(calls[name], name).toBeDefined();
  });

  it("a hole or non-number past what the call reads passes with production's result; inside, it throws as before (every element of every such parameter, on js and wasm)", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const prod = production.batch as unknown as BatchModule;
    const dev = development.batch as unknown as BatchModule;
    const tally = new Tally();
    /** Per parameter: elements not read (passed), read and affecting the result (thrown), read without a probe changing it. */
    const counts: Record<string, [unread: number, affecting: number, inert: number]> = {};
    /** Reports of a NaN or a numeric string inside the read extents (development build, "throw" modes). */
    const reported = { nan: 0, string: 0 };
    try {
      for (const [name, at, pname] of bufferParams()) {
        const entry = table.batch![name]!;
        const countAt = entry[0].findIndex(([p]) => p === "count");
        // two layouts: 2 numbers past the array's items (a partial item), and count 3 of the 5 items
        for (const variant of countAt < 0 ? ["slack"] : ["slack", "count 3"]) {
          /** The call, the array at `at` a plain Array with 2 more numbers than the harness gives. */
          const make = (b: BatchModule) => {
            const args = batchCalls(b, seeded(3), 5)[name]!().args;
            args[at] = [...Array.from(args[at] as ArrayLike<number>), 0.25, -0.5];
            if (variant === "count 3") args[countAt] = 3;
            return args;
          };
          // the elements the js backend reads, recorded
          const reads = new Set<number>();
          prod.setBackend("js");
          const recorded = make(prod);
          recorded[at] = new Proxy(recorded[at] as unknown[], {
            get(target, key, receiver) {
              if (typeof key === "string" && /^\d+$/.test(key)) reads.add(Number(key));
              return Reflect.get(target, key, receiver);
            },
          });
          (prod[name] as AnyFunction)(...recorded);
          const length = (make(prod)[at] as unknown[]).length;
          const label = `batch.${name}(${pname}) ${variant}`;
          counts[`${name}(${pname})`] ??= [0, 0, 0];
          const c = counts[`${name}(${pname})`]!;
          for (let k = 0; k < length; k++) {
            const at_k = `${label}: ${pname}[${k}]`;
            // whether production's result depends on element k: some probe value changes it, on a backend
            let affecting = false;
            for (const backend of backends()) {
              prod.setBackend(backend);
              const base = resultOf(prod, name, make(prod), at, k, (make(prod)[at] as unknown[])[k]);
              for (const v of PROBES) {
                const r = resultOf(prod, name, probed(make(prod), at, k, v), at, k, v);
                if (r !== base) affecting = true;
                // an element the js backend does not read: production's results are the same whatever it holds
                if (!reads.has(k)) expect(r, `${at_k} = ${String(v)} ${backend}: not read, so no effect`).toBe(base);
              }
            }
            // a NaN and a numeric string: reported inside as today (the NaN where a result is non-finite), silent outside
            for (const v of [Number.NaN, "2"]) {
              prod.setBackend("js");
              options.glmxDevelopment = { nonFinite: "throw", suspicious: "throw" };
              const d = run(dev[name] as AnyFunction, dev, probed(make(dev), at, k, v));
              if (!reads.has(k) || d.threw === undefined) {
                quiet();
                tally.compare(
                  `${at_k} = ${String(v)}`,
                  run(prod[name] as AnyFunction, prod, probed(make(prod), at, k, v)),
                  d,
                );
              } else if (v === "2") {
                expect(String(d.threw), at_k).toContain(`${pname}[${k}] is the string "2", not a number`);
                reported.string++;
              } else {
                expect(String(d.threw), at_k).toContain(`: NaN in argument \`${pname}\`[${k}], so `);
                reported.nan++;
              }
              if (v === "2" && affecting) expect(d.threw, `${at_k} = "2" is reported`).toBeDefined();
            }
            for (const v of [undefined, "x"]) {
              const what = v === undefined ? "undefined" : 'the string "x"';
              if (!reads.has(k)) {
                // past the read extent: production's outcome, silently, on every backend
                for (const backend of backends()) {
                  prod.setBackend(backend);
                  quiet();
                  const p = run(prod[name] as AnyFunction, prod, probed(make(prod), at, k, v));
                  options.glmxDevelopment = { nonFinite: "throw", suspicious: "throw" };
                  tally.compare(
                    `${at_k} = ${what} ${backend}`,
                    p,
                    run(dev[name] as AnyFunction, dev, probed(make(dev), at, k, v)),
                  );
                }
              } else if (affecting) {
                // inside: the development build's report of today
                prod.setBackend("js");
                expect(
                  devError(() => (dev[name] as AnyFunction)(...probed(make(dev), at, k, v))),
                  at_k,
                ).toMatch(
                  new RegExp(`^glmx: batch\\.${name}\\(.*\\): ${pname}\\[${k}\\] must be a number, got ${what}, at `),
                );
              }
            }
            c[reads.has(k) ? (affecting ? 1 : 2) : 0]++;
          }
        }
      }
    } finally {
      prod.setBackend("auto");
      delete options.glmxDevelopment;
    }
    console.log(`batch buffers past their read extents through both builds: ${tally.summary()}`);
    console.log(
      `  inside: ${reported.nan} NaN reported (where a result is non-finite), ${reported.string} numeric strings`,
    );
    console.log(
      `  elements (not read / read, affecting the result / read, no probe changing it): ${Object.entries(counts)
        .map(([p, [u, a, i]]) => `${p} ${u}/${a}/${i}`)
        .join(", ")}`,
    );
    expect(tally.devOnly).toEqual({});
    expect(tally.same).toBe(tally.calls);
    expect(warn).not.toHaveBeenCalled();
    expect(reported.nan).toBeGreaterThan(500);
    for (const [p, [unread, affecting]] of Object.entries(counts)) {
      expect(affecting, `${p}: some element read`).toBeGreaterThan(0);
      // blendPoses reads every weight: their number is the number of poses
      if (p !== "blendPoses(weights)") expect(unread, `${p}: some element past what the call reads`).toBeGreaterThan(0);
    }
  });
  it("the reported call: transformPoints(out, [1, 2, 3, 4, 5, <hole>], m, 1) gives production's point; a hole it reads throws", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    const prod = production.batch as unknown as Record<string, AnyFunction>;
    const m = [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1];
    // biome-ignore lint/suspicious/noSparseArray: the hole is the case
    const points = () => [1, 2, 3, 4, 5, ,];
    expect(dev.transformPoints!([0, 0, 0], points(), m, 1)).toEqual(prod.transformPoints!([0, 0, 0], points(), m, 1));
    expect(dev.transformPoints!(new Float32Array(6), points(), m, 1)).toEqual(Float32Array.of(3, 5, 7, 0, 0, 0));
    // out [] holds no point: none is transformed, none read
    expect(dev.transformPoints!([], [Number.NaN, "x"], m)).toEqual([]);
    // biome-ignore lint/suspicious/noSparseArray: the hole is the case
    expect(devError(() => dev.transformPoints!([0, 0, 0], [1, , 3, 4, 5, 6], m, 1))).toMatch(
      /^glmx: batch\.transformPoints\(out, points, m, count\): points\[1\] must be a number, got undefined, at /,
    );
    expect(warn).not.toHaveBeenCalled();
  });

  it("reads the joint matrices and weights of the joints read, and the vertices of the triangles tested", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    const prod = production.batch as unknown as BatchModule & Record<string, AnyFunction>;
    const same = (name: string, args: () => unknown[]) => {
      for (const backend of backends()) {
        prod.setBackend(backend);
        const p = run(prod[name]!, prod, args());
        expect(p.threw).toBeUndefined();
        tally.compare(`${name} ${backend}`, p, run(dev[name]!, dev, args()));
      }
      prod.setBackend("auto");
    };
    const tally = new Tally();
    // skinning: 6 joint matrices, the 2 vertices read joints 0, 1 and 7 (past them: adds nothing)
    const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    const mats = (hole: number) => {
      const a: unknown[] = Array.from({ length: 6 }, () => identity).flat();
      delete a[hole];
      return a;
    };
    const weights = [0.5, 0.5, 1, Number.NaN];
    for (const name of ["skinPoints", "skinNormals"]) {
      const args = (hole: number) => [[0, 0, 0, 0, 0, 0], [1, 2, 3, 4, 5, 6], mats(hole), [0, 1, 1, 7], weights, 2];
      for (const hole of [32, 47, 80, 95]) same(name, () => args(hole)); // joints 2 and 5: not read
      // the weight of joint 7: not read (NaN there gives production's result)
      expect(devError(() => dev[name]!(...args(16)))).toContain("jointMatrices[16] must be a number, got undefined");
    }
    // skinNormals reads a joint matrix's upper 3×3 only: its translation and last row may hold anything
    same("skinNormals", () => [[0, 0, 0], [1, 2, 3], mats(12), [0], [1], 1]);
    expect(devError(() => dev.skinPoints!([0, 0, 0], [1, 2, 3], mats(12), [0], [1], 1))).toContain("jointMatrices[12]");
    // ray casting: 4 vertices, the one triangle tested (count 1) is 0 1 2; the ray hits it
    const positions = (hole: number) => {
      const a: unknown[] = [-1, -1, 0, 1, -1, 0, 0, 1, 0, 5, 5, 5];
      delete a[hole];
      return a;
    };
    const cast = (hole: number, count?: number) => [
      [0, 0, 0, 0],
      [0, 0, -1],
      [0, 0, 1],
      positions(hole),
      [0, 1, 2, 1, 2, 3],
      count,
    ];
    for (const hole of [9, 10, 11]) same("raycastMesh", () => cast(hole, 1)); // vertex 3: only in triangle 1
    expect(devError(() => dev.raycastMesh!(...cast(10)))).toContain("positions[10] must be a number, got undefined");
    expect(devError(() => dev.raycastMesh!(...cast(4, 1)))).toContain("positions[4] must be a number");
    // a direction that casts no ray reads no vertex
    same("raycastMesh", () => [[0, 0, 0, 0], [0, 0, -1], [0, 0, 0], positions(0), [0, 1, 2]]);
    expect(tally.same).toBe(tally.calls);
    expect(warn).not.toHaveBeenCalled();
  });

  it("reports a NaN in an out only where the call wrote it", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    // the second point of out is not written (count 1): its NaN is no result of this call
    expect(dev.transformPoints!([0, 0, 0, Number.NaN, 0, 0], [1, 2, 3, 4, 5, 6], m, 1)).toEqual([
      1,
      2,
      3,
      Number.NaN,
      0,
      0,
    ]);
    expect(dev.multiplyMatrices!(new Float32Array(32).fill(Number.NaN, 16), m, m)).toHaveLength(32);
    expect(warn).not.toHaveBeenCalled();
    dev.transformPoints!([0, 0, 0], [1, 2, Number.NaN], m); /* site-out-nan */
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: batch.transformPoints(out, points, m, count): NaN in argument \`points\`[2], so out[0] is NaN, at ${THIS_FILE}:${lineOf("/* site-out-nan */")}`,
    ]);
  });
});

describe("batch.packClip's targets, as production reads them (Math.floor into an Int32Array header, a target below 0 left out)", () => {
  const channel = (target: unknown) => ({
    target,
    path: "translation",
    times: [0, 1],
    values: [0, 0, 0, 1, 2, 3],
    interpolation: "LINEAR",
  });
  /** Production's clip and the translations it samples at t = 0.5 into 3 nodes (js backend). */
  const sampled = (b: BatchModule & Record<string, AnyFunction>, target: unknown) => {
    const clip = b.packClip([channel(target)]) as { channels: number; header: Int32Array; nodes: number };
    const t = new Float32Array(9);
    b.setBackend("js");
    b.sampleClip!(clip, 0.5, new Float32Array(12), t, new Float32Array(9));
    b.setBackend("auto");
    return { channels: clip.channels, node: clip.header[0], nodes: clip.nodes, t: Array.from(t) };
  };

  it("a fraction or a numeric string is a node all the same: production's clip, one warning per call site", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const prod = production.batch as unknown as BatchModule & Record<string, AnyFunction>;
    const dev = development.batch as unknown as BatchModule & Record<string, AnyFunction>;
    // 1.5 animates node 1 (the header holds Math.floor: 1; nodes 2), as 1 does
    expect(sampled(prod, 1.5)).toEqual({ channels: 1, node: 1, nodes: 2, t: [0, 0, 0, 0.5, 1, 1.5, 0, 0, 0] });
    expect(sampled(prod, 1.5)).toEqual(sampled(prod, 1));
    for (const target of [1.5, 0.999, "1", null, true, 2 ** 31 - 0.5]) {
      const p = run(prod.packClip!, prod, [[channel(target)]]);
      expect(p.threw, String(target)).toBeUndefined();
      quiet();
      expect(run(dev.packClip!, dev, [[channel(target)]]).log, String(target)).toEqual(p.log);
      delete options.glmxDevelopment;
    }
    for (let i = 0; i < 2; i++) dev.packClip!([channel(1.5)]); /* site-target */
    dev.packClip!([channel("2")]); /* site-target-string */
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: batch.packClip(channels): channels[0].target = 1.5 is not an integer: production animates node 1 (it rounds down), at ${THIS_FILE}:${lineOf("/* site-target */")}`,
      `glmx: batch.packClip(channels): channels[0].target is the string "2", not a number (production converts it: node 2), at ${THIS_FILE}:${lineOf("/* site-target-string */")}`,
    ]);
    expect(dev.packClip!([channel(2 ** 31 - 1)]).channels).toBe(1); // the largest node an Int32Array holds: silent
    expect(warn).toHaveBeenCalledTimes(2);
  });

  it("a target the header cannot hold throws (production animates another node), as do those production leaves out", () => {
    const prod = production.batch as unknown as BatchModule & Record<string, AnyFunction>;
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    // 1e300 and Infinity animate node 0; 2^31 is held as −2^31, nodes 2^31 + 1
    expect(sampled(prod, 1e300)).toEqual({ channels: 1, node: 0, nodes: 1e300, t: [0.5, 1, 1.5, 0, 0, 0, 0, 0, 0] });
    expect(sampled(prod, Number.POSITIVE_INFINITY).node).toBe(0);
    expect(sampled(prod, 2 ** 31)).toMatchObject({ node: -(2 ** 31), nodes: 2 ** 31 + 1 });
    for (const [target, held] of [
      [1e300, 0],
      [Number.POSITIVE_INFINITY, 0],
      [2 ** 31, -(2 ** 31)],
    ] as const) {
      expect(devError(() => dev.packClip!([channel(target)]))).toMatch(
        new RegExp(
          `: channels\\[0\\]\\.target = ${String(target).replace("+", "\\+")} is past the largest node index, 2³¹ − 1: the packed clip's Int32Array header holds it as ${held}, at `,
        ),
      );
    }
    // below 0, NaN or not a number: production leaves the channel out (no keyframe is sampled)
    for (const target of [-1, -0.5, Number.NaN, undefined, "abc"]) {
      expect(sampled(prod, target).channels, String(target)).toBe(0);
      expect(devError(() => dev.packClip!([channel(target)]))).toContain(
        `channels[0].target = ${String(target)} is not a node index (an integer ≥ 0)`,
      );
    }
  });
});

// --- batch's integer arrays: any array of numbers, the indices it reads checked (docs/debugging.md) ---

/** The role of each integer-array parameter of glmx/batch (a typed one the table gains must be listed here). */
const INTEGER_ROLES: Record<string, "read" | "hint" | "out"> = {
  parents: "read",
  joints: "read",
  indices: "read",
  cursors: "hint", // an interval hint per channel: any value gives the same samples
  outVisible: "out",
  singular: "out",
  outIndices: "out",
};
/** The integer array the wasm backend copies each read index array into (what a value becomes there). */
const KERNEL_TYPES: Record<string, new (a: ArrayLike<number>) => ArrayLike<number>> = {
  parents: Int32Array,
  joints: Uint16Array,
  indices: Uint32Array,
};
/** The typed arrays of this runtime (Float16Array where it has one), by name. */
const TYPED_ARRAYS = [
  "Float16Array",
  "Float32Array",
  "Float64Array",
  "Int8Array",
  "Uint8Array",
  "Uint8ClampedArray",
  "Int16Array",
  "Uint16Array",
  "Int32Array",
  "Uint32Array",
].filter((t) => typeof (globalThis as Record<string, unknown>)[t] === "function");
const typedArray = (t: string) =>
  (globalThis as unknown as Record<string, new (a: ArrayLike<number>) => ArrayLike<number>>)[t]!;

describe("batch's integer arrays: any array of numbers in both builds, the indices a call reads checked", () => {
  /** Every batch parameter declared as an integer typed array, from the table: [function, position, name]. */
  const integerParams = () =>
    Object.entries(table.batch!).flatMap(([name, entry]) =>
      entry[0].flatMap(([pname, kind], at) => (kind.startsWith("typed:") ? [[name, at, pname] as const] : [])),
    );
  const backends = () => ((production.batch as unknown as BatchModule).hasWasmSimd() ? ["js", "wasm"] : ["js"]);

  it("lists a role for every integer-array parameter of the table, and the calls give each its declared typed array", () => {
    const params = integerParams();
    expect(params).toHaveLength(16);
    const prod = production.batch as unknown as BatchModule;
    for (const [name, at, pname] of params) {
      expect(INTEGER_ROLES[pname], `batch.${name}(${pname})`).toBeDefined();
      const a = batchCalls(prod, seeded(1), 5)[name]!().args[at];
      expect(ArrayBuffer.isView(a) && !(a instanceof Float32Array), `batch.${name}(${pname})`).toBe(true);
    }
  });

  it("every integer-array parameter as every typed array that holds its values, on js and wasm: no throw, no warning, production's result", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const prod = production.batch as unknown as BatchModule;
    const dev = development.batch as unknown as BatchModule;
    const tally = new Tally();
    const holds = (t: string, v: unknown) =>
      Array.from(new (typedArray(t))(v as ArrayLike<number>)).every((x, i) =>
        Object.is(x, (v as ArrayLike<number>)[i]),
      );
    try {
      for (const backend of backends()) {
        prod.setBackend(backend);
        for (const [name, at, pname] of integerParams()) {
          for (const [n, seed] of [
            [5, 1],
            [37, 2],
            [300, 3],
          ] as const) {
            const make = (b: BatchModule) => batchCalls(b, seeded(seed), n)[name]!().args;
            const before = make(prod)[at];
            const after = make(prod);
            (prod[name] as AnyFunction)(...after);
            for (const t of TYPED_ARRAYS.filter((t) => holds(t, before) && holds(t, after[at]))) {
              const args = (b: BatchModule) =>
                make(b).map((a, i) => (i === at ? new (typedArray(t))(a as number[]) : a));
              const label = `batch.${name}(${pname}) ${backend} n=${n} a ${t}`;
              tally.compare(
                label,
                run(prod[name] as AnyFunction, prod, args(prod)),
                run(dev[name] as AnyFunction, dev, args(dev)),
              );
            }
          }
        }
      }
    } finally {
      prod.setBackend("auto");
    }
    console.log(`batch integer arrays in every typed array through both builds: ${tally.summary()}`);
    expect(tally.devOnly).toEqual({});
    expect(tally.bothThrew).toBe(0);
    expect(tally.calls).toBeGreaterThan(16 * 3 * 5);
    expect(warn).not.toHaveBeenCalled();
  });

  /** Values of an index that the backends may read differently; undefined is a hole of a plain Array. */
  const SPECIAL: unknown[] = [
    Number.NaN,
    Number.POSITIVE_INFINITY,
    Number.NEGATIVE_INFINITY,
    1.5,
    0.5,
    -1,
    -5,
    2 ** 31,
    2 ** 32,
    2 ** 32 + 1,
    65537,
    70000,
    1e10,
    "1",
    null,
    undefined,
  ];
  /** The values that the two backends read alike at the element tested (the rest warn, or throw where not finite). */
  const ALIKE: Record<string, unknown[]> = {
    parents: [-1, -5, 2 ** 31, 65537, 70000, 1e10], // a root on both: not an earlier node
    joints: [70000, 1e10], // no joint on both: 70000 and 1e10 wrap to 4464 and 58368, past the 4 joints
    indices: [-1, -5, 2 ** 31, 65537, 70000, 1e10], // no vertex on both: past the 39 vertices
  };
  /** The element tested: the last node's parent, the first vertex's first joint, the first index of the triangle the ray hits. */
  const AT: Record<string, (n: number, hit: () => number) => number> = {
    parents: (n) => n - 1,
    joints: () => 0,
    indices: (_, hit) => 3 * hit(),
  };

  it("an index the backends read differently warns (a finite number) or throws (NaN, ±Infinity, a non-number), as measured on production; one they read alike passes silently", () => {
    const prod = production.batch as unknown as BatchModule;
    const dev = development.batch as unknown as BatchModule;
    const tally = new Tally();
    const n = 37;
    let cases = 0;
    const differing: string[] = [];
    /** The call's results: its return value and every argument but the index array. */
    const results = (b: BatchModule, name: string, args: unknown[], at: number) => {
      const r = run(b[name] as AnyFunction, b, args);
      return r.threw !== undefined
        ? `threw ${String(r.threw)}`
        : r.log[0]!.replace(new RegExp(`(; )?#${at} [^;]*`), "");
    };
    try {
      for (const [name, at, pname] of integerParams().filter(([, , p]) => INTEGER_ROLES[p] === "read")) {
        const k = AT[pname]!(n, () => {
          prod.setBackend("js");
          const t = (prod[name] as AnyFunction)(...batchCalls(prod, seeded(7), n)[name]!().args) as number;
          expect(t, "the ray hits a triangle").toBeGreaterThanOrEqual(0);
          return t;
        });
        /** For indices: vertices 0 and 1 moved onto the tested index's vertex, so that the wasm backend's 0 or 1 keeps the hit triangle. */
        const prepare = (args: unknown[]) => {
          if (pname !== "indices") return;
          const [positions, indices] = [args[3] as Float32Array, args[4] as Uint16Array];
          const p = positions.slice(3 * indices[k]!, 3 * indices[k]! + 3);
          positions.set(p, 0);
          positions.set(p, 3);
        };
        for (const v of SPECIAL) {
          const numeric = typeof v === "number";
          /** The call with the index array holding `x` at k: a Float64Array for a number, else a plain Array. */
          const call = (b: BatchModule, x: unknown) => {
            const args = batchCalls(b, seeded(7), n)[name]!().args;
            prepare(args);
            const values: unknown[] = Array.from(args[at] as ArrayLike<number>);
            values[k] = x;
            if (x === undefined) delete values[k];
            args[at] = typeof x === "number" ? new Float64Array(values as number[]) : values;
            return args;
          };
          const held = new KERNEL_TYPES[pname]!([Number(v)])[0]!; // what the wasm backend reads
          const label = `batch.${name}(${pname}[${k}] = ${String(v)})`;
          const reported: string[] = [];
          let differ = false;
          for (const backend of backends()) {
            prod.setBackend(backend);
            quiet();
            const mine = results(prod, name, call(prod, v), at);
            const asHeld = results(prod, name, call(prod, held), at);
            if (backend === "wasm") expect(mine, `${label}: the wasm backend reads ${held}`).toBe(asHeld);
            else differ = mine !== asHeld;
            // the same outcome, or a listed development-only throw
            tally.compare(
              `${label} ${backend}`,
              run(prod[name] as AnyFunction, prod, call(prod, v)),
              run(dev[name] as AnyFunction, dev, call(dev, v)),
            );
            // what the development build reports: "throw" makes a warning an Error
            options.glmxDevelopment = { nonFinite: "silent", suspicious: "throw" };
            const r = run(dev[name] as AnyFunction, dev, call(dev, v));
            reported.push(r.threw === undefined ? "silent" : devThrow(r.threw) ? "throw" : "warn");
            if (r.threw !== undefined) expect(String(r.threw), label).toContain(`${pname}[${k}]`);
            cases++;
          }
          const alike = ALIKE[pname]!.includes(v);
          const expected = alike
            ? "silent"
            : numeric && Number.isFinite(v)
              ? "warn"
              : typeof v === "string" || v === null
                ? "warn"
                : "throw";
          expect(reported, label).toEqual(backends().map(() => expected));
          // measured: the js backend's results with the value differ from its results with the wasm
          // backend's integer exactly where the development build reports a reading (the elements
          // tested are ones the result depends on); a numeric string or null is converted alike, and
          // warned as such
          const converted = typeof v === "string" || v === null;
          expect(differ, `${label}: production's results differ between the backends`).toBe(
            expected !== "silent" && !converted,
          );
          if (differ) differing.push(`${name}(${pname} = ${String(v)})`);
        }
      }
    } finally {
      prod.setBackend("auto");
    }
    console.log(`batch index values through both builds: ${tally.summary()}`);
    console.log(`  production's results differ between the backends for ${differing.join(", ")}`);
    expect(Object.keys(tally.devOnly).sort()).toEqual(["index not a finite number", "non-numeric element or value"]);
    expect(cases).toBe(5 * SPECIAL.length * backends().length);
  });

  it("cursors hold hints only: any values give the poses (and cursors after) of fresh ones, in both builds, silently", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const prod = production.batch as unknown as BatchModule;
    const dev = development.batch as unknown as BatchModule;
    const tally = new Tally();
    const params = integerParams().filter(([, , p]) => INTEGER_ROLES[p] === "hint");
    expect(params.map(([name]) => name).sort()).toEqual(["sampleClip", "sampleClipInstances"]);
    try {
      for (const backend of backends()) {
        prod.setBackend(backend);
        for (const [name, at] of params) {
          const make = (b: BatchModule) => batchCalls(b, seeded(4), 37)[name]!().args;
          const fresh = run(prod[name] as AnyFunction, prod, make(prod));
          for (const hint of [Number.NaN, Number.POSITIVE_INFINITY, -7, 1.5, 1e9]) {
            const args = (b: BatchModule) => {
              const a = make(b);
              a[at] = new Float64Array((a[at] as Int32Array).length).fill(hint);
              return a;
            };
            const p = run(prod[name] as AnyFunction, prod, args(prod));
            // the same log but the container of the cursors
            expect(p.log, `${name} ${backend} cursors ${hint}`).toEqual(
              fresh.log.map((l) => l.replace(/Int32Array\[/, "Float64Array[")),
            );
            tally.compare(`${name} ${backend} cursors ${hint}`, p, run(dev[name] as AnyFunction, dev, args(dev)));
          }
        }
      }
    } finally {
      prod.setBackend("auto");
    }
    expect(tally.same).toBe(tally.calls);
    expect(warn).not.toHaveBeenCalled();
  });

  it("NaN as node 0's parent passes silently: node 0 is a root on both backends", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    const world = new Float32Array(32);
    const local = Float32Array.from({ length: 32 }, (_, i) => i);
    expect(dev.worldMatrices!(world, local, new Float64Array([Number.NaN, 0]))).toBe(world);
    expect(Array.from(world.subarray(0, 16))).toEqual(Array.from(local.subarray(0, 16)));
    expect(warn).not.toHaveBeenCalled();
  });

  it("warns once per call site, naming the element, with production's result", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    const prod = production.batch as unknown as Record<string, AnyFunction>;
    const local = Float32Array.from({ length: 48 }, (_, i) => 1 + (i % 5));
    const parents = new Float32Array([-1, 0, 1.5]);
    const results: string[] = [];
    for (let i = 0; i < 3; i++)
      results.push(String(dev.worldMatrices!(new Float32Array(48), local, parents))); /* site-index */
    expect(results).toEqual(Array(3).fill(String(prod.worldMatrices!(new Float32Array(48), local, parents))));
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: batch.worldMatrices(world, local, parents, count): parents[2] is 1.5: the js backend reads it as node 1.5, the wasm backend as node 1 (an Int32Array holds 1), at ${THIS_FILE}:${lineOf("/* site-index */")}`,
    ]);
  });

  it("culling's index lists warn where their typed array cannot hold the indices, as production stores them wrapped", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const dev = development.batch as unknown as Record<string, AnyFunction>;
    const prod = production.batch as unknown as Record<string, AnyFunction>;
    // 300 spheres at the origin, all inside the frustum of the identity projection
    const spheres = new Float32Array(1200).fill(0.1);
    const planes = [1, 0, 0, 1, -1, 0, 0, 1, 0, 1, 0, 1, 0, -1, 0, 1, 0, 0, 1, 1, 0, 0, -1, 1];
    const wrapped = new Uint8Array(300);
    expect(prod.cullSpheresToIndices!(wrapped, spheres, planes)).toBe(300);
    expect(Array.from(wrapped.subarray(254, 258))).toEqual([254, 255, 0, 1]); // 256 and 257 stored as 0 and 1
    expect(dev.cullSpheresToIndices!(new Uint8Array(300), spheres, planes)).toBe(300); /* site-wrap */
    expect(dev.cullBoxesToIndices!(new Uint8Array(256), new Float32Array(1800).fill(0.1), planes)).toBe(256);
    expect(dev.cullSpheresToIndices!(new Uint16Array(300), spheres, planes)).toBe(300);
    expect(dev.cullSpheresToIndices!(new Float32Array(300), spheres, planes)).toBe(300);
    expect(dev.cullSpheresToIndices!([], spheres, planes)).toBe(0);
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: batch.cullSpheresToIndices(outIndices, spheres, planes, count): outIndices is a Uint8Array, which cannot hold index 299 of the 300 objects tested (it would store 43), at ${THIS_FILE}:${lineOf("/* site-wrap */")}`,
    ]);
  });
});

// --- forEach over a buffer that is not a whole number of vectors (issue 26) ---

describe("forEach over a buffer that is not a whole number of vectors: gl-matrix's bits in both builds, one warning", () => {
  /** [length, stride, offset, count], each with a last vector past the end of the array. */
  const layouts = (n: number): Array<[number, number, number, number]> => [
    [n === 3 ? 32 : 8 * n + 1, n, 0, 0], // a WebGPU vertex buffer padded to 16 bytes: 32 floats as vec3s
    [10 * n + n - 1, 0, 0, 0],
    [6 * (n + 1) + 1, n + 1, 2, 0],
    [5 * n + 1, n, 1, 100],
    [3 * n, 1, 0, 0], // stride 1: the last n − 1 vectors run past the end
    [n - 1, 0, 0, 0], // no whole vector
  ];
  const CONTAINERS_OF: Array<[string, (xs: number[]) => ArrayLike<number>]> = [
    ["Float32Array", (xs) => new Float32Array(xs)],
    ["Float64Array", (xs) => new Float64Array(xs)],
    ["Array", (xs) => xs.slice()],
  ];
  const bits = (a: ArrayLike<number>) => Array.from(a, (x) => (Object.is(x, -0) ? "-0" : String(x)));
  type ForEach = (a: unknown, stride: unknown, offset: unknown, count: unknown, fn: unknown, arg?: unknown) => unknown;

  it("vec2, vec3, vec4 (functions, classes, f64): typed arrays and Arrays, strides, offsets, counts, with production's and gl-matrix's results", async () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    options.glmxDevelopment = { nonFinite: "silent" }; // the callbacks' NaN: only the partial vectors are reported here
    const gl = (await import("gl-matrix")) as unknown as Namespaces;
    let cases = 0;
    for (const [ns, n] of [
      ["vec2", 2],
      ["vec3", 3],
      ["vec4", 4],
    ] as const) {
      const cls = `V${ns.slice(1)}`;
      // [label, production forEach, development forEach, gl-matrix's, normalize of that library]
      const peers: Array<[string, ForEach, ForEach, ForEach | undefined, AnyFunction]> = [
        [ns, prodRoot[ns]!.forEach!, devRoot[ns]!.forEach!, gl[ns]!.forEach!, prodRoot[ns]!.normalize!],
        [
          `${cls}.forEach`,
          (production["classes/index"]![cls] as Record<string, ForEach>).forEach!,
          (development["classes/index"]![cls] as Record<string, ForEach>).forEach!,
          gl[ns]!.forEach!,
          prodRoot[ns]!.normalize!,
        ],
        [
          `f64 ${ns}`,
          production[`f64/${ns}`]!.forEach as ForEach,
          development[`f64/${ns}`]!.forEach as ForEach,
          undefined, // float64 scratch: its own results, production's
          production[`f64/${ns}`]!.normalize as AnyFunction,
        ],
        [
          `f64 ${cls}.forEach`,
          (production["f64/classes/index"]![cls] as Record<string, ForEach>).forEach!,
          (development["f64/classes/index"]![cls] as Record<string, ForEach>).forEach!,
          undefined,
          production[`f64/${ns}`]!.normalize as AnyFunction,
        ],
      ];
      for (const [label, prod, dev, theirs, normalize] of peers) {
        for (const [length, stride, offset, count] of layouts(n)) {
          for (const [cname, make] of CONTAINERS_OF) {
            const data = Array.from({ length }, (_, i) => 0.1 * i - 1.3);
            const double = (o: number[], a: number[]) => {
              for (let k = 0; k < n; k++) o[k] = a[k]! * 2 + 1;
            };
            for (const fn of [double, normalize]) {
              const what = `${label} ${cname} length ${length} stride ${stride} offset ${offset} count ${count} ${fn === double ? "2a + 1" : "normalize"}`;
              const a = make(data);
              const b = make(data);
              expect(prod(a, stride, offset, count, fn), what).toBe(a);
              expect(dev(b, stride, offset, count, fn), what).toBe(b); /* site-partial */
              expect(bits(b), what).toEqual(bits(a));
              if (theirs !== undefined) {
                const c = make(data);
                theirs(c, stride, offset, count, fn === normalize ? gl[ns]!.normalize : fn);
                expect(bits(a), `${what} against gl-matrix`).toEqual(bits(c));
              }
              cases++;
            }
          }
        }
      }
    }
    expect(cases).toBe(3 * 4 * 6 * 3 * 2);
    // once for the call site, however many calls made it
    const line = lineOf("/* site-partial */");
    // the first of them: vec2 over 17 floats
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: vec2.forEach(a, stride, offset, count, fn, arg): a has 17 elements: the vector at 16 reads a[16] … a[17], past its end (stride 2, offset 0, count 0): fn gets NaN for a[17] and its write there is lost, as in gl-matrix; count 8 takes the whole vectors only, at ${THIS_FILE}:${line}`,
    ]);
  });

  it("the issue's call: 32 floats as vec3s warns once per call site, with the numbers of the call, and returns production's result", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const padded = () => Float32Array.from({ length: 32 }, (_, i) => i);
    const scale = (o: number[], a: number[]) => {
      o[0] = a[0]! * 2;
      o[1] = a[1]! * 2;
      o[2] = a[2]! * 2;
    };
    const results: unknown[] = [];
    for (let i = 0; i < 3; i++) results.push(devRoot.vec3!.forEach!(padded(), 3, 0, 0, scale)); /* site-issue */
    const expected = prodRoot.vec3!.forEach!(padded(), 3, 0, 0, scale) as Float32Array;
    for (const r of results) expect(Array.from(r as Float32Array)).toEqual(Array.from(expected));
    // every whole vector's result, and the last vector's in-range elements as gl-matrix writes them
    expect(Array.from(expected)).toEqual(Array.from({ length: 32 }, (_, i) => 2 * i));
    const line = lineOf("/* site-issue */");
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: vec3.forEach(a, stride, offset, count, fn, arg): a has 32 elements: the vector at 30 reads a[30] … a[32], past its end (stride 3, offset 0, count 0): fn gets NaN for a[32] and its write there is lost, as in gl-matrix; count 10 takes the whole vectors only, at ${THIS_FILE}:${line}`,
    ]);
    // a plain Array: lengthened as gl-matrix lengthens it
    const plain = Array.from({ length: 32 }, (_, i) => i);
    devRoot.vec3!.forEach!(plain, 3, 0, 0, scale);
    expect(plain).toHaveLength(33);
    expect(warn.mock.calls[1]![0]).toContain("fn gets NaN for a[32] and its writes there lengthen a to 33 elements");
    // suspicious: "throw" makes it an Error, "silent" silences it (as the other warnings)
    options.glmxDevelopment = { suspicious: "throw" };
    expect(() => devRoot.vec3!.forEach!(padded(), 3, 0, 0, scale)).toThrow(/a has 32 elements: the vector at 30/);
    options.glmxDevelopment = { suspicious: "silent" };
    devRoot.vec3!.forEach!(padded(), 3, 0, 0, scale);
    expect(warn).toHaveBeenCalledTimes(2);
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
      expect(readFileSync(join(dist, "esm/development", `${m}.js`), "utf8"), m).toMatch(/, domains[,)]/);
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

  it("a check's warn reports once per call site, as `suspicious` says, and the call returns production's result", async () => {
    const { registerDomainChecks } = (await import(join(dist, "esm/development/check.js"))) as {
      registerDomainChecks(
        checks: Record<string, (args: readonly unknown[], warn: (problem: string) => void) => string | undefined>,
      ): void;
    };
    const SENTINEL = 54321.5;
    registerDomainChecks({
      "vec4.scale": (args, warn) => {
        if (args[2] === SENTINEL) warn(`b = ${SENTINEL} is the fixture's doubtful factor`);
        return undefined;
      },
    });
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const { vec4 } = devRoot;
    const results: unknown[] = [];
    for (let i = 0; i < 3; i++) results.push(vec4!.scale!([], [1, 2, 3, 4], SENTINEL)); /* site-domain-warn */
    expect(results).toEqual(Array(3).fill(prodRoot.vec4!.scale!([], [1, 2, 3, 4], SENTINEL)));
    expect(warn.mock.calls.map((c) => c[0])).toEqual([
      `glmx: vec4.scale(out, a, b): b = 54321.5 is the fixture's doubtful factor, at ${THIS_FILE}:${lineOf("/* site-domain-warn */")}`,
    ]);
    options.glmxDevelopment = { suspicious: "throw" };
    expect(() => vec4!.scale!([], [1, 2, 3, 4], SENTINEL)).toThrow(/the fixture's doubtful factor/);
    options.glmxDevelopment = { suspicious: "silent" };
    vec4!.scale!([], [1, 2, 3, 4], SENTINEL);
    expect(warn).toHaveBeenCalledTimes(1);
  });
});

// --- every function and array parameter: checked where production reads it, not elsewhere ---
// (src/development/reads.generated.json, scripts/gen-reads.mjs; docs/debugging.md, "What every call checks")

/** Functions that change global state (the array type, the backend, relaxed SIMD, the class prototypes): not called here. */
const GLOBAL_STATE = /^(setMatrixArrayType|setBackend|setRelaxedSimd|EnableSwizzles)$/;

/** One function or class method: its parameters, its entry of the reads table, and a call through either build. */
interface ReadTarget {
  /** "mat3.fromMat4", "f64/mat4.getTranslation", "classes/index Mat4.getTranslation", "… Mat4#multiply" */
  label: string;
  /** the public name domain read extents are keyed by ("mat3.fromMat4", "batch.transformPoints") */
  key: string;
  module: string;
  name: string;
  params: Param[];
  reads: Record<string, ParamReads> | undefined;
  /** `this` of a class method: the values of the instance it is called on (a fresh one per call) */
  self?: number[];
  /** a class's elements (a static's rest parameter takes as many numbers) */
  size?: number;
  call(build: "production" | "development", args: unknown[]): unknown;
}

/** Every function of the signature table and every class static and method, each production function once. */
function readTargets(): ReadTarget[] {
  const targets: ReadTarget[] = [];
  const seen = new Set<unknown>();
  const publicName = (m: string) => m.split("/").pop()!;
  for (const [m, fns] of Object.entries(table)) {
    for (const [name, entry] of Object.entries(fns)) {
      const fn = production[m]![name];
      if (GLOBAL_STATE.test(name) || seen.has(fn)) continue;
      seen.add(fn);
      targets.push({
        label: `${m}.${name}`,
        key: `${publicName(m)}.${name}`,
        module: m,
        name,
        params: entry[0],
        reads: READS.functions[m]?.[name],
        call: (build, args) => {
          const ns = (build === "production" ? production : development)[m]!;
          return (ns[name] as AnyFunction).apply(ns, args);
        },
      });
    }
  }
  const classTable: Record<string, Record<string, ClassEntryJson>> = JSON.parse(
    readFileSync(join(dist, "esm/development/classes.json"), "utf8"),
  );
  for (const [m, classes] of Object.entries(classTable)) {
    for (const [cls, entry] of Object.entries(classes)) {
      const P = production[m]![cls] as Record<string, AnyFunction> & { prototype: Record<string, AnyFunction> };
      const D = development[m]![cls] as typeof P;
      const size = NEEDS[entry.kind]!;
      for (const [name, e] of Object.entries(entry.statics)) {
        if (GLOBAL_STATE.test(name) || seen.has(P[name])) continue;
        seen.add(P[name]);
        targets.push({
          label: `${m} ${cls}.${name}`,
          key: `${cls}.${name}`,
          module: m,
          name,
          params: e[0],
          reads: READS.classes[m]?.[cls]?.statics?.[name],
          size,
          call: (build, args) => {
            const C = build === "production" ? P : D;
            return C[name]!.apply(C, args);
          },
        });
      }
      for (const [name, e] of Object.entries(entry.methods)) {
        if (seen.has(P.prototype[name])) continue;
        seen.add(P.prototype[name]);
        const target: ReadTarget = {
          label: `${m} ${cls}#${name}`,
          key: `${cls}#${name}`,
          module: m,
          name,
          params: e[0],
          reads: READS.classes[m]?.[cls]?.methods?.[name],
          self: baseValues(entry.kind, seeded(size)),
          call: (build, args) => {
            const C = (build === "production" ? P : D) as unknown as new () => number[];
            const self = new C();
            target.self!.forEach((v, i) => {
              self[i] = v;
            });
            return (self as unknown as Record<string, AnyFunction>)[name]!.apply(self, args);
          },
        };
        targets.push(target);
      }
    }
  }
  return targets;
}
type ClassEntryJson = { kind: string; statics: Record<string, Entry>; methods: Record<string, Entry> };

/** Values of a fixed kind: a matrix near the identity (invertible, well conditioned), others in [0.2, 0.8]. */
function baseValues(kind: string, rand: () => number): number[] {
  const base = baseKind(kind);
  const n = NEEDS[base]!;
  const side = { mat2: 2, mat2d: 2, mat3: 3, mat4: 4 }[base];
  return Array.from({ length: n }, (_, i) =>
    side !== undefined ? (i % (side + 1) === 0 && i < side * side ? 1 : 0) + 0.2 * (rand() - 0.5) : 0.2 + 0.6 * rand(),
  );
}

/** A plain-Array copy of an argument (typed arrays too), so that a test can put holes and strings in it. */
const plain = (a: unknown) => (ArrayBuffer.isView(a) || Array.isArray(a) ? Array.from(a as ArrayLike<unknown>) : a);
/** A fresh copy of a call's arguments: arrays and typed arrays copied, other values as they are. */
const freshArgs = (args: readonly unknown[]) =>
  args.map((a) => (Array.isArray(a) ? a.slice() : ArrayBuffer.isView(a) ? (a as Float32Array).slice() : a));

/** The array parameters the element test covers: every one but batch's buffers and integer arrays (their own tests above). */
function elementParams(target: ReadTarget): number[] {
  return target.params.flatMap(([, kind], i) => {
    const base = baseKind(kind);
    const array = base in NEEDS || base === "numbers" || base === "f32" || base.startsWith("strided:");
    const batchBuffer = target.module === "batch" && (kind === "f32" || kind === "in:numbers");
    return array && !batchBuffer ? [i] : [];
  });
}

/**
 * Valid arguments of a target, every array parameter the test covers a plain Array: a fixed kind
 * 2 elements longer than needed, any length 26 (6 planes and 2; a box's min below its max);
 * counts 2, offsets 1; the harness's calls for batch and animation.
 */
function baseArguments(target: ReadTarget, rand: () => number): unknown[] {
  const covered = new Set(elementParams(target));
  const given =
    target.module === "batch"
      ? batchCalls(production.batch as unknown as BatchModule, rand, 5)[target.name]?.().args
      : CONSISTENT_CALLS[target.label]?.();
  if (given !== undefined) {
    return given.map((a, i) => {
      if (!covered.has(i)) return a;
      const p = plain(a) as number[];
      return baseKind(target.params[i]![1]) in NEEDS ? [...p, 0.25, -0.5] : p;
    });
  }
  return target.params.flatMap(([name, kind]) => {
    // a class's set and fromValues: one number per element
    if (kind === "rest:number") return Array.from({ length: target.size ?? 0 }, () => 0.2 + 0.6 * rand());
    return [argumentOf(name, kind)];
  });
  function argumentOf(name: string, kind: string): unknown {
    const base = baseKind(kind);
    if (base in NEEDS) return [...baseValues(kind, rand), 0.25, -0.5];
    // a box's min below its max (an inverted box transforms to ±Infinity, reported in the development build)
    if (name === "aabb") return Array.from({ length: 26 }, (_, k) => (k < 3 ? 0.2 : k < 6 ? 0.6 : 0.2) + 0.2 * rand());
    if (base === "numbers" || base === "f32" || base.startsWith("strided:"))
      return Array.from({ length: 26 }, () => 0.2 + 0.6 * rand());
    if (kind === "number|falsy") return { stride: 4, offset: 1, count: 3 }[name] ?? 0;
    if (kind === "number" || kind === "number|null")
      return name === "count" ? 2 : name === "offset" ? 1 : 0.2 + 0.6 * rand();
    if (kind.startsWith("string:")) return kind.slice(7).split("|")[0];
    if (kind === "function")
      return (out: number[], a: number[]) => {
        for (let i = 0; i < a.length; i++) out[i] = 2 * a[i]! + 1;
      };
    if (kind.startsWith("object:"))
      return Object.fromEntries(
        kind
          .slice(7)
          .split(",")
          .map((f, k) => [f, 20 + 5 * k]),
      );
    if (kind === "any") return [];
    if (kind === "boolean") return true;
    return undefined;
  }
}

/** A Proxy over `a` recording the indices read before the call writes them (as scripts/gen-reads.mjs does). */
function readRecorder(a: unknown[]): { proxy: unknown[]; reads: Set<number> } {
  const reads = new Set<number>();
  const written = new Set<number>();
  const index = (key: string | symbol) => (typeof key === "string" && /^\d+$/.test(key) ? Number(key) : undefined);
  const proxy = new Proxy(a, {
    get(t, key, r) {
      const i = index(key);
      if (i !== undefined && !written.has(i)) reads.add(i);
      return Reflect.get(t, key, r);
    },
    set(t, key, v, r) {
      const i = index(key);
      if (i !== undefined) written.add(i);
      return Reflect.set(t, key, v, r);
    },
  });
  return { proxy, reads };
}

/** The elements in `runs` ([start, stride, width, items, …], see src/development/check.ts) below `length`. */
function runElements(runs: readonly number[], length: number): Set<number> {
  const out = new Set<number>();
  for (let r = 0; r < runs.length; r += 4) {
    const [start, stride, width, items] = runs.slice(r, r + 4) as [number, number, number, number];
    for (let i = 0; i < items; i++)
      for (let k = 0; k < width; k++) if (start + i * stride + k < length) out.add(start + i * stride + k);
  }
  return out;
}

/**
 * Whether production's result of a call is NaN or ±Infinity somewhere the development build looks:
 * the returned number or new array, or an out other than argument `probed` (its written elements).
 */
function nonFiniteResult(target: ReadTarget, probed: number, args: unknown[]): boolean {
  const before = freshArgs(args);
  const r = target.call("production", args);
  const bad = (x: unknown) => typeof x === "number" && !Number.isFinite(x);
  if (bad(r)) return true;
  if (typeof r === "object" && r !== null && !args.includes(r) && Array.from(r as ArrayLike<unknown>).some(bad))
    return true;
  return target.params.some(([, kind], j) => {
    if (j === probed || !(kind.startsWith("out:") || kind === "numbers")) return false;
    const a = args[j] as ArrayLike<unknown>;
    // the elements the call changed
    return Array.from(a).some((x, k) => bad(x) && !Object.is(x, (before[j] as ArrayLike<unknown>)[k]));
  });
}

describe("every function and array parameter: an element production does not read passes silently, one it reads is checked as before", () => {
  /** The read extents of src/development/domain/*.ts, by public name (what a call reads where a count or an offset decides). */
  const extents: Record<string, (args: readonly unknown[]) => ReadonlyArray<readonly number[] | undefined>> = {};
  beforeAll(async () => {
    for (const f of readdirSync(join(dist, "esm/development/domain")).filter((f) => f.endsWith(".js"))) {
      Object.assign(extents, (await import(join(dist, "esm/development/domain", f))).readExtents ?? {});
    }
  });

  /**
   * The elements the development build checks of argument i: a domain read extent's, else the
   * reads table's, else the declaration's (a fixed kind's length; all of an array of any length,
   * or of forEach's vectors those its stride, offset and count select); none of an out.
   */
  function checkedElements(target: ReadTarget, i: number, args: unknown[]): { set: Set<number>; by: string } {
    const [pname, kind] = target.params[i]!;
    const a = args[i] as unknown[];
    const spec = target.reads?.[pname];
    const out = kind.startsWith("out:") || ((kind === "numbers" || kind === "f32") && spec?.reads === "");
    if (out) return { set: new Set(), by: "an out" };
    const runs = extents[target.key]?.(args)[i];
    if (runs !== undefined) return { set: runElements(runs, a.length), by: "a read extent" };
    if (kind.startsWith("strided:")) {
      const size = Number(kind.slice(8));
      const [stride, offset, count] = [args[i + 1], args[i + 2], args[i + 3]] as number[];
      const set = new Set<number>();
      for (let v = 0; v < count; v++)
        for (let k = 0; k < size; k++) if (offset + v * stride + k < a.length) set.add(offset + v * stride + k);
      return { set, by: "forEach's vectors" };
    }
    if (spec?.reads !== undefined)
      return { set: new Set(indices(spec.reads).filter((k) => k < a.length)), by: "the reads table" };
    const n = NEEDS[baseKind(kind)] ?? a.length;
    return { set: new Set(Array.from({ length: n }, (_, k) => k)), by: "the declaration" };
  }

  it("every element of every array parameter of every function, class static and method, in both builds (batch on js and wasm)", () => {
    const warn = vi.spyOn(console, "warn").mockImplementation(() => undefined);
    const prodBatch = production.batch as unknown as BatchModule;
    const wasm = prodBatch.hasWasmSimd();
    const targets = readTargets();
    const count = { targets: 0, params: 0, calls: 0, unread: 0, read: 0, nanReported: 0 };
    /** Elements checked but not read by the call tested: where the reads depend on the values, by parameter. */
    const elsewhere: Record<string, number> = {};
    /** Parameters checked whole though the call reads part: their reads follow the values and nothing narrows them. */
    const whole = new Set<string>();
    const throwing = { nonFinite: "throw", suspicious: "throw" } as const;
    /** A call's outcome in a build: the log (its result and every argument after it) and the exception. */
    const outcome = (target: ReadTarget, build: "production" | "development", args: unknown[]) => {
      if (build === "development") options.glmxDevelopment = throwing;
      try {
        return run((...a: unknown[]) => target.call(build, a), undefined, args);
      } finally {
        delete options.glmxDevelopment;
      }
    };
    /**
     * Outcomes as compared: a class instance by its declared name (the bundler names production's
     * `_Vec3`, the development subclass is `Vec3`); random's values come from Math.random, so but
     * for the numbers.
     */
    const masked = (o: Outcome, target: ReadTarget): Outcome => {
      const log = o.log.map((l) => l.replace(/(#\d+ )_(?=[A-Z])/g, "$1"));
      return {
        ...o,
        log: /^random/.test(target.name)
          ? log.map((l) => l.replace(/(?<![#\w.])-?\d+(\.\d+)?(e[+-]?\d+)?|NaN/g, "n"))
          : log,
      };
    };
    const same = (label: string, p: Outcome, d: Outcome, target: ReadTarget) => {
      expect(d.threw === undefined ? undefined : String(d.threw), label).toBe(
        p.threw === undefined ? undefined : String(p.threw),
      );
      expect(masked(d, target).log, label).toEqual(masked(p, target).log);
    };
    try {
      prodBatch.setBackend("js");
      for (const target of targets) {
        const params = elementParams(target);
        if (params.length === 0) continue;
        // valid arguments that both builds compute silently (a few seeds: random values may make an ortho of zero width)
        let base: unknown[] | undefined;
        for (let seed = 1; seed <= 8 && base === undefined; seed++) {
          const args = baseArguments(target, seeded(seed));
          const p = outcome(target, "production", freshArgs(args));
          const d = outcome(target, "development", freshArgs(args));
          if (p.threw === undefined && d.threw === undefined) base = args;
        }
        expect(base, `${target.label}: valid arguments computed silently`).toBeDefined();
        count.targets++;
        for (const i of params) {
          const [pname, kind] = target.params[i]!;
          const at = `${target.label}(${pname})`;
          count.params++;
          // what production reads of it (the js backend, for batch)
          const recorded = freshArgs(base!);
          const { proxy, reads } = readRecorder(recorded[i] as unknown[]);
          recorded[i] = proxy;
          target.call("production", recorded);
          const need = NEEDS[baseKind(kind)];
          const read = new Set([...reads].filter((k) => need === undefined || k < need)); // past a fixed kind: longer than needed, never checked
          const { set: checked, by } = checkedElements(target, i, base!);
          // every element production reads is checked
          for (const k of read) expect(checked.has(k), `${at}: reads [${k}], checked by ${by}`).toBe(true);
          const spec = target.reads?.[pname];
          const extra = [...checked].filter((k) => !read.has(k));
          if (extra.length > 0) {
            // checked but not read by this call: only where the reads depend on the values, as the table says
            expect(spec?.varies, `${at}: checks [${extra}] (${by}) that this call does not read`).toBe(true);
            elsewhere[at] = extra.length;
            if (by === "the declaration" && need === undefined) whole.add(at);
          }
          const length = (base![i] as unknown[]).length;
          for (let k = 0; k < length; k++) {
            for (const v of [undefined, "x", Number.NaN]) {
              const label = `${at}[${k}] = ${String(v)}`;
              const probed = () => {
                const args = freshArgs(base!);
                const a = args[i] as unknown[];
                if (v === undefined) delete a[k];
                else a[k] = v;
                return args;
              };
              const p = outcome(target, "production", probed());
              const d = outcome(target, "development", probed());
              count.calls += 2;
              if (!checked.has(k)) {
                // not read: production's outcome, silently (on the wasm backend too)
                same(label, p, d, target);
                count.unread++;
                if (target.module === "batch" && wasm) {
                  prodBatch.setBackend("wasm");
                  try {
                    same(
                      `${label} wasm`,
                      outcome(target, "production", probed()),
                      outcome(target, "development", probed()),
                      target,
                    );
                  } finally {
                    prodBatch.setBackend("js");
                  }
                }
                continue;
              }
              count.read++;
              if (Number.isNaN(v)) {
                // a NaN read: named where the result is not finite (or by a domain check), else production's outcome
                if (d.threw === undefined) {
                  same(label, p, d, target);
                  expect(nonFiniteResult(target, i, probed()), `${label}: production's result is not finite`).toBe(
                    false,
                  );
                } else {
                  expect(String(d.threw), label).toMatch(new RegExp(`(\`${pname}\`|\\b${pname})\\[${k}\\]`));
                  count.nanReported++;
                }
                continue;
              }
              const what = v === undefined ? "undefined" : 'the string "x"';
              expect(devThrow(d.threw) ? d.threw.message : String(d.threw), label).toMatch(
                new RegExp(`: ${pname}\\[${k}\\] must be a number, got ${what}, at `),
              );
            }
          }
        }
      }
    } finally {
      prodBatch.setBackend("auto");
    }
    console.log(
      `array elements through both builds: ${count.targets} functions and methods, ${count.params} array parameters, ${count.calls} calls: ${count.unread} element values not read (production's outcome, silently), ${count.read} read (a hole and a string throw, ${count.nanReported} NaNs named)`,
    );
    console.log(
      `  checked though this call does not read them (the reads depend on the values): ${Object.entries(elsewhere)
        .map(([p, n]) => `${p} ${n}`)
        .join(", ")}`,
    );
    // checked whole: animation's keyframe values, which its domain check reads whole (no NaN
    // keyframe: production's interval search assumes them; the 3 times are all read here), and
    // the positions of glmx/bvh's traversals, whose reads follow the query (here raycastAny's,
    // which stops at its first hit on this small mesh); every other array whose reads follow a
    // count or an offset has a read extent
    expect([...whole].sort()).toEqual([
      ...["sampleQuat", "sampleScalars", "sampleVec3"].map((f) => `animation.${f}(values)`),
      "bvh.raycastAny(positions)",
    ]);
    expect(count.nanReported).toBeGreaterThan(1000);
    expect(warn).not.toHaveBeenCalled();
  });
});
