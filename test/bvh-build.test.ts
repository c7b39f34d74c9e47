/**
 * bvh.buildMesh (src/bvh/mesh.ts, src/bvh/build.ts): the tree is laid out as src/bvh/layout.ts
 * says (checked by test/harness/bvh.ts, from the layout's text) on the test meshes, both
 * strategies and every leaf size; the inputs are not changed; bad input gives the documented
 * tree; a tree survives structuredClone; the wasm build (src/bvh/build.wat) gives the JavaScript
 * build's tree, bit for bit.
 */
import { afterEach, describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import { allocateItemBounds, DEFAULT_LEAF_SIZE } from "../src/bvh/build.js";
import * as bvh from "../src/bvh.js";
import { checkTree, triangleBox } from "./harness/bvh.js";
import { scanned, torusKnot, uvSphere, withDegenerates } from "./harness/meshes.js";
import { seeded } from "./harness/seeded.js";

const MESHES = [torusKnot(), uvSphere(), scanned(), withDegenerates()];

afterEach(() => batch.setBackend("auto"));

/** A tree's words (nodes as integers, so that −0, +0 and NaN bits count) and items. */
const bits = (t: bvh.Tree) => [
  Array.from(new Uint32Array(t.nodes.buffer, t.nodes.byteOffset, t.nodes.length)),
  Array.from(t.items),
];

describe("buildMesh", () => {
  it.each(MESHES)("$name: the layout holds, for both strategies and leaf sizes 1, 4, the default and 15", (mesh) => {
    const pos = mesh.positions.slice();
    const idx = mesh.indices.slice();
    for (const strategy of ["sah", "center"] as const) {
      for (const leafSize of [1, 4, undefined, 15]) {
        const tree = bvh.buildMesh(mesh.positions, mesh.indices, { strategy, leafSize });
        expect(tree.format).toBe("glmx-bvh");
        expect(tree.version).toBe(bvh.BVH_VERSION);
        expect(tree.kind).toBe("triangles");
        expect(tree.itemCount).toBe(mesh.indices.length / 3);
        expect(tree.vertexCount).toBe(mesh.positions.length / 3);
        const stats = checkTree(tree, triangleBox(mesh.positions, mesh.indices), leafSize ?? DEFAULT_LEAF_SIZE);
        expect(stats.depth).toBeLessThan(40);
      }
    }
    // inputs left alone
    expect(mesh.positions).toEqual(pos);
    expect(mesh.indices).toEqual(idx);
  });

  it("without indices every three vertices are a triangle; Uint16 indices give the same tree as Uint32", () => {
    const mesh = uvSphere(16, 8);
    const flat = new Float32Array(mesh.indices.length * 3);
    for (let i = 0; i < mesh.indices.length; i++)
      flat.set(mesh.positions.subarray(3 * mesh.indices[i]!, 3 * mesh.indices[i]! + 3), 3 * i);
    const tree = bvh.buildMesh(flat);
    expect(tree.itemCount).toBe(mesh.indices.length / 3);
    checkTree(tree, triangleBox(flat, undefined), DEFAULT_LEAF_SIZE);
    const t32 = bvh.buildMesh(mesh.positions, mesh.indices);
    const t16 = bvh.buildMesh(mesh.positions, Uint16Array.from(mesh.indices));
    expect(t16.nodes).toEqual(t32.nodes);
    expect(t16.items).toEqual(t32.items);
  });

  it("is deterministic: the same input gives the same tree", () => {
    const m = scanned();
    const a = bvh.buildMesh(m.positions, m.indices);
    const b = bvh.buildMesh(m.positions, m.indices);
    expect(new Uint32Array(a.nodes.buffer)).toEqual(new Uint32Array(b.nodes.buffer));
    expect(a.items).toEqual(b.items);
  });

  it("survives structuredClone (links still a view of nodes' bytes) and postMessage's transfer", async () => {
    const m = torusKnot(40, 8);
    const tree = bvh.buildMesh(m.positions, m.indices);
    const copy = structuredClone(tree);
    expect(copy.links.buffer).toBe(copy.nodes.buffer);
    expect(new Uint32Array(copy.nodes.buffer)).toEqual(new Uint32Array(tree.nodes.buffer));
    checkTree(copy, triangleBox(m.positions, m.indices), DEFAULT_LEAF_SIZE);
    const { port1, port2 } = new MessageChannel();
    const received = new Promise<bvh.Tree>((resolve) => {
      port2.onmessage = (e) => resolve(e.data as bvh.Tree);
    });
    const sent = structuredClone(tree);
    port1.postMessage(sent, [sent.nodes.buffer, sent.items.buffer]);
    const got = await received;
    port1.close();
    port2.close();
    expect(sent.nodes.length).toBe(0); // transferred: detached here
    expect(got.links.buffer).toBe(got.nodes.buffer);
    checkTree(got, triangleBox(m.positions, m.indices), DEFAULT_LEAF_SIZE);
  });

  describe("the wasm build", () => {
    /** Builds with the JavaScript and the wasm path; expects the same bits. */
    const same = (build: () => bvh.Tree) => {
      batch.setBackend("js");
      const js = build();
      batch.setBackend("wasm");
      expect(allocateItemBounds(1).wasm).not.toBeNull(); // the wasm path is taken
      const wasm = build();
      expect(bits(wasm)).toEqual(bits(js));
    };
    it.each(MESHES)(
      "$name: the JavaScript build's tree, bit for bit, for both strategies, every leaf size and index type",
      (mesh) => {
        for (const leafSize of [1, 2, 4, 9, 15]) {
          same(() => bvh.buildMesh(mesh.positions, mesh.indices, { leafSize }));
          same(() => bvh.buildMesh(mesh.positions, mesh.indices, { leafSize, strategy: "center" }));
          same(() => bvh.buildMesh(mesh.positions, Uint16Array.from(mesh.indices), { leafSize }));
        }
        const flat = new Float32Array(mesh.indices.length * 3);
        for (let i = 0; i < mesh.indices.length; i++)
          flat.set(mesh.positions.subarray(3 * mesh.indices[i]!, 3 * mesh.indices[i]! + 3), 3 * i);
        same(() => bvh.buildMesh(flat));
      },
    );
    it("special coordinates (±0 mixed, ±∞, NaN, subnormals, 1e±30), indices past the end, one point, boxes: the same bits", () => {
      const rnd = seeded(25);
      const special = [
        0,
        -0,
        1,
        -1,
        0.5,
        Number.POSITIVE_INFINITY,
        Number.NEGATIVE_INFINITY,
        Number.NaN,
        1e-40,
        -1e-40,
        1e30,
        -1e30,
        1e-30,
      ];
      for (const mix of [0.02, 0.3, 1]) {
        const nv = 3000;
        const pos = Float32Array.from({ length: 3 * nv }, () =>
          rnd() < mix ? special[Math.floor(rnd() * special.length)]! : Math.round((rnd() - 0.5) * 8) / 4,
        );
        const idx = Uint32Array.from({ length: 3 * 4000 }, () => (rnd() < 0.01 ? nv + 5 : Math.floor(rnd() * nv)));
        for (const leafSize of [1, 4, 9]) {
          same(() => bvh.buildMesh(pos, idx, { leafSize }));
          same(() => bvh.buildMesh(pos, idx, { leafSize, strategy: "center" }));
        }
        const boxes = pos.slice(0, 6 * Math.floor(pos.length / 6));
        same(() => bvh.buildBoxes(boxes));
      }
      const point = new Float32Array([1, 2, 3, -0, 2, 3]);
      const idx = Uint32Array.from({ length: 3 * 2000 }, () => Math.floor(rnd() * 2));
      same(() => bvh.buildMesh(point, idx, { leafSize: 3 }));
      same(() => bvh.buildMesh(new Float32Array(0)));
      same(() => bvh.buildMesh(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])));
    });
  });

  describe("bad input", () => {
    it("no triangles: one node of four empty slots", () => {
      for (const tree of [
        bvh.buildMesh(new Float32Array(0)),
        bvh.buildMesh(new Float32Array(9), new Uint32Array(0)),
        bvh.buildMesh(new Float32Array(8)),
      ]) {
        expect(tree.itemCount).toBe(0);
        expect(tree.nodes.length).toBe(28);
        expect(Array.from(tree.links.subarray(24, 28))).toEqual([0x80000000, 0x80000000, 0x80000000, 0x80000000]);
        checkTree(tree, () => [], 8);
      }
    });
    it("one triangle: a root with one leaf; a partial last triple of indices is ignored", () => {
      const tree = bvh.buildMesh(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), new Uint32Array([0, 1, 2, 0]));
      expect(tree.itemCount).toBe(1);
      expect(tree.nodes.length).toBe(28);
      expect(tree.links[24]).toBe((0x80000000 | (1 << 27)) >>> 0);
      expect(Array.from(tree.nodes.subarray(0, 24)).filter((_, i) => i % 4 === 0)).toEqual([0, 0, 0, 1, 1, 0]);
    });
    it("an index past the end and NaN coordinates: kept under an empty box", () => {
      const m = uvSphere(12, 6);
      const pos = m.positions.slice();
      const idx = m.indices.slice();
      idx[4] = 100000;
      pos[3 * idx[9]! + 1] = Number.NaN;
      const tree = bvh.buildMesh(pos, idx);
      checkTree(tree, triangleBox(pos, idx), DEFAULT_LEAF_SIZE);
    });
    it("all triangles in one point, and all of them invalid: split at the median, leaves ≤ leafSize", () => {
      const rnd = seeded(1);
      const n = 1000;
      const idx = Uint32Array.from({ length: 3 * n }, () => Math.floor(rnd() * 4));
      const point = new Float32Array([1, 2, 3, 1, 2, 3, 1, 2, 3, 1, 2, 3]);
      const stats = checkTree(bvh.buildMesh(point, idx, { leafSize: 3 }), triangleBox(point, idx), 3);
      expect(stats.depth).toBeLessThan(12);
      const nan = new Float32Array(12).fill(Number.NaN);
      checkTree(bvh.buildMesh(nan, idx), triangleBox(nan, idx), DEFAULT_LEAF_SIZE);
      const past = Uint32Array.from(idx, (i) => i + 4);
      checkTree(bvh.buildMesh(point, past), triangleBox(point, past), DEFAULT_LEAF_SIZE);
    });
    it("infinite and huge coordinates give a tree that holds them", () => {
      const pos = new Float32Array([
        0,
        0,
        0,
        Infinity,
        0,
        0,
        0,
        1,
        0,
        -3e38,
        3e38,
        1,
        1e-45,
        -1e-45,
        0,
        5,
        5,
        -Infinity,
      ]);
      const idx = new Uint32Array([0, 1, 2, 3, 4, 5, 0, 2, 4, 1, 3, 5]);
      checkTree(bvh.buildMesh(pos, idx, { leafSize: 1 }), triangleBox(pos, idx), 1);
    });
    it("leafSize outside 1 … 15 and an unknown strategy throw RangeError", () => {
      const p = new Float32Array(9);
      for (const leafSize of [0, 16, Number.NaN, -1])
        expect(() => bvh.buildMesh(p, undefined, { leafSize })).toThrow(RangeError);
      expect(() => bvh.buildMesh(p, undefined, { strategy: "sweep" as "sah" })).toThrow(RangeError);
      expect(bvh.buildMesh(p, undefined, { leafSize: 2.5 }).itemCount).toBe(1);
    });
  });
});
