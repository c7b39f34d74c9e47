// Keyframe animation against three.js 0.187, in one run (issue 20): sampling a clip for 1,000
// characters × 64 bones × 3 tracks of 30 keyframes; the whole frame (sample, world matrices,
// joint matrices, CPU skinning) for 100 characters × 64 bones × 2,000 vertices; and the
// accurate slerp per call against gl-matrix's quat.slerp (bench/animation-suite.js has the loops).
//   node bench/animation.mjs [--quick]     print the table (also: node bench/run.mjs --animation)
// Each figure is the median over rounds (the variants' order rotating) of the median time of
// one frame (or call batch) within a round; ratios are within this one run.
import { mkdtempSync, rmSync } from "node:fs";
import { cpus, loadavg, tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { build } from "esbuild";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
};

async function loadSuite() {
  const dir = mkdtempSync(join(tmpdir(), "glmx-bench-animation-"));
  try {
    await build({
      entryPoints: [join(root, "bench", "animation-suite.js")],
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

/** Runs every case; returns the rows (ms per frame, or ns per call for slerp) and the ratios. */
export async function runAnimationBench({ quick = false, exit = false } = {}) {
  const suite = await loadSuite();
  const load = loadavg();
  const rounds = quick ? 3 : 7;
  const ms = quick ? 150 : 400;
  const rows = [];
  let sink = 0;
  for (const [name, make] of Object.entries(suite.cases)) {
    const { items, variants } = make();
    const names = Object.keys(variants);
    const samples = Object.fromEntries(names.map((v) => [v, []]));
    for (const v of names) {
      suite.setBackend(variants[v][1] ?? "auto");
      for (let i = 0; i < 5; i++) sink += variants[v][0]();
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
          times.push(Number(process.hrtime.bigint() - t0) / 1e6);
        } while (performance.now() < until || times.length < 3);
        samples[v].push(median(times));
      }
    }
    suite.setBackend("auto");
    const msPer = Object.fromEntries(names.map((v) => [v, median(samples[v])]));
    const peer = names[0].startsWith("three") ? names[0] : names.find((v) => v.startsWith("gl-matrix"));
    const row = {
      case: name,
      items,
      ms: msPer,
      peer,
      ratio: Object.fromEntries(names.map((v) => [v, msPer[peer] / msPer[v]])),
    };
    rows.push(row);
    console.log(`\n${name} (${items} items)`);
    for (const v of names) {
      const per = name.startsWith("slerp")
        ? `${((msPer[v] * 1e6) / items).toFixed(1)} ns per call`
        : `${msPer[v].toFixed(3)} ms per frame`;
      console.log(`  ${v.padEnd(76)} ${per.padStart(22)}   ${(msPer[peer] / msPer[v]).toFixed(2)}× ${peer}`);
    }
  }
  const result = {
    date: new Date().toISOString(),
    command: `node bench/animation.mjs${quick ? " --quick" : ""}`,
    node: process.version,
    cpu: `${cpus()[0]?.model ?? "?"} × ${cpus().length}`,
    load,
    rounds,
    rows,
    sinkFinite: Number.isFinite(sink),
  };
  console.log(
    `\n${result.cpu}, Node ${result.node}, load ${load.map((x) => x.toFixed(2)).join(" ")}, ${rounds} rounds`,
  );
  if (exit) process.exit(0);
  return result;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  await runAnimationBench({ quick: process.argv.includes("--quick") });
}
