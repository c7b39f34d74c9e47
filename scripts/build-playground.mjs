/**
 * Builds the playground (docs/playground/src/main.ts, which imports glmx from ../../src)
 * into docs/playground/dist/ with esbuild.
 *
 *   node scripts/build-playground.mjs           # minified, with a source map
 *   node scripts/build-playground.mjs --watch   # rebuild on change
 */
import { rm } from "node:fs/promises";
import { dirname, resolve } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import * as esbuild from "esbuild";

const root = resolve(dirname(fileURLToPath(import.meta.url)), "..");
export const PLAYGROUND_DIR = resolve(root, "docs/playground");

/** @param {{ minify?: boolean }} [options] */
function config({ minify = true } = {}) {
  return {
    entryPoints: [resolve(PLAYGROUND_DIR, "src/main.ts")],
    outdir: resolve(PLAYGROUND_DIR, "dist"),
    bundle: true,
    format: /** @type {const} */ ("esm"),
    target: ["chrome111", "firefox111", "safari16"],
    minify,
    sourcemap: true,
    legalComments: /** @type {const} */ ("none"),
    logLevel: /** @type {const} */ ("warning"),
  };
}

/**
 * Builds docs/playground/dist/main.js.
 * @param {{ minify?: boolean }} [options]
 * @returns {Promise<{ outdir: string, bytes: number }>}
 */
export async function buildPlayground(options = {}) {
  const c = config(options);
  await rm(c.outdir, { recursive: true, force: true });
  const result = await esbuild.build({ ...c, metafile: true });
  const bytes = Object.entries(result.metafile.outputs)
    .filter(([file]) => file.endsWith(".js"))
    .reduce((sum, [, out]) => sum + out.bytes, 0);
  return { outdir: c.outdir, bytes };
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  if (process.argv.includes("--watch")) {
    const ctx = await esbuild.context({ ...config({ minify: false }), logLevel: "info" });
    await ctx.watch();
  } else {
    const { outdir, bytes } = await buildPlayground();
    console.log(`playground: ${(bytes / 1024).toFixed(1)} KB of JavaScript in ${outdir}`);
  }
}
