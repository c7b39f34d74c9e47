// The production script-tag files, for scripts/build.mjs (step 3), from src/ and dist/esm/:
//   dist/glmx.min.js             the global `glMatrix`: gl-matrix-min.js's namespaces with exactly
//                                its keys (read from node_modules/gl-matrix/gl-matrix-min.js)
//   dist/glmx-extensions.min.js  loaded after it: every other function of glmx's namespaces
//                                (dist/esm's keys beyond gl-matrix's) added to them, and the
//                                namespaces of EXTENSION_NAMESPACES; the core's modules are read
//                                through the global, so no module is in both files
//   dist/glmx-batch.min.js       loaded after glmx.min.js: `glMatrix.batch`
// esbuild bundles, terser minifies (its output compresses ~1 KB better under gzip than
// esbuild's here, which keeps glmx.min.js under gl-matrix-min.js's size).
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { join, relative, resolve } from "node:path";
import { pathToFileURL } from "node:url";
import vm from "node:vm";
import { build } from "esbuild";
import { minify } from "terser";

/** gl-matrix's namespaces on the global, each with the module of src/ that defines it. */
export const CORE_NAMESPACES = {
  glMatrix: "common",
  mat2: "mat2",
  mat2d: "mat2d",
  mat3: "mat3",
  mat4: "mat4",
  quat: "quat",
  quat2: "quat2",
  vec2: "vec2",
  vec3: "vec3",
  vec4: "vec4",
};
/** Namespaces beyond gl-matrix's that glmx-extensions.min.js adds whole: name → module of src/. */
// A new entry point's namespace goes in with one line. (One that imports batch would bundle
// batch's modules a second time: give batch's global the same treatment first.)
export const EXTENSION_NAMESPACES = { animation: "animation", geometry: "geometry", bvh: "bvh" };

const target = "es2020";

/**
 * gl-matrix-min.js's keys per namespace, in its order, from running the file in a context of its
 * own; `getters`: the "ns.key"s it defines by a getter (glMatrix.ARRAY_TYPE, which setMatrixArrayType changes).
 */
export function glMatrixMinKeys(root) {
  const context = vm.createContext({});
  vm.runInContext(readFileSync(join(root, "node_modules/gl-matrix/gl-matrix-min.js"), "utf8"), context);
  return JSON.parse(
    vm.runInContext(
      `JSON.stringify({
        keys: Object.fromEntries(Object.keys(glMatrix).map((n) => [n, Object.keys(glMatrix[n])])),
        getters: Object.keys(glMatrix).flatMap((n) =>
          Object.keys(glMatrix[n]).filter((k) => Object.getOwnPropertyDescriptor(glMatrix[n], k).get).map((k) => n + "." + k)),
      })`,
      context,
    ),
  );
}

/**
 * The keys of each file: `core` (gl-matrix's), `extensions` (what dist/esm's namespace modules have
 * beyond them, and the whole EXTENSION_NAMESPACES). Throws if glmx lacks a key of gl-matrix's.
 */
export async function scriptTagKeys(root, esmDir) {
  const { keys: core, getters } = glMatrixMinKeys(root);
  const extensions = {};
  for (const [ns, module] of Object.entries({ ...CORE_NAMESPACES, ...EXTENSION_NAMESPACES })) {
    const all = Object.keys(await import(pathToFileURL(join(esmDir, `${module}.js`)).href));
    const missing = (core[ns] ?? []).filter((k) => !all.includes(k));
    if (missing.length > 0) throw new Error(`script-tag: glmx's ${ns} lacks gl-matrix's ${missing.join(", ")}`);
    const extra = all.filter((k) => !(core[ns] ?? []).includes(k));
    if (extra.length > 0) extensions[ns] = extra;
  }
  return { core, extensions, getters };
}

