// Compiles glmx/bvh's hand-written WebAssembly SIMD kernels (src/bvh/*.wat, module fields only,
// in the order of SOURCES) into modules whose memory is imported (env.memory), with
// scripts/build-wasm.mjs's kernelBuilds (wabt): the SIMD build (relaxed instructions rewritten
// unfused) and the relaxed build (the sources that use relaxed SIMD, as written, instantiated
// beside the SIMD build on the same memory where usesRelaxedSimd: src/bvh/wasm.ts). Writes
// src/bvh/wasm.generated.ts, which embeds the bytes as base64. Modules of their own, so that
// glmx/batch does not carry them.
//   node scripts/build-bvh-wasm.mjs          write the generated module
//   node scripts/build-bvh-wasm.mjs --check  exit 1 if it is out of date (drift check)
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { kernelBuilds, usesRelaxed } from "./build-wasm.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const dir = join(root, "src/bvh");
/** The kernel sources. */
const SOURCES = ["traverse.wat"];
const outPath = join(dir, "wasm.generated.ts");

/** The generated TypeScript module for the two builds (`relaxed` from `relaxedSources`, or null). */
export function render({ simd, relaxed }, relaxedSources) {
  const b64 = (bytes) => Buffer.from(bytes).toString("base64");
  return `// Generated from src/bvh/{${SOURCES.join(",")}} by scripts/build-bvh-wasm.mjs — edit the .wat, then run \`node scripts/build-bvh-wasm.mjs\`.

/** The glmx/bvh kernels (WebAssembly with SIMD, ${simd.length} bytes), base64-encoded. */
export const BVH_WASM_BASE64 =
  "${b64(simd)}";

/** The kernels of ${relaxedSources.join(", ") || "none"} as written, with relaxed SIMD (${relaxed?.length ?? 0} bytes), base64-encoded, or null. */
export const BVH_RELAXED_WASM_BASE64: string | null =
  ${relaxed === null ? "null" : `"${b64(relaxed)}"`};
`;
}

/** The generated module's text from the sources as they are now. */
export async function generated() {
  const texts = SOURCES.map((s) => readFileSync(join(dir, s), "utf8"));
  return render(
    await kernelBuilds(texts),
    SOURCES.filter((_, i) => usesRelaxed(texts[i])),
  );
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const out = await generated();
  if (process.argv.includes("--check")) {
    let current = "";
    try {
      current = readFileSync(outPath, "utf8");
    } catch {}
    if (current !== out) {
      console.error("src/bvh/wasm.generated.ts is out of date: run node scripts/build-bvh-wasm.mjs");
      process.exit(1);
    }
    console.log("src/bvh/wasm.generated.ts is up to date");
  } else {
    writeFileSync(outPath, out);
    console.log(`wrote ${outPath}`);
  }
}
