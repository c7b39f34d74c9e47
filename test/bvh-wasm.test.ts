/**
 * glmx/bvh on wasm SIMD (src/bvh/wasm.ts, src/bvh/traverse.wat): on a mesh placed by placeMesh,
 * every ray's hit (triangle, t, u, v, w) is brute force's (batch.raycastMesh on its js backend,
 * the code of src/watertight.ts) bit for bit: rays at random points, vertices and edges, from
 * near and far, along the axes and nearly so, on the test meshes, at scales from 2⁻⁷⁰ to 2⁷⁰;
 * degenerate triangles, NaN positions, indices past the end, ties between coincident triangles;
 * tMax; any-hit rays agree; nothing is written past an output; the generated module is current;
 * `batch.setBackend("js")` takes the arrays off the wasm path.
 */
import { execFileSync } from "node:child_process";
import fc from "fast-check";
import { afterEach, describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import {
  CAST_IN_JS,
  castResident,
  closestResident,
  placeMesh,
  RAY_CHUNK,
  raycastAnyResident,
  raycastResident,
  refitResident,
  residentOf,
  results,
  resultTriangle,
} from "../src/bvh/wasm.js";
import * as bvh from "../src/bvh.js";
import { scanned, type TestMesh, torusKnot, uvSphere, withDegenerates } from "./harness/meshes.js";
import { seeded } from "./harness/seeded.js";

afterEach(() => batch.setBackend("auto"));

type Indices = Uint16Array | Uint32Array;

/** Brute force's nearest hit within tMax: batch.raycastMesh on the js backend (every triangle in order). */
function bruteForce(
  out: Float64Array,
  o: ArrayLike<number>,
  d: ArrayLike<number>,
  positions: Float32Array,
  indices: Indices,
  tMax = Number.POSITIVE_INFINITY,
): number {
  batch.setBackend("js");
  const tri = batch.raycastMesh(out, o as number[], d as number[], positions, indices);
  batch.setBackend("auto");
  return tri >= 0 && out[0]! <= tMax ? tri : -1;
}

/** Three indices per triangle of a mesh without indices: 0, 1, 2, … */
function identity(n: number): Uint32Array {
  return Uint32Array.from({ length: 3 * n }, (_, i) => i);
}

interface Rays {
  origins: Float64Array;
  directions: Float64Array;
  count: number;
}

/**
 * Rays at a mesh: each aims from an origin (around the mesh at up to `far` times its size, on its
 * surface, or inside its box) at a random point of a random triangle, one of its vertices, or a
 * point of one of its edges (its midpoint or a random one), and some directions are axis-aligned
 * or have one tiny component.
 */
function raysAt(positions: Float32Array, indices: Indices, count: number, seed: number, far = 3): Rays {
  const rnd = seeded(seed);
  const nt = indices.length / 3;
  let lo = [Infinity, Infinity, Infinity];
  let hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3)
    for (let k = 0; k < 3; k++) {
      const x = positions[i + k]!;
      if (!Number.isNaN(x)) {
        lo[k] = Math.min(lo[k]!, x);
        hi[k] = Math.max(hi[k]!, x);
      }
    }
  if (!(lo[0]! <= hi[0]!)) {
    lo = [-1, -1, -1];
    hi = [1, 1, 1];
  }
  const size = Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!, 1e-30);
  const centre = [0, 1, 2].map((k) => (lo[k]! + hi[k]!) / 2);
  const vertex = (i: number, k: number) => positions[3 * indices[i]! + k]!;
  const origins = new Float64Array(3 * count);
  const directions = new Float64Array(3 * count);
  for (let r = 0; r < count; r++) {
    const t = Math.floor(rnd() * nt);
    const kind = rnd();
    const target = [0, 0, 0];
    const a = 3 * t + Math.floor(rnd() * 3);
    const b = 3 * t + ((a - 3 * t + 1) % 3);
    for (let k = 0; k < 3; k++) {
      if (kind < 0.3) {
        // a point of the triangle
        let u = rnd();
        let v = rnd();
        if (u + v > 1) {
          u = 1 - u;
          v = 1 - v;
        }
        target[k] =
          vertex(3 * t, k) +
          u * (vertex(3 * t + 1, k) - vertex(3 * t, k)) +
          v * (vertex(3 * t + 2, k) - vertex(3 * t, k));
      } else if (kind < 0.55) target[k] = vertex(a, k);
      else if (kind < 0.75) target[k] = (vertex(a, k) + vertex(b, k)) / 2;
      else {
        const s = rnd();
        target[k] = vertex(a, k) + s * (vertex(b, k) - vertex(a, k));
      }
    }
    const place = rnd();
    const o = [0, 0, 0];
    for (let k = 0; k < 3; k++) {
      if (place < 0.6) o[k] = centre[k]! + (rnd() - 0.5) * far * size;
      else if (place < 0.8) o[k] = lo[k]! + rnd() * (hi[k]! - lo[k]!);
      else o[k] = vertex(3 * Math.floor(rnd() * nt) + Math.floor(rnd() * 3), k);
    }
    let d = [target[0]! - o[0]!, target[1]! - o[1]!, target[2]! - o[2]!];
    const shape = rnd();
    if (shape < 0.05) {
      // along an axis, from a point on the target's line
      const axis = Math.floor(rnd() * 3);
      d = [0, 0, 0];
      d[axis] = rnd() < 0.5 ? 1 : -1;
      for (let k = 0; k < 3; k++) if (k !== axis) o[k] = target[k]!;
    } else if (shape < 0.08) d[Math.floor(rnd() * 3)] *= 1e-30;
    origins.set(o, 3 * r);
    directions.set(d, 3 * r);
  }
  return { origins, directions, count };
}

