// `npm run bench` (bench/run.mjs): every suite of bench/suites.mjs on the pinned Node 24 and in
// the project's Chromium, one suite at a time, the two runtimes one after the other for each;
// prints each suite's tables and, after a full run, writes bench/results.json and renders
// docs/performance.md from it (bench/chart.mjs). The flags are in bench/README.md.
import { spawnSync } from "node:child_process";
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { cpus, loadavg } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { nodeBinary } from "../../scripts/node-runtime.mjs";
import { nodeFor, runSuite } from "./runtimes.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const RESULTS = join(root, "bench", "results.json");
const RUNTIMES = ["node", "chromium"];

/** The command line's flags. */
function parseFlags(argv) {
  const value = (name) => argv.find((a) => a.startsWith(`--${name}=`))?.slice(name.length + 3);
  const flags = {
    quick: argv.includes("--quick"),
    /** per-call functions whose name matches (the per-call suite only) */
    only: value("only") ?? null,
    /** only the batch transforms (the per-call suite only) */
    batchOnly: argv.includes("--batch-only"),
    /** the class rows with each library in its own process */
    isolated: argv.includes("--isolated"),
    suites: value("suite")?.split(",") ?? null,
    runtimes: value("runtime")?.split(",") ?? RUNTIMES,
    node: value("node") ?? "24",
    jsFlags: value("js-flags") ?? "",
    write: argv.includes("--write"),
  };
  if (flags.only !== null || flags.batchOnly) flags.suites ??= ["calls"];
  for (const name of ["classes", "animation", "picking", "bvh", "bvh-wasm", "matrices", "development"]) {
    if (argv.includes(`--${name}`)) flags.suites = [...(flags.suites ?? []), name];
  }
  for (const r of flags.runtimes) if (!RUNTIMES.includes(r)) throw new Error(`--runtime=${r}: one of ${RUNTIMES}`);
  return flags;
}

const fmtLoad = (l) => l.map((x) => x.toFixed(2)).join(" ");
/** "Node 24.24.0" or "Chromium 143.0.7499.0". */
const label = (runtime) => `${runtime.name} ${runtime.version}`;

/**
 * Runs the suites that `argv` selects and prints them; stores them in bench/results.json (and
 * re-renders docs/performance.md) after a full run, or with --write.
 */
export async function main(argv) {
  // test/browser/chromium.ts is TypeScript: run on a Node that strips types (22.18 and later)
  if (!process.features.typescript) {
    const node = nodeBinary(24);
    console.log(`Node ${process.versions.node} reads no TypeScript: the bench runs on ${node}`);
    const r = spawnSync(node, [...process.execArgv, process.argv[1], ...process.argv.slice(2)], { stdio: "inherit" });
    process.exit(r.status ?? 1);
  }
  const { SUITES } = await import("../suites.mjs");
  const flags = parseFlags(argv);
  const names = SUITES.map((s) => s.name);
  for (const s of flags.suites ?? []) if (!names.includes(s)) throw new Error(`--suite=${s}: one of ${names}`);
  const chosen = SUITES.filter((s) => (flags.suites ?? names).includes(s.name));
  const full = flags.suites === null && flags.runtimes.length === RUNTIMES.length;
  const started = performance.now();
  const node = nodeFor(flags.node);
  const cpu = `${cpus()[0]?.model ?? "?"} × ${cpus().length}`;
  console.log(
    `glmx bench${flags.quick ? " (quick)" : ""}: ${chosen.map((s) => s.name).join(", ")} on ${flags.runtimes.join(" and ")}; ${cpu}; load ${fmtLoad(loadavg())}`,
  );
  const results = { suites: {}, runtimes: {} };
  for (const suite of chosen) {
    const missing = suite.missing?.();
    if (missing) {
      console.log(`\n${suite.name}: skipped (${missing})`);
      continue;
    }
    const plan = [suite.options(flags)].flat();
    for (const runtime of flags.runtimes) {
      const load = [loadavg()];
      const t0 = performance.now();
      console.log(`\n── ${suite.name} (${suite.title}), ${runtime}, load ${fmtLoad(load[0])}`);
      const outputs = await runSuite(suite, runtime, plan, {
        node,
        nodeArgs: process.execArgv,
        jsFlags: flags.jsFlags,
      });
      load.push(loadavg());
      const stored = {
        ...(suite.summarize
          ? suite.summarize(
              outputs.map((o) => o.result),
              flags,
            )
          : outputs[0].result),
        title: suite.title,
        options: plan[0],
        date: new Date().toISOString(),
        load,
        seconds: Math.round((performance.now() - t0) / 1000),
        timerMs: outputs[0].timerMs,
      };
      results.runtimes[runtime] = outputs[0].runtime;
      results.suites[suite.name] = { ...results.suites[suite.name], [runtime]: stored };
      console.log(
        `\n${suite.name} on ${label(outputs[0].runtime)} (${stored.seconds} s, load after ${fmtLoad(load[1])}):`,
      );
      suite.print?.(stored);
    }
  }
  const seconds = Math.round((performance.now() - started) / 1000);
  if (!full && !flags.write) {
    console.log(`\nprinted only (${seconds} s): a full run or --write stores the results`);
    return;
  }
  const stored =
    full || !existsSync(RESULTS) ? { suites: {}, runtimes: {} } : JSON.parse(readFileSync(RESULTS, "utf8"));
  if (full) {
    const command = `npm run bench${flags.quick ? " -- --quick" : ""}`;
    Object.assign(stored, { date: new Date(Date.now() - seconds * 1000).toISOString(), command, seconds });
  }
  stored.cpu = cpu;
  Object.assign(stored.runtimes, results.runtimes);
  for (const [name, byRuntime] of Object.entries(results.suites)) {
    stored.suites[name] = { ...stored.suites[name], ...byRuntime };
  }
  writeFileSync(RESULTS, `${JSON.stringify(stored, null, 2)}\n`);
  const { renderDocs } = await import("../chart.mjs");
  renderDocs(stored, root);
  console.log(`\nwrote bench/results.json, docs/performance.md, docs/performance.svg (${seconds} s)`);
}
