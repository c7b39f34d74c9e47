/**
 * batch.raycastMesh (src/batch/raycast.ts): on the js backend the nearest hit equals
 * geometry.rayTriangle's over every triangle (bit for bit); on the wasm backend the same
 * triangle, with t and the weights within RAYCAST_WASM_MAX_ULPS, and the same watertightness
 * count (rays aimed at the vertices and edges of closed meshes: exactly 2 hits per ray);
 * three.js 0.187's Raycaster.intersectObject agrees on the distance, and rays aimed at
 * vertices of a closed mesh never miss it.
 */
import {
  type BufferGeometry,
  DoubleSide,
  IcosahedronGeometry,
  Mesh,
  MeshBasicMaterial,
  Raycaster,
  SphereGeometry,
  Vector3,
} from "three";
import { afterAll, afterEach, describe, expect, it } from "vitest";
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

afterEach(() => batch.setBackend("auto"));
const worst = { t: 0, weights: 0 };
afterAll(() => console.log("raycastMesh wasm against js, worst seen (units of RAYCAST_WASM_MAX_ULPS):", worst));

describe("raycastMesh", () => {
  it("js: is geometry.rayTriangle's nearest hit over all triangles, bit for bit; Uint16 indices the same", () => {
    batch.setBackend("js");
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
  it.each(["js", "wasm"] as const)(
    "%s: agrees with three.js Raycaster.intersectObject (DoubleSide, no BVH) on the nearest distance",
    (backend) => {
      batch.setBackend(backend);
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
    },
  );
  it.each(["js", "wasm"] as const)(
    "%s: rays aimed at the vertices never miss; degenerate input gives −1 and writes nothing",
    (backend) => {
      batch.setBackend(backend);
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
    },
  );
});

/** The largest |component| of the positions. */
function extent(p: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < p.length; i++) m = Math.max(m, Math.abs(p[i]!));
  return m;
}

describe("raycastMesh on the wasm backend", () => {
  const meshes: Record<string, [Float32Array, Uint32Array]> = {
    "UV sphere 48 × 24, radius 1.5": [positions, indices],
    "icosphere detail 4, radius 2 (not indexed)": (() => {
      const ico = new IcosahedronGeometry(2, 4);
      const p = new Float32Array(ico.getAttribute("position").array);
      return [p, Uint32Array.from({ length: p.length / 3 }, (_, i) => i)];
    })(),
    "UV sphere 256 × 196, radius 100 (99,840 triangles)": (() => {
      const big = new SphereGeometry(100, 256, 196);
      return [new Float32Array(big.getAttribute("position").array), new Uint32Array(big.index!.array)];
    })(),
  };
  for (const [name, [P, I]] of Object.entries(meshes)) {
    it(`${name}: the js backend's triangle; t and the weights within RAYCAST_WASM_MAX_ULPS; Uint16 indices the same`, () => {
      const rnd = seeded(name.length);
      const scale = extent(P);
      const rays = I.length > 1e5 ? 200 : 3000;
      const I16 = P.length / 3 <= 65536 ? Uint16Array.from(I) : null;
      let hits = 0;
      for (let r = 0; r < rays; r++) {
        const o = [rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4].map((x) => (x * scale) / 1.5);
        const d = o.map((x) => rnd() - 0.5 - x / (8 * scale));
        const js = new Float64Array(4);
        const wasm = new Float64Array(4);
        batch.setBackend("js");
        const tri = batch.raycastMesh(js, o, d, P, I);
        batch.setBackend("wasm");
        expect(batch.raycastMesh(wasm, o, d, P, I)).toBe(tri);
        if (I16 !== null) {
          const w16 = new Float64Array(4);
          expect(batch.raycastMesh(w16, o, d, P, I16)).toBe(tri);
          expect(w16).toEqual(wasm);
        }
        if (tri < 0) continue;
        hits++;
        // t: ulps of the ray's scale (origin and mesh, over the direction's major component),
        // over the cosine between the ray and the triangle's normal
        const v = [0, 1, 2].map((k) => Array.from(P.subarray(3 * I[3 * tri + k]!, 3 * I[3 * tri + k]! + 3)));
        const e1 = [0, 1, 2].map((c) => v[1]![c]! - v[0]![c]!);
        const e2 = [0, 1, 2].map((c) => v[2]![c]! - v[0]![c]!);
        const n = [
          e1[1]! * e2[2]! - e1[2]! * e2[1]!,
          e1[2]! * e2[0]! - e1[0]! * e2[2]!,
          e1[0]! * e2[1]! - e1[1]! * e2[0]!,
        ];
        const area2 = Math.hypot(n[0]!, n[1]!, n[2]!);
        const cos = Math.abs(n[0]! * d[0]! + n[1]! * d[1]! + n[2]! * d[2]!) / (area2 * Math.hypot(d[0]!, d[1]!, d[2]!));
        const S = (extent(o) + scale) / extent(d);
        const et = Math.abs(js[0]! - wasm[0]!) / ((S * 2 ** -24) / cos);
        // the weights: ulps of (‖origin‖∞ + ‖positions‖∞) over the triangle's least height, over the cosine
        const longest = Math.max(
          ...[0, 1, 2].map((k) => Math.hypot(...[0, 1, 2].map((c) => v[k]![c]! - v[(k + 1) % 3]![c]!))),
        );
        const height = area2 / longest;
        let ew = 0;
        for (let k = 1; k < 4; k++)
          ew = Math.max(ew, Math.abs(js[k]! - wasm[k]!) / (((extent(o) + scale) * 2 ** -24) / (height * cos)));
        worst.t = Math.max(worst.t, et);
        worst.weights = Math.max(worst.weights, ew);
        expect(et).toBeLessThanOrEqual(batch.RAYCAST_WASM_MAX_ULPS);
        expect(ew).toBeLessThanOrEqual(batch.RAYCAST_WASM_MAX_ULPS);
        expect(wasm[1]! + wasm[2]! + wasm[3]!).toBeCloseTo(1, 12);
      }
      expect(hits).toBeGreaterThan(rays / 10);
    });
  }

  it("a direction of any magnitude (1e-300 to 1e300) gives the same triangle, t scaled by it", () => {
    const rnd = seeded(45);
    for (let r = 0; r < 50; r++) {
      const o = [rnd() * 0.2 - 0.1, rnd() * 0.2 - 0.1, 5];
      const d = [rnd() * 0.1 - 0.05, rnd() * 0.1 - 0.05, -1];
      batch.setBackend("wasm");
      const unit = new Float64Array(4);
      const tri = batch.raycastMesh(unit, o, d, positions, indices);
      expect(tri).toBeGreaterThanOrEqual(0);
      for (const s of [1e-300, 1e-40, 1e40, 1e300]) {
        const scaled = new Float64Array(4);
        expect(
          batch.raycastMesh(
            scaled,
            o,
            d.map((x) => x * s),
            positions,
            indices,
          ),
        ).toBe(tri);
        expect(scaled[0]! * s).toBeCloseTo(unit[0]!, 5);
      }
    }
  });
  it('"auto" takes js below 128 triangles and wasm from 128 on', () => {
    // down onto the +y pole, where the first triangles are: hit with 127 triangles and with 128
    const o = [0.05, 5, 0.1];
    const d = [0.01, -1, -0.02];
    const run = (backend: "auto" | "js" | "wasm", count: number) => {
      batch.setBackend(backend);
      const out = new Float64Array(4);
      return [batch.raycastMesh(out, o, d, positions, indices, count), ...out];
    };
    for (const count of [127, 128]) {
      expect(run("js", count)[0]).toBeGreaterThanOrEqual(0);
      // the backends differ in the last bits, so the comparisons below tell them apart
      expect(run("js", count)).not.toEqual(run("wasm", count));
    }
    expect(run("auto", 127)).toEqual(run("js", 127));
    expect(run("auto", 128)).toEqual(run("wasm", 128));
  });
  it("any count (the last group of four padded) gives the js backend's triangle", () => {
    const rnd = seeded(44);
    for (let r = 0; r < 200; r++) {
      const count = 1 + Math.floor(rnd() * 200);
      const o = [rnd() * 0.2 - 0.1, rnd() * 0.2 - 0.1, 5];
      const d = [rnd() * 0.1 - 0.05, rnd() * 0.1 - 0.05, -1];
      batch.setBackend("js");
      const tri = batch.raycastMesh([0, 0, 0, 0], o, d, positions, indices, count);
      batch.setBackend("wasm");
      expect(batch.raycastMesh([0, 0, 0, 0], o, d, positions, indices, count)).toBe(tri);
    }
  });
});

/** A closed mesh welded by position (a UV sphere's seam and poles), degenerate triangles dropped. */
function welded(g: BufferGeometry): [Float32Array, Uint32Array] {
  const pos = g.getAttribute("position").array;
  const n = g.getAttribute("position").count;
  const key = new Map<string, number>();
  const remap: number[] = [];
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    const k = [0, 1, 2].map((c) => (pos[3 * i + c]! + 0).toFixed(6).replace(/^-(0\.0+)$/, "$1")).join(",");
    let j = key.get(k);
    if (j === undefined) {
      j = out.length / 3;
      key.set(k, j);
      out.push(pos[3 * i]!, pos[3 * i + 1]!, pos[3 * i + 2]!);
    }
    remap.push(j);
  }
  const idx = g.index ? Array.from(g.index.array) : Array.from({ length: n }, (_, i) => i);
  const tris: number[] = [];
  for (let i = 0; i < idx.length; i += 3) {
    const [a, b, c] = [remap[idx[i]!]!, remap[idx[i + 1]!]!, remap[idx[i + 2]!]!];
    if (a !== b && b !== c && a !== c) tris.push(a, b, c);
  }
  return [Float32Array.from(out), Uint32Array.from(tris)];
}

