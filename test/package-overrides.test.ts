/**
 * The npm recipes of docs/switching.md, with real npm: a scratch app with a direct dependency
 * on gl-matrix and a local package (a `file:` dependency) that depends on gl-matrix itself.
 * npm installs from a stand-in registry on localhost that serves two tarballs: glmx packed
 * from this repository (glmx is not published yet) and gl-matrix 3.4.4 packed from
 * node_modules. So the recipes are tested as written (`npm:glmx@^0.1.0`), quickly and without
 * the network.
 */
import { execFile } from "node:child_process";
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { promisify } from "node:util";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { type Packed, pack, repo } from "./pack.js";

const execFileAsync = promisify(execFile);

let work = "";
let server: Server | undefined;
let registry = "";
/** Packages the stand-in registry serves, by name. */
const served = new Map<string, { packed: Packed; manifest: Record<string, unknown> }>();

/** The JSON blocks of docs/switching.md, parsed. */
function docRecipes(): Record<string, Record<string, string>>[] {
  const doc = readFileSync(join(repo, "docs/switching.md"), "utf8");
  return [...doc.matchAll(/```json\n([\s\S]*?)```/g)].map((m) => JSON.parse(m[1]!));
}
const recipe = docRecipes().find((r) => r.overrides?.["gl-matrix"] === "$gl-matrix");
const overrideOnly = docRecipes().find((r) => !r.dependencies && r.overrides?.["gl-matrix"]?.startsWith("npm:glmx@"));

/** Answers npm's two requests: a package's metadata (`/name`) and its tarball (`/name/-/file.tgz`). */
function handle(path: string): { type: string; body: Buffer | string } | undefined {
  const [name, dash, file] = decodeURIComponent(path.slice(1)).split("/");
  const entry = served.get(name!);
  if (!entry) return undefined;
  const { packed, manifest } = entry;
  if (dash === "-") {
    return file === packed.tarball.split("/").pop()
      ? { type: "application/octet-stream", body: readFileSync(packed.tarball) }
      : undefined;
  }
  const dist = { tarball: `${registry}${name}/-/${packed.tarball.split("/").pop()}`, integrity: packed.integrity };
  const version = { ...manifest, name: packed.name, version: packed.version, dist };
  const metadata = { name, "dist-tags": { latest: packed.version }, versions: { [packed.version]: version } };
  return { type: "application/json", body: JSON.stringify(metadata) };
}

beforeAll(async () => {
  work = mkdtempSync(join(tmpdir(), "glmx-overrides-"));
  for (const from of [repo, join(repo, "node_modules/gl-matrix")]) {
    const packed = pack(work, from);
    const {
      scripts: _s,
      devDependencies: _d,
      ...manifest
    } = JSON.parse(readFileSync(join(from, "package.json"), "utf8"));
    served.set(packed.name, { packed, manifest });
  }
  server = createServer((req, res) => {
    const answer = handle(req.url ?? "/");
    res.statusCode = answer ? 200 : 404;
    res.setHeader("content-type", answer?.type ?? "application/json");
    res.end(answer?.body ?? "{}");
  });
  await new Promise<void>((resolve) => server!.listen(0, "127.0.0.1", resolve));
  registry = `http://127.0.0.1:${(server.address() as AddressInfo).port}/`;
});

afterAll(async () => {
  await new Promise((resolve) => (server ? server.close(resolve) : resolve(undefined)));
  if (work) rmSync(work, { recursive: true, force: true });
});

/** Runs npm in `cwd` against the stand-in registry, with a cache of this test's own. */
function npm(args: string[], cwd: string) {
  const flags = ["--no-audit", "--no-fund", "--ignore-scripts", "--loglevel=error", `--registry=${registry}`];
  return execFileAsync("npm", [...args, ...flags, `--cache=${join(work, "npm-cache")}`], { cwd, encoding: "utf8" });
}

/**
 * A scratch app: package.json from `fields`, plus `lib`, a `file:` package that depends on
 * gl-matrix ^3.4.4 and reports which package its `import "gl-matrix"` loads, and `bundled`,
 * a `file:` package with gl-matrix-min.js copied into its dist (no dependency on gl-matrix).
 */
function app(name: string, fields: Record<string, unknown>): string {
  const dir = join(work, name);
  mkdirSync(join(dir, "lib"), { recursive: true });
  mkdirSync(join(dir, "bundled/dist"), { recursive: true });
  const lib = {
    name: "lib",
    version: "1.0.0",
    type: "module",
    main: "index.js",
    dependencies: { "gl-matrix": "^3.4.4" },
  };
  writeFileSync(join(dir, "lib/package.json"), JSON.stringify(lib));
  writeFileSync(
    join(dir, "lib/index.js"),
    `import { createRequire } from "node:module";
import { mat4 } from "gl-matrix";
export const loaded = createRequire(import.meta.url)("gl-matrix/package.json").name;
export const lectureExtension = typeof mat4.fromRotationAboutLine;
`,
  );
  writeFileSync(
    join(dir, "bundled/package.json"),
    JSON.stringify({ name: "bundled", version: "1.0.0", main: "dist/index.js" }),
  );
  cpSync(join(repo, "node_modules/gl-matrix/gl-matrix-min.js"), join(dir, "bundled/dist/index.js"));
  const deps = { ...(fields.dependencies as object), lib: "file:./lib", bundled: "file:./bundled" };
  writeFileSync(
    join(dir, "package.json"),
    JSON.stringify({ name, private: true, type: "module", ...fields, dependencies: deps }, null, 2),
  );
  return dir;
}

