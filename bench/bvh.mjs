// glmx/bvh against three-mesh-bvh 0.9.17 on the JavaScript path (bench/bvh-suite.js has the
// measured part): builds and their SAH cost, bytes per triangle, rays, refit and closest points
// on a 100k TorusKnot, a scanned-looking mesh and a 1M TorusKnot, and 1M instance boxes.
//   node bench/bvh.mjs [--quick] [--only=<mesh regex>] [--write]   (npm run bench -- --suite=bvh)
import { fileURLToPath } from "node:url";

export const suite = {
  name: "bvh",
  title: "glmx/bvh against three-mesh-bvh 0.9.17, JavaScript path",
  entry: "bench/bvh-suite.js",
  run: "run",
  options: ({ quick, only }) => ({ quick, ...(only ? { only } : {}) }),
  summarize: ([meshes]) => ({ meshes }),
};

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  // not awaited: bench/suites.mjs imports this module, whose evaluation must end first
  import("./harness/controller.mjs").then(({ main }) => main(["--suite=bvh", ...process.argv.slice(2)]));
}
