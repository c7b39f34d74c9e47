// Builds dist/ from src/:
//   dist/esm/*.js + *.d.ts   ES modules, one file per source module (type: module from package.json)
//   dist/cjs/*.js + *.d.ts   CommonJS, one file per source module (dist/cjs/package.json: type commonjs)
//   dist/glmx.min.js         minified script-tag bundle defining the global `glMatrix` (gl-matrix-min.js's keys)
//   dist/glmx-extensions.min.js  script-tag file that adds glmx's other namespace functions to it
//   dist/glmx-batch.min.js   minified script-tag file that adds `glMatrix.batch` to it
//   <subpath>/package.json   stubs for resolvers that predate `exports` (TypeScript's node10, webpack 4),
//                            the same layout gl-matrix 3.4.4 ships
// JavaScript by esbuild, declarations by tsc. Usage: node scripts/build.mjs
import { spawnSync } from "node:child_process";
import { copyFileSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { build } from "esbuild";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const src = join(root, "src");
const dist = join(root, "dist");
const pkg = JSON.parse(readFileSync(join(root, "package.json"), "utf8"));
const target = "es2020";

/** Every .ts module under src/, recursively (so modules that others add are built too). */
function sources(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return sources(p);
    return e.name.endsWith(".ts") && !e.name.endsWith(".d.ts") ? [p] : [];
  });
}

/** Files under dir (recursively) whose names end with ext. */
function filesEndingWith(dir, ext) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return filesEndingWith(p, ext);
    return e.name.endsWith(ext) ? [p] : [];
  });
}

await (await import("./gen-f64.mjs")).generateF64({ check: true }); // src/f64 must match its float32 sources
await (await import("./gen-class-kernels.mjs")).generateClassKernels({ check: true }); // the classes' copies of the functions
rmSync(dist, { recursive: true, force: true });
const entryPoints = sources(src);
const common = { entryPoints, outbase: src, bundle: false, target, platform: "neutral", logLevel: "warning" };

// 1. JavaScript, module per module: imports stay as written ("./vec4.js"), so each subpath
//    pulls in only the modules it imports and bundlers can tree-shake across them.
await build({ ...common, format: "esm", outdir: join(dist, "esm") });
await build({ ...common, format: "cjs", outdir: join(dist, "cjs") });
// esbuild reads src/ as Node ESM (package.json "type": "module"), so it wraps each
// require of a sibling in __toESM(…, 1), which adds a `default` key to the namespace.
// The siblings are esbuild's own CommonJS output (__esModule set), so the plain require
// is the namespace: require("glmx").mat4 is then require("glmx/mat4") itself.
for (const file of filesEndingWith(join(dist, "cjs"), ".js")) {
  const text = readFileSync(file, "utf8");
  let fixed = text.replace(/__toESM\((require\("\.{1,2}\/[^"]+\.js"\)), 1\)/g, "$1");
  if (/__toESM\(require/.test(fixed)) throw new Error(`build: unexpected __toESM call left in ${file}`);
  // Drop the helper and what only it used, now that nothing calls it.
  fixed = fixed
    .replace(/^var __toESM = \(mod, isNodeMode, target\) => [\s\S]*?\n\)\);\n/m, "")
    .replace(/^var __create = Object\.create;\n/m, "")
    .replace(/^var __getProtoOf = Object\.getPrototypeOf;\n/m, "");
  for (const helper of ["__toESM", "__create", "__getProtoOf"]) {
    if (fixed.includes(helper)) throw new Error(`build: ${helper} left in ${file}`);
  }
  writeFileSync(file, fixed);
}
writeFileSync(join(dist, "cjs", "package.json"), `${JSON.stringify({ type: "commonjs" }, null, 2)}\n`);

// 2. Declarations by tsc, once, then copied beside the CommonJS files: the same text is
//    read as ESM declarations next to dist/esm and as CommonJS ones under dist/cjs.
const tsc = createRequire(import.meta.url).resolve("typescript/bin/tsc");
const r = spawnSync(process.execPath, [tsc, "-p", join(root, "tsconfig.build.json")], { stdio: "inherit" });
if (r.status !== 0) {
  console.error("build: tsc failed");
  process.exit(1);
}
for (const file of filesEndingWith(join(dist, "esm"), ".d.ts")) {
  const to = join(dist, "cjs", relative(join(dist, "esm"), file));
  mkdirSync(dirname(to), { recursive: true });
  copyFileSync(file, to);
}

// 3. The script-tag files (scripts/script-tag.mjs): glmx.min.js, the global `glMatrix` with
//    exactly gl-matrix-min.js's namespaces and keys; glmx-extensions.min.js, loaded after it,
//    adds the rest of glmx's namespace functions to them, calling the core's functions through
//    the global (no module is in both files); glmx-batch.min.js adds `glMatrix.batch`.
await (await import("./script-tag.mjs")).buildScriptTags({
  root,
  outdir: dist,
  banner: `/*! ${pkg.name} ${pkg.version} | ${pkg.license} | drop-in for gl-matrix 3.4.4 */`,
});

// 4. Stub folders for subpaths under resolvers without `exports` support (they are in `files`).
for (const key of Object.keys(pkg.exports)) {
  const name = key.slice(2);
  if (name === "" || name === "package.json" || name.startsWith("development")) continue;
  const up = "../".repeat(name.split("/").length); // nested subpaths (f64/classes) sit deeper
  const file = pkg.exports[key].require.default.replace(/^\.\/dist\/cjs\//, "").replace(/\.js$/, "");
  const stub = {
    main: `${up}dist/cjs/${file}.js`,
    module: `${up}dist/esm/${file}.js`,
    types: `${up}dist/cjs/${file}.d.ts`,
    sideEffects: false,
  };
  mkdirSync(join(root, name), { recursive: true });
  writeFileSync(join(root, name, "package.json"), `${JSON.stringify(stub, null, 2)}\n`);
}

await import("./build-development.mjs");

console.log(`build: ${entryPoints.length} modules → dist/esm, dist/cjs, dist/glmx{,-extensions,-batch}.min.js`);