describe("watertightness on both backends: rays aimed at the vertices and edges of closed convex meshes", () => {
  const meshes: Record<string, [Float32Array, Uint32Array]> = {
    "icosphere (detail 2, 320 triangles)": welded(new IcosahedronGeometry(1, 2)),
    "UV sphere (16 × 8)": welded(new SphereGeometry(1, 16, 8)),
    "cube (12 triangles)": [
      Float32Array.from([-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1]),
      Uint32Array.from([
        0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3,
      ]),
    ],
  };
  const RAYS = Number(process.env.WATERTIGHT_RAYS ?? 400);
  for (const [name, [P, I]] of Object.entries(meshes)) {
    for (const backend of ["js", "wasm"] as const) {
      it(`${backend}, ${name}: exactly 2 hits per ray (each triangle cast alone), and the whole mesh is hit`, () => {
        batch.setBackend(backend);
        const rnd = seeded(0x21 + name.length);
        const nv = P.length / 3;
        const nt = I.length / 3;
        const tally: Record<number, number> = {};
        const hit = new Float64Array(4);
        for (let r = 0; r < RAYS; r++) {
          // a vertex exactly, or a point on an edge (rounded onto or next to it)
          let target: number[];
          if (r % 2 === 0) {
            const v = Math.floor(rnd() * nv);
            target = [P[3 * v]!, P[3 * v + 1]!, P[3 * v + 2]!];
          } else {
            const t = Math.floor(rnd() * nt);
            const k = Math.floor(rnd() * 3);
            const [a, b] = [I[3 * t + k]!, I[3 * t + ((k + 1) % 3)]!];
            const f = rnd();
            target = [0, 1, 2].map((c) => P[3 * a + c]! + f * (P[3 * b + c]! - P[3 * a + c]!));
          }
          // entering through the target from outside, on the line from an interior point
          const inner = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5];
          const out = target.map((x, k) => x - inner[k]!);
          const s = (3 + rnd() * 3) / Math.hypot(out[0]!, out[1]!, out[2]!);
          const o = target.map((x, k) => x + s * out[k]!);
          const d = target.map((x, k) => x - o[k]!);
          let hits = 0;
          for (let t = 0; t < nt; t++) if (batch.raycastMesh(hit, o, d, P, I.subarray(3 * t, 3 * t + 3)) >= 0) hits++;
          tally[hits] = (tally[hits] ?? 0) + 1;
          expect(batch.raycastMesh(hit, o, d, P, I)).toBeGreaterThanOrEqual(0);
        }
        expect(tally).toEqual({ 2: RAYS });
      });
    }
  }
});