/** `{ a: ns.a, … }`, with a getter for each key in `getters` (so that ARRAY_TYPE stays live). */
function objectLiteral(local, keys, getters) {
  const entries = keys.map((k) =>
    getters.includes(k) ? `get ${k}() { return ${local}.${k}; }` : `${k}: ${local}.${k}`,
  );
  return `{ ${entries.join(", ")} }`;
}

/**
 * The entries of the two files, as source text: `core` sets `globalThis.glMatrix` to gl-matrix's
 * namespaces with their keys; `extensions` adds the other keys to them (and the whole
 * EXTENSION_NAMESPACES), each key as a value or, as gl-matrix-min.js has it, a getter.
 * `specifier(module, full)` is the import of a module (`full`: for the extensions).
 */
export function scriptTagEntries({ core, extensions, getters }, specifier) {
  const gettersOf = (ns) => getters.filter((g) => g.startsWith(`${ns}.`)).map((g) => g.slice(ns.length + 1));
  let coreEntry = "";
  const literals = [];
  for (const [ns, module] of Object.entries(CORE_NAMESPACES)) {
    coreEntry += `import * as ${ns}_ from "${specifier(module, false)}";\n`;
    literals.push(`${ns}: ${objectLiteral(`${ns}_`, core[ns], gettersOf(ns))}`);
  }
  coreEntry += `globalThis.glMatrix = { ${literals.join(", ")} };\n`;
  let extensionEntry = "";
  for (const [ns, keys] of Object.entries(extensions)) {
    const module = CORE_NAMESPACES[ns] ?? EXTENSION_NAMESPACES[ns];
    extensionEntry += `import * as ${ns}_ from "${specifier(module, true)}";\n`;
    const literal = objectLiteral(`${ns}_`, keys, []);
    extensionEntry +=
      ns in CORE_NAMESPACES ? `Object.assign(glMatrix.${ns}, ${literal});\n` : `glMatrix.${ns} = ${literal};\n`;
  }
  return { core: coreEntry, extensions: extensionEntry };
}

/** The check at the top of a file loaded after glmx.min.js. */
export function requireCore(file, what, core = "glmx.min.js") {
  return (
    `if (typeof glMatrix !== "object" || !Object.isExtensible(glMatrix.mat4)) throw new Error(` +
    `"${file} adds ${what} to glmx's glMatrix: load ${core} before it");`
  );
}

const bundleOptions = { bundle: true, format: "iife", target, platform: "browser", logLevel: "warning", write: false };

/** Bundles `contents` (an entry in src/), then minifies it with terser; returns the code and esbuild's metafile. */
async function bundle(src, contents, { plugins = [], minified = true } = {}) {
  const r = await build({
    ...bundleOptions,
    stdin: { contents, resolveDir: src, loader: "ts", sourcefile: "script-tag-entry.ts" },
    absWorkingDir: resolve(src, ".."), // metafile paths relative to the root
    minifySyntax: minified,
    plugins,
    metafile: true,
  });
  const text = r.outputFiles[0].text;
  const code = minified ? (await minify(text, { ecma: 2020, compress: { passes: 2 }, mangle: true })).code : text;
  return { code, metafile: r.metafile };
}

/**
 * esbuild plugin for the extensions file: an import that names a module of the core file is
 * read from the global instead (`module.exports = glMatrix.mat4`, property by property at each
 * call, so ARRAY_TYPE stays live); the entry's own `glmx-full:` imports load the module itself.
 */
function fromGlobal(coreModules) {
  return {
    name: "glmx-core-from-global",
    setup(b) {
      b.onResolve({ filter: /^glmx-full:/ }, (args) => ({ path: args.path.slice("glmx-full:".length) }));
      b.onResolve({ filter: /^\.\.?\// }, (args) => {
        const path = resolve(args.resolveDir, args.path.replace(/\.js$/, ".ts"));
        const ns = coreModules.get(path);
        return ns === undefined ? undefined : { path: ns, namespace: "glmx-global" };
      });
      b.onLoad({ filter: /.*/, namespace: "glmx-global" }, (args) => ({
        contents: `module.exports = glMatrix.${args.path};`,
        loader: "js",
      }));
    },
  };
}

