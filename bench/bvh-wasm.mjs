// glmx/bvh on wasm SIMD (bvh.placeMesh / placeBoxes) against three-mesh-bvh 0.9.17 and glmx's
// JavaScript path (bench/bvh-wasm-suite.js has the measured part): rays, closest points and
// refit on a 100k and a 1M TorusKnot and a 1M scanned field, the floors, and 1M instance boxes.
//   node bench/bvh-wasm.mjs [--quick] [--write]   (npm run bench -- --suite=bvh-wasm)
import { fileURLToPath } from "node:url";

export const suite = {
  name: "bvh-wasm",
  title: "glmx/bvh on wasm SIMD against three-mesh-bvh 0.9.17",
  entry: "bench/bvh-wasm-suite.js",
  run: "runBvhWasm",
  options: ({ quick }) => ({ quick }),
  summarize: ([r]) => ({ meshes: r.meshes, boxes: r.boxes.rows, rounds: r.rounds }),
};

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  // not awaited: bench/suites.mjs imports this module, whose evaluation must end first
  import("./harness/controller.mjs").then(({ main }) => main(["--suite=bvh-wasm", ...process.argv.slice(2)]));
}
