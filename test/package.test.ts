/**
 * Tests what ships: `npm pack`, install the tarball into a temporary project, then use it
 * the way consumers do, each in a child process or a vm context of its own:
 * ESM root and subpaths, CJS root and subpaths, the script-tag files (against
 * gl-matrix-min.js run the same way), TypeScript fixtures (test/types/) compiled against
 * the installed declarations, publint and arethetypeswrong on the tarball.
 */
import { spawnSync } from "node:child_process";
import {
  closeSync,
  cpSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  openSync,
  readdirSync,
  readFileSync,
  rmSync,
  symlinkSync,
  writeFileSync,
} from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import vm from "node:vm";
import { gzipSync } from "node:zlib";
import * as gl from "gl-matrix";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { CONSISTENT_CALLS } from "./harness/kinds.js";
import { pack, repo, run } from "./pack.js";

const require = createRequire(import.meta.url);
const tsc = require.resolve("typescript/bin/tsc");

/** The subpaths of the exports map besides "." and "./package.json". */
const SUBPATHS = [
  "common",
  "mat2",
  "mat2d",
  "mat3",
  "mat4",
  "quat",
  "quat2",
  "vec2",
  "vec3",
  "vec4",
  "batch",
  "animation",
  "geometry",
  "bvh",
];
/** Subpaths beyond gl-matrix 3's layout: the class API (issue 14). */
const CLASS_SUBPATHS = ["classes", "f64", "f64/classes"];
const ALL_SUBPATHS = [...SUBPATHS, ...CLASS_SUBPATHS];
/** The root's exports beyond gl-matrix 3's: gl-matrix 4's classes by their capitalized names. */
const ROOT_CLASSES = ["EnableSwizzles", "Mat2", "Mat2d", "Mat3", "Mat4", "Quat", "Quat2", "Vec2", "Vec3", "Vec4"];
/** The exports map's keys: the root, the subpaths, their development builds, package.json. */
const EXPORT_KEYS = [
  ".",
  "./package.json",
  "./development",
  ...ALL_SUBPATHS.flatMap((s) => [`./${s}`, `./development/${s}`]),
].sort();
/** gl-matrix's namespaces, by their name on the root export. */
const GL_NAMESPACES = ["glMatrix", "mat2", "mat2d", "mat3", "mat4", "quat", "quat2", "vec2", "vec3", "vec4"] as const;
/** gl-matrix's root export, looked up by namespace name. */
const glByName: Record<string, object> = { ...gl };
/** Pairs "ns.name" of gl-matrix exports that are one function object (mul = multiply, quat.add = vec4.add, …). */
const ALIASES: [string, string][] = (() => {
  const first = new Map<unknown, string>();
  const pairs: [string, string][] = [];
  for (const ns of GL_NAMESPACES) {
    for (const [name, value] of Object.entries(glByName[ns]!)) {
      if (typeof value !== "function") continue;
      const seen = first.get(value);
      if (seen) pairs.push([seen, `${ns}.${name}`]);
      else first.set(value, `${ns}.${name}`);
    }
  }
  return pairs;
})();
/** The root export's name of a subpath's module. */
const rootName = (subpath: string) => (subpath === "common" ? "glMatrix" : subpath);

/**
 * Source of a function `(g) => string` that computes a few typical results with a
 * gl-matrix-shaped root object `g` and returns them as JSON; run through every entry point
 * and through gl-matrix-min.js, the strings must be equal.
 */
const RESULTS = `(g) => {
  const { mat2, mat2d, mat3, mat4, quat, quat2, vec2, vec3, vec4 } = g;
  const rot = quat.setAxisAngle(quat.create(), [0.6, 0.8, 0], 0.7);
  const model = mat4.fromRotationTranslationScale(mat4.create(), rot, [1, 2, 3], [2, 3, 4]);
  const view = mat4.lookAt(mat4.create(), [3, 4, 5], [0, 0, 0], [0, 1, 0]);
  const proj = mat4.perspective(mat4.create(), 0.9, 1.5, 0.1, 100);
  const mvp = mat4.multiply(mat4.create(), proj, mat4.multiply(mat4.create(), view, model));
  const results = [
    mvp,
    mat4.invert(mat4.create(), mvp),
    mat3.normalFromMat4(mat3.create(), mat4.multiply(mat4.create(), view, model)),
    vec3.transformMat4(vec3.create(), [1, -2, 0.5], mvp),
    quat.fromEuler(quat.create(), 10, 20, 30),
    quat2.fromRotationTranslation(quat2.create(), rot, [1, 2, 3]),
    vec2.transformMat2d(vec2.create(), [1, 2], mat2d.fromRotation(mat2d.create(), 0.3)),
    mat2.invert(mat2.create(), mat2.fromValues(1, 2, 3, 4)),
    vec4.transformMat4(vec4.create(), [1, 2, 3, 1], mvp),
    [g.glMatrix.toRadian(30), g.glMatrix.EPSILON, vec3.length([1, 2, 3])],
  ];
  return JSON.stringify(results.map((a) => Array.from(a)));
}`;

let work = "";
let consumer = "";
let tarball = "";
let packed: { path: string }[] = [];
let installed = "";

