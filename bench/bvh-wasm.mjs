// glmx/bvh's wasm rows: `node bench/bvh-wasm.mjs [--quick] [--chromium] [--wall]`.
// Bundles bench/bvh-wasm-suite.js (the measured part) with esbuild and runs it in Node, or with
// --chromium in a page of the project's pinned Chromium (test/browser/chromium.ts), served from
// localhost. In Node the clock is this process's CPU time (process.cpuUsage), so that other
// processes on a loaded machine do not count; --wall takes performance.now(), as the page does.
// Prints the tables with the CPU, the runtime and the load average.
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { createServer } from "node:http";
import { cpus, loadavg, tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { build } from "esbuild";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const quick = process.argv.includes("--quick");

/** Bundles `entry`; with `external`, its packages stay imports (resolved from node_modules: the bundle is written under it). */
async function bundle(entry, platform, external = false) {
  const cache = join(root, "node_modules", ".cache");
  mkdirSync(cache, { recursive: true });
  const dir = mkdtempSync(join(external ? cache : tmpdir(), "glmx-bvh-wasm-"));
  const outfile = join(dir, "out.mjs");
  try {
    await build({
      entryPoints: [entry],
      bundle: true,
      format: "esm",
      platform,
      packages: external ? "external" : undefined,
      // the launcher finds the pinned browser relative to its own file
      define: external ? { "import.meta.url": JSON.stringify(pathToFileURL(entry).href) } : undefined,
      target: "es2022",
      outfile,
      nodePaths: [join(root, "node_modules")],
      mainFields: ["module", "main"],
      logLevel: "warning",
    });
    return { dir, outfile };
  } catch (e) {
    rmSync(dir, { recursive: true, force: true });
    throw e;
  }
}

const load = () =>
  loadavg()
    .map((x) => x.toFixed(2))
    .join(" ");

if (process.argv.includes("--chromium")) {
  const { chromium } = await import("playwright-core");
  const launcher = await bundle(join(root, "test/browser/chromium.ts"), "node", true);
  const { browserLaunchOptions } = await import(pathToFileURL(launcher.outfile).href);
  const suite = await bundle(join(root, "bench/bvh-wasm-suite.js"), "browser");
  const code = readFileSync(suite.outfile, "utf8");
  const server = createServer((req, res) => {
    if (req.url === "/suite.js") {
      res.writeHead(200, { "content-type": "text/javascript" });
      res.end(code);
    } else {
      res.writeHead(200, { "content-type": "text/html" });
      res.end("<!doctype html><title>bvh wasm bench</title>");
    }
  });
  await new Promise((r) => server.listen(0, "127.0.0.1", r));
  const browser = await chromium.launch({ ...(await browserLaunchOptions()), headless: true });
  try {
    const page = await browser.newPage();
    page.on("console", (m) => console.log(m.text()));
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    const version = browser.version();
    console.log(
      `bvh wasm bench${quick ? " (quick)" : ""}: ${cpus()[0]?.model}, ${cpus().length} cores, Chromium ${version}, load ${load()}; wall clock; × = three-mesh-bvh's time / this row's`,
    );
    await page.evaluate(async (q) => {
      const m = await import("/suite.js");
      m.runBvhWasm({ quick: q, log: (s) => console.log(s) });
    }, quick);
    console.log(`load at the end ${load()}`);
  } finally {
    await browser.close();
    server.close();
    rmSync(launcher.dir, { recursive: true, force: true });
    rmSync(suite.dir, { recursive: true, force: true });
  }
} else {
  const suite = await bundle(join(root, "bench/bvh-wasm-suite.js"), "node");
  try {
    const m = await import(pathToFileURL(suite.outfile).href);
    const wall = process.argv.includes("--wall");
    const cpu = () => {
      const u = process.cpuUsage();
      return (u.user + u.system) / 1000;
    };
    console.log(
      `bvh wasm bench${quick ? " (quick)" : ""}: ${cpus()[0]?.model}, ${cpus().length} cores, Node ${process.version}, load ${load()}; ${wall ? "wall clock" : "CPU time of this process"}; × = three-mesh-bvh's time / this row's`,
    );
    m.runBvhWasm({ quick, now: wall ? () => performance.now() : cpu });
    console.log(`load at the end ${load()}`);
  } finally {
    rmSync(suite.dir, { recursive: true, force: true });
  }
}
