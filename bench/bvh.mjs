// glmx/bvh bench: `node bench/bvh.mjs [--quick] [--only=<regex>] [--chromium]` (also run by
// `npm run bench`). Bundles bench/bvh-suite.js (glmx from src/, three and three-mesh-bvh from
// node_modules; no Node imports in it) with esbuild and runs its `run(options)` here, or with
// --chromium in the project's Chromium (test/browser/chromium.ts's launcher, through
// playwright-core, the page served from localhost). Prints the tables with the runtime, the CPU
// and the load average before and after.

import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { createServer } from "node:http";
import { cpus, loadavg, tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { build } from "esbuild";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");

async function bundle(dir, platform) {
  const outfile = join(dir, `bvh-suite.${platform}.mjs`);
  await build({
    entryPoints: [join(root, "bench/bvh-suite.js")],
    bundle: true,
    format: "esm",
    platform,
    target: "es2022",
    outfile,
    nodePaths: [join(root, "node_modules")],
    mainFields: ["module", "main"],
    logLevel: "warning",
  });
  return outfile;
}

const header = (runtime) =>
  `glmx/bvh against three-mesh-bvh 0.9.17 — ${runtime}, ${cpus()[0]?.model.trim()} × ${cpus().length}, load ${loadavg()
    .map((x) => x.toFixed(2))
    .join(" ")}`;

/** Runs the suite in this process; returns its results. */
export async function runBvhBench({ quick = false, only } = {}) {
  const dir = mkdtempSync(join(tmpdir(), "glmx-bvh-bench-"));
  try {
    const suite = await import(pathToFileURL(await bundle(dir, "node")).href);
    console.log(`\n${header(`Node ${process.versions.node}`)}`);
    const results = suite.run({ quick, only });
    console.log(
      `load at the end: ${loadavg()
        .map((x) => x.toFixed(2))
        .join(" ")}`,
    );
    return results;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** Runs the suite in the project's Chromium (a page on localhost); returns its results. */
async function runInChromium({ quick = false, only } = {}) {
  const dir = mkdtempSync(join(tmpdir(), "glmx-bvh-bench-"));
  const file = await bundle(dir, "browser");
  const page = `<!doctype html><script type="module">import { run } from "./suite.mjs"; window.results = run(${JSON.stringify({ quick, only })}); window.done = true;</script>`;
  const server = createServer((req, res) => {
    const body = req.url === "/suite.mjs" ? readFileSync(file) : page;
    res.writeHead(200, {
      "content-type": req.url === "/suite.mjs" ? "text/javascript" : "text/html",
      "cross-origin-opener-policy": "same-origin",
      "cross-origin-embedder-policy": "require-corp",
    });
    res.end(body);
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  // the launcher of the browser tests (a .ts file: this needs a Node that strips types, 22.18 and later)
  const { browserLaunchOptions } = await import(pathToFileURL(join(root, "test/browser/chromium.ts")).href);
  const { chromium } = await import("playwright-core");
  const browser = await chromium.launch({ ...(await browserLaunchOptions()), headless: true });
  try {
    const tab = await browser.newPage();
    tab.on("console", (m) => console.log(m.text()));
    console.log(`\n${header(`Chromium ${browser.version()}`)}`);
    await tab.goto(`http://127.0.0.1:${server.address().port}/`);
    await tab.waitForFunction(() => window.done === true, undefined, { timeout: 0 });
    const results = await tab.evaluate(() => window.results);
    console.log(
      `load at the end: ${loadavg()
        .map((x) => x.toFixed(2))
        .join(" ")}`,
    );
    return results;
  } finally {
    await browser.close();
    server.close();
    rmSync(dir, { recursive: true, force: true });
  }
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const quick = process.argv.includes("--quick");
  const only = process.argv.find((a) => a.startsWith("--only="))?.slice(7);
  const results = process.argv.includes("--chromium")
    ? await runInChromium({ quick, only })
    : await runBvhBench({ quick, only });
  const out = process.argv.find((a) => a.startsWith("--json="))?.slice(7);
  if (out) writeFileSync(out, JSON.stringify(results, null, 2));
}
