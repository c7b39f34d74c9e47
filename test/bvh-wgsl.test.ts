/**
 * The GPU side of glmx/bvh in Node (src/bvh/wgsl.ts): WGSL_RAYCAST agrees with the tree layout of
 * src/bvh/layout.ts (the node struct, the child-word constants, the version), wgslBindings declares
 * what it reads, wgslArrays hands over the tree's and the mesh's own arrays (copies only to pad to
 * 4 bytes) and refuses a tree built for another mesh. The WGSL itself runs in
 * test/browser/bvh-webgpu.test.ts.
 */
import { readFileSync } from "node:fs";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { EMPTY, LEAF, MAX_ITEMS, MAX_LEAF_SIZE, NODE_WORDS } from "../src/bvh/layout.js";
import * as bvh from "../src/bvh.js";
import { torusKnot, uvSphere } from "./harness/meshes.js";

/** The fields of a WGSL struct, `name: type` without spaces, in order. */
function fields(source: string, name: string): string[] {
  const match = source.match(new RegExp(`struct ${name}\\s*\\{([^}]*)\\}`));
  if (!match) throw new Error(`no struct ${name}`);
  return match[1]!
    .split(",")
    .map((f) => f.replace(/\s+/g, ""))
    .filter((f) => f.length > 0);
}

/** The value of a WGSL `const NAME = …u;` of WGSL_RAYCAST. */
function constant(name: string): number {
  const match = bvh.WGSL_RAYCAST.match(new RegExp(`const ${name} = (0x[0-9a-f]+|\\d+)u;`));
  if (!match) throw new Error(`no const ${name}`);
  return Number(match[1]);
}

describe("WGSL_RAYCAST and the tree layout", () => {
  it("BvhNode is the layout's node struct: six vec4f of bounds and vec4u of child words, 112 bytes", () => {
    const layout = readFileSync(new URL("../src/bvh/layout.ts", import.meta.url), "utf8");
    const documented = fields(layout, "Node");
    expect(fields(bvh.WGSL_RAYCAST, "BvhNode")).toEqual(documented);
    expect(documented).toEqual([
      "minX:vec4f",
      "minY:vec4f",
      "minZ:vec4f",
      "maxX:vec4f",
      "maxY:vec4f",
      "maxZ:vec4f",
      "child:vec4u",
    ]);
    expect(documented.length * 16).toBe(4 * NODE_WORDS);
  });

  it("reads child words as the layout writes them, and names the layout's version", () => {
    expect(constant("BVH_LEAF")).toBe(LEAF);
    expect(constant("BVH_EMPTY")).toBe(EMPTY);
    expect(constant("BVH_NODE")).toBe(MAX_ITEMS - 1);
    // a leaf's count: 4 bits from bit 27
    expect(bvh.WGSL_RAYCAST).toContain("let count = (c >> 27u) & 15u;");
    expect(MAX_LEAF_SIZE).toBe(15);
    // the linear-scan flag is above every node index
    expect(constant("BVH_LINEAR")).toBeGreaterThanOrEqual(MAX_ITEMS);
    expect(constant("BVH_LINEAR") & LEAF).toBe(0);
    expect(bvh.WGSL_RAYCAST).toContain(`(layout version ${bvh.BVH_VERSION})`);
    expect(constant("BVH_STACK_SIZE")).toBe(bvh.WGSL_STACK_SIZE);
  });

  it("names what wgslBindings declares, and declares nothing itself", () => {
    for (const name of ["bvhNodes", "bvhItems", "bvhPositions", "bvhIndices"]) {
      expect(bvh.WGSL_RAYCAST).toContain(name);
      expect(bvh.wgslBindings()).toContain(name);
    }
    expect(bvh.WGSL_RAYCAST).not.toMatch(/@group|@binding/);
    for (const fn of ["bvhRaycast", "bvhRaycastAny", "bvhMakeRay", "bvhIntersect"])
      expect(bvh.WGSL_RAYCAST).toMatch(new RegExp(`\\bfn ${fn}\\(`));
  });
});