/** Compares the wasm path with brute force on every ray; returns how many hit. */
function compareAll(
  mesh: { positions: Float32Array; indices?: Indices },
  rays: Rays,
  tMax = Number.POSITIVE_INFINITY,
  leafTriangles = false,
) {
  const tree = bvh.buildMesh(mesh.positions, mesh.indices);
  const placed = placeMesh(tree, mesh.positions, mesh.indices, { leafTriangles });
  const r = residentOf(placed.tree, placed.positions, placed.indices)!;
  expect(r).toBeDefined();
  const idx = mesh.indices ?? identity(tree.itemCount);
  const want = new Float64Array(4);
  const got = new Float64Array(4);
  let hits = 0;
  let inJs = 0;
  for (let i = 0; i < rays.count; i++) {
    const o = rays.origins.subarray(3 * i, 3 * i + 3);
    const d = rays.directions.subarray(3 * i, 3 * i + 3);
    want.fill(-7);
    got.fill(-7);
    const a = bruteForce(want, o, d, mesh.positions, idx, tMax);
    if (a < 0) want.fill(-7);
    const b = raycastResident(r, got, o, d, tMax);
    if (b === CAST_IN_JS) {
      inJs++;
      continue;
    }
    if (a !== b || !want.every((x, k) => Object.is(x, got[k]))) {
      throw new Error(`ray ${i} (${[...o]} → ${[...d]}): brute force ${a} [${[...want]}], wasm ${b} [${[...got]}]`);
    }
    const any = raycastAnyResident(r, o, d, tMax);
    if (any !== (a >= 0 ? 1 : 0)) throw new Error(`ray ${i}: raycastAny ${any}, brute force ${a}`);
    if (a >= 0) hits++;
  }
  return { hits, inJs };
}

const MESHES: TestMesh[] = [torusKnot(), uvSphere(), scanned(), withDegenerates()];

