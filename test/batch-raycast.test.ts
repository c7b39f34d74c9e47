/**
 * batch.raycastMesh (src/batch/raycast.ts): the nearest hit equals geometry.rayTriangle's over
 * every triangle (bit for bit), three.js 0.187's Raycaster.intersectObject agrees on the
 * distance, and rays aimed at vertices of a closed mesh never miss it.
 */
import { DoubleSide, Mesh, MeshBasicMaterial, Raycaster, SphereGeometry, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import * as geometry from "../src/geometry.js";
import { seeded } from "./harness/seeded.js";

const g = new SphereGeometry(1.5, 48, 24);
const positions = new Float32Array(g.getAttribute("position").array);
const indices = new Uint32Array(g.index!.array);

function brute(o: number[], d: number[]) {
  let best = -1;
  let bestT = Number.POSITIVE_INFINITY;
  const bary = [0, 0, 0];
  let hit = [0, 0, 0];
  for (let t = 0; t < indices.length / 3; t++) {
    const v = [0, 1, 2].map((k) => positions.subarray(3 * indices[3 * t + k]!, 3 * indices[3 * t + k]! + 3));
    const r = geometry.rayTriangle(bary, o, d, v[0]!, v[1]!, v[2]!);
    if (r !== null && r < bestT) {
      bestT = r;
      best = t;
      hit = bary.slice();
    }
  }
  return { best, bestT, hit };
}

describe("raycastMesh", () => {
  it("is geometry.rayTriangle's nearest hit over all triangles, bit for bit; Uint16 indices the same", () => {
    const rnd = seeded(21);
    const idx16 = Uint16Array.from(indices);
    for (let r = 0; r < 200; r++) {
      const o = [rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4];
      const d = [rnd() - 0.5 - o[0]! / 8, rnd() - 0.5 - o[1]! / 8, rnd() - 0.5 - o[2]! / 8];
      const out = new Float64Array(4);
      const tri = batch.raycastMesh(out, o, d, positions, indices);
      const ref = brute(o, d);
      expect(tri).toBe(ref.best);
      if (tri >= 0) expect(Array.from(out)).toEqual([ref.bestT, ...ref.hit]);
      const out16 = new Float64Array(4);
      expect(batch.raycastMesh(out16, o, d, positions, idx16)).toBe(tri);
      expect(out16).toEqual(out);
    }
  });
  it("agrees with three.js Raycaster.intersectObject (DoubleSide, no BVH) on the nearest distance", () => {
    const mesh = new Mesh(g, new MeshBasicMaterial({ side: DoubleSide }));
    mesh.updateMatrixWorld(true);
    const rc = new Raycaster();
    const rnd = seeded(5);
    let hits = 0;
    for (let r = 0; r < 100; r++) {
      const o = [rnd() * 8 - 4, rnd() * 8 - 4, 4 + rnd()];
      const d = new Vector3(rnd() * 0.6 - 0.3 - o[0]! / 8, rnd() * 0.6 - 0.3 - o[1]! / 8, -1).normalize();
      rc.set(new Vector3(o[0], o[1], o[2]), d);
      const theirs = rc.intersectObject(mesh);
      const out = [0, 0, 0, 0];
      const tri = batch.raycastMesh(out, o, [d.x, d.y, d.z], positions, indices);
      expect(tri >= 0).toBe(theirs.length > 0);
      if (tri >= 0) {
        hits++;
        expect(Math.abs(out[0]! - theirs[0]!.distance)).toBeLessThan(1e-5);
      }
    }
    expect(hits).toBeGreaterThan(20);
  });
  it("rays aimed at the vertices never miss; degenerate input gives −1 and writes nothing", () => {
    const rnd = seeded(8);
    const nv = positions.length / 3;
    for (let r = 0; r < 300; r++) {
      const v = Math.floor(rnd() * nv);
      const target = Array.from(positions.subarray(3 * v, 3 * v + 3));
      const o = target.map((x) => x * 4 + (rnd() - 0.5) * 0.01);
      const d = target.map((x, k) => x - o[k]!);
      expect(batch.raycastMesh([0, 0, 0, 0], o, d, positions, indices)).toBeGreaterThanOrEqual(0);
    }
    const out = [7, 7, 7, 7];
    expect(batch.raycastMesh(out, [0, 0, 5], [0, 0, 0], positions, indices)).toBe(-1);
    expect(batch.raycastMesh(out, [0, 0, 5], [0, Number.NaN, -1], positions, indices)).toBe(-1);
    expect(batch.raycastMesh(out, [0, 0, 5], [0, 0, 1], positions, indices)).toBe(-1);
    expect(batch.raycastMesh(out, [0, 0, 5], [0, 0, -1], positions, indices, 0)).toBe(-1);
    expect(batch.raycastMesh(out, [0, 0, 5], [0, 0, -1], positions, Uint32Array.from([0, 1, 99999]))).toBe(-1);
    expect(out).toEqual([7, 7, 7, 7]);
  });
});
