/**
 * bvh.refit (src/bvh/refit.ts): after moving the vertices (a twist, a wave, a skinned pose from
 * batch.skinPoints), the tree is laid out as src/bvh/layout.ts says for the new positions (every
 * box the exact union below it: test/harness/bvh.ts), and raycast and closestPoint on them are
 * brute force's answers bit for bit; refit back restores the built tree's boxes; bad input.
 */
import { describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import * as bvh from "../src/bvh.js";
import * as mat4 from "../src/mat4.js";
import { checkTree, triangleBox } from "./harness/bvh.js";
import { scanned, type TestMesh, torusKnot, uvSphere, withDegenerates } from "./harness/meshes.js";
import { seeded } from "./harness/seeded.js";

const MESHES = [torusKnot(), uvSphere(), scanned(), withDegenerates()];

/** A twist about y and a wave: every vertex moves, the topology stays. */
function deform(p: Float32Array, amount: number): Float32Array {
  const q = p.slice();
  for (let i = 0; i < q.length; i += 3) {
    const a = q[i + 1]! * amount;
    const c = Math.cos(a);
    const s = Math.sin(a);
    const x = q[i]!;
    const z = q[i + 2]!;
    q[i] = c * x - s * z + 0.1 * Math.sin(3 * q[i + 1]!);
    q[i + 2] = s * x + c * z;
  }
  return q;
}

describe.each(MESHES)("$name", (mesh) => {
  it("after refit the layout holds for the moved positions, and rays and closest points are brute force's, bit for bit", () => {
    batch.setBackend("js");
    const tree = bvh.buildMesh(mesh.positions, mesh.indices);
    const built = tree.nodes.slice();
    const moved = deform(mesh.positions, 1.5);
    expect(bvh.refit(tree, moved, mesh.indices)).toBe(true);
    checkTree(tree, triangleBox(moved, mesh.indices), 8);
    const rnd = seeded(8);
    const out = new Float64Array(4);
    const ref = new Float64Array(4);
    const nv = moved.length / 3;
    for (let r = 0; r < 3000; r++) {
      const v = Math.floor(rnd() * nv);
      const target = [moved[3 * v]!, moved[3 * v + 1]!, moved[3 * v + 2]!].map(
        (x) => x + (r % 2) * (rnd() - 0.5) * 0.1,
      );
      const o = target.map((x) => x + (rnd() * 2 - 1) * 5);
      const d = target.map((x, k) => x - o[k]!);
      out.fill(0);
      ref.fill(0);
      expect(bvh.raycast(out, o, d, tree, moved, mesh.indices)).toBe(batch.raycastMesh(ref, o, d, moved, mesh.indices));
      expect(out).toEqual(ref);
    }
    const fresh = bvh.buildMesh(moved, mesh.indices);
    for (let r = 0; r < 300; r++) {
      const p = [rnd() * 4 - 2, rnd() * 4 - 2, rnd() * 4 - 2];
      const a = bvh.closestPoint(out, p, tree, moved, mesh.indices);
      const b = bvh.closestPoint(ref, p, fresh, moved, mesh.indices);
      expect(a).toBe(b);
      expect(out).toEqual(ref);
    }
    // back to the built positions: the built boxes again, bit for bit
    expect(bvh.refit(tree, mesh.positions, mesh.indices)).toBe(true);
    expect(new Uint32Array(tree.nodes.buffer)).toEqual(new Uint32Array(built.buffer));
    batch.setBackend("auto");
  });
});

describe("refit", () => {
  it("after batch.skinPoints (two bones, weights by height): the layout holds, rays exact", () => {
    const mesh = torusKnot(60, 12);
    const nv = mesh.positions.length / 3;
    const bones = new Float32Array(32);
    mat4.identity(bones.subarray(0, 16));
    mat4.fromRotation(bones.subarray(16, 32), 0.8, [0, 0, 1]);
    const joints = new Uint16Array(4 * nv);
    const weights = new Float32Array(4 * nv);
    for (let i = 0; i < nv; i++) {
      joints[4 * i + 1] = 1;
      const w = Math.min(1, Math.max(0, (mesh.positions[3 * i + 1]! + 1) / 2));
      weights[4 * i] = 1 - w;
      weights[4 * i + 1] = w;
    }
    const skinned = new Float32Array(mesh.positions.length);
    batch.skinPoints(skinned, mesh.positions, bones, joints, weights, 4, nv);
    const tree = bvh.buildMesh(mesh.positions, mesh.indices);
    expect(bvh.refit(tree, skinned, mesh.indices)).toBe(true);
    checkTree(tree, triangleBox(skinned, mesh.indices), 8);
    batch.setBackend("js");
    const out = new Float64Array(4);
    const ref = new Float64Array(4);
    const rnd = seeded(2);
    for (let r = 0; r < 2000; r++) {
      const o = [rnd() * 6 - 3, rnd() * 6 - 3, 4];
      const d = [rnd() - 0.5 - o[0]! / 4, rnd() - 0.5 - o[1]! / 4, -1];
      expect(bvh.raycast(out, o, d, tree, skinned, mesh.indices)).toBe(
        batch.raycastMesh(ref, o, d, skinned, mesh.indices),
      );
      expect(out).toEqual(ref);
    }
    batch.setBackend("auto");
  });
  it("no indices, Uint16 indices; NaN and indices past the end left out", () => {
    const mesh = uvSphere(12, 8);
    const idx16 = Uint16Array.from(mesh.indices);
    const tree = bvh.buildMesh(mesh.positions, idx16);
    const moved = deform(mesh.positions, 2);
    moved[7] = Number.NaN;
    expect(bvh.refit(tree, moved, idx16)).toBe(true);
    checkTree(tree, triangleBox(moved, idx16), 8);
    const flat = new Float32Array(9 * (mesh.indices.length / 3));
    for (let i = 0; i < mesh.indices.length; i++)
      flat.set(moved.subarray(3 * mesh.indices[i]!, 3 * mesh.indices[i]! + 3), 3 * i);
    const t2 = bvh.buildMesh(flat);
    const flat2 = deform(flat, -1);
    expect(bvh.refit(t2, flat2)).toBe(true);
    checkTree(t2, triangleBox(flat2, undefined), 8);
    const past = mesh.indices.slice();
    past[5] = 9999;
    const t3 = bvh.buildMesh(mesh.positions, past);
    expect(bvh.refit(t3, moved, past)).toBe(true);
    checkTree(t3, triangleBox(moved, past), 8);
  });
  it("positions or indices of another size: false, nothing written", () => {
    const mesh = uvSphere(12, 8);
    const tree = bvh.buildMesh(mesh.positions, mesh.indices);
    const before = tree.nodes.slice();
    expect(bvh.refit(tree, mesh.positions.subarray(3), mesh.indices)).toBe(false);
    expect(bvh.refit(tree, mesh.positions, mesh.indices.subarray(3))).toBe(false);
    expect(bvh.refit(tree, mesh.positions)).toBe(false);
    expect(tree.nodes).toEqual(before);
  });
  it("a structuredClone of a tree refits as the tree does", () => {
    const mesh: TestMesh = scanned(20, 14);
    const tree = bvh.buildMesh(mesh.positions, mesh.indices);
    const copy = structuredClone(tree);
    const moved = deform(mesh.positions, 0.7);
    bvh.refit(tree, moved, mesh.indices);
    bvh.refit(copy, moved, mesh.indices);
    expect(copy.nodes).toEqual(tree.nodes);
  });
});
