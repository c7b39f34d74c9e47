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
import vm from "node:vm";
import { gzipSync } from "node:zlib";
import * as gl from "gl-matrix";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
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
  "geometry",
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
  expect((out.rootKeys as string[]).sort()).toEqual([...GL_NAMESPACES, "batch", "geometry", ...ROOT_CLASSES].sort());
  const keys = out.keys as Record<string, string[]>;
  for (const s of SUBPATHS) {
    if (s === "batch" || s === "geometry") continue;
    const theirs = Object.keys(glByName[rootName(s)]!);
    const missing = theirs.filter((k) => !keys[s]!.includes(k));
    expect(missing, `glmx/${s} lacks gl-matrix exports`).toEqual([]);
    expect(keys[s], `glmx/${s}`).not.toContain("default");
  }
  expect(keys.batch!.length).toBeGreaterThan(0);
  expect(keys.geometry!.length).toBeGreaterThan(0);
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
/** The installed package's script-tag files: the one `unpkg` names, and batch's, which goes after it. */
function scriptFiles(): { main: string; batch: string } {
  const pkg = JSON.parse(readFileSync(join(installed, "package.json"), "utf8"));
  return { main: join(installed, pkg.unpkg), batch: join(installed, "dist/glmx-batch.min.js") };
}
const gzipped = (file: string) => gzipSync(readFileSync(file), { level: 9 }).length;
const globals = (c: vm.Context) => vm.runInContext("Object.keys(globalThis)", c) as string[];
const keys = (c: vm.Context, path: string) => vm.runInContext(`Object.keys(${path})`, c) as string[];

describe("the script-tag files", () => {
  it("the main one is what package.json names in unpkg and jsdelivr, and both are minified", () => {
    const pkg = JSON.parse(readFileSync(join(installed, "package.json"), "utf8"));
    expect(pkg.unpkg).toBe(pkg.jsdelivr);
    for (const file of Object.values(scriptFiles())) {
      expect(readFileSync(file, "utf8").split("\n").length, file).toBeLessThan(10);
    }
  });

  it("the main one defines the global glMatrix with exactly gl-matrix-min.js's namespaces and results", () => {
    const ours = scriptTag(scriptFiles().main);
    const theirs = glMatrixMin();
    expect(globals(ours.context)).toEqual(["glMatrix"]);
    expect(globals(theirs.context)).toEqual(["glMatrix"]);
    const theirKeys = [...keys(theirs.context, "glMatrix")].sort();
    expect([...keys(ours.context, "glMatrix")].sort()).toEqual(theirKeys);
    for (const ns of theirKeys) {
      const mine = keys(ours.context, `glMatrix.${ns}`);
      const missing = keys(theirs.context, `glMatrix.${ns}`).filter((k) => !mine.includes(k));
      expect(missing, `glMatrix.${ns} lacks`).toEqual([]);
    }
    expect(vm.runInContext("glMatrix.glMatrix.ARRAY_TYPE === Float32Array", ours.context)).toBe(true);
    expect(ours.results).toBe(theirs.results);
  });

  it("the batch one, loaded after it, adds glMatrix.batch and nothing else; alone, it says what to load first", () => {
    const { main, batch } = scriptFiles();
    const both = scriptTag(main, batch);
    expect(globals(both.context)).toEqual(["glMatrix"]);
    expect([...keys(both.context, "glMatrix")].sort()).toEqual(
      [...keys(glMatrixMin().context, "glMatrix"), "batch"].sort(),
    );
    expect(both.results).toBe(glMatrixMin().results);
    const moved = vm.runInContext(
      "Array.from(glMatrix.batch.transformPoints(new Float32Array(6), new Float32Array([1, 2, 3, -1, 0, 0.5]), glMatrix.mat4.fromTranslation(glMatrix.mat4.create(), [1, 2, 3])))",
      both.context,
    );
    expect(moved, "batch.transformPoints by a translation").toEqual([2, 4, 6, 0, 2, 3.5]);
    expect(() => scriptTag(batch)).toThrow(/load glmx\.min\.js before it/);
  });

  // 16.3 KB before issues 12 and 13. Issue 13's WebGPU extensions (frustumZO, reverse-Z, WGSL's
  // padded mat3) added 0.5 KB; issue 12's Euler angles in 24 sequences 1.4 KB, decomposeWithMirror
  // and the look-at fallback 0.85 KB, the accuracy fixes 0.6 KB: 19.7 KB. Issue 21's projection,
  // screen rays and frustum planes in vec3 and mat4 (geometry is not in it): 20.8 KB.
  it("the main one stays ≤ 21 KB gzipped (gl-matrix-min.js: 13.4 KB): batch is not in it", () => {
    const { main, batch } = scriptFiles();
    const sizes = {
      main: gzipped(main),
      batch: gzipped(batch),
      glMatrixMin: gzipped(join(repo, "node_modules/gl-matrix/gl-matrix-min.js")),
    };
    console.log(`script-tag files, gzip -9: ${JSON.stringify(sizes)}`);
    expect(sizes.main).toBeLessThanOrEqual(21_000);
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