describe("placeMesh + the wasm traversal", () => {
  it("the generated module is current (scripts/build-bvh-wasm.mjs --check)", () => {
    const r = execFileSync(process.execPath, ["scripts/build-bvh-wasm.mjs", "--check"], { encoding: "utf8" });
    expect(r).toContain("up to date");
  });

  it.each(MESHES)(
    "$name: the same hits as brute force, bit for bit, on 6,000 rays (and with leafTriangles)",
    (mesh) => {
      const rays = raysAt(mesh.positions, mesh.indices, 6000, 11);
      for (const leafTriangles of [false, true]) {
        const { hits, inJs } = compareAll(mesh, rays, Number.POSITIVE_INFINITY, leafTriangles);
        expect(inJs).toBe(0);
        expect(hits).toBeGreaterThan(3000);
      }
    },
  );

  it.each(MESHES.flatMap((mesh) => [false, true].map((leafTriangles) => ({ ...mesh, leafTriangles }))))(
    "$name, leafTriangles $leafTriangles: bvh.raycast on the placed arrays (wasm) gives the js path's hits bit for bit on 100,000 rays",
    (mesh) => {
      const tree = bvh.buildMesh(mesh.positions, mesh.indices);
      const p = bvh.placeMesh(tree, mesh.positions, mesh.indices, { leafTriangles: mesh.leafTriangles });
      const r = residentOf(p.tree, p.positions, p.indices)!;
      const rays = raysAt(mesh.positions, mesh.indices, 100_000, 31);
      const js = new Float64Array(4);
      const wasm = new Float64Array(4);
      let hits = 0;
      for (let i = 0; i < rays.count; i++) {
        const o = rays.origins.subarray(3 * i, 3 * i + 3);
        const d = rays.directions.subarray(3 * i, 3 * i + 3);
        js.fill(-7);
        wasm.fill(-7);
        const a = bvh.raycast(js, o, d, tree, mesh.positions, mesh.indices);
        // the wasm traversal itself (not a fallback to js)
        expect(raycastResident(r, new Float64Array(4), o, d, Infinity)).not.toBe(CAST_IN_JS);
        const b = bvh.raycast(wasm, o, d, p.tree, p.positions, p.indices);
        if (a !== b || !js.every((x, k) => Object.is(x, wasm[k])))
          throw new Error(`ray ${i} (${[...o]} → ${[...d]}): js ${a} [${[...js]}], wasm ${b} [${[...wasm]}]`);
        if (a >= 0) hits++;
      }
      expect(hits).toBeGreaterThan(50_000);
    },
  );

  it("bvh.raycastMany and raycastAny on the placed arrays: the js path's results, Float32 and Float64 rays, rays left to JavaScript among them, nothing written past the outputs nor into a miss's hit", () => {
    const m = scanned();
    const tree = bvh.buildMesh(m.positions, m.indices);
    const p = bvh.placeMesh(tree, m.positions, m.indices);
    const rays = raysAt(m.positions, m.indices, 2 * RAY_CHUNK + 77, 12);
    // rays that the wasm path leaves to JavaScript, among the others
    rays.origins[30] = Number.POSITIVE_INFINITY;
    rays.directions.set([1e300, 1e300, Number.NaN], 3 * 300);
    rays.origins.set([2 ** 70, 0, 0], 3 * 301);
    for (const Ray of [Float64Array, Float32Array]) {
      const origins = Ray.from(rays.origins);
      const directions = Ray.from(rays.directions);
      for (const Out of [Float64Array, Float32Array]) {
        const n = rays.count - 5;
        const want = new Out(4 * n + 8).fill(-3);
        const wantTris = new Int32Array(n + 2).fill(-3);
        const got = new Out(4 * n + 8).fill(-3);
        const gotTris = new Int32Array(n + 2).fill(-3);
        batch.setBackend("js");
        const a = bvh.raycastMany(
          want.subarray(0, 4 * n),
          wantTris.subarray(0, n),
          origins,
          directions,
          p.tree,
          p.positions,
          p.indices,
        );
        batch.setBackend("auto");
        const b = bvh.raycastMany(
          got.subarray(0, 4 * n),
          gotTris.subarray(0, n),
          origins,
          directions,
          p.tree,
          p.positions,
          p.indices,
        );
        expect(b).toBe(a);
        expect(a).toBeGreaterThan(n / 2);
        expect(gotTris).toEqual(wantTris);
        expect(got).toEqual(want);
        expect([...gotTris.subarray(n)]).toEqual([-3, -3]);
        expect([...got.subarray(4 * n)]).toEqual(new Array(8).fill(-3));
        for (let i = 0; i < n; i++)
          if (gotTris[i]! < 0) expect([...got.subarray(4 * i, 4 * i + 4)]).toEqual([-3, -3, -3, -3]);
      }
      for (let i = 0; i < rays.count; i++) {
        const o = origins.subarray(3 * i, 3 * i + 3);
        const d = directions.subarray(3 * i, 3 * i + 3);
        for (const tMax of [Number.POSITIVE_INFINITY, 0.5]) {
          batch.setBackend("js");
          const a = bvh.raycastAny(o, d, p.tree, p.positions, p.indices, tMax);
          batch.setBackend("auto");
          expect(bvh.raycastAny(o, d, p.tree, p.positions, p.indices, tMax)).toBe(a);
        }
      }
    }
  });

  it("refit on the resident mesh: each box the exact bounds of what is below it (as buildMesh gives them on the positions it was built over); then every query is exact on the moved vertices", () => {
    for (const leafTriangles of [false, true]) refitThenQuery(leafTriangles);
  });

  function refitThenQuery(leafTriangles: boolean) {
    const m = torusKnot(80, 12);
    const tree = bvh.buildMesh(m.positions, m.indices);
    const p = bvh.placeMesh(tree, m.positions, m.indices, { leafTriangles });
    const r = residentOf(p.tree, p.positions, p.indices)!;
    // on the same positions: the build's boxes (compared with ===, so that −0 and +0 are one)
    refitResident(r);
    expect(Array.from(p.tree.nodes).every((x, i) => x === tree.nodes[i])).toBe(true);
    expect(p.tree.links).toEqual(tree.links);
    // moved as a skinned mesh moves (written straight into the resident positions), with NaN
    // vertices and a collapsed region: boxes against an independent bottom-up reference
    const rnd = seeded(5);
    for (let i = 0; i < p.positions.length; i += 3) {
      const x = p.positions[i]!;
      const y = p.positions[i + 1]!;
      p.positions[i] = x * Math.cos(y) - 0.4 * Math.sin(3 * y);
      p.positions[i + 1] = y * 1.7 + 0.2 * x;
      p.positions[i + 2] *= i % 7 === 0 ? 0 : 1.3;
    }
    for (let i = 0; i < 20; i++) p.positions[Math.floor(rnd() * p.positions.length)] = Number.NaN;
    refitResident(r);
    const want = referenceBoxes(p.tree, p.positions, p.indices!);
    // bvh.refit on the placed arrays is the wasm refit; on ordinary arrays (js) the same boxes
    const js = { ...tree, nodes: tree.nodes.slice(), items: tree.items.slice() };
    js.links = new Uint32Array(js.nodes.buffer);
    expect(bvh.refit(js, p.positions.slice(), m.indices)).toBe(true);
    for (let i = 0; i < want.length; i++)
      if (!(js.nodes[i] === p.tree.nodes[i]))
        throw new Error(`node word ${i}: wasm ${p.tree.nodes[i]}, js ${js.nodes[i]}`);
    p.tree.nodes.fill(0, 0, 24);
    expect(bvh.refit(p.tree, p.positions, p.indices)).toBe(true);
    for (let i = 0; i < want.length; i++)
      if (!(want[i] === p.tree.nodes[i])) throw new Error(`node word ${i}: ${p.tree.nodes[i]}, reference ${want[i]}`);
    const rays = raysAt(p.positions, p.indices!, 3000, 6);
    const moved = { positions: p.positions.slice(), indices: m.indices };
    const got = new Float64Array(4);
    const exp = new Float64Array(4);
    for (let i = 0; i < rays.count; i++) {
      const o = rays.origins.subarray(3 * i, 3 * i + 3);
      const d = rays.directions.subarray(3 * i, 3 * i + 3);
      const a = bruteForce(exp, o, d, moved.positions, moved.indices);
      const b = bvh.raycast(got, o, d, p.tree, p.positions, p.indices);
      expect(b).toBe(a);
      if (a >= 0) expect([...got]).toEqual([...exp]);
    }
  }

  it.each(MESHES)(
    "$name: bvh.closestPoint on the placed arrays (wasm) gives the js path's answer bit for bit on 30,000 points (and with leafTriangles, and maxDistance)",
    (mesh) => {
      const tree = bvh.buildMesh(mesh.positions, mesh.indices);
      const rnd = seeded(77);
      const nt = mesh.indices.length / 3;
      const points = new Float64Array(3 * 30_000);
      for (let i = 0; i < 30_000; i++) {
        const t = Math.floor(rnd() * nt);
        const kind = rnd();
        for (let k = 0; k < 3; k++) {
          const a = mesh.positions[3 * mesh.indices[3 * t]! + k]!;
          const b = mesh.positions[3 * mesh.indices[3 * t + 1]! + k]!;
          // on a vertex, on an edge, near the surface, or anywhere around
          points[3 * i + k] =
            kind < 0.15 ? a : kind < 0.3 ? (a + b) / 2 : kind < 0.7 ? a + (rnd() - 0.5) * 0.05 : (rnd() - 0.5) * 8;
        }
      }
      for (const leafTriangles of [false, true]) {
        const p = bvh.placeMesh(tree, mesh.positions, mesh.indices, { leafTriangles });
        const r = residentOf(p.tree, p.positions, p.indices)!;
        const js = new Float64Array(4);
        const wasm = new Float64Array(4);
        for (let i = 0; i < 30_000; i++) {
          const q = points.subarray(3 * i, 3 * i + 3);
          const maxDistance = i % 5 === 0 ? 0.05 + rnd() * 0.3 : Number.POSITIVE_INFINITY;
          js.fill(-7);
          wasm.fill(-7);
          const a = bvh.closestPoint(js, q, tree, mesh.positions, mesh.indices, maxDistance);
          const b = bvh.closestPoint(wasm, q, p.tree, p.positions, p.indices, maxDistance);
          // the wasm traversal itself (not a fallback to js)
          if (i % 97 === 0) expect(closestResident(r, new Float64Array(4), q, maxDistance)).not.toBe(CAST_IN_JS);
          if (a !== b || !js.every((x, k) => Object.is(x, wasm[k])))
            throw new Error(`point ${i} (${[...q]}, ${maxDistance}): js ${a} [${[...js]}], wasm ${b} [${[...wasm]}]`);
        }
      }
    },
  );

  it("closestPoint on placed arrays: degenerate meshes, points the wasm path leaves to JavaScript, maxDistance NaN and negative, after refit", () => {
    const rnd = seeded(8);
    const m = withDegenerates();
    const positions = m.positions.slice();
    for (let i = 0; i < 30; i++) positions[Math.floor(rnd() * positions.length)] = Number.NaN;
    const indices = m.indices.slice();
    for (let i = 0; i < 30; i++) indices[Math.floor(rnd() * indices.length)] = positions.length / 3 + 2;
    const tree = bvh.buildMesh(positions, indices);
    const p = bvh.placeMesh(tree, positions, indices);
    const js = new Float64Array(4);
    const wasm = new Float64Array(4);
    const check = (q: number[], maxDistance?: number) => {
      js.fill(-7);
      wasm.fill(-7);
      const a = bvh.closestPoint(js, q, tree, positions, indices, maxDistance);
      const b = bvh.closestPoint(wasm, q, p.tree, p.positions, p.indices, maxDistance);
      expect(b).toBe(a);
      expect([...wasm]).toEqual([...js]);
    };
    for (let i = 0; i < 2000; i++) check([(rnd() - 0.5) * 4, (rnd() - 0.5) * 4, (rnd() - 0.5) * 4]);
    for (const q of [
      [Number.NaN, 0, 0],
      [Number.POSITIVE_INFINITY, 0, 0],
      [2 ** 70, 0, 0],
      [0, 0, 0],
    ])
      check(q);
    for (const d of [Number.NaN, -1, 0, 1e-9, 0.5]) check([0.3, 1.2, 0.1], d);
    // after moving the vertices and bvh.refit on the placed arrays
    for (let i = 0; i < p.positions.length; i++) p.positions[i] = positions[i]! * (1 + 0.3 * Math.sin(i));
    bvh.refit(p.tree, p.positions, p.indices);
    positions.set(p.positions);
    bvh.refit(tree, positions, indices);
    for (let i = 0; i < 2000; i++) check([(rnd() - 0.5) * 4, (rnd() - 0.5) * 4, (rnd() - 0.5) * 4]);
  });

  it("Uint16 indices and no indices give the same hits", () => {
    const m = torusKnot(40, 8);
    const rays = raysAt(m.positions, m.indices, 2000, 5);
    compareAll({ positions: m.positions, indices: Uint16Array.from(m.indices) }, rays);
    compareAll({ positions: m.positions, indices: Uint16Array.from(m.indices) }, rays, Infinity, true);
    const flat = new Float32Array(m.indices.length * 3);
    for (let i = 0; i < m.indices.length; i++)
      flat.set(m.positions.subarray(3 * m.indices[i]!, 3 * m.indices[i]! + 3), 3 * i);
    compareAll({ positions: flat }, rays);
    compareAll({ positions: flat }, rays, Infinity, true);
  });

  it("tMax: only hits with t ≤ tMax, as brute force within it; any-hit rays agree", () => {
    const m = torusKnot(60, 10);
    const rays = raysAt(m.positions, m.indices, 1500, 9);
    for (const tMax of [0, 0.3, 1, 2.5, 1e-300]) compareAll(m, rays, tMax);
    const tree = bvh.buildMesh(m.positions, m.indices);
    const p = placeMesh(tree, m.positions, m.indices);
    const r = residentOf(p.tree, p.positions, p.indices)!;
    const out = new Float64Array(4);
    for (const tMax of [-1, -1e-300, Number.NaN, Number.NEGATIVE_INFINITY]) {
      expect(raycastResident(r, out, [0, 0, 3], [0, 0, -1], tMax)).toBe(-1);
      expect(raycastAnyResident(r, [0, 0, 3], [0, 0, -1], tMax)).toBe(0);
    }
    // tMax = −0 counts a hit at t = 0 (0 ≤ −0), as brute force's comparison
    const v = [m.positions[0]!, m.positions[1]!, m.positions[2]!];
    const want = new Float64Array(4);
    const a = bruteForce(want, v, [0.1, 0.2, 1], m.positions, m.indices, -0);
    expect(raycastResident(r, out, v, [0.1, 0.2, 1], -0)).toBe(a);
  });

  it("scales from 2⁻⁷⁰ to 2⁷⁰: the same hits; rays beyond float32's safe range (scale outside 2⁻⁶⁰ … 2⁶⁰) are left to JavaScript", () => {
    const m = torusKnot(30, 6);
    for (const e of [-70, -55, -20, 0, 20, 55, 70]) {
      const s = 2 ** e;
      const positions = m.positions.map((x) => x * s);
      const rays = raysAt(positions, m.indices, 600, 13 + e);
      const { inJs } = compareAll({ positions, indices: m.indices }, rays, Number.POSITIVE_INFINITY, e % 2 === 0);
      if (Math.abs(e) > 60) expect(inJs).toBe(600);
      else expect(inJs).toBe(0);
    }
  });

  it("degenerate input: NaN positions, indices past the end, coincident triangles (the lowest number among equal t), one triangle, all in one point, no triangles", () => {
    const rnd = seeded(21);
    const m = uvSphere(24, 12);
    // NaN coordinates and indices past the end make triangles miss
    const positions = m.positions.slice();
    for (let i = 0; i < 40; i++) positions[Math.floor(rnd() * positions.length)] = Number.NaN;
    const indices = m.indices.slice();
    for (let i = 0; i < 40; i++)
      indices[Math.floor(rnd() * indices.length)] = positions.length / 3 + Math.floor(rnd() * 5);
    compareAll({ positions, indices }, raysAt(positions, m.indices, 3000, 3));
    compareAll({ positions, indices }, raysAt(positions, m.indices, 3000, 3), Infinity, true);
    // every triangle twice, the copies in reverse order: ties go to the lower number
    const n = m.indices.length / 3;
    const doubled = new Uint32Array(6 * n);
    doubled.set(m.indices);
    for (let t = 0; t < n; t++) doubled.set(m.indices.subarray(3 * (n - 1 - t), 3 * (n - t)), 3 * (n + t));
    compareAll({ positions: m.positions, indices: doubled }, raysAt(m.positions, m.indices, 3000, 4));
    compareAll({ positions: m.positions, indices: doubled }, raysAt(m.positions, m.indices, 3000, 4), Infinity, true);
    // one triangle; every triangle in one point; no triangles
    compareAll(
      { positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]) },
      raysAt(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), identity(1), 500, 5),
    );
    const point = new Float32Array(30).fill(0.25);
    compareAll({ positions: point }, raysAt(point, identity(10), 300, 6));
    const tree = bvh.buildMesh(new Float32Array(0));
    const p = placeMesh(tree, new Float32Array(0));
    const r = residentOf(p.tree, p.positions, p.indices)!;
    // an empty tree leaves the scale to the origin: 0 is left to JavaScript
    expect(raycastResident(r, new Float64Array(4), [0, 0, 0], [0, 0, 1], Infinity)).toBe(CAST_IN_JS);
    expect(raycastResident(r, new Float64Array(4), [0.5, 1, 0], [0, 0, 1], Infinity)).toBe(-1);
  });

  it("a tree built for other positions, or with garbage in its nodes and items: no trap, no hang, a triangle of the mesh or −1", () => {
    const m = torusKnot(30, 6);
    const other = m.positions.map((x, i) => x + 0.3 * Math.sin(i));
    const rnd = seeded(41);
    const rays = raysAt(m.positions, m.indices, 300, 2);
    const nt = m.indices.length / 3;
    for (let trial = 0; trial < 40; trial++) {
      const tree = bvh.buildMesh(trial === 0 ? other : m.positions, m.indices);
      if (trial > 0) {
        const words = new Uint32Array(tree.nodes.buffer);
        for (let i = 0; i < 20; i++) {
          const w = Math.floor(rnd() * words.length);
          words[w] =
            rnd() < 0.5
              ? (rnd() * 2 ** 32) >>> 0
              : rnd() < 0.5
                ? 0x80000000 | Math.floor(rnd() * 64)
                : Math.floor(rnd() * 8);
        }
        for (let i = 0; i < 10; i++) tree.items[Math.floor(rnd() * tree.items.length)] = (rnd() * 2 ** 32) >>> 0;
      }
      const p = placeMesh(tree, m.positions, m.indices);
      const r = residentOf(p.tree, p.positions, p.indices)!;
      const out = new Float64Array(4);
      for (let i = 0; i < rays.count; i++) {
        const o = rays.origins.subarray(3 * i, 3 * i + 3);
        const d = rays.directions.subarray(3 * i, 3 * i + 3);
        const tri = raycastResident(r, out, o, d, Infinity);
        expect(tri >= -2 && tri < nt).toBe(true);
        expect([0, 1, CAST_IN_JS]).toContain(raycastAnyResident(r, o, d, Infinity));
      }
    }
  });

  it("rays that are not finite, or zero and NaN directions", () => {
    const m = torusKnot(30, 6);
    const tree = bvh.buildMesh(m.positions, m.indices);
    const p = placeMesh(tree, m.positions, m.indices);
    const r = residentOf(p.tree, p.positions, p.indices)!;
    const out = new Float64Array(4).fill(5);
    for (const d of [
      [0, 0, 0],
      [Number.NaN, 0, 0],
      [0, Number.NaN, 1e-300 * 0],
    ])
      expect(raycastResident(r, out, [0, 0, 3], d, Infinity)).toBe(-1);
    for (const [o, d] of [
      [
        [Number.POSITIVE_INFINITY, 0, 0],
        [1, 0, 0],
      ],
      [
        [0, 0, 3],
        [Number.POSITIVE_INFINITY, 0, 1],
      ],
      [
        [0, Number.NaN, 3],
        [0, 0, -1],
      ],
    ])
      expect(raycastResident(r, out, o!, d!, Infinity)).toBe(CAST_IN_JS);
    expect([...out]).toEqual([5, 5, 5, 5]);
    // huge and tiny finite directions are traversed
    const rays = raysAt(m.positions, m.indices, 400, 17);
    for (const s of [1e300, 1e-300]) compareAll(m, { ...rays, directions: rays.directions.map((x) => x * s) });
  });

  it("many rays per call (castResident in chunks): the single-ray results", () => {
    const m = scanned();
    const tree = bvh.buildMesh(m.positions, m.indices);
    const p = placeMesh(tree, m.positions, m.indices);
    const r = residentOf(p.tree, p.positions, p.indices)!;
    const rays = raysAt(m.positions, m.indices, 3 * RAY_CHUNK + 17, 8);
    const one = new Float64Array(4);
    for (const any of [0, 1]) {
      for (let first = 0; first < rays.count; first += RAY_CHUNK) {
        const count = Math.min(RAY_CHUNK, rays.count - first);
        // a plain array of origins takes the same path
        castResident(
          r,
          first % 2 ? Array.from(rays.origins) : rays.origins,
          rays.directions,
          first,
          count,
          Infinity,
          any,
        );
        const h = results(r);
        const tris = Array.from({ length: count }, (_, i) => resultTriangle(r, i));
        const hs = Array.from({ length: count }, (_, i) => [...h.subarray(5 * i, 5 * i + 4)]);
        for (let i = 0; i < count; i++) {
          const o = rays.origins.subarray(3 * (first + i), 3 * (first + i) + 3);
          const d = rays.directions.subarray(3 * (first + i), 3 * (first + i) + 3);
          if (any) {
            expect(tris[i]! >= 0).toBe(raycastAnyResident(r, o, d, Infinity) === 1);
          } else {
            const tri = raycastResident(r, one, o, d, Infinity);
            expect(tris[i]).toBe(tri);
            if (tri >= 0) expect(hs[i]).toEqual([...one]);
          }
        }
      }
    }
  });

  it("property: random meshes of random triangles (any size, overlapping, degenerate) and random rays", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 200 }),
        fc.integer({ min: 0, max: 2 ** 31 }),
        fc.constantFrom(1e-6, 1, 1e6),
        (n, seed, scale) => {
          const rnd = seeded(seed);
          const positions = new Float32Array(9 * n);
          for (let i = 0; i < positions.length; i++) {
            const kind = rnd();
            positions[i] = kind < 0.05 ? 0 : kind < 0.1 && i > 3 ? positions[i - 3]! : (rnd() - 0.5) * scale;
          }
          const rays = raysAt(positions, identity(n), 200, seed + 1);
          compareAll({ positions }, rays, Number.POSITIVE_INFINITY, seed % 2 === 1);
        },
      ),
      { numRuns: 60 },
    );
  });

  it("writes no further than outHit's four numbers; leaves it alone on a miss", () => {
    const m = torusKnot(30, 6);
    const tree = bvh.buildMesh(m.positions, m.indices);
    const p = placeMesh(tree, m.positions, m.indices);
    const r = residentOf(p.tree, p.positions, p.indices)!;
    const buffer = new Float32Array(12).fill(9);
    const out = buffer.subarray(4, 8);
    // at the first triangle's centroid
    const c = [0, 1, 2].map(
      (k) =>
        (m.positions[3 * m.indices[0]! + k]! +
          m.positions[3 * m.indices[1]! + k]! +
          m.positions[3 * m.indices[2]! + k]!) /
        3,
    );
    expect(raycastResident(r, out, [0, 0, 5], [c[0]!, c[1]!, c[2]! - 5], Infinity)).toBeGreaterThanOrEqual(0);
    expect([...buffer.subarray(0, 4), ...buffer.subarray(8)]).toEqual(new Array(8).fill(9));
    out.fill(3);
    expect(raycastResident(r, out, [0, 0, 5], [0, 0, 1], Infinity)).toBe(-1);
    expect([...out]).toEqual([3, 3, 3, 3]);
  });

  it("placeMesh copies the inputs and leaves them alone; a tree of other lengths is refused; setBackend('js') takes the arrays off the wasm path", () => {
    const m = torusKnot(30, 6);
    const pos = m.positions.slice();
    const idx = m.indices.slice();
    const tree = bvh.buildMesh(m.positions, m.indices);
    const nodes = tree.nodes.slice();
    const p = placeMesh(tree, m.positions, m.indices);
    expect(p.positions).not.toBe(m.positions);
    expect(p.positions).toEqual(m.positions);
    expect(p.indices).toEqual(m.indices);
    expect(p.tree.nodes).toEqual(tree.nodes);
    expect(new Uint32Array(p.tree.links.buffer, p.tree.links.byteOffset, p.tree.links.length)).toEqual(
      new Uint32Array(tree.nodes.buffer),
    );
    expect(p.tree.items).toEqual(tree.items);
    expect(bvh.buildMesh(p.positions, p.indices).nodes).toEqual(nodes);
    expect(m.positions).toEqual(pos);
    expect(m.indices).toEqual(idx);
    expect(() => placeMesh(tree, m.positions.subarray(3), m.indices)).toThrow(RangeError);
    expect(() => placeMesh(tree, m.positions, m.indices.subarray(3))).toThrow(RangeError);
    expect(residentOf(p.tree, p.positions, p.indices)).toBeDefined();
    // only these very arrays
    expect(residentOf(tree, p.positions, p.indices)).toBeUndefined();
    expect(residentOf(p.tree, m.positions, p.indices)).toBeUndefined();
    expect(residentOf(p.tree, p.positions, m.indices)).toBeUndefined();
    expect(residentOf(p.tree, p.positions.subarray(0), p.indices)).toBeUndefined();
    batch.setBackend("js");
    expect(residentOf(p.tree, p.positions, p.indices)).toBeUndefined();
    batch.setBackend("wasm");
    expect(residentOf(p.tree, p.positions, p.indices)).toBeDefined();
  });
});

