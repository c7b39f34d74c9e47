/**
 * The generated type fixtures of issue 16 (test/types/*.generated.ts, compiled by
 * test/package.test.ts) are what scripts/gen-type-tests.mjs makes from the current
 * declarations of glmx and gl-matrix.
 */
import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import { expect, it } from "vitest";

const repo = fileURLToPath(new URL("..", import.meta.url));

it("test/types/*.generated.ts are current (node scripts/gen-type-tests.mjs --check)", () => {
  const r = spawnSync(process.execPath, ["scripts/gen-type-tests.mjs", "--check"], { cwd: repo, encoding: "utf8" });
  expect(r.status, `${r.stdout}${r.stderr}`).toBe(0);
});