/** Top-level function names of an unminified bundle (esbuild keeps them, adding digits on clashes). */
function functionNames(code) {
  return new Set([...code.matchAll(/^ {2}function (\w+)\(/gm)].map((m) => m[1].replace(/\d+$/, "")));
}

/** Builds the three script-tag files into `outdir`; checks keys and that no function is in both main files. */
export async function buildScriptTags({ root, outdir, banner }) {
  const src = join(root, "src");
  const esm = join(root, "dist", "esm");
  const { core, extensions, getters } = await scriptTagKeys(root, esm);
  const load = async (module) => import(pathToFileURL(join(esm, `${module}.js`)).href);

  // glmx.min.js
  const { core: coreEntry, extensions: extensionEntry } = scriptTagEntries(
    { core, extensions, getters },
    (module, full) => (full ? `glmx-full:${join(src, `${module}.ts`)}` : `./${module}.ts`),
  );
  const main = await bundle(src, coreEntry);

  // Which global namespace holds the exports of each module in the core file: its own, or the one
  // that re-exports all of them (src/normal-matrix.ts → mat3). A module with none (internal.ts,
  // whose helpers are not on the global) is bundled into the extensions file as usual.
  const coreModules = new Map();
  for (const input of Object.keys(main.metafile.inputs)) {
    const path = resolve(root, input);
    if (!input.endsWith(".ts") || !existsSync(path)) continue; // the entry itself
    const module = await import(pathToFileURL(join(esm, relative(src, path).replace(/\.ts$/, ".js"))).href);
    for (const [ns, nsModule] of Object.entries(CORE_NAMESPACES)) {
      const namespace = await load(nsModule);
      const exported = Object.keys(module);
      if (exported.length > 0 && exported.every((k) => core[ns].includes(k) && namespace[k] === module[k])) {
        coreModules.set(path, ns);
        break;
      }
    }
  }

  // glmx-extensions.min.js
  const extensionPlugins = [fromGlobal(coreModules)];
  const ext = await bundle(src, extensionEntry, { plugins: extensionPlugins });
  const shared = Object.keys(ext.metafile.inputs).filter((i) => coreModules.has(resolve(root, i)));
  if (shared.length > 0)
    throw new Error(`script-tag: core modules bundled into the extensions file: ${shared.join(", ")}`);
  // No function in both: compare the unminified bundles' top-level function names.
  const mainNames = functionNames((await bundle(src, coreEntry, { minified: false })).code);
  const extNames = functionNames(
    (await bundle(src, extensionEntry, { plugins: extensionPlugins, minified: false })).code,
  );
  if (mainNames.size < 80 || extNames.size < 30) throw new Error("script-tag: function names not found in the bundles");
  const twice = [...extNames].filter((n) => mainNames.has(n));
  if (twice.length > 0) throw new Error(`script-tag: functions in both glmx.min.js and the extensions file: ${twice}`);

  writeFileSync(join(outdir, "glmx.min.js"), `${banner}\n${main.code}\n`);
  writeFileSync(
    join(outdir, "glmx-extensions.min.js"),
    `${banner}\n"use strict";${requireCore("glmx-extensions.min.js", "the extensions")}\n${ext.code}\n`,
  );

  // glmx-batch.min.js: batch shares no module with the rest, so nothing is bundled twice.
  await build({
    ...bundleOptions,
    write: true,
    minify: true,
    legalComments: "inline",
    entryPoints: [join(src, "batch.ts")],
    globalName: "glMatrix.batch",
    banner: { js: `${banner}\n"use strict";\n${requireCore("glmx-batch.min.js", "glMatrix.batch")}` },
    outfile: join(outdir, "glmx-batch.min.js"),
  });
}