/** The boxes of a tree's topology over these positions, bottom-up in plain JavaScript: the refit reference. */
function referenceBoxes(tree: bvh.Tree, positions: Float32Array, indices: Indices): Float32Array {
  const nodes = tree.nodes.slice();
  const links = tree.links;
  const nv = positions.length / 3;
  const count = nodes.length / 28;
  for (let n = count - 1; n >= 0; n--) {
    for (let k = 0; k < 4; k++) {
      const w = links[28 * n + 24 + k]!;
      const lo = [Infinity, Infinity, Infinity];
      const hi = [-Infinity, -Infinity, -Infinity];
      if (w >= 0x80000000) {
        const first = w & 0x7ffffff;
        for (let j = first; j < first + ((w >>> 27) & 15); j++) {
          const t = tree.items[j]!;
          const v = [indices[3 * t]!, indices[3 * t + 1]!, indices[3 * t + 2]!];
          if (v.some((i) => i >= nv)) continue;
          const c = v.flatMap((i) => [positions[3 * i]!, positions[3 * i + 1]!, positions[3 * i + 2]!]);
          if (c.some(Number.isNaN)) continue;
          for (let a = 0; a < 3; a++) {
            lo[a] = Math.min(lo[a]!, c[a]!, c[3 + a]!, c[6 + a]!);
            hi[a] = Math.max(hi[a]!, c[a]!, c[3 + a]!, c[6 + a]!);
          }
        }
      } else {
        for (let a = 0; a < 3; a++)
          for (let j = 0; j < 4; j++) {
            lo[a] = Math.min(lo[a]!, nodes[28 * w + 4 * a + j]!);
            hi[a] = Math.max(hi[a]!, nodes[28 * w + 12 + 4 * a + j]!);
          }
      }
      for (let a = 0; a < 3; a++) {
        nodes[28 * n + 4 * a + k] = lo[a]!;
        nodes[28 * n + 12 + 4 * a + k] = hi[a]!;
      }
    }
  }
  return nodes;
}
