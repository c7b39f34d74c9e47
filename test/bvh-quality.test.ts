/**
 * The tree's quality and size against three-mesh-bvh 0.9.17's, by one formula: the SAH cost of
 * the binary tree buildMesh collapses to 4-wide (build.ts's binarySahCost) against that of
 * `new MeshBVH(geometry, { strategy: SAH })`, with their constants (traversal 1, triangle 1.25,
 * half areas over the root's); the bytes per triangle of the tree (nodes and items) against
 * theirs with `indirect: true` (their node buffers and indirect buffer) and default options.
 * Below 65,536 triangles their indirect buffer is 16-bit where our items stay 32-bit (one layout
 * for JavaScript, wasm and WGSL): there the items are compared at the same width, 4 bytes.
 */
import { BufferGeometry, Float32BufferAttribute, TorusKnotGeometry } from "three";
import { MeshBVH, SAH } from "three-mesh-bvh";
import { describe, expect, it } from "vitest";
import { binarySahCost } from "../src/bvh/build.js";
import { triangleBounds } from "../src/bvh/mesh.js";
import * as bvh from "../src/bvh.js";
import { scanned, type TestMesh, torusKnot, uvSphere, withDegenerates } from "./harness/meshes.js";

type Their = { _roots: ArrayBuffer[]; _indirectBuffer: Uint16Array | Uint32Array | null };

function theirCost(tree: Their): number {
  const buf = tree._roots[0]!;
  const f = new Float32Array(buf);
  const u16 = new Uint16Array(buf);
  const area = (o: number) => {
    const dx = f[o + 3]! - f[o]!;
    const dy = f[o + 4]! - f[o + 1]!;
    const dz = f[o + 5]! - f[o + 2]!;
    return dx * dy + dy * dz + dz * dx;
  };
  const root = area(0);
  let cost = 0;
  for (let i = 0; i < buf.byteLength / 32; i++) {
    const a = area(8 * i) / root;
    cost += u16[16 * i + 15] === 0xffff ? 1.25 * u16[16 * i + 14]! * a : a;
  }
  return cost;
}

function geometryOf(m: TestMesh): BufferGeometry {
  const g = new BufferGeometry();
  g.setAttribute("position", new Float32BufferAttribute(m.positions.slice(), 3));
  g.setIndex(Array.from(m.indices));
  return g;
}

const big = (): TestMesh => {
  const g = new TorusKnotGeometry(1, 0.3, 600, 60);
  return {
    name: "torus knot 600×60",
    positions: new Float32Array(g.getAttribute("position").array),
    indices: new Uint32Array(g.index!.array),
  };
};

describe.each([torusKnot(), uvSphere(), scanned(), withDegenerates(), big()])("$name", (mesh) => {
  it("SAH cost no worse than three-mesh-bvh's SAH tree; bytes per triangle no more than theirs with indirect (items at 4 bytes)", () => {
    const ours = binarySahCost(triangleBounds(mesh.positions, mesh.indices), undefined, 1, 1.25);
    const theirs = theirCost(new MeshBVH(geometryOf(mesh), { strategy: SAH, indirect: true }) as unknown as Their);
    expect(ours).toBeLessThanOrEqual(theirs);
    const tree = bvh.buildMesh(mesh.positions, mesh.indices);
    const t = new MeshBVH(geometryOf(mesh), { indirect: true }) as unknown as Their;
    const theirBytes = t._roots.reduce((s, r) => s + r.byteLength, 0) + 4 * t._indirectBuffer!.length;
    if (mesh.indices.length / 3 > 65536) expect(t._indirectBuffer).toBeInstanceOf(Uint32Array);
    expect(tree.nodes.byteLength + tree.items.byteLength).toBeLessThanOrEqual(theirBytes);
    console.log(
      `${mesh.name}: SAH cost ${ours.toFixed(2)} against ${theirs.toFixed(2)}; ${((tree.nodes.byteLength + tree.items.byteLength) / (mesh.indices.length / 3)).toFixed(2)} bytes a triangle against ${(theirBytes / (mesh.indices.length / 3)).toFixed(2)}`,
    );
  });
});
