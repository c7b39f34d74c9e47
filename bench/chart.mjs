// Renders docs/performance.md (tables) and docs/performance.svg (chart) from
// bench/results.json: every suite's figures on Node and in Chromium side by side. The bench
// harness (bench/harness/controller.mjs) calls it after a run; `node bench/chart.mjs`
// re-renders from the stored results.
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const RUNTIMES = ["node", "chromium"];
const PEERS = ["glmx", "wgpu-matrix", "three"];
const COLORS = { glmx: "#2b6cb0", "wgpu-matrix": "#c05621", three: "#2f855a" };
const fmt = (x, d = 1) => (x === null || x === undefined || Number.isNaN(x) ? "—" : x.toFixed(d));
const esc = (s) => s.replace(/&/g, "&amp;").replace(/</g, "&lt;");
const label = (rt) => (rt ? `${rt.name} ${rt.version}` : "—");
const loadText = (l) => (l ? l[0].map((x) => x.toFixed(2)).join(" / ") : "?");
/** A time per call in its own unit. */
const perCall = (ms) =>
  ms >= 1 ? `${fmt(ms, 2)} ms` : ms >= 1e-3 ? `${fmt(ms * 1e3, 1)} µs` : `${fmt(ms * 1e6, 0)} ns`;

/** The chart: per function, speed relative to gl-matrix (gl-matrix ns / library ns), one panel per runtime. */
export function svg(results) {
  const byRuntime = RUNTIMES.map((r) => results.suites.calls?.[r]).filter(Boolean);
  const fs = byRuntime[0]?.functions ?? [];
  const rowH = 22;
  const top = 56;
  const left = 250;
  const panelW = 420;
  const width = left + byRuntime.length * (panelW + 30) + 10;
  const speeds = byRuntime.flatMap((c) => c.functions.flatMap((f) => PEERS.map((p) => speed(f, p) ?? 0)));
  const max = Math.max(2, Math.ceil(Math.max(...speeds)));
  const height = top + fs.length * rowH + 56;
  const o = [];
  o.push(
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="system-ui, sans-serif" font-size="12">`,
  );
  o.push(`<rect width="100%" height="100%" fill="#fff"/>`);
  o.push(
    `<text x="${left}" y="20" font-size="14" font-weight="600">Speed relative to gl-matrix 3.4.4 (gl-matrix ns/op ÷ library ns/op; right is faster)</text>`,
  );
  PEERS.forEach((p, i) => {
    o.push(`<rect x="${left + i * 130}" y="32" width="12" height="12" fill="${COLORS[p]}"/>`);
    o.push(`<text x="${left + i * 130 + 18}" y="42">${p}</text>`);
  });
  fs.forEach((f, i) => {
    o.push(`<text x="${left - 8}" y="${top + i * rowH + 15}" text-anchor="end">${esc(f.name)}</text>`);
  });
  byRuntime.forEach((calls, k) => {
    const x0 = left + k * (panelW + 30);
    const x = (v) => x0 + (Math.min(v, max) / max) * panelW;
    const runtime = RUNTIMES.filter((r) => results.suites.calls?.[r])[k];
    o.push(
      `<text x="${x0}" y="${top + fs.length * rowH + 34}" font-weight="600">${esc(label(results.runtimes[runtime]))}: geometric mean ${fmt(calls.geomean, 2)}×</text>`,
    );
    for (let t = 0; t <= max; t += max > 4 ? 1 : 0.5) {
      o.push(
        `<line x1="${x(t)}" y1="${top - 4}" x2="${x(t)}" y2="${top + fs.length * rowH}" stroke="${t === 1 ? "#000" : "#ddd"}"/>`,
      );
      o.push(`<text x="${x(t)}" y="${top + fs.length * rowH + 16}" text-anchor="middle">${t}×</text>`);
    }
    calls.functions.forEach((f, i) => {
      const y = top + i * rowH;
      PEERS.forEach((p, j) => {
        const s = speed(f, p);
        if (s === null) return;
        o.push(`<rect x="${x0}" y="${y + 3 + j * 6}" width="${x(s) - x0}" height="5" fill="${COLORS[p]}"/>`);
      });
      if (f.ratio !== null)
        o.push(`<text x="${x(f.ratio) + 4}" y="${y + 10}" font-size="10">${fmt(f.ratio, 2)}</text>`);
    });
  });
  o.push(`<text x="${left}" y="${height - 6}" fill="#555">${esc(results.cpu)} · ${results.date.slice(0, 10)}</text>`);
  o.push("</svg>");
  return `${o.join("\n")}\n`;
}

