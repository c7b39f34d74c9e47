// The suites of `npm run bench`, in the order they run and appear in docs/performance.md. Each is
// a descriptor (bench/README.md): the module the harness bundles and runs in Node and in
// Chromium, its options from the command line, and how its results are summed up and printed.
import { suite as animation } from "./animation.mjs";
import { suite as bvh } from "./bvh.mjs";
import { suite as bvhWasm } from "./bvh-wasm.mjs";
import { suite as calls } from "./calls.mjs";
import { suite as classes } from "./classes.mjs";
import { suite as development } from "./development.mjs";
import { suite as matrices } from "./matrices.mjs";
import { suite as picking } from "./picking.mjs";

export const SUITES = [calls, matrices, classes, picking, bvh, bvhWasm, animation, development];