describe("wgslBindings", () => {
  it("declares the four read-only buffers at group g, bindings b … b + 3", () => {
    fc.assert(
      fc.property(fc.nat(1000), fc.nat(1000), (g, b) => {
        const text = bvh.wgslBindings(g, b);
        const lines = text.trim().split("\n");
        expect(lines).toEqual([
          `@group(${g}) @binding(${b}) var<storage, read> bvhNodes: array<BvhNode>;`,
          `@group(${g}) @binding(${b + 1}) var<storage, read> bvhItems: array<u32>;`,
          `@group(${g}) @binding(${b + 2}) var<storage, read> bvhPositions: array<f32>;`,
          `@group(${g}) @binding(${b + 3}) var<storage, read> bvhIndices: array<u32>;`,
        ]);
      }),
    );
    expect(bvh.wgslBindings()).toBe(bvh.wgslBindings(0, 0));
  });

  it("throws a RangeError for a group or binding that is not an integer ≥ 0", () => {
    fc.assert(
      fc.property(
        fc.oneof(fc.integer({ max: -1 }), fc.double({ noInteger: true }), fc.constantFrom(Number.NaN, Infinity)),
        (bad) => {
          expect(() => bvh.wgslBindings(bad, 0)).toThrow(RangeError);
          expect(() => bvh.wgslBindings(0, bad)).toThrow(RangeError);
        },
      ),
    );
  });
});

describe("wgslArrays", () => {
  const knot = torusKnot(20, 6);

  it("hands over the tree's and the mesh's own arrays, each a multiple of 4 bytes, with the index format", () => {
    const tree = bvh.buildMesh(knot.positions, knot.indices);
    const a = bvh.wgslArrays(tree, knot.positions, knot.indices);
    expect(a.nodes).toBe(tree.nodes);
    expect(a.items).toBe(tree.items);
    expect(a.positions).toBe(knot.positions);
    expect(a.indices).toBe(knot.indices);
    expect(a.indexFormat).toBe(32);
    const even = Uint16Array.from(knot.indices);
    expect(even.length % 2).toBe(0);
    const b = bvh.wgslArrays(bvh.buildMesh(knot.positions, even), knot.positions, even);
    expect(b.indices).toBe(even);
    expect(b.indexFormat).toBe(16);
  });

  it("pads Uint16 indices of odd length with one 0, and gives one 0 for a mesh without indices or a tree of nothing", () => {
    fc.assert(
      fc.property(fc.oneof(fc.constant(0), fc.integer({ min: 0, max: 40 })), fc.boolean(), (triangles, indexed) => {
        const sphere = uvSphere(8, 6);
        const indices = indexed ? Uint16Array.from(sphere.indices.subarray(0, 3 * triangles)) : undefined;
        const positions = indexed ? sphere.positions : sphere.positions.subarray(0, 9 * triangles);
        const tree = bvh.buildMesh(positions, indices);
        const a = bvh.wgslArrays(tree, positions, indices);
        for (const array of [a.nodes, a.items, a.positions, a.indices]) {
          expect(array.byteLength % 4).toBe(0);
          expect(array.byteLength).toBeGreaterThanOrEqual(4);
        }
        expect(a.indexFormat).toBe(indexed ? 16 : 0);
        if (indices?.length) expect(Array.from(a.indices.subarray(0, indices.length))).toEqual(Array.from(indices));
        if (indices && indices.length % 2 === 1) expect(a.indices[indices.length]).toBe(0);
        if (!indices?.length) expect(Array.from(a.indices)).toEqual([0]);
        expect(Array.from(a.items)).toEqual(triangles === 0 ? [0] : Array.from(tree.items));
      }),
    );
  });

  it("throws a TypeError for a tree built over other positions or indices, or for what is not a tree", () => {
    const tree = bvh.buildMesh(knot.positions, knot.indices);
    const sphere = uvSphere(8, 6);
    expect(() => bvh.wgslArrays(tree, sphere.positions, sphere.indices)).toThrow(TypeError);
    expect(() => bvh.wgslArrays(tree, knot.positions, knot.indices.subarray(3))).toThrow(TypeError);
    expect(() => bvh.wgslArrays(tree, knot.positions)).toThrow(TypeError);
    expect(() => bvh.wgslArrays({ ...tree, version: 2 }, knot.positions, knot.indices)).toThrow(TypeError);
    expect(() => bvh.wgslArrays(null as unknown as bvh.Tree, knot.positions, knot.indices)).toThrow(TypeError);
  });
});
