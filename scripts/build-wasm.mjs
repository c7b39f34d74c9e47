// Joins the hand-written WebAssembly SIMD kernels of src/batch/ (*.wat, module fields
// only, in the order of SOURCES) into one module whose memory is imported (env.memory),
// compiles it with wabt and writes src/batch/wasm.generated.ts, which embeds the bytes
// as base64.
//   node scripts/build-wasm.mjs          write the generated module
//   node scripts/build-wasm.mjs --check  exit 1 if it is out of date (drift check)
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import wabt from "wabt";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const dir = join(root, "src/batch");
/** The kernel sources, by kind. */
const SOURCES = [
  "vectors.wat",
  "matrices.wat",
  "inverse.wat",
  "skinning.wat",
  "culling.wat",
  "raycast.wat",
  "animation.wat",
];
const outPath = join(dir, "wasm.generated.ts");

/** The module text: the memory import, then every source's fields. */
export function moduleText(sources) {
  return `(module\n  (import "env" "memory" (memory 1))\n${sources.join("\n")})\n`;
}

/** Compiles the .wat text to wasm bytes. */
export async function compileWat(text) {
  const w = await wabt();
  const mod = w.parseWat("batch.wat", text, { simd: true });
  try {
    mod.validate();
    return mod.toBinary({}).buffer;
  } finally {
    mod.destroy();
  }
}

/** The generated TypeScript module for the given wasm bytes. */
export function render(bytes) {
  const b64 = Buffer.from(bytes).toString("base64");
  return `// Generated from src/batch/{${SOURCES.join(",")}} by scripts/build-wasm.mjs — edit the .wat, then run \`node scripts/build-wasm.mjs\`.

/** The batch kernels (WebAssembly with SIMD, ${bytes.length} bytes), base64-encoded. */
export const BATCH_WASM_BASE64 =
  "${b64}";
`;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const text = moduleText(SOURCES.map((s) => readFileSync(join(dir, s), "utf8")));
  const out = render(await compileWat(text));
  if (process.argv.includes("--check")) {
    let current = "";
    try {
      current = readFileSync(outPath, "utf8");
    } catch {}
    if (current !== out) {
      console.error("src/batch/wasm.generated.ts is out of date: run node scripts/build-wasm.mjs");
      process.exit(1);
    }
    console.log("src/batch/wasm.generated.ts is up to date");
  } else {
    writeFileSync(outPath, out);
    console.log(`wrote ${outPath}`);
  }
}
