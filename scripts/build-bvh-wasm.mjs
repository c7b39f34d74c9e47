// Compiles glmx/bvh's hand-written WebAssembly SIMD kernels (src/bvh/*.wat, module fields only,
// in the order of SOURCES) into one module whose memory is imported (env.memory), with
// scripts/build-wasm.mjs's moduleText and compileWat (wabt), and writes src/bvh/wasm.generated.ts,
// which embeds the bytes as base64. A module of its own, so that glmx/batch does not carry it.
//   node scripts/build-bvh-wasm.mjs          write the generated module
//   node scripts/build-bvh-wasm.mjs --check  exit 1 if it is out of date (drift check)
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { compileWat, moduleText } from "./build-wasm.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const dir = join(root, "src/bvh");
/** The kernel sources. */
const SOURCES = ["traverse.wat", "build.wat"];
const outPath = join(dir, "wasm.generated.ts");

/** The generated TypeScript module for the given wasm bytes. */
export function render(bytes) {
  return `// Generated from src/bvh/{${SOURCES.join(",")}} by scripts/build-bvh-wasm.mjs — edit the .wat, then run \`node scripts/build-bvh-wasm.mjs\`.

/** The glmx/bvh kernels (WebAssembly with SIMD, ${bytes.length} bytes), base64-encoded. */
export const BVH_WASM_BASE64 =
  "${Buffer.from(bytes).toString("base64")}";
`;
}

/** The generated module's text from the sources as they are now. */
export async function generated() {
  return render(await compileWat(moduleText(SOURCES.map((s) => readFileSync(join(dir, s), "utf8")))));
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
