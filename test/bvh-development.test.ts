/**
 * The development build's checks of glmx/bvh (src/development/domain/bvh.ts): each bad input of
 * issue 25 whose production answer is meaningless throws a TypeError naming the function and
 * the argument (a tree used with other positions, indices or boxes, or of the other kind, a
 * value that is not a tree, NaN positions or boxes, an index past the end, a zero ray
 * direction, NaN tMax or maxDistance, short planes); meaningful degenerate input (an empty mesh,
 * one triangle, zero-area triangles, all triangles in one point) passes, and valid calls give
 * production's results.
 */
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { describe, expect, it } from "vitest";
import * as prod from "../src/bvh.js";
import { domainChecks } from "../src/development/domain/bvh.js";

const dist = join(import.meta.dirname, "..", "dist", "esm");
const dev = (await import(pathToFileURL(join(dist, "development", "bvh.js")).href)) as typeof prod;

const check = (name: string, ...args: unknown[]) => domainChecks[name]!(args);

const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
const indices = new Uint32Array([0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3]);
const boxes = new Float32Array([0, 0, 0, 1, 1, 1, 3, 0, 0, 1, 1, 1]);
const planes = new Float64Array([1, 0, 0, 4, -1, 0, 0, 4, 0, 1, 0, 4, 0, -1, 0, 4, 0, 0, 1, 4, 0, 0, -1, 4]);

describe("bvh domain checks", () => {
  it("keys are bvh's exports", () => {
    for (const key of Object.keys(domainChecks))
      expect(typeof (prod as Record<string, unknown>)[key.slice(4)], key).toBe("function");
  });
  it("a tree built for other positions or indices, of the other kind, or not a tree", () => {
    const tree = prod.buildMesh(positions, indices);
    const out = new Float64Array(4);
    expect(check("bvh.raycast", out, [0, 0, 2], [0, 0, -1], tree, positions.subarray(3), indices)).toMatch(
      /positions has 3 vertices, the tree was built over 4/,
    );
    expect(check("bvh.raycast", out, [0, 0, 2], [0, 0, -1], tree, positions, indices.subarray(3))).toMatch(
      /indices holds 3 triangles, the tree was built over 4/,
    );
    expect(check("bvh.raycast", out, [0, 0, 2], [0, 0, -1], tree, positions)).toMatch(/indices is missing/);
    expect(check("bvh.closestPoint", out, [0, 0, 2], prod.buildBoxes(boxes), positions, indices)).toMatch(
      /tree of boxes/,
    );
    expect(check("bvh.cullBoxes", new Uint8Array(2), tree, boxes, planes)).toMatch(/tree of triangles/);
    expect(check("bvh.refit", {}, positions, indices)).toMatch(/not a tree of glmx\/bvh/);
    expect(check("bvh.raycastAny", [0, 0, 2], [0, 0, -1], { ...tree, version: 2 }, positions, indices)).toMatch(
      /version 2/,
    );
    expect(check("bvh.raycastBoxes", out, [0, 0, 9], [0, 0, -1], prod.buildBoxes(boxes), boxes.subarray(6))).toMatch(
      /boxes holds 1 boxes, the tree was built over 2/,
    );
    // the same tree through structuredClone is still a tree
    expect(check("bvh.raycast", out, [0, 0, 2], [0, 0, -1], structuredClone(tree), positions, indices)).toBeUndefined();
  });
  it("NaN positions, indices past the end, NaN boxes; a zero direction; NaN tMax or maxDistance; short planes", () => {
    const nan = positions.slice();
    nan[4] = Number.NaN;
    expect(check("bvh.buildMesh", nan, indices)).toMatch(/positions\[4\] \(vertex 1\) is NaN/);
    expect(check("bvh.buildMesh", positions, new Uint32Array([0, 1, 9]))).toMatch(
      /indices\[2\] = 9 is past the positions' end \(4 vertices\)/,
    );
    const tree = prod.buildMesh(positions, indices);
    expect(check("bvh.refit", tree, nan, indices)).toMatch(/is NaN/);
    const nb = boxes.slice();
    nb[7] = Number.NaN;
    expect(check("bvh.buildBoxes", nb)).toMatch(/boxes\[7\] \(box 1\) is NaN/);
    expect(check("bvh.raycast", new Float64Array(4), [0, 0, 2], [0, 0, 0], tree, positions, indices)).toMatch(
      /zero vector/,
    );
    expect(check("bvh.raycastAny", [0, 0, 2], [0, 0, -1], tree, positions, indices, Number.NaN)).toMatch(/tMax is NaN/);
    expect(check("bvh.closestPoint", new Float64Array(4), [0, 0, 2], tree, positions, indices, Number.NaN)).toMatch(
      /maxDistance is NaN/,
    );
    expect(check("bvh.cullBoxes", new Uint8Array(2), prod.buildBoxes(boxes), boxes, planes.subarray(4))).toMatch(
      /planes has 20 elements/,
    );
  });
  it("meaningful degenerate input passes: an empty mesh, one triangle, zero-area triangles, all in one point; a zero direction for boxes", () => {
    expect(check("bvh.buildMesh", new Float32Array(0))).toBeUndefined();
    expect(check("bvh.buildMesh", positions, new Uint32Array([0, 1, 2]))).toBeUndefined();
    expect(check("bvh.buildMesh", positions, new Uint32Array([0, 0, 1, 2, 2, 2]))).toBeUndefined();
    const point = new Float32Array(12).fill(1);
    const tree = prod.buildMesh(point, indices);
    expect(check("bvh.raycast", new Float64Array(4), [0, 0, 2], [0, 0, -1], tree, point, indices)).toBeUndefined();
    expect(
      check("bvh.raycastBoxes", new Float64Array(4), [0.5, 0.5, 0.5], [0, 0, 0], prod.buildBoxes(boxes), boxes),
    ).toBeUndefined();
  });
});

describe("bvh through the development build", () => {
  it("throws a TypeError naming the function and the argument", () => {
    const tree = dev.buildMesh(positions, indices);
    expect(() => dev.raycast(new Float64Array(4), [0, 0, 2], [0, 0, -1], tree, positions.subarray(3), indices)).toThrow(
      /^glmx: bvh\.raycast\(outHit, origin, direction, tree, positions, indices, tMax\): positions has 3 vertices/,
    );
    expect(() => dev.cullBoxes(new Uint8Array(2), tree, boxes, planes)).toThrow(
      /bvh\.cullBoxes\(.*\): tree is a tree of triangles/,
    );
  });
  it("gives production's results for valid calls", () => {
    const tree = prod.buildMesh(positions, indices);
    const a = new Float64Array(4);
    const b = new Float64Array(4);
    expect(dev.raycast(a, [0.2, 0.2, 2], [0, 0, -1], tree, positions, indices)).toBe(
      prod.raycast(b, [0.2, 0.2, 2], [0, 0, -1], tree, positions, indices),
    );
    expect(a).toEqual(b);
    expect(dev.closestPoint(a, [1, 1, 1], tree, positions, indices)).toBe(
      prod.closestPoint(b, [1, 1, 1], tree, positions, indices),
    );
    expect(a).toEqual(b);
    const bt = prod.buildBoxes(boxes);
    const v1 = new Uint8Array(2);
    const v2 = new Uint8Array(2);
    expect(dev.cullBoxes(v1, bt, boxes, planes)).toBe(prod.cullBoxes(v2, bt, boxes, planes));
    expect(v1).toEqual(v2);
    expect(dev.buildMesh(positions, indices).nodes).toEqual(tree.nodes);
  });
});