/** Runs `node file` in the consumer project and parses the JSON it prints. */
function node(file: string): Record<string, unknown> {
  return JSON.parse(run(process.execPath, [file], consumer));
}

beforeAll(() => {
  work = mkdtempSync(join(tmpdir(), "glmx-package-"));
  ({ tarball, files: packed } = pack(work));
  consumer = join(work, "consumer");
  mkdirSync(consumer);
  writeFileSync(join(consumer, "package.json"), JSON.stringify({ name: "consumer", private: true, type: "module" }));
  run(
    "npm",
    ["install", tarball, "--offline", "--no-audit", "--no-fund", "--ignore-scripts", "--loglevel=error"],
    consumer,
  );
  installed = join(consumer, "node_modules", "glmx");
});

afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

describe("the tarball", () => {
  it("holds dist/, the subpath stubs, README.md and package.json, and nothing else", () => {
    const allowed = new Set([
      "package.json",
      "README.md",
      "LICENSE",
      "development/package.json",
      ...ALL_SUBPATHS.flatMap((s) => [`${s}/package.json`, `development/${s}/package.json`]),
    ]);
    const stray = packed.map((f) => f.path).filter((p) => !p.startsWith("dist/") && !allowed.has(p));
    expect(stray).toEqual([]);
    expect(packed.map((f) => f.path)).toContain("README.md");
  });

  it("has a README whose relative links point at files of the repository", () => {
    const readme = readFileSync(join(installed, "README.md"), "utf8");
    const links = [...readme.matchAll(/\]\(([^)#]+)(#[^)]*)?\)/g)].map((m) => m[1]!).filter((l) => !/^[a-z]+:/.test(l));
    expect(links.length).toBeGreaterThan(0);
    expect(links.filter((l) => !existsSync(join(repo, l)))).toEqual([]);
  });

  it("has no runtime dependencies and no install scripts", () => {
    const pkg = JSON.parse(readFileSync(join(installed, "package.json"), "utf8"));
    expect(pkg.name).toBe("glmx");
    expect(pkg.sideEffects).toBe(false);
    for (const field of ["dependencies", "peerDependencies", "optionalDependencies", "bundleDependencies"]) {
      expect(pkg[field], field).toBeUndefined();
    }
    for (const script of ["preinstall", "install", "postinstall", "prepare"]) {
      expect(pkg.scripts?.[script], script).toBeUndefined();
    }
  });

  it("maps every subpath to its own ESM and CJS files, types first, each with its own declarations", () => {
    const pkg = JSON.parse(readFileSync(join(installed, "package.json"), "utf8"));
    expect(Object.keys(pkg.exports).sort()).toEqual(EXPORT_KEYS);
    for (const [key, target] of Object.entries(pkg.exports)) {
      if (key === "./package.json") continue;
      const t = target as Record<string, Record<string, string>>;
      expect(Object.keys(t), key).toEqual(["import", "require"]);
      for (const cond of ["import", "require"]) {
        // the development build (docs/debugging.md) as a condition, and as an explicit subpath
        const conditions = key.startsWith("./development") ? ["types", "default"] : ["types", "development", "default"];
        expect(Object.keys(t[cond]!), `${key} ${cond}`).toEqual(conditions);
        for (const file of Object.values(t[cond]!)) expect(existsSync(join(installed, file)), file).toBe(true);
      }
      expect(t.import!.types).not.toBe(t.require!.types);
    }
  });

  it("ships no eval and no new Function", () => {
    const offenders: string[] = [];
    const walk = (dir: string) => {
      for (const e of readdirSync(dir, { withFileTypes: true })) {
        const p = join(dir, e.name);
        if (e.isDirectory()) walk(p);
        else if (/\.(c|m)?js$/.test(e.name) && /\beval\s*\(|new\s+Function\b/.test(readFileSync(p, "utf8"))) {
          offenders.push(p);
        }
      }
    };
    walk(join(installed, "dist"));
    expect(offenders).toEqual([]);
  });

  it("passes publint, strict", () => {
    const cli = join(repo, "node_modules/publint/src/cli.js");
    const r = spawnSync(process.execPath, [cli, "run", tarball, "--strict"], { cwd: work, encoding: "utf8" });
    const output = `${r.stdout}${r.stderr}`;
    console.log(`publint: ${output.trim().split("\n").slice(-3).join(" | ")}`);
    expect(r.status, output).toBe(0);
    expect(output).not.toMatch(/error|warning/i);
  });

  it("passes arethetypeswrong in every resolution mode (node10, node16 from CJS and ESM, bundler)", () => {
    const cli = join(repo, "node_modules/@arethetypeswrong/cli/dist/index.js");
    // into a file: the report outgrows what a pipe holds when attw exits
    const file = join(work, "attw.json");
    const out = openSync(file, "w");
    const r = spawnSync(process.execPath, [cli, tarball, "--no-definitely-typed", "--format", "json"], {
      cwd: work,
      stdio: ["ignore", out, "pipe"],
    });
    closeSync(out);
    const report = JSON.parse(readFileSync(file, "utf8"));
    const problems = report.analysis.problems;
    const entrypoints = Object.keys(report.analysis.entrypoints);
    console.log(`attw: ${entrypoints.length} entry points, ${problems.length} problems`);
    expect(problems).toEqual([]);
    expect(r.status).toBe(0);
    expect(entrypoints.sort()).toEqual(EXPORT_KEYS);
  });
});

describe("in Node", () => {
  it("imports through the ESM root and every ESM subpath", () => {
    writeFileSync(
      join(consumer, "esm.mjs"),
      `import * as root from "glmx";
import { mat4 } from "glmx";
import { create, multiply } from "glmx/mat4";
const subs = {};
for (const s of ${JSON.stringify(SUBPATHS)}) subs[s] = await import("glmx/" + s);
const lookup = (root, path) => path.split(".").reduce((o, k) => o[k], root);
console.log(JSON.stringify({
  rootKeys: Object.keys(root),
  keys: Object.fromEntries(Object.entries(subs).map(([s, m]) => [s, Object.keys(m)])),
  same: Object.entries(subs).filter(([s, m]) => root[s === "common" ? "glMatrix" : s] !== m).map(([s]) => s),
  named: Array.from(multiply(create(), mat4.create(), create())),
  resolved: import.meta.resolve("glmx/mat4"),
  aliases: ${JSON.stringify(ALIASES)}.filter(([a, b]) => lookup(root, a) !== lookup(root, b)),
  batch: Array.from(root.batch.transformPoints(new Float32Array(6), new Float32Array([1, 2, 3, -1, 0, 0.5]), mat4.fromTranslation(mat4.create(), [1, 2, 3]))),
  results: (${RESULTS})(root),
}));
`,
    );
    checkNode(node("esm.mjs"), "dist/esm/mat4.js");
  });

  it("requires the CJS root and every CJS subpath", () => {
    writeFileSync(
      join(consumer, "cjs.cjs"),
      `const root = require("glmx");
const { mat4 } = require("glmx");
const { create, multiply } = require("glmx/mat4");
const subs = {};
for (const s of ${JSON.stringify(SUBPATHS)}) subs[s] = require("glmx/" + s);
const lookup = (root, path) => path.split(".").reduce((o, k) => o[k], root);
console.log(JSON.stringify({
  rootKeys: Object.keys(root),
  keys: Object.fromEntries(Object.entries(subs).map(([s, m]) => [s, Object.keys(m)])),
  same: Object.entries(subs).filter(([s, m]) => root[s === "common" ? "glMatrix" : s] !== m).map(([s]) => s),
  named: Array.from(multiply(create(), mat4.create(), create())),
  resolved: require.resolve("glmx/mat4"),
  aliases: ${JSON.stringify(ALIASES)}.filter(([a, b]) => lookup(root, a) !== lookup(root, b)),
  batch: Array.from(root.batch.transformPoints(new Float32Array(6), new Float32Array([1, 2, 3, -1, 0, 0.5]), mat4.fromTranslation(mat4.create(), [1, 2, 3]))),
  version: require("glmx/package.json").version,
  results: (${RESULTS})(root),
}));
`,
    );
    checkNode(node("cjs.cjs"), "dist/cjs/mat4.js");
  });
});

describe("in Node: the class subpaths", () => {
  const script = (load: string) => `${load}
const v = new Vec3(1, 2, 3).scale(2);
console.log(JSON.stringify({ v: Array.from(v), x: v.x, m: Array.from(Mat4.create().translate([1, 2, 3])), str: v.str }));
`;
  for (const [file, load] of [
    ["classes.mjs", `import { Mat4, Vec3 } from "glmx/classes";`],
    ["classes.cjs", `const { Mat4, Vec3 } = require("glmx/classes");`],
    ["f64-classes.mjs", `import { Mat4, Vec3 } from "glmx/f64/classes";`],
    ["f64-classes.cjs", `const { Mat4, Vec3 } = require("glmx/f64/classes");`],
  ]) {
    it(`loads glmx/classes (${file})`, () => {
      writeFileSync(join(consumer, file as string), script(load as string));
      expect(node(file as string)).toEqual({
        v: [2, 4, 6],
        x: 2,
        m: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1],
        str: "Vec3(2, 4, 6)",
      });
    });
  }
});

/** What the ESM and the CJS child report must show. */
function checkNode(out: Record<string, unknown>, mat4File: string): void {
  expect((out.rootKeys as string[]).sort()).toEqual(
    [...GL_NAMESPACES, "batch", "animation", "geometry", "bvh", ...ROOT_CLASSES].sort(),
  );
  const keys = out.keys as Record<string, string[]>;
  for (const s of SUBPATHS) {
    if (s === "batch" || s === "animation" || s === "geometry" || s === "bvh") continue;
    const theirs = Object.keys(glByName[rootName(s)]!);
    const missing = theirs.filter((k) => !keys[s]!.includes(k));
    expect(missing, `glmx/${s} lacks gl-matrix exports`).toEqual([]);
    expect(keys[s], `glmx/${s}`).not.toContain("default");
  }
  expect(keys.batch!.length).toBeGreaterThan(0);
  expect(keys.geometry!.length).toBeGreaterThan(0);
  expect(keys.bvh!.length).toBeGreaterThan(0);
  expect(ALIASES.length).toBeGreaterThan(20);
  expect(out.aliases, "gl-matrix aliases that are not one function object in glmx").toEqual([]);
  // The root's namespaces are the subpath modules themselves (one instance, one ARRAY_TYPE).
  expect(out.same).toEqual([]);
  expect(out.named).toEqual(Array.from(gl.mat4.create()));
  expect(String(out.resolved).replace(/\\/g, "/")).toMatch(new RegExp(`node_modules/glmx/${mat4File}$`));
  expect(out.results).toBe(glMatrixMin().results);
  expect(out.batch, "batch.transformPoints by a translation").toEqual([2, 4, 6, 0, 2, 3.5]);
}

/** Script-tag files run one after the other in one vm context of their own, then RESULTS on its glMatrix. */
function scriptTag(...files: string[]): { context: vm.Context; results: string } {
  const context = vm.createContext({});
  for (const file of files) vm.runInContext(readFileSync(file, "utf8"), context, { filename: file });
  return { context, results: vm.runInContext(`(${RESULTS})(glMatrix)`, context) };
}
let glMatrixMinCache: ReturnType<typeof scriptTag> | undefined;
function glMatrixMin() {
  glMatrixMinCache ??= scriptTag(join(repo, "node_modules/gl-matrix/gl-matrix-min.js"));
  return glMatrixMinCache;
}
/** The installed package's script-tag files: the one `unpkg` names, and those that go after it. */
function scriptFiles(): { main: string; extensions: string; batch: string } {
  const pkg = JSON.parse(readFileSync(join(installed, "package.json"), "utf8"));
  return {
    main: join(installed, pkg.unpkg),
    extensions: join(installed, "dist/glmx-extensions.min.js"),
    batch: join(installed, "dist/glmx-batch.min.js"),
  };
}
/** The development script-tag files, in the same roles. */
function developmentScriptFiles(): { main: string; extensions: string; batch: string } {
  return {
    main: join(installed, "dist/glmx.development.js"),
    extensions: join(installed, "dist/glmx-extensions.development.js"),
    batch: join(installed, "dist/glmx-batch.development.js"),
  };
}
const gzipped = (file: string) => gzipSync(readFileSync(file), { level: 9 }).length;
const globals = (c: vm.Context) => vm.runInContext("Object.keys(globalThis)", c) as string[];
const keys = (c: vm.Context, path: string) => vm.runInContext(`Object.keys(${path})`, c) as string[];
/** Each namespace of the global with its keys, sorted. */
const namespaceKeys = (c: vm.Context): Record<string, string[]> =>
  Object.fromEntries([...keys(c, "glMatrix")].sort().map((ns) => [ns, [...keys(c, `glMatrix.${ns}`)].sort()]));

/** The namespaces beyond gl-matrix's that glmx-extensions.min.js adds (batch has a file of its own). */
const EXTENSION_NAMESPACES = ["animation", "geometry", "bvh"] as const;

/** The installed ESM root's namespaces that the core and extensions files hold: gl-matrix's (with glmx's extensions in them) and EXTENSION_NAMESPACES. */
async function esmNamespaces(): Promise<Record<string, Record<string, unknown>>> {
  const root = await import(pathToFileURL(join(installed, "dist/esm/index.js")).href);
  return Object.fromEntries([...GL_NAMESPACES, ...EXTENSION_NAMESPACES].map((ns) => [ns, root[ns]]));
}

/**
 * Source of `(g, cases) => results`: runs each case `[ns, fn, args]` on the namespaces of `g`
 * (the args encoded as below, built afresh in the realm it runs in) and returns, per case, the
 * return value and every array argument afterwards, numbers as strings that keep −0 and NaN.
 * Arguments: `["f32" | "f64" | "arr", numbers]` arrays, `["num", n]`, `["str", s]`, `["obj", {…}]`, `["undef"]`.
 */
const RUN_CASES = `(g, cases) => {
  const num = (s) => (s === "-0" ? -0 : Number(s));
  const enc = (x) => (Object.is(x, -0) ? "-0" : String(x));
  const show = (v) =>
    v === null || v === undefined || typeof v !== "object"
      ? typeof v === "number" ? enc(v) : String(v)
      : Array.from(v, enc).join(",") + ":" + v.constructor.name;
  return cases.map(([ns, fn, args]) => {
    const built = args.map(([t, v]) =>
      t === "f32" ? new Float32Array(v.map(num)) : t === "f64" ? new Float64Array(v.map(num)) : t === "arr" ? v.map(num)
      : t === "num" ? num(v) : t === "obj" ? Object.fromEntries(Object.entries(v).map(([k, x]) => [k, num(x)]))
      : t === "str" ? v : undefined);
    let result;
    try { result = show(g[ns][fn](...built)); } catch (e) { result = "throws " + e.message; }
    return [result, ...built.map((b) => (typeof b === "object" && b !== null ? show(b) : ""))].join(" | ");
  });
}`;

/** Functions the differential leaves out, each with its reason. */
const NOT_RUN: Record<string, string> = {
  "glMatrix.ARRAY_TYPE": "the array type, a constructor",
  "glMatrix.RANDOM": "Math.random",
  "glMatrix.setMatrixArrayType": "changes the state of the realm",
  "vec2.forEach": "takes a function",
  "vec3.forEach": "takes a function",
  "vec4.forEach": "takes a function",
  "vec2.random": "Math.random",
  "vec3.random": "Math.random",
  "vec4.random": "Math.random",
  "quat.random": "Math.random",
  ...Object.fromEntries(
    [
      "buildMesh",
      "raycast",
      "raycastAny",
      "raycastMany",
      "closestPoint",
      "refit",
      "buildBoxes",
      "refitBoxes",
      "cullBoxes",
      "raycastBoxes",
      "wgslArrays",
      "placeMesh",
      "placeBoxes",
    ].map((f) => [`bvh.${f}`, "takes or makes a tree: the glMatrix.bvh test below runs it"]),
  ),
};

/**
 * Seeded cases for every function of `namespaces` from the development build's signature table
 * (the declared parameter kinds): numbers mostly in ±10 with special values mixed in, arrays of
 * the kind's size as Float32Array, Float64Array or number[], `offset`s small integers.
 */
function differentialCases(namespaces: Record<string, Record<string, unknown>>, perFunction: number) {
  const table = JSON.parse(readFileSync(join(installed, "dist/esm/development/signatures.json"), "utf8"));
  const sizes: Record<string, number> = {
    vec2: 2,
    vec3: 3,
    vec4: 4,
    quat: 4,
    quat2: 8,
    mat2: 4,
    mat2d: 6,
    mat3: 9,
    mat4: 16,
    f32: 16,
  };
  const specials = ["0", "-0", "NaN", "Infinity", "-Infinity", "1e30", "-1e-40", "1", "-1", "0.5"];
  let seed = 0x2545f491;
  const random = () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const number = () =>
    random() < 0.15 ? specials[Math.floor(random() * specials.length)]! : String((random() - 0.5) * 20);
  const cases: [string, string, [string, unknown?][]][] = [];
  const ran: string[] = [];
  for (const [ns, namespace] of Object.entries(namespaces)) {
    for (const [fn, value] of Object.entries(namespace)) {
      if (typeof value !== "function" || `${ns}.${fn}` in NOT_RUN) continue;
      const overloads = (table[ns === "glMatrix" ? "common" : ns]?.[fn] as unknown[] | undefined)?.filter(
        Array.isArray,
      );
      expect(overloads, `signature of ${ns}.${fn}`).toBeDefined();
      const params = overloads![overloads!.length - 1] as [string, string, number?][];
      ran.push(`${ns}.${fn}`);
      const consistent = CONSISTENT_CALLS[`${ns}.${fn}`];
      if (consistent) {
        // keyframes whose arguments must agree: the fixed call, at seeded times t in and beyond the keys
        const at = params.findIndex(([name]) => name === "t");
        for (let i = 0; i < perFunction; i++) {
          const args = consistent().map((a, j): [string, unknown?] =>
            j === at
              ? ["num", String(random() * 1.4 - 0.2)]
              : a instanceof Float32Array
                ? ["f32", Array.from(a, String)]
                : typeof a === "string"
                  ? ["str", a]
                  : ["num", String(a)],
          );
          cases.push([ns, fn, args]);
        }
        continue;
      }
      for (let i = 0; i < perFunction; i++) {
        const args = params.map(([name, kind]): [string, unknown?] => {
          const base = kind.replace(/^out:/, "");
          if (base in sizes) {
            const container =
              kind === "f32" || kind === "out:f32" ? "f32" : ["f32", "f64", "arr"][Math.floor(random() * 3)]!;
            return [container, Array.from({ length: sizes[base]! }, number)];
          }
          if (base === "numbers" || base === "in:numbers") {
            // an array of any length (points, six planes): 24 numbers
            return [["f32", "f64", "arr"][Math.floor(random() * 3)]!, Array.from({ length: 24 }, number)];
          }
          if (name === "offset") return ["num", String(Math.floor(random() * 4))];
          if (kind.startsWith("string:")) {
            const options = kind.slice(7).split("|");
            return ["str", options[Math.floor(random() * options.length)]];
          }
          if (kind.startsWith("object:"))
            return [
              "obj",
              Object.fromEntries(
                kind
                  .slice(7)
                  .split(",")
                  .map((k) => [k, String(random() * 80)]),
              ),
            ];
          // "any": a parameter the function neither reads nor writes (mat2.LDU's D)
          expect(["number", "number|null", "any"], `kind ${kind} of ${ns}.${fn}(${name})`).toContain(kind);
          return ["num", number()];
        });
        cases.push([ns, fn, args]);
      }
    }
  }
  return { cases, ran };
}

describe("the script-tag files", () => {
  it("glMatrix.bvh of the extensions file gives the ESM root's trees and answers, bit for bit", async () => {
    const { context } = scriptTag(scriptFiles().main, scriptFiles().extensions);
    const root = await import(pathToFileURL(join(installed, "dist/esm/index.js")).href);
    // the same calls in both: a torus-like ring of triangles, rays, a closest point, boxes culled
    const scenario = `(bvh) => {
      const n = 40, positions = new Float32Array(3 * 2 * n), indices = new Uint32Array(6 * n);
      for (let i = 0; i < n; i++) {
        const a = (2 * Math.PI * i) / n;
        positions.set([Math.cos(a), Math.sin(a), 0.3, Math.cos(a), Math.sin(a), -0.3], 6 * i);
        const j = (i + 1) % n;
        indices.set([2 * i, 2 * j, 2 * i + 1, 2 * j, 2 * j + 1, 2 * i + 1], 6 * i);
      }
      const tree = bvh.buildMesh(positions, indices, { leafSize: 3 });
      const out = [];
      const hit = new Float64Array(4);
      for (let r = 0; r < 20; r++) {
        const t = bvh.raycast(hit, [0, 0, 0], [Math.cos(r), Math.sin(r), 0.1 * (r % 3)], tree, positions, indices);
        out.push(t, ...hit, bvh.raycastAny([3, 0, 0], [-1, 0.01 * r, 0], tree, positions, indices, 5));
        out.push(bvh.closestPoint(hit, [0.1 * r, 0.5, 2], tree, positions, indices), ...hit);
      }
      const boxes = new Float32Array(6 * 50).map((_, k) => (k % 6 < 3 ? ((k * 7919) % 101) - 50 : 1 + (k % 5)));
      const bt = bvh.buildBoxes(boxes);
      const vis = new Uint8Array(50);
      out.push(bvh.cullBoxes(vis, bt, boxes, [1, 0, 0, 20, -1, 0, 0, 20, 0, 1, 0, 20, 0, -1, 0, 20, 0, 0, 1, 20, 0, 0, -1, 20]), ...vis);
      out.push(bvh.raycastBoxes(hit, [0, 0, -80], [0.01, 0.02, 1], bt, boxes), ...hit);
      out.push(bvh.refit(tree, positions.map((x) => 2 * x), indices), bvh.refitBoxes(bt, boxes));
      const placed = bvh.placeMesh(tree, positions, indices, { leafTriangles: true });
      out.push(bvh.raycast(hit, [0, 0, 0], [1, 0.2, 0.1], placed.tree, placed.positions, placed.indices), ...hit);
      const placedBoxes = bvh.placeBoxes(bt, boxes);
      out.push(bvh.cullBoxes(vis, placedBoxes.tree, placedBoxes.boxes, [1, 0, 0, 5, -1, 0, 0, 20, 0, 1, 0, 20, 0, -1, 0, 20, 0, 0, 1, 20, 0, 0, -1, 20]), ...vis);
      const gpu = bvh.wgslArrays(tree, positions, indices);
      out.push(gpu.indexFormat, gpu.nodes === tree.nodes, gpu.indices === indices, bvh.WGSL_RAYCAST, bvh.wgslBindings(1, 2));
      return JSON.stringify([out, Array.from(new Uint32Array(tree.nodes.buffer)), Array.from(tree.items)]);
    }`;
    const theirs = vm.runInContext(`(${scenario})(glMatrix.bvh)`, context) as string;
    const ours = (vm.runInThisContext(scenario) as (b: unknown) => string)(root.bvh);
    expect(theirs).toBe(ours);
    expect(JSON.parse(ours)[0].filter((x: unknown) => typeof x === "number" && x >= 0).length).toBeGreaterThan(20);
  });

  it("the main one is what package.json names in unpkg and jsdelivr, and all are minified", () => {
    const pkg = JSON.parse(readFileSync(join(installed, "package.json"), "utf8"));
    expect(pkg.unpkg).toBe(pkg.jsdelivr);
    for (const file of Object.values(scriptFiles())) {
      expect(readFileSync(file, "utf8").split("\n").length, file).toBeLessThan(10);
    }
  });

  it("the main one defines the global glMatrix with exactly gl-matrix-min.js's namespaces, keys and results", () => {
    const ours = scriptTag(scriptFiles().main);
    const theirs = glMatrixMin();
    expect(globals(ours.context)).toEqual(["glMatrix"]);
    expect(globals(theirs.context)).toEqual(["glMatrix"]);
    expect(namespaceKeys(ours.context)).toEqual(namespaceKeys(theirs.context));
    expect(vm.runInContext("glMatrix.glMatrix.ARRAY_TYPE === Float32Array", ours.context)).toBe(true);
    // ARRAY_TYPE stays live, as gl-matrix's getter is.
    expect(
      vm.runInContext(
        "glMatrix.glMatrix.setMatrixArrayType(Array); const t = [glMatrix.glMatrix.ARRAY_TYPE === Array, Array.isArray(glMatrix.vec3.create())]; glMatrix.glMatrix.setMatrixArrayType(Float32Array); t",
        ours.context,
      ),
    ).toEqual([true, true]);
    expect(ours.results).toBe(theirs.results);
  });

  it("the extensions one, loaded after it, adds the rest of glmx's namespaces: then the keys are the ESM root's", async () => {
    const { main, extensions } = scriptFiles();
    const both = scriptTag(main, extensions);
    const esm = await esmNamespaces();
    expect(globals(both.context)).toEqual(["glMatrix"]);
    const esmKeys = Object.fromEntries(Object.entries(esm).map(([ns, m]) => [ns, Object.keys(m).sort()]));
    expect(namespaceKeys(both.context)).toEqual(Object.fromEntries(Object.entries(esmKeys).sort()));
    const added =
      Object.values(namespaceKeys(both.context)).flat().length -
      Object.values(namespaceKeys(glMatrixMin().context)).flat().length;
    expect(added, "extension functions").toBeGreaterThan(40);
    // It adds keys and replaces none: the core's functions stay the same objects.
    const core = scriptTag(main).context;
    vm.runInContext(
      "globalThis.saved = Object.fromEntries(Object.keys(glMatrix).map((ns) => [ns, { ...glMatrix[ns] }]))",
      core,
    );
    vm.runInContext(readFileSync(extensions, "utf8"), core);
    const replaced = vm.runInContext(
      `Object.entries(saved).flatMap(([ns, o]) =>
        Object.keys(o).filter((k) => typeof o[k] === "function" && glMatrix[ns][k] !== o[k]).map((k) => ns + "." + k))`,
      core,
    );
    expect(replaced).toEqual([]);
    expect(both.results).toBe(glMatrixMin().results);
  });

  it("the core and extensions files give the ESM root's results bit for bit, for every function", async () => {
    const { main, extensions } = scriptFiles();
    const both = scriptTag(main, extensions).context;
    const esm = await esmNamespaces();
    const { cases, ran } = differentialCases(esm, 12);
    const ours = vm.runInContext(`(${RUN_CASES})(glMatrix, ${JSON.stringify(cases)})`, both) as string[];
    const reference = vm.runInThisContext(`(${RUN_CASES})`)(esm, cases) as string[];
    const differing = cases.flatMap(([ns, fn, args], i) =>
      ours[i] === reference[i] ? [] : [`${ns}.${fn}(${JSON.stringify(args)}): ${ours[i]} vs ${reference[i]}`],
    );
    expect(differing.slice(0, 5)).toEqual([]);
    const functions = Object.entries(esm).flatMap(([ns, m]) =>
      Object.keys(m)
        .filter((k) => typeof m[k] === "function")
        .map((k) => `${ns}.${k}`),
    );
    expect([...ran, ...Object.keys(NOT_RUN)].sort()).toEqual(functions.sort());
    console.log(
      `script-tag differential: ${ran.length} functions, ${cases.length} cases bit-identical to the ESM root`,
    );
  });

  it("the extensions and batch ones, loaded alone or after gl-matrix-min.js, say what to load first", () => {
    const { main, extensions, batch } = scriptFiles();
    expect(() => scriptTag(extensions)).toThrow(/glmx-extensions\.min\.js .*: load glmx\.min\.js before it/);
    expect(() => scriptTag(join(repo, "node_modules/gl-matrix/gl-matrix-min.js"), extensions)).toThrow(
      /load glmx\.min\.js before it/,
    );
    expect(() => scriptTag(batch)).toThrow(/glmx-batch\.min\.js .*: load glmx\.min\.js before it/);
    expect(() => scriptTag(batch, main)).toThrow(/load glmx\.min\.js before it/);
    expect(() => scriptTag(extensions, main)).toThrow(/load glmx\.min\.js before it/);
  });

  it("the batch one, loaded after it (and after the extensions), adds glMatrix.batch and nothing else", () => {
    const { main, extensions, batch } = scriptFiles();
    for (const files of [
      [main, batch],
      [main, extensions, batch],
      [main, batch, extensions],
    ]) {
      const loaded = scriptTag(...files);
      expect(globals(loaded.context)).toEqual(["glMatrix"]);
      const extended = files.includes(extensions) ? EXTENSION_NAMESPACES : [];
      expect([...keys(loaded.context, "glMatrix")].sort()).toEqual(
        [...keys(glMatrixMin().context, "glMatrix"), "batch", ...extended].sort(),
      );
      expect(loaded.results).toBe(glMatrixMin().results);
      const moved = vm.runInContext(
        "Array.from(glMatrix.batch.transformPoints(new Float32Array(6), new Float32Array([1, 2, 3, -1, 0, 0.5]), glMatrix.mat4.fromTranslation(glMatrix.mat4.create(), [1, 2, 3])))",
        loaded.context,
      );
      expect(moved, "batch.transformPoints by a translation").toEqual([2, 4, 6, 0, 2, 3.5]);
    }
  });

  it("the development ones mirror the split: the same keys, checked", () => {
    const dev = developmentScriptFiles();
    const prod = scriptFiles();
    const core = scriptTag(dev.main);
    expect(namespaceKeys(core.context)).toEqual(namespaceKeys(glMatrixMin().context));
    expect(core.results).toBe(glMatrixMin().results);
    const all = scriptTag(dev.main, dev.extensions, dev.batch);
    expect(namespaceKeys(all.context)).toEqual(
      namespaceKeys(scriptTag(prod.main, prod.extensions, prod.batch).context),
    );
    expect(() =>
      vm.runInContext("glMatrix.mat4.fromEulerAngles(glMatrix.mat4.create(), 1, 2, 3, 'abc')", all.context),
    ).toThrow(/glmx: mat4\.fromEulerAngles/);
    expect(() => scriptTag(dev.extensions)).toThrow(/load glmx\.development\.js before it/);
  });

  // 19.7 KB with the extensions in it (issues 12 and 13); gl-matrix's surface alone, minified by
  // terser: 12.7 KB (issue 22).
  it("the main one is at most gl-matrix-min.js's size gzipped (gzip -9)", () => {
    const { main, extensions, batch } = scriptFiles();
    const sizes = {
      main: gzipped(main),
      extensions: gzipped(extensions),
      batch: gzipped(batch),
      glMatrixMin: gzipped(join(repo, "node_modules/gl-matrix/gl-matrix-min.js")),
    };
    console.log(`script-tag files, gzip -9: ${JSON.stringify(sizes)}`);
    expect(sizes.main).toBeLessThanOrEqual(sizes.glMatrixMin);
  });
});

/**
 * Fixtures of issue 16 written as gl-matrix code (`[]` and the other out idioms), compiled
 * against glmx and against gl-matrix; types/out-types.generated.ts is glmx only.
 */
const ISSUE_16_FIXTURES = ["types/issue-16.ts", "types/idioms.generated.ts"];

describe("TypeScript against the installed package", () => {
  const fixtures = join(repo, "test/types");
  const options = (module: string, moduleResolution: string) => ({
    strict: true,
    noEmit: true,
    target: "ES2020",
    lib: ["ES2020"],
    types: [],
    module,
    moduleResolution,
    skipLibCheck: false,
    noUnusedLocals: true,
    noUnusedParameters: true,
    noImplicitReturns: true,
    exactOptionalPropertyTypes: true,
  });
  const modes = {
    bundler: options("ESNext", "Bundler"),
    node16: options("Node16", "Node16"),
    node10: options("CommonJS", "Node10"),
  };

  /** Compiles `files` of `dir` under `compilerOptions` with tsc; returns tsc's output on failure. */
  function compile(dir: string, name: string, compilerOptions: object, files: string[]): void {
    const config = join(dir, `tsconfig.${name}.json`);
    writeFileSync(config, JSON.stringify({ compilerOptions, files }, null, 2));
    const r = spawnSync(process.execPath, [tsc, "-p", config], { cwd: dir, encoding: "utf8" });
    expect(r.status, `tsc -p ${config}\n${r.stdout}${r.stderr}`).toBe(0);
  }

  beforeAll(() => {
    cpSync(fixtures, join(consumer, "types"), { recursive: true });
  });

  it.each(Object.keys(modes))("compiles the fixtures, strict, under moduleResolution %s", (mode) => {
    const files = ["types/root.ts", "types/subpaths.ts", ...ISSUE_16_FIXTURES, "types/out-types.generated.ts"];
    if (mode === "node16") files.push("types/require.cts");
    compile(consumer, mode, modes[mode as keyof typeof modes], files);
  });

  it("compiles the README's example", () => {
    const readme = readFileSync(join(repo, "README.md"), "utf8");
    const example = /```ts\n([\s\S]*?)```/.exec(readme)?.[1];
    expect(example).toContain('from "glmx"');
    const declarations = ["gl: WebGLRenderingContext", "mvpLocation: WebGLUniformLocation"]
      .concat("normalLocation: WebGLUniformLocation")
      .map((d) => `declare const ${d};\n`)
      .join("");
    writeFileSync(join(consumer, "types/readme.ts"), `${declarations}${example}export {};\n`);
    compile(consumer, "readme", { ...modes.bundler, lib: ["ES2020", "DOM"] }, ["types/readme.ts"]);
  });

  it("compiles the batch example of docs/getting-started.md", () => {
    const guide = readFileSync(join(repo, "docs/getting-started.md"), "utf8");
    const example = [...guide.matchAll(/```ts\n([\s\S]*?)```/g)]
      .map((m) => m[1])
      .find((b) => b?.includes("batch.allocate"));
    expect(example).toContain('from "glmx"');
    writeFileSync(join(consumer, "types/guide-batch.ts"), `${example}export {};\n`);
    compile(consumer, "guide-batch", modes.bundler, ["types/guide-batch.ts"]);
  });

  it.each(["bundler", "node16"])(
    "compiles the same gl-matrix-style fixtures against gl-matrix's own types (%s)",
    (mode) => {
      const dir = join(work, "gl-matrix-consumer");
      const files = ["types/root.ts", ...ISSUE_16_FIXTURES];
      if (!existsSync(dir)) {
        mkdirSync(join(dir, "node_modules"), { recursive: true });
        mkdirSync(join(dir, "types"));
        writeFileSync(join(dir, "package.json"), JSON.stringify({ name: "gl", private: true, type: "module" }));
        symlinkSync(join(repo, "node_modules/gl-matrix"), join(dir, "node_modules/gl-matrix"), "dir");
        for (const file of files) {
          const text = readFileSync(join(repo, "test", file), "utf8");
          expect(text).toContain('from "glmx";');
          writeFileSync(join(dir, file), text.replace('from "glmx";', 'from "gl-matrix";'));
        }
      }
      compile(dir, mode, modes[mode as keyof typeof modes], files);
    },
  );
});
