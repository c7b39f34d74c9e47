/**
 * Tree-shaking, measured on dist/ through the package's exports map: an app that calls only
 * mat4.create and mat4.multiply, bundled, minified and gzipped, must be no larger than the
 * same app on gl-matrix 3.4.4 — with Rollup (what Vite uses for production builds) from the
 * root, and with esbuild from the subpath. And importing glmx must do no work: alone, it
 * bundles to nothing.
 */
import { execFileSync } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";
import { nodeResolve } from "@rollup/plugin-node-resolve";
import terserModule from "@rollup/plugin-terser";
import { build } from "esbuild";
import { rollup } from "rollup";
import { afterAll, beforeAll, describe, expect, it } from "vitest";

// The plugin's types are read as CommonJS under NodeNext, where the default import is the
// module object; at run time (its ESM build) the default export is the plugin function.
const terser = terserModule as unknown as typeof terserModule.default;
const repo = fileURLToPath(new URL("..", import.meta.url));
let app = "";

/** The app, written against `specifier` with `importLine` (which binds `mat4`). */
const appSource = (importLine: string) => `${importLine}
const out = mat4.create();
export const product = mat4.multiply(out, mat4.create(), out);
`;

beforeAll(() => {
  if (!existsSync(join(repo, "dist/esm/index.js"))) {
    execFileSync(process.execPath, ["scripts/build.mjs"], { cwd: repo, stdio: "pipe" });
  }
  // A project whose node_modules holds glmx (this repository, resolved through its exports
  // map to dist/) and gl-matrix, as a consumer's would.
  app = mkdtempSync(join(tmpdir(), "glmx-treeshake-"));
  mkdirSync(join(app, "node_modules"));
  symlinkSync(repo, join(app, "node_modules/glmx"), "dir");
  symlinkSync(join(repo, "node_modules/gl-matrix"), join(app, "node_modules/gl-matrix"), "dir");
});

afterAll(() => {
  if (app) rmSync(app, { recursive: true, force: true });
});

function entry(name: string, source: string): string {
  const file = join(app, `${name}.js`);
  writeFileSync(file, source);
  return file;
}

/** Rollup + node-resolve + terser, ES module output; the code. */
async function withRollup(file: string, treeshake: object = {}): Promise<string> {
  // "production" as a production build resolves it: under Vitest NODE_ENV is "test", for which
  // plugin-node-resolve 16 would add "development" and bundle glmx's development build.
  const plugins = [nodeResolve({ exportConditions: ["production"] })];
  const bundle = await rollup({ input: file, plugins, treeshake, logLevel: "silent" });
  const { output } = await bundle.generate({ format: "es", plugins: [terser()] });
  await bundle.close();
  return output[0].code;
}

/** esbuild, bundled and minified, ES module output; the code. */
async function withEsbuild(file: string): Promise<string> {
  const r = await build({
    entryPoints: [file],
    bundle: true,
    minify: true,
    format: "esm",
    write: false,
    logOverride: { "ignored-bare-import": "silent" }, // `import "glmx/mat4"` alone: dropping it is the point
  });
  return r.outputFiles[0]!.text;
}

const gzipped = (code: string) => gzipSync(code, { level: 9 }).length;

describe("an app that uses mat4.create and mat4.multiply", () => {
  const sizes: Record<string, number> = {};
  afterAll(() => {
    console.log(
      `treeshake (min+gz bytes): ${Object.entries(sizes)
        .map(([k, v]) => `${k} ${v}`)
        .join(", ")}`,
    );
  });

  it("is no larger with Rollup from `import { mat4 } from 'glmx'` than with gl-matrix", async () => {
    const ours = await withRollup(entry("rollup-glmx", appSource('import { mat4 } from "glmx";')));
    const theirs = await withRollup(entry("rollup-gl", appSource('import { mat4 } from "gl-matrix";')));
    sizes["rollup glmx"] = gzipped(ours);
    sizes["rollup gl-matrix"] = gzipped(theirs);
    expect(gzipped(theirs)).toBeLessThan(600); // the measure itself is sound: gl-matrix's is ~0.4 KB
    expect(gzipped(ours), ours).toBeLessThanOrEqual(gzipped(theirs));
  });

  it("is no larger with esbuild from `import * as mat4 from 'glmx/mat4'` than with gl-matrix", async () => {
    const ours = await withEsbuild(entry("esbuild-glmx", appSource('import * as mat4 from "glmx/mat4";')));
    const theirs = await withEsbuild(entry("esbuild-gl", appSource('import * as mat4 from "gl-matrix/mat4";')));
    sizes["esbuild glmx/mat4"] = gzipped(ours);
    sizes["esbuild gl-matrix/mat4"] = gzipped(theirs);
    expect(gzipped(theirs)).toBeLessThan(600);
    expect(gzipped(ours), ours).toBeLessThanOrEqual(gzipped(theirs));
  });

  it("keeps the whole namespace with esbuild from the root, for both libraries (why the docs say: use subpaths)", async () => {
    const ours = await withEsbuild(entry("esbuild-root-glmx", appSource('import { mat4 } from "glmx";')));
    const theirs = await withEsbuild(entry("esbuild-root-gl", appSource('import { mat4 } from "gl-matrix";')));
    sizes["esbuild root glmx"] = gzipped(ours);
    sizes["esbuild root gl-matrix"] = gzipped(theirs);
    expect(gzipped(theirs)).toBeGreaterThan(2000);
  });
});

describe("no work at import time", () => {
  it("`import 'glmx'` bundles to nothing with Rollup", async () => {
    expect((await withRollup(entry("bare", 'import "glmx";'))).trim()).toBe("");
  });

  it("bundles to nothing with Rollup even when told every module has side effects", async () => {
    // Ignores "sideEffects": false, so this proves no module does anything at top level.
    const code = await withRollup(entry("bare-effects", 'import "glmx";'), { moduleSideEffects: true });
    expect(code.trim()).toBe("");
  });

  it.each(["common", "mat2", "mat2d", "mat3", "mat4", "quat", "quat2", "vec2", "vec3", "vec4", "batch", "geometry", "bvh"])(
    "`import 'glmx/%s'` bundles to nothing with esbuild",
    async (subpath) => {
      expect((await withEsbuild(entry(`bare-${subpath}`, `import "glmx/${subpath}";`))).trim()).toBe("");
    },
  );
});
