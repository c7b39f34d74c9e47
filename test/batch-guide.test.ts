/**
 * The instancing and scene-graph example of docs/getting-started.md runs and computes
 * what it says (test/package.test.ts type-checks the other batch example).
 */
import { readFileSync } from "node:fs";
import * as gl from "gl-matrix";
import { expect, it, vi } from "vitest";
import * as glmx from "../src/index.js";

it("the 'Instances and scene graphs' example runs, and its world matrices are the gl-matrix loop's", () => {
  const doc = readFileSync(new URL("../docs/getting-started.md", import.meta.url), "utf8");
  const section = doc.slice(doc.indexOf("## Instances and scene graphs"));
  const code = section.slice(section.indexOf("```ts\n") + 6, section.indexOf("```\n", section.indexOf("```ts\n")));
  expect(code).toContain("batch.worldMatricesFromTRS");
  const body = code.replace(/^import .*\n/m, "").replace(/console\.log\(/g, "log(");
  const log = vi.fn();
  // the example is plain JavaScript (no type annotations), so it runs as written; g is returned
  const run = new Function("batch", "mat4", "log", `${body}\nreturn { g, count, singular };`);
  glmx.batch.setBackend("js");
  try {
    const { g, count, singular } = run(glmx.batch, glmx.mat4, log);
    expect(log).toHaveBeenCalledWith(`${count} singular`);
    expect(count).toBe(singular.reduce((a: number, b: number) => a + b, 0));
    // world matrices as the gl-matrix loop gives them
    const n = g.parents.length;
    const local = new Float32Array(16);
    const world = new Float32Array(16 * n);
    for (let i = 0; i < n; i++) {
      gl.mat4.fromRotationTranslationScale(
        local,
        g.rotations.subarray(4 * i, 4 * i + 4),
        g.translations.subarray(3 * i, 3 * i + 3),
        g.scales.subarray(3 * i, 3 * i + 3),
      );
      const p = g.parents[i];
      const w = world.subarray(16 * i, 16 * i + 16);
      if (p < 0) gl.mat4.copy(w, local);
      else gl.mat4.multiply(w, world.subarray(16 * p, 16 * p + 16), local);
    }
    expect(Array.from(g.world)).toEqual(Array.from(world));
  } finally {
    glmx.batch.setBackend("auto");
  }
});