function speed(f, lib) {
  const g = f.ns["gl-matrix"];
  const v = f.ns[lib];
  return g && v ? g / v : null;
}

/** The line above each table: the two runtimes, when and under what load each ran, and the CPU. */
function provenance(results, byRuntime) {
  const parts = RUNTIMES.filter((r) => byRuntime[r]).map((r) => {
    const { date, load } = byRuntime[r];
    return `**${results.runtimes[r].name}** is ${label(results.runtimes[r])} (run ${date.slice(0, 16).replace("T", " ")} UTC, load average ${loadText(load)})`;
  });
  return `${parts.join("; ")}; CPU ${results.cpu}.`;
}

/** The runtimes a suite ran in, each with its column label ("Node", "Chromium"). */
function runtimesOf(results, byRuntime) {
  return RUNTIMES.filter((r) => byRuntime[r]).map((r) => ({ key: r, label: results.runtimes[r].name }));
}

function perCallSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime);
  const first = byRuntime[rts[0].key];
  L.push("## Per call (ns/op)", "");
  L.push(provenance(results, byRuntime), "");
  L.push(
    `Each function runs on seeded pools of ${first.pool} pre-made Float32Array inputs cycled by a ring index, its results summed into a sink; mitata measures each (function, library) after a warm-up, in batches of calls that last at least 200 steps of the runtime's clock, in ${first.rounds} rounds that rotate the order of the libraries, and each figure is the median over the rounds. Lower ns/op is faster; "gl-matrix / glmx" is gl-matrix's time over glmx's (above 1: glmx is faster), the median over the rounds of the ratio within a round, with the lowest and highest round in brackets, a gauge of the noise. wgpu-matrix and three.js appear where they have an equivalent (three.js writes into its own objects; \`copy\` is included where its method works in place).`,
  );
  L.push("");
  const libs = ["glmx", "gl-matrix", "wgpu-matrix", "three"];
  const names = { glmx: "glmx", "gl-matrix": "gl-matrix 3.4.4", "wgpu-matrix": "wgpu-matrix", three: "three.js" };
  L.push(
    `| function | ${rts.map((r) => `${libs.map((l) => `${r.label}: ${names[l]}`).join(" | ")} | ${r.label}: gl-matrix / glmx`).join(" | ")} | gl-matrix's code |`,
  );
  L.push(`| --- | ${rts.map(() => `${libs.map(() => "---:").join(" | ")} | ---:`).join(" | ")} | :---: |`);
  for (const f of first.functions) {
    const note = f.note ? ` (${f.note})` : "";
    const cells = rts.map((r) => {
      const g = byRuntime[r.key].functions.find((x) => x.name === f.name);
      if (!g) return [...libs.map(() => "—"), "—"].join(" | ");
      const range = g.range ? ` (${fmt(g.range[0], 2)}–${fmt(g.range[1], 2)})` : "";
      return `${libs.map((l) => fmt(g.ns[l])).join(" | ")} | ${fmt(g.ratio, 2)}×${range}`;
    });
    L.push(`| ${f.name}${note} | ${cells.join(" | ")} | ${f.sameCode ? "✓" : ""} |`);
  }
  L.push(
    `| **geometric mean** | ${rts.map((r) => `${libs.map(() => "").join(" | ")} | **${fmt(byRuntime[r.key].geomean, 3)}×**`).join(" | ")} | |`,
  );
  L.push("");
  for (const r of rts) {
    const c = byRuntime[r.key];
    const same = c.functions.filter((f) => f.sameCode).length;
    L.push(
      `- **${r.label}**: every figure includes the harness (ring index, pool loads, sink and the call itself), ${fmt(c.overhead)} ns/op for an empty call in the same loop. Slower than gl-matrix (median): ${c.slower.length ? c.slower.join(", ") : "none"}; in every round: ${c.slowerEveryRound.length ? c.slowerEveryRound.join(", ") : "none"}.${c.noise ? ` The ${same} functions that are gl-matrix's code token for token (✓) measure ${fmt(c.noise[0], 2)}–${fmt(c.noise[1], 2)}×; slower than the lowest of them and in every round: ${c.slowerBeyondNoise.length ? c.slowerBeyondNoise.join(", ") : "none"}.` : ""}`,
    );
  }
  L.push("");
  L.push(
    "The functions marked ✓ are gl-matrix's code token for token (ignoring comments, whitespace and var/let/const), so they compile to the same machine code: their ratios are what this bench measures for no difference at all (where each function's code lands in memory, the order of the rounds, the machine's other work).",
  );
  L.push("");
  L.push("### What bounds the per-call figures");
  L.push("");
  L.push(
    "glmx keeps gl-matrix's arithmetic operation for operation (that is what makes its results bit-identical), and V8 compiles the same operations to the same machine code, so most ratios sit at 1 within the noise above. glmx is faster where gl-matrix does work besides the arithmetic: `mat4.getRotation` allocates nothing, where gl-matrix makes a new array for the scaling on every call; `quat.fromEuler` and `mat4.translate` are small enough for V8 to inline into the caller (342 and 389 bytes of bytecode, against gl-matrix's 1040 and 646); `quat.rotationTo` has no closure temporaries.",
  );
  L.push("");
  L.push(
    "The largest cost left is V8's inlining limit: TurboFan never inlines a function over 460 bytes of bytecode, and `mat4.multiply` (896 bytes), `invert` (1013), `rotate` (892), `lookAt` (780), `mat3.normalFromMat4` (733) and `quat2.multiply` (600) are over it, in either library. Raising the limit shows its price: with `node --max-inlined-bytecode-size=2000 --max-inlined-bytecode-size-cumulative=4000 bench/run.mjs --quick --runtime=node --only='mat4.multiply|lookAt|quat2.multiply'` gl-matrix's own code took about 15%, 27% and 23% less time (measured on Node 20 in a --quick run). The same multiplies and adds do not fit in 460 bytes without a loop, and a loop costs what the call did: its machine code re-checks the arrays' maps and reloads their lengths and data pointers on every iteration.",
  );
  if (first.batch.length) L.push("", ...batchSection(results, byRuntime));
  return L;
}

function batchSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime).filter((r) => byRuntime[r.key].batch.length);
  L.push("## Batch transforms (ns/point)", "");
  L.push(provenance(results, byRuntime), "");
  L.push(
    '`batch.transformPoints(a, a, m)` on a Float32Array the caller made (the wasm backend\'s copy into and out of its memory included; "allocated": on a buffer made by `batch.allocate`, no copies), against `vec3.forEach(a, 0, 0, 0, vec3.transformMat4, m)` and a plain inline JS loop of the same arithmetic, all in place. The affine matrix is a rotation (the points stay bounded over repeated runs); for the projective one (perspective × lookAt) the points are restored before each timed sample. "× forEach" is gl-matrix\'s `forEach` time over the row\'s.',
  );
  L.push("");
  L.push(
    "All in a process where no ArrayBuffer has been detached. In V8, one detach anywhere (a WebAssembly memory growing, a transfer by `postMessage`) makes typed-array access slower in the whole process from then on: `vec3.forEach` went from about 15 to 20 ns/point on Node 20 and the js backend by a similar share, while the wasm kernel is unaffected. glmx/batch never grows a WebAssembly memory for that reason (each memory is made at its final size).",
  );
  L.push("");
  L.push(
    '"copies only" is the wasm backend\'s copies without the kernel: the caller\'s Float32Array into a WebAssembly memory and back, in the same 128 KiB chunks. It is the floor under "glmx wasm": with copies the wasm path costs about the copies plus the kernel ("allocated"), and the kernel is bound by the float units (per point 3 multiplies and 3 adds in f32x4).',
  );
  L.push("");
  L.push(`| matrix | points | variant | ${rts.map((r) => `${r.label}: ns/point | × forEach`).join(" | ")} |`);
  L.push(`| --- | ---: | --- | ${rts.map(() => "---: | ---:").join(" | ")} |`);
  const first = byRuntime[rts[0].key].batch;
  for (const b of first) {
    for (const v of Object.keys(b.nsPerPoint)) {
      const cells = rts.map((r) => {
        const row = byRuntime[r.key].batch.find((x) => x.matrix === b.matrix && x.points === b.points);
        const ns = row?.nsPerPoint[v];
        return `${fmt(ns, 2)} | ${ns ? `${fmt(row.nsPerPoint["gl-matrix forEach"] / ns, 1)}×` : "—"}`;
      });
      L.push(`| ${b.matrix} | ${b.points.toLocaleString("en-US")} | ${v} | ${cells.join(" | ")} |`);
    }
  }
  return L;
}

function matricesSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime);
  const first = byRuntime[rts[0].key];
  L.push("## Batch matrices (ns per item)", "");
  L.push(provenance(results, byRuntime), "");
  L.push(
    `Each figure the median over ${first.options.rounds} rounds of the median sample within a round. Each operation on flat Float32Arrays (16 floats a mat4): \`composeMatrices\` (instance matrices from rotation, translation and scale), \`multiplyMatricesLeft\` (view-projection × each model matrix), \`multiplyMatrices\` (pairwise), \`invertMatrices\`, \`worldMatricesFromTRS\` (local matrices from TRS and world matrices down a random tree, node 0 the root, each other node's parent a random earlier node) and \`skinPoints\` (4 influences, Uint16Array joints, 64 joints, the joint matrices computed in the same call). "glmx wasm, allocated": every array made by \`batch.allocateGroup\` (no copies); "glmx wasm": the caller's arrays, copied into the module's memory and back; "glmx js": the js backend. Peers, each writing into a flat Float32Array: gl-matrix 3.4.4 through scratch arrays and \`set\`, gl-matrix on subarray views made once and reused (one Float32Array object per item, kept alive), and three.js on its own objects made once (\`Matrix4.compose\` + \`InstancedMesh.setMatrixAt\`; \`multiplyMatrices\` + \`toArray\`; \`invert\` + \`toArray\`; \`updateMatrixWorld(true)\` on the same tree of Object3Ds; \`SkinnedMesh.applyBoneTransform\` per vertex). "× best peer" is the fastest peer's time over the row's. "copies only" copies the same arrays into a WebAssembly memory and the output back, with no kernel: the floor under "glmx wasm" (for skinning it leaves out the joint indices).`,
  );
  L.push("");
  L.push(
    'What bounds the figures: the js backend does gl-matrix\'s float64 operations, operation for operation (that is what keeps it bit-identical), so against gl-matrix on views made once, which adds little but a call per item, its ratio is near 1: that is the floor of a bit-identical JavaScript path; against scratch arrays and `set` it saves the copies. The wasm backend with copies costs about "copies only" plus "allocated". The kernels are bound by the vector units: a mat4 product is 16 f32x4 multiplies and 12 adds; compose and invert transpose 4 matrices at a time into lanes and back (shuffles), and invert needs more vector registers than x64 has, so part of its values live on the stack. At 100k nodes the scene graph\'s reads of random parents miss the cache (6.4 MB of world matrices).',
  );
  L.push("");
  for (const op of [...new Set(first.rows.map((r) => r.op))]) {
    L.push(`### ${op}`, "");
    L.push(`| items | variant | ${rts.map((r) => `${r.label}: ns/item | × best peer`).join(" | ")} |`);
    L.push(`| ---: | --- | ${rts.map(() => "---: | ---:").join(" | ")} |`);
    for (const row of first.rows.filter((r) => r.op === op)) {
      for (const v of Object.keys(row.ns)) {
        const cells = rts.map((r) => {
          const x = byRuntime[r.key].rows.find((y) => y.op === op && y.items === row.items);
          const ns = x?.ns[v];
          return `${fmt(ns, 2)} | ${ns ? `${fmt(x.ns[x.bestPeer] / ns, 1)}×` : "—"}`;
        });
        L.push(`| ${row.items.toLocaleString("en-US")} | ${v} | ${cells.join(" | ")} |`);
      }
    }
    L.push("");
  }
  return L;
}

function classesSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime);
  const first = byRuntime[rts[0].key];
  const libs = Object.keys(first.rows[0].ns);
  L.push("## Classes (ns/op)", "");
  L.push(provenance(results, byRuntime), "");
  L.push(
    `bench/classes.mjs (docs/classes.md explains it): the same in-place operations through glmx/classes methods, glmx's functions, a copy of the functions that only plain Float32Arrays reach (alone: an app without classes), a copy fed Mat4s and Float32Arrays at one call site (mixed), gl-matrix 4.0.0-beta.2's classes and a copy of beta.2 fed both kinds, and three.js, all in each process (a fresh Node process, or a fresh browser), each figure the median over ${first.processes} processes of the 10th percentile of that process's samples; a ratio is the median of the processes' ratios.`,
  );
  L.push("");
  L.push(
    `| operation | ${rts.map((r) => `${libs.map((l) => `${r.label}: ${l}`).join(" | ")} | ${r.label}: class / function | ${r.label}: mixed / alone`).join(" | ")} |`,
  );
  L.push(`| --- | ${rts.map(() => `${libs.map(() => "---:").join(" | ")} | ---: | ---:`).join(" | ")} |`);
  for (const row of first.rows) {
    const cells = rts.map((r) => {
      const x = byRuntime[r.key].rows.find((y) => y.name === row.name);
      return `${libs.map((l) => fmt(x?.ns[l])).join(" | ")} | ${fmt(x?.classPerFunction, 2)}× | ${fmt(x?.mixedPerAlone, 2)}×`;
    });
    L.push(`| ${row.name} | ${cells.join(" | ")} |`);
  }
  return L;
}

function developmentSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime);
  L.push("## The development build (ns per call)", "");
  L.push(provenance(results, byRuntime), "");
  L.push(
    "bench/development-suite.js: a few functions through dist/esm (production) and dist/esm/development (the checked build that Vite's dev server and webpack's development mode serve), side by side in the same rounds (docs/debugging.md).",
  );
  L.push("");
  L.push(`| function | ${rts.map((r) => `${r.label}: production | development | × production`).join(" | ")} |`);
  L.push(`| --- | ${rts.map(() => "---: | ---: | ---:").join(" | ")} |`);
  for (const row of byRuntime[rts[0].key].rows) {
    const cells = rts.map((r) => {
      const x = byRuntime[r.key].rows.find((y) => y.name === row.name);
      return `${fmt(x?.production)} | ${fmt(x?.development)} | ${fmt(x && x.development / x.production, 1)}×`;
    });
    L.push(`| ${row.name} | ${cells.join(" | ")} |`);
  }
  return L;
}

/**
 * Any suite whose result has `rows` of { case, items, ms: { variant: ms per call }, peer }
 * (the harness's runCases rows, with the peer named): per case, each variant's time per call,
 * per item, and the peer's time over the variant's.
 */
function rowsSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime);
  const title = byRuntime[rts[0].key].title;
  L.push(`## ${title[0].toUpperCase()}${title.slice(1)}`, "");
  L.push(provenance(results, byRuntime), "");
  if (!byRuntime[rts[0].key].rows?.[0]?.case)
    return [...L, "(Printed by the bench, not tabulated here: its result has no rows.)"];
  for (const row of byRuntime[rts[0].key].rows) {
    L.push(`### ${row.case} (${row.items.toLocaleString("en-US")} items)`, "");
    L.push(`| variant | ${rts.map((r) => `${r.label}: per call | ns/item | × ${row.peer}`).join(" | ")} |`);
    L.push(`| --- | ${rts.map(() => "---: | ---: | ---:").join(" | ")} |`);
    for (const v of Object.keys(row.ms)) {
      const cells = rts.map((r) => {
        const x = byRuntime[r.key].rows.find((y) => y.case === row.case);
        const ms = x?.ms[v];
        return ms === undefined
          ? "— | — | —"
          : `${perCall(ms)} | ${fmt((ms * 1e6) / x.items, 2)} | ${fmt(x.ms[x.peer] / ms, 2)}×`;
      });
      L.push(`| ${v} | ${cells.join(" | ")} |`);
    }
    L.push("");
  }
  return L;
}

/** glmx/bvh's JavaScript path (bench/bvh-suite.js): per mesh, each row's glmx and three-mesh-bvh figures and their ratio, per runtime. */
function bvhSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime);
  L.push(`## ${byRuntime[rts[0].key].title}`, "");
  L.push(provenance(results, byRuntime), "");
  L.push(
    "bench/bvh-suite.js: glmx's trees on the caller's arrays (no `placeMesh`), three-mesh-bvh 0.9.17 with `indirect: true` where it leaves the index alone, the variants in rotating order, medians over rounds; each row's unit is in its name; a ratio above 1 is glmx ahead (docs/bvh.md).",
    "",
  );
  for (const mesh of byRuntime[rts[0].key].meshes) {
    L.push(`### ${mesh.mesh}`, "");
    L.push(`| what | ${rts.map((r) => `${r.label}: glmx | three-mesh-bvh | ratio`).join(" | ")} |`);
    L.push(`| --- | ${rts.map(() => "---: | ---: | ---:").join(" | ")} |`);
    for (const row of mesh.rows) {
      const cells = rts.map((r) => {
        const x = byRuntime[r.key].meshes.find((m) => m.mesh === mesh.mesh)?.rows.find((y) => y.what === row.what);
        return x ? `${fmt(x.glmx, 2)} | ${fmt(x.three, 2)} | ${fmt(x.ratio, 2)}×` : "— | — | —";
      });
      L.push(`| ${row.what} | ${cells.join(" | ")} |`);
    }
    L.push("");
  }
  return L;
}

/** glmx/bvh on wasm SIMD (bench/bvh-wasm-suite.js): per mesh, three-mesh-bvh's time and glmx's, per runtime; then the instance boxes. */
function bvhWasmSection(results, byRuntime) {
  const L = [];
  const rts = runtimesOf(results, byRuntime);
  const first = byRuntime[rts[0].key];
  L.push(`## ${first.title}`, "");
  L.push(provenance(results, byRuntime), "");
  L.push(
    `bench/bvh-wasm-suite.js: \`bvh.placeMesh\` (arrays resident in wasm memory; "leafTriangles" also keeps the triangles in leaf order), three-mesh-bvh 0.9.17 with \`indirect: true\`, the variants in rotating order, ${first.rounds} rounds, medians; times per call (per ray for the rays), × = three-mesh-bvh's time over glmx's (docs/bvh-wasm.md).`,
    "",
  );
  const variants = [
    ["js", "glmx js"],
    ["wasm", "glmx wasm"],
    ["copied", "wasm, leafTriangles"],
  ];
  for (const mesh of first.meshes) {
    L.push(`### ${mesh.mesh} (${mesh.triangles.toLocaleString("en-US")} triangles)`, "");
    L.push(
      `| what | ${rts.map((r) => `${r.label}: three-mesh-bvh | ${variants.map(([, v]) => v).join(" | ")}`).join(" | ")} |`,
    );
    L.push(`| --- | ${rts.map(() => ["---:", ...variants.map(() => "---:")].join(" | ")).join(" | ")} |`);
    for (const row of mesh.rows) {
      const cells = rts.map((r) => {
        const x = byRuntime[r.key].meshes.find((m) => m.mesh === mesh.mesh)?.rows.find((y) => y.what === row.what);
        if (!x) return ["—", ...variants.map(() => "—")].join(" | ");
        const cell = (k) =>
          x[k] === undefined ? "—" : `${perCall(x[k])}${x.three === undefined ? "" : ` (${fmt(x.three / x[k], 2)}×)`}`;
        return [x.three === undefined ? "—" : perCall(x.three), ...variants.map(([k]) => cell(k))].join(" | ");
      });
      L.push(`| ${row.what} | ${cells.join(" | ")} |`);
    }
    L.push("");
  }
  L.push(
    "### Instance boxes (1M; 200k with --quick): `bvh.cullBoxes` against `batch.cullBoxes` (wasm, copying the boxes in)",
    "",
  );
  L.push(
    `| view | ${rts.map((r) => `${r.label}: visible | batch.cullBoxes | bvh js | bvh wasm (placeBoxes)`).join(" | ")} |`,
  );
  L.push(`| --- | ${rts.map(() => "---: | ---: | ---: | ---:").join(" | ")} |`);
  for (const row of first.boxes) {
    const cells = rts.map((r) => {
      const x = byRuntime[r.key].boxes.find((y) => y.what === row.what);
      return x
        ? `${x.visible.toLocaleString("en-US")} | ${perCall(x.batch)} | ${perCall(x.js)} (${fmt(x.batch / x.js, 2)}×) | ${perCall(x.wasm)} (${fmt(x.batch / x.wasm, 2)}×)`
        : "— | — | — | —";
    });
    L.push(`| ${row.what} | ${cells.join(" | ")} |`);
  }
  return L;
}

