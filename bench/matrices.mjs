// glmx/batch matrix functions against the best gl-matrix loop and three.js, in one run:
// ns per item at 1k, 10k and 100k items (bench/matrices-suite.js has the loops).
//   node bench/matrices.mjs [--quick] [--only=<regex>]   print the table
//   node bench/matrices.mjs --write                      also store it in bench/results.json
//                                                        (key "matrices") and re-render docs/performance.md
// bench/run.mjs calls runMatrices() for `npm run bench`.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { cpus, loadavg, tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { build } from "esbuild";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const SIZES = [1_000, 10_000, 100_000];

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? null : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
};

async function loadSuite() {
  const dir = mkdtempSync(join(tmpdir(), "glmx-bench-matrices-"));
  try {
    await build({
      entryPoints: [join(root, "bench", "matrices-suite.js")],
      bundle: true,
      format: "esm",
      platform: "node",
      target: "es2022",
      outfile: join(dir, "suite.mjs"),
      nodePaths: [join(root, "node_modules")],
      mainFields: ["module", "main"],
      logLevel: "warning",
    });
    return await import(pathToFileURL(join(dir, "suite.mjs")).href);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The peers' variants (the best of them per row is "best peer"). */
const isPeer = (v) => v.startsWith("gl-matrix") || v.startsWith("three");
const isGlMatrix = (v) => v.startsWith("gl-matrix");

/**
 * Runs every case at every size, in rounds that rotate the order of the variants; each
 * figure is the median over rounds of the median ns per item within a round.
 * @param {{ quick?: boolean, only?: RegExp | null }} options
 */
export async function runMatrices({ quick = false, only = null } = {}) {
  const suite = await loadSuite();
  const load = loadavg();
  const rounds = quick ? 2 : 5;
  const ms = quick ? 25 : 60;
  const rows = [];
  for (const [name, make] of Object.entries(suite.cases)) {
    if (only && !only.test(name)) continue;
    for (const n of SIZES) {
      const variants = make(n);
      const names = Object.keys(variants);
      const samples = Object.fromEntries(names.map((v) => [v, []]));
      let sink = 0;
      for (const v of names) {
        suite.setBackend(variants[v][1] ?? "auto");
        for (let i = 0; i < 20; i++) sink += variants[v][0]();
      }
      for (let round = 0; round < rounds; round++) {
        for (let j = 0; j < names.length; j++) {
          const v = names[(j + round) % names.length];
          suite.setBackend(variants[v][1] ?? "auto");
          const fn = variants[v][0];
          const times = [];
          const until = performance.now() + ms;
          do {
            const t0 = process.hrtime.bigint();
            sink += fn();
            times.push(Number(process.hrtime.bigint() - t0) / n);
          } while (performance.now() < until || times.length < 3);
          samples[v].push(median(times));
        }
      }
      suite.setBackend("auto");
      const ns = Object.fromEntries(names.map((v) => [v, median(samples[v])]));
      const peers = names.filter(isPeer);
      const best = peers.reduce((b, v) => (b === null || ns[v] < ns[b] ? v : b), null);
      const bestGl = names.filter(isGlMatrix).reduce((b, v) => (b === null || ns[v] < ns[b] ? v : b), null);
      const three = names.find((v) => v.startsWith("three"));
      rows.push({
        op: name,
        items: n,
        ns,
        bestPeer: best,
        speedup: {
          "allocated / best peer": ns[best] / ns["glmx wasm, allocated"],
          "wasm / best peer": ns[best] / ns["glmx wasm"],
          "js / best gl-matrix": ns[bestGl] / ns["glmx js"],
          "three / allocated": three ? ns[three] / ns["glmx wasm, allocated"] : null,
        },
        sink: Number.isFinite(sink) || Number.isNaN(sink),
      });
      console.log(formatRow(rows.at(-1)));
    }
  }
  return {
    date: new Date().toISOString(),
    command: `node bench/matrices.mjs${quick ? " --quick" : ""}`,
    node: process.version,
    cpu: `${cpus()[0]?.model ?? "?"} × ${cpus().length}`,
    rounds,
    /** the machine's load average (1, 5, 15 minutes) when the run started */
    load,
    rows,
  };
}

const fmt = (x, d = 2) => (x === null || x === undefined ? "—" : x.toFixed(d));

function formatRow(r) {
  const cells = Object.entries(r.ns).map(([v, x]) => `${v} ${fmt(x)}`);
  const s = r.speedup;
  return `${r.op.padEnd(14)} ${String(r.items).padStart(7)}  ${cells.join(" | ")}  → allocated ${fmt(s["allocated / best peer"], 1)}×, wasm ${fmt(s["wasm / best peer"], 1)}× the best peer (${r.bestPeer}), allocated ${fmt(s["three / allocated"], 1)}× three; js ${fmt(s["js / best gl-matrix"], 1)}× gl-matrix`;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const only = process.argv.find((a) => a.startsWith("--only="))?.slice(7);
  const result = await runMatrices({
    quick: process.argv.includes("--quick"),
    only: only === undefined ? null : new RegExp(only),
  });
  console.log(`ns per item; ${result.cpu}, Node ${result.node}, ${result.rounds} rounds`);
  if (process.argv.includes("--write")) {
    const path = join(root, "bench", "results.json");
    const results = JSON.parse(readFileSync(path, "utf8"));
    results.matrices = result;
    writeFileSync(path, `${JSON.stringify(results, null, 2)}\n`);
    const { renderDocs } = await import("./chart.mjs");
    renderDocs(results, root);
    console.log("wrote bench/results.json (matrices), docs/performance.md");
  }
}