/** What the app's own `import "gl-matrix"`, lib's and bundled's copies are, run in a child Node. */
async function resolved(dir: string): Promise<Record<string, string>> {
  const script = `
import { createRequire } from "node:module";
import * as lib from "lib";
import bundled from "bundled";
import { mat4 } from "gl-matrix";
const require = createRequire(import.meta.url);
console.log(JSON.stringify({
  app: require("gl-matrix/package.json").name,
  appExtension: typeof mat4.fromRotationAboutLine,
  lib: lib.loaded,
  libExtension: lib.lectureExtension,
  bundledExtension: typeof bundled.mat4.fromRotationAboutLine,
}));
`;
  writeFileSync(join(dir, "check.mjs"), script);
  const { stdout } = await execFileAsync(process.execPath, ["check.mjs"], { cwd: dir, encoding: "utf8" });
  return JSON.parse(stdout);
}

describe("switching with npm (docs/switching.md), real npm", () => {
  it("docs/switching.md has both recipes", () => {
    expect(recipe).toEqual({
      dependencies: { "gl-matrix": "npm:glmx@^0.1.0" },
      overrides: { "gl-matrix": "$gl-matrix" },
    });
    expect(overrideOnly).toEqual({ overrides: { "gl-matrix": "npm:glmx@^0.1.0" } });
    expect(JSON.parse(readFileSync(join(repo, "package.json"), "utf8")).version).toMatch(/^0\.1\./);
  });

  it("without an override, the app and lib get gl-matrix 3.4.4 (the control)", async () => {
    const dir = app("control", { dependencies: { "gl-matrix": "^3.4.4" } });
    await npm(["install"], dir);
    expect(await resolved(dir)).toEqual({
      app: "gl-matrix",
      appExtension: "undefined",
      lib: "gl-matrix",
      libExtension: "undefined",
      bundledExtension: "undefined",
    });
  });

  it("a direct dependency on gl-matrix plus the override alone: npm fails with EOVERRIDE", async () => {
    const dir = app("override-only-direct", {
      dependencies: { "gl-matrix": "^3.4.4" },
      overrides: overrideOnly!.overrides,
    });
    const failure = await npm(["install"], dir).then(
      () => "installed",
      (e: { stderr: string }) => e.stderr,
    );
    expect(failure).toContain("EOVERRIDE");
    expect(failure).toContain("Override for gl-matrix@^3.4.4 conflicts with direct dependency");
  });

  it("the recipe (dependency npm:glmx@^0.1.0, override $gl-matrix): the app and lib get glmx, the bundled copy stays", async () => {
    const dir = app("recipe", recipe!);
    await npm(["install"], dir);
    expect(await resolved(dir)).toEqual({
      app: "glmx",
      appExtension: "function",
      lib: "glmx",
      libExtension: "function",
      bundledExtension: "undefined",
    });
    const { stdout } = await npm(["ls", "gl-matrix", "--all"], dir);
    expect(stdout.match(/gl-matrix@\S+/g)).toEqual(["gl-matrix@npm:glmx@0.1.0", "gl-matrix@npm:glmx@0.1.0"]);
    const lock = JSON.parse(readFileSync(join(dir, "package-lock.json"), "utf8"));
    expect(lock.packages["node_modules/gl-matrix"]).toMatchObject({ name: "glmx", version: "0.1.0" });
  });

  it("no direct dependency on gl-matrix: the override alone gives lib glmx", async () => {
    const dir = app("override-only-transitive", { overrides: overrideOnly!.overrides });
    await npm(["install"], dir);
    const result = await resolved(dir);
    expect(result.lib).toBe("glmx");
    expect(result.libExtension).toBe("function");
    expect(result.bundledExtension).toBe("undefined");
  });

  it("tells a bundled copy apart as docs/switching.md says: no gl-matrix import, gl-matrix's strings in the code", () => {
    const dir = app("detect", {});
    const text = (file: string) => readFileSync(join(dir, file), "utf8");
    const importsGlMatrix = /from\s*["']gl-matrix["']|require\(\s*["']gl-matrix["']\s*\)/;
    expect(text("lib/index.js")).toMatch(importsGlMatrix);
    expect(text("lib/index.js")).not.toContain('"quat2("');
    expect(text("bundled/dist/index.js")).not.toMatch(importsGlMatrix);
    expect(text("bundled/dist/index.js")).toContain('"quat2("');
  });
});