const SECTIONS = {
  calls: perCallSection,
  matrices: matricesSection,
  classes: classesSection,
  bvh: bvhSection,
  "bvh-wasm": bvhWasmSection,
  development: developmentSection,
};

/** The Markdown page. */
export function markdown(results) {
  const L = [];
  L.push("# Performance", "");
  L.push(
    "Generated by `npm run bench` (bench/run.mjs, then bench/chart.mjs) from bench/results.json — do not edit by hand; `node bench/chart.mjs` re-renders it from the stored results. The bench runs every suite in two runtimes, one after the other: the pinned Node 24 LTS (a child process per suite, from scripts/node-runtime.mjs) and the project's Chromium (@sparticuz/chromium, headless, a fresh browser per suite, the page served from localhost and cross-origin isolated, so that its clock steps by 5 µs). Each suite's code is the same bundle in both (bench/README.md).",
  );
  L.push("");
  L.push(
    `This run: \`${results.command}\`, started ${results.date.slice(0, 16).replace("T", " ")} UTC, ${results.seconds} s in all, on ${results.cpu}, a machine shared with other work (the load average is given with each table: a load above the 2 cores means the figures are noisier than their spread says). Runtimes: ${RUNTIMES.filter(
      (r) => results.runtimes[r],
    )
      .map((r) => {
        const rt = results.runtimes[r];
        return `${label(rt)}${rt.v8 ? ` (V8 ${rt.v8})` : ""}`;
      })
      .join("; ")}.`,
  );
  L.push("");
  L.push("![Speed relative to gl-matrix, on Node and in Chromium](performance.svg)");
  for (const [name, byRuntime] of Object.entries(results.suites))
    L.push("", ...(SECTIONS[name] ?? rowsSection)(results, byRuntime));
  L.push("");
  return `${L.join("\n")
    .replace(/\n{3,}/g, "\n\n")
    .trimEnd()}\n`;
}

/** Writes docs/performance.md and docs/performance.svg. */
export function renderDocs(results, root) {
  writeFileSync(join(root, "docs", "performance.md"), markdown(results));
  writeFileSync(join(root, "docs", "performance.svg"), svg(results));
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const root = join(dirname(fileURLToPath(import.meta.url)), "..");
  renderDocs(JSON.parse(readFileSync(join(root, "bench", "results.json"), "utf8")), root);
  console.log("wrote docs/performance.md, docs/performance.svg");
}
