/**
 * The import graph of src/ has no cycle (issue 22): every module's imports and re-exports,
 * type-only ones included (test/harness/import-graph.ts). The cycle finder is tested first on
 * graphs made for it, so that "no cycle" cannot come from a finder that finds none.
 */
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { findCycle, type ImportGraph, importGraph, specifiers } from "./harness/import-graph.js";
import { repo } from "./pack.js";

const graphOf = (edges: Record<string, string[]>): ImportGraph => new Map(Object.entries(edges));

describe("the cycle finder", () => {
  it("finds none in a graph without one (a diamond, a chain, a lone node)", () => {
    expect(findCycle(graphOf({ a: ["b", "c"], b: ["d"], c: ["d"], d: [], e: [] }))).toBeUndefined();
    expect(findCycle(graphOf({}))).toBeUndefined();
  });

  it("finds a module that imports itself", () => {
    expect(findCycle(graphOf({ a: ["a"] }))).toEqual(["a", "a"]);
  });

  it("finds two modules that import each other (as mat3 ↔ wgsl did)", () => {
    expect(
      findCycle(graphOf({ "mat3.ts": ["common.ts", "extensions/wgsl.ts"], "extensions/wgsl.ts": ["mat3.ts"] })),
    ).toEqual(["mat3.ts", "extensions/wgsl.ts", "mat3.ts"]);
  });

  it("finds a long cycle behind acyclic parts, reported from where it closes", () => {
    const g = graphOf({ a: ["b", "x"], x: [], b: ["c"], c: ["d"], d: ["e"], e: ["c"] });
    expect(findCycle(g)).toEqual(["c", "d", "e", "c"]);
  });

  it("reads every kind of import and re-export as an edge", () => {
    const text = [
      'import { a } from "./a.js";',
      'import type { B } from "./b.js";',
      'import * as c from "./c.js";',
      'import "./d.js";',
      'export * from "./e.js";',
      'export { f } from "./f.js";',
      'export type { G } from "./g.js";',
      'export * as h from "./h.js";',
      'import i = require("./i.js");',
      'const j = () => import("./j.js");',
      'type K = import("./k.js").K;',
      'export const notAnImport = "./l.js";',
    ].join("\n");
    expect(specifiers("x.ts", text)).toEqual([
      "./a.js",
      "./b.js",
      "./c.js",
      "./d.js",
      "./e.js",
      "./f.js",
      "./g.js",
      "./h.js",
      "./i.js",
      "./j.js",
      "./k.js",
    ]);
  });
});

describe("src/", () => {
  const graph = importGraph(repo, join(repo, "src"));
  const edges = [...graph.values()].reduce((n, to) => n + to.length, 0);

  it("has an import graph without a cycle", () => {
    console.log(`src/ import graph: ${graph.size} modules, ${edges} edges`);
    expect(graph.size).toBeGreaterThan(40);
    // The re-exports are read: mat3 re-exports its kernel and its extensions.
    expect(graph.get("src/mat3.ts")).toEqual(
      expect.arrayContaining(["src/normal-matrix.ts", "src/extensions/wgsl.ts"]),
    );
    expect(graph.get("src/batch.ts")).toContain("src/extensions/wgsl-batch.ts");
    expect(findCycle(graph)).toBeUndefined();
  });

  it("has its extensions import kernels from where they are defined, not from a namespace that re-exports them", () => {
    expect(graph.get("src/extensions/wgsl.ts")).not.toContain("src/mat3.ts");
    expect(graph.get("src/extensions/wgsl-batch.ts")).not.toContain("src/batch.ts");
  });
});
