/**
 * test/types/classes-beta.ts, strict TypeScript written against gl-matrix 4 beta.2's
 * declarations, compiles against beta.2 (so it is valid beta.2 code) and against glmx/classes
 * (so switching compiles), with "gl-matrix" mapped to each by `paths`.
 */
import { spawnSync } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, describe, expect, it } from "vitest";

const repo = fileURLToPath(new URL("..", import.meta.url));
const tsc = createRequire(import.meta.url).resolve("typescript/bin/tsc");
const work = mkdtempSync(join(tmpdir(), "glmx-classes-types-"));
afterAll(() => rmSync(work, { recursive: true, force: true }));

function compile(name: string, target: string): string {
  const config = join(work, `${name}.json`);
  const compilerOptions = {
    strict: true,
    noEmit: true,
    target: "ES2020",
    module: "ESNext",
    moduleResolution: "Bundler",
    lib: ["ES2020", "DOM"],
    types: [],
    skipLibCheck: true,
    noUnusedLocals: true,
    paths: { "gl-matrix": [target] },
  };
  writeFileSync(config, JSON.stringify({ compilerOptions, files: [join(repo, "test/types/classes-beta.ts")] }));
  const r = spawnSync(process.execPath, [tsc, "-p", config], { encoding: "utf8" });
  return r.status === 0 ? "" : `${r.stdout}${r.stderr}`;
}

describe("beta.2-typed code", () => {
  it("compiles against gl-matrix 4 beta.2's declarations", () => {
    expect(compile("beta", join(repo, "node_modules/gl-matrix-4/dist/esm/index.d.ts"))).toBe("");
  });
  it("compiles against glmx/classes", () => {
    expect(compile("glmx", join(repo, "src/classes/index.ts"))).toBe("");
  });
});
