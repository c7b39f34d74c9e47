/**
 * What the class API costs in a bundle, measured on dist/ through the exports map, next to
 * gl-matrix 4 beta.2's classes for the same app (the figures are printed; docs/classes.md has them). A class is one unit: using Mat4 at all brings
 * in every static and instance method, so the whole mat4 module. The functional API is not
 * affected: the root re-exports the classes, and an app that does not use them bundles as
 * before (test/treeshake.test.ts keeps its sizes).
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

const terser = terserModule as unknown as typeof terserModule.default;
const repo = fileURLToPath(new URL("..", import.meta.url));
let app = "";

beforeAll(() => {
  if (!existsSync(join(repo, "dist/esm/classes/index.js"))) {
    execFileSync(process.execPath, ["scripts/build.mjs"], { cwd: repo, stdio: "pipe" });
  }
  app = mkdtempSync(join(tmpdir(), "glmx-treeshake-classes-"));
  mkdirSync(join(app, "node_modules"));
  symlinkSync(repo, join(app, "node_modules/glmx"), "dir");
  symlinkSync(join(repo, "node_modules/gl-matrix-4"), join(app, "node_modules/gl-matrix"), "dir");
});

afterAll(() => {
  if (app) rmSync(app, { recursive: true, force: true });
});

function entry(name: string, source: string): string {
  const file = join(app, `${name}.js`);
  writeFileSync(file, source);
  return file;
}

async function withEsbuild(file: string): Promise<string> {
  const r = await build({ entryPoints: [file], bundle: true, minify: true, format: "esm", write: false });
  return r.outputFiles[0]?.text ?? "";
}

async function withRollup(file: string): Promise<string> {
  // a production build: under vitest NODE_ENV is "test", which makes node-resolve take the development condition
  const bundle = await rollup({
    input: file,
    plugins: [nodeResolve({ exportConditions: ["production"] })],
    logLevel: "silent",
  });
  const { output } = await bundle.generate({ format: "es", plugins: [terser()] });
  await bundle.close();
  return output[0].code;
}

const gzipped = (code: string) => gzipSync(code, { level: 9 }).length;

/** The issue's app: Mat4.create and Mat4.multiply, through the statics. */
const staticApp = (from: string) => `import { Mat4 } from "${from}";
const out = Mat4.create();
export const product = Mat4.multiply(out, Mat4.create(), out);
`;
/** The same through an instance method. */
const instanceApp = (from: string) => `import { Mat4 } from "${from}";
export const product = new Mat4().multiply(new Mat4());
`;
/** Vec3 alone: a small class brings only vec3. */
const vec3App = (from: string) => `import { Vec3 } from "${from}";
export const v = new Vec3(1, 2, 3).add([1, 1, 1]);
`;

describe("the class API's bundle cost (min+gz bytes)", () => {
  const sizes: Record<string, number> = {};
  afterAll(() => {
    console.log(
      `treeshake classes (min+gz bytes): ${Object.entries(sizes)
        .map(([k, v]) => `${k} ${v}`)
        .join(", ")}`,
    );
  });
  for (const [label, source] of [
    ["Mat4.create + Mat4.multiply", staticApp],
    ["new Mat4().multiply", instanceApp],
    ["new Vec3().add", vec3App],
  ] as const) {
    it(`${label}: glmx/classes within 25% of gl-matrix 4 beta.2, with esbuild and with Rollup`, async () => {
      const tag = label.replace(/\W+/g, "-");
      for (const [bundler, run] of [
        ["esbuild", withEsbuild],
        ["rollup", withRollup],
      ] as const) {
        const ours = gzipped(await run(entry(`${bundler}-${tag}-glmx`, source("glmx/classes"))));
        const theirs = gzipped(await run(entry(`${bundler}-${tag}-beta`, source("gl-matrix"))));
        sizes[`${bundler} ${label} glmx`] = ours;
        sizes[`${bundler} ${label} beta.2`] = theirs;
        expect(theirs).toBeGreaterThan(1000); // the measure is sound: beta.2 keeps its whole Mat4/Vec3
        // glmx's functions are larger than beta.2's (its fixes, its V8-inlining splits), and its
        // classes also carry the 3.x statics beta.2 dropped (forEach, random, round, …).
        expect(ours).toBeLessThan(theirs * 1.25);
      }
    });
  }
  it("from the root (`import { Mat4 } from 'glmx'`), within 64 bytes of glmx/classes (minified names differ)", async () => {
    for (const [bundler, run] of [
      ["esbuild", withEsbuild],
      ["rollup", withRollup],
    ] as const) {
      const root = gzipped(await run(entry(`${bundler}-root-classes`, staticApp("glmx"))));
      const sub = gzipped(await run(entry(`${bundler}-sub-classes`, staticApp("glmx/classes"))));
      sizes[`${bundler} root Mat4.create + Mat4.multiply`] = root;
      sizes[`${bundler} glmx/classes Mat4.create + Mat4.multiply`] = sub;
      expect(Math.abs(root - sub), bundler).toBeLessThanOrEqual(64);
    }
  });
  it("an app with both Mat4 and the mat4 functions pays little for the classes' copy of the functions (gzip finds it)", async () => {
    const both = `import { Mat4, mat4 } from "glmx";
export const a = new Mat4().multiply(new Mat4());
export const b = mat4.multiply(mat4.create(), mat4.create(), mat4.create());
`;
    const functions = `import { mat4 } from "glmx";
export const b = mat4.multiply(mat4.create(), mat4.create(), mat4.create());
`;
    for (const [bundler, run] of [
      ["esbuild", withEsbuild],
      ["rollup", withRollup],
    ] as const) {
      const mixed = gzipped(await run(entry(`${bundler}-both`, both)));
      const plain = gzipped(await run(entry(`${bundler}-functions`, functions)));
      const classes = gzipped(await run(entry(`${bundler}-instance-root`, instanceApp("glmx"))));
      sizes[`${bundler} Mat4 and mat4.multiply from the root`] = mixed;
      sizes[`${bundler} mat4.multiply from the root`] = plain;
      // src/classes/kernels/mat4 repeats src/mat4's code; compressed, the repeat costs a fraction of
      // the class. esbuild keeps all of mat4 for a root import, so the class adds only a repeat;
      // Rollup keeps only mat4.multiply, so the functions add only a repeat to the class app.
      if (bundler === "esbuild") expect(mixed - plain, bundler).toBeLessThan(0.4 * classes);
      else expect(mixed - classes, bundler).toBeLessThan(0.4 * plain);
    }
  });
  it("a Vec3-only app does not bring in Mat4 (one class, one module)", async () => {
    const code = await withEsbuild(entry("vec3-only", vec3App("glmx/classes")));
    expect(code).not.toMatch(/perspective|lookAt/);
  });
});
