/**
 * Property tests for every export of glmx/bvh, derived from the export list (a new export without
 * a property fails the first test): random, structured and special inputs (0, −0, NaN, ±∞,
 * 1e±30, subnormals, the float32 extremes) for coordinates, origins and directions; number[],
 * Float32Array and Float64Array containers; outputs inside larger arrays, whose guard entries
 * must stay untouched; out aliasing an input. Each query is compared with brute force
 * (batch.raycastMesh on its js backend, closestOnTriangle over every triangle, batch.cullBoxes,
 * geometry.rayAABB), and every tree with the layout checker.
 */
import fc from "fast-check";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import { ceilToFloat32, floorToFloat32 } from "../src/bvh/boxes.js";
import { DEFAULT_LEAF_SIZE } from "../src/bvh/build.js";
import { closestOnTriangle, closestScratch } from "../src/bvh/closest.js";
import * as bvh from "../src/bvh.js";
import * as geometry from "../src/geometry.js";
import { checkTree, triangleBox } from "./harness/bvh.js";

const RUNS = { numRuns: Number(process.env.BVH_PROPERTY_RUNS ?? 150) };

beforeAll(() => batch.setBackend("js"));
afterAll(() => batch.setBackend("auto"));

const SPECIAL = [
  0,
  -0,
  Number.NaN,
  Number.POSITIVE_INFINITY,
  Number.NEGATIVE_INFINITY,
  1e30,
  -1e30,
  1e-30,
  5e-324,
  -1e-45,
  3.4e38,
  -3.4e38,
];
/** A coordinate: mostly ordinary, sometimes on a small grid (coincidences, collinear vertices), sometimes special. */
const coord = fc.oneof(
  { arbitrary: fc.double({ min: -10, max: 10, noNaN: true }), weight: 6 },
  { arbitrary: fc.integer({ min: -3, max: 3 }), weight: 3 },
  { arbitrary: fc.constantFrom(...SPECIAL), weight: 1 },
);
/** A mesh: 1–40 triangles over 3–30 vertices, indices sometimes past the end. */
const mesh = fc.tuple(fc.integer({ min: 3, max: 30 }), fc.integer({ min: 0, max: 40 })).chain(([nv, nt]) =>
  fc.record({
    positions: fc.array(coord, { minLength: 3 * nv, maxLength: 3 * nv }).map((a) => Float32Array.from(a)),
    indices: fc
      .array(
        fc.oneof(
          { arbitrary: fc.integer({ min: 0, max: nv - 1 }), weight: 20 },
          { arbitrary: fc.integer({ min: nv, max: nv + 5 }), weight: 1 },
        ),
        {
          minLength: 3 * nt,
          maxLength: 3 * nt,
        },
      )
      .map((a) => Uint32Array.from(a)),
  }),
);
const vec3 = fc.tuple(coord, coord, coord);
type Container = "arr" | "f32" | "f64";
const container = fc.constantFrom<Container>("arr", "f32", "f64");
const as = (c: Container, v: readonly number[]) =>
  c === "arr" ? [...v] : c === "f32" ? Float32Array.from(v) : Float64Array.from(v);

/** An output of length n inside a guarded array: [guard×2, out×n, guard×2]; returns the view and a check of the guards. */
function guarded(
  n: number,
  F: Float32ArrayConstructor | Float64ArrayConstructor | Int32ArrayConstructor | Uint8ArrayConstructor = Float64Array,
) {
  const all = new F(n + 4).fill(7);
  return {
    out: all.subarray(2, 2 + n),
    intact: () => all[0] === 7 && all[1] === 7 && all[n + 2] === 7 && all[n + 3] === 7,
  };
}

function bruteRay(m: { positions: Float32Array; indices: Uint32Array }, o: ArrayLike<number>, d: ArrayLike<number>) {
  const out = new Float64Array(4);
  const tri = m.indices.length >= 3 ? batch.raycastMesh(out, o as number[], d as number[], m.positions, m.indices) : -1;
  return { tri, out };
}

function bruteClosest(m: { positions: Float32Array; indices: Uint32Array }, p: readonly number[]) {
  const nv = m.positions.length / 3;
  let tri = -1;
  let d2 = Number.POSITIVE_INFINITY;
  let q: number[] = [];
  const v = new Float64Array(12);
  for (let t = 0; t < m.indices.length / 3; t++) {
    const ix = [0, 1, 2].map((k) => m.indices[3 * t + k]!);
    if (ix.some((i) => i >= nv)) continue;
    v.set(p, 0);
    for (let k = 0; k < 3; k++) v.set(m.positions.subarray(3 * ix[k]!, 3 * ix[k]! + 3), 3 + 3 * k);
    const d = closestOnTriangle(v);
    if (d < d2) {
      d2 = d;
      tri = t;
      q = Array.from(closestScratch);
    }
  }
  return { tri, d2, q };
}

const boxesArb = fc
  .integer({ min: 0, max: 60 })
  .chain((n) =>
    fc.array(
      fc.oneof(
        { arbitrary: fc.double({ min: -20, max: 20, noNaN: true }), weight: 8 },
        { arbitrary: fc.constantFrom(...SPECIAL), weight: 1 },
      ),
      { minLength: 6 * n, maxLength: 6 * n },
    ),
  )
  .map((a) => Float32Array.from(a));
const planesArb = fc.array(
  fc.oneof(
    { arbitrary: fc.double({ min: -2, max: 2, noNaN: true }), weight: 8 },
    { arbitrary: fc.constantFrom(...SPECIAL), weight: 1 },
  ),
  { minLength: 24, maxLength: 24 },
);

/** One property per export. */
const PROPERTIES: Record<string, () => void> = {
  buildMesh: () =>
    fc.assert(
      fc.property(
        mesh,
        fc.constantFrom(undefined, 1, 3, 15),
        fc.constantFrom<"sah" | "center" | undefined>("sah", "center", undefined),
        (m, leafSize, strategy) => {
          const before = [m.positions.slice(), m.indices.slice()];
          const tree = bvh.buildMesh(m.positions, m.indices, { leafSize, strategy });
          checkTree(tree, triangleBox(m.positions, m.indices), leafSize ?? DEFAULT_LEAF_SIZE);
          expect([m.positions, m.indices]).toEqual(before);
        },
      ),
      RUNS,
    ),
  raycast: () =>
    fc.assert(
      fc.property(mesh, vec3, vec3, container, fc.boolean(), (m, o, d, c, alias) => {
        const tree = bvh.buildMesh(m.positions, m.indices);
        // the values as the container holds them
        const oc = as(c, o);
        const dc = as(c, d);
        const want = bruteRay(m, oc, dc);
        const g = guarded(4);
        let origin: ArrayLike<number> = oc;
        if (alias) {
          // out aliasing the origin: read before written
          g.out.set(oc);
          origin = g.out;
        }
        const got = bvh.raycast(g.out, origin as number[], dc as number[], tree, m.positions, m.indices);
        expect(got).toBe(want.tri);
        if (got >= 0) expect(Array.from(g.out)).toEqual(Array.from(want.out));
        expect(g.intact()).toBe(true);
      }),
      RUNS,
    ),
  raycastAny: () =>
    fc.assert(
      fc.property(
        mesh,
        vec3,
        vec3,
        fc.oneof(fc.double({ min: 0, max: 30, noNaN: true }), fc.constantFrom(...SPECIAL)),
        (m, o, d, tMax) => {
          const tree = bvh.buildMesh(m.positions, m.indices);
          const want = bruteRay(m, o, d);
          expect(bvh.raycastAny(o, d, tree, m.positions, m.indices, tMax)).toBe(want.tri >= 0 && want.out[0]! <= tMax);
        },
      ),
      RUNS,
    ),
  raycastMany: () =>
    fc.assert(
      fc.property(
        mesh,
        fc.array(fc.tuple(vec3, vec3), { minLength: 0, maxLength: 8 }),
        fc.integer({ min: 0, max: 8 }),
        (m, rays, room) => {
          const tree = bvh.buildMesh(m.positions, m.indices);
          const hits = guarded(4 * room);
          const tris = guarded(room, Int32Array);
          const count = bvh.raycastMany(
            hits.out as Float64Array,
            tris.out as Int32Array,
            Float64Array.from(rays.flatMap(([o]) => o)),
            Float32Array.from(rays.flatMap(([, d]) => d)),
            tree,
            m.positions,
            m.indices,
          );
          expect(hits.intact() && tris.intact()).toBe(true);
          const n = Math.min(room, rays.length);
          let want = 0;
          for (let r = 0; r < n; r++) {
            const b = bruteRay(m, rays[r]![0], Float32Array.from(rays[r]![1]));
            expect(tris.out[r]).toBe(b.tri);
            if (b.tri >= 0) want++;
          }
          expect(count).toBe(want);
        },
      ),
      RUNS,
    ),
  closestPoint: () =>
    fc.assert(
      fc.property(
        mesh,
        vec3,
        container,
        fc.oneof(fc.constant(undefined), fc.double({ min: 0, max: 20, noNaN: true })),
        (m, p, c, maxDistance) => {
          const tree = bvh.buildMesh(m.positions, m.indices);
          // the point as the container holds it
          const pc = Array.from(as(c, p));
          const want = bruteClosest(m, pc);
          const g = guarded(4);
          const got = bvh.closestPoint(g.out, as(c, p) as number[], tree, m.positions, m.indices, maxDistance);
          const d = Math.sqrt(want.d2);
          if (want.tri >= 0 && !(d <= (maxDistance ?? Number.POSITIVE_INFINITY))) expect(got).toBe(-1);
          else {
            expect(got).toBe(want.tri);
            if (got >= 0) expect(Array.from(g.out)).toEqual([...want.q, d]);
          }
          expect(g.intact()).toBe(true);
        },
      ),
      RUNS,
    ),
  refit: () =>
    fc.assert(
      fc.property(mesh, fc.array(coord, { minLength: 90, maxLength: 90 }), (m, moves) => {
        const tree = bvh.buildMesh(m.positions, m.indices);
        const moved = m.positions.map((x, i) => x + moves[i % 90]!);
        expect(bvh.refit(tree, moved, m.indices)).toBe(true);
        checkTree(tree, triangleBox(moved, m.indices), DEFAULT_LEAF_SIZE);
        expect(bvh.refit(tree, moved.subarray(3), m.indices)).toBe(false);
      }),
      RUNS,
    ),
  buildBoxes: () =>
    fc.assert(
      fc.property(boxesArb, (boxes) => {
        const tree = bvh.buildBoxes(boxes);
        checkTree(tree, boxBounds(boxes), DEFAULT_LEAF_SIZE);
      }),
      RUNS,
    ),
  refitBoxes: () =>
    fc.assert(
      fc.property(boxesArb, fc.double({ min: -5, max: 5, noNaN: true }), (boxes, shift) => {
        const tree = bvh.buildBoxes(boxes);
        const moved = boxes.map((x, i) => (i % 6 < 3 ? x + shift * (i % 7) : x));
        expect(bvh.refitBoxes(tree, moved)).toBe(true);
        checkTree(tree, boxBounds(moved), DEFAULT_LEAF_SIZE);
      }),
      RUNS,
    ),
  cullBoxes: () =>
    fc.assert(
      fc.property(boxesArb, planesArb, fc.integer({ min: 0, max: 70 }), (boxes, planes, room) => {
        const tree = bvh.buildBoxes(boxes);
        const g = guarded(room, Uint8Array);
        const want = new Uint8Array(room).fill(7);
        const a = bvh.cullBoxes(g.out as Uint8Array, tree, boxes, planes);
        const b = batch.cullBoxes(want, boxes, planes, tree.itemCount);
        expect(a).toBe(b);
        const n = Math.min(room, tree.itemCount);
        expect(Array.from(g.out.subarray(0, n))).toEqual(Array.from(want.subarray(0, n)));
        expect(g.intact()).toBe(true);
      }),
      RUNS,
    ),
  placeMesh: () =>
    fc.assert(
      fc.property(
        mesh,
        fc.array(fc.tuple(vec3, vec3), { minLength: 1, maxLength: 6 }),
        fc.boolean(),
        (m, rays, leaf) => {
          const tree = bvh.buildMesh(m.positions, m.indices);
          const before = [m.positions.slice(), m.indices.slice()];
          batch.setBackend("auto");
          try {
            const placed = bvh.placeMesh(tree, m.positions, m.indices, { leafTriangles: leaf });
            expect([m.positions, m.indices]).toEqual(before);
            expect(Array.from(placed.positions)).toEqual(Array.from(m.positions));
            // the placed arrays' queries (wasm where the engine has SIMD) give brute force's answers
            for (const [o, d] of rays) {
              const want = bruteRay(m, o, d);
              const out = new Float64Array(4);
              expect(bvh.raycast(out, o, d, placed.tree, placed.positions, placed.indices)).toBe(want.tri);
              if (want.tri >= 0) expect(Array.from(out)).toEqual(Array.from(want.out));
              const c = bruteClosest(m, o);
              expect(bvh.closestPoint(out, o, placed.tree, placed.positions, placed.indices)).toBe(c.tri);
            }
          } finally {
            batch.setBackend("js");
          }
        },
      ),
      { numRuns: Math.ceil(RUNS.numRuns / 3) },
    ),
  placeBoxes: () =>
    fc.assert(
      fc.property(boxesArb, planesArb, (boxes, planes) => {
        const tree = bvh.buildBoxes(boxes);
        const before = boxes.slice();
        const want = new Uint8Array(tree.itemCount);
        const b = batch.cullBoxes(want, boxes, planes, tree.itemCount);
        batch.setBackend("auto");
        try {
          const placed = bvh.placeBoxes(tree, boxes);
          expect(boxes).toEqual(before);
          const got = new Uint8Array(tree.itemCount);
          expect(bvh.cullBoxes(got, placed.tree, placed.boxes, planes)).toBe(b);
          expect(Array.from(got)).toEqual(Array.from(want));
        } finally {
          batch.setBackend("js");
        }
      }),
      { numRuns: Math.ceil(RUNS.numRuns / 3) },
    ),
  raycastBoxes: () =>
    fc.assert(
      fc.property(boxesArb, vec3, vec3, container, (boxes, o0, d0, c) => {
        const tree = bvh.buildBoxes(boxes);
        const o = Array.from(as(c, o0));
        const d = Array.from(as(c, d0));
        let box = -1;
        let best = Number.POSITIVE_INFINITY;
        for (let b = 0; b < tree.itemCount; b++) {
          const q = 6 * b;
          const aabb = [0, 1, 2]
            .map((a) => boxes[q + a]! - boxes[q + 3 + a]!)
            .concat([0, 1, 2].map((a) => boxes[q + a]! + boxes[q + 3 + a]!));
          const t = geometry.rayAABB(o, d, aabb);
          if (t !== null && t < best) {
            best = t;
            box = b;
          }
        }
        const g = guarded(4);
        expect(bvh.raycastBoxes(g.out, as(c, o) as number[], as(c, d) as number[], tree, boxes)).toBe(box);
        if (box >= 0) expect(g.out[0]).toBe(best);
        expect(g.intact()).toBe(true);
      }),
      RUNS,
    ),
  // the GPU side (src/bvh/wgsl.ts; the WGSL itself runs in test/browser/bvh-webgpu.test.ts)
  wgslArrays: () =>
    fc.assert(
      fc.property(mesh, fc.constantFrom("u32", "u16", "none"), (m, kind) => {
        const indices = kind === "u32" ? m.indices : kind === "u16" ? Uint16Array.from(m.indices) : undefined;
        const tree = bvh.buildMesh(m.positions, indices);
        const a = bvh.wgslArrays(tree, m.positions, indices);
        for (const array of [a.nodes, a.items, a.positions, a.indices]) {
          expect(array.byteLength % 4).toBe(0);
          expect(array.byteLength).toBeGreaterThanOrEqual(4);
        }
        expect(a.nodes).toBe(tree.nodes);
        expect(a.positions).toBe(m.positions);
        expect(Array.from(a.items.subarray(0, tree.itemCount))).toEqual(Array.from(tree.items));
        expect(a.indexFormat).toBe(kind === "u32" ? 32 : kind === "u16" ? 16 : 0);
        if (indices?.length) expect(Array.from(a.indices.subarray(0, indices.length))).toEqual(Array.from(indices));
        // a tree built over other positions is refused
        expect(() => bvh.wgslArrays(tree, m.positions.subarray(3), indices)).toThrow(TypeError);
      }),
      RUNS,
    ),
  wgslBindings: () =>
    fc.assert(
      fc.property(
        fc.nat(64),
        fc.nat(64),
        fc.constantFrom(-1, 0.5, Number.NaN, Number.POSITIVE_INFINITY),
        (g, b, bad) => {
          const lines = bvh.wgslBindings(g, b).trim().split("\n");
          expect(
            lines.map((l) =>
              l
                .match(/^@group\((\d+)\) @binding\((\d+)\)/)!
                .slice(1)
                .map(Number),
            ),
          ).toEqual([0, 1, 2, 3].map((k) => [g, b + k]));
          expect(() => bvh.wgslBindings(bad, b)).toThrow(RangeError);
          expect(() => bvh.wgslBindings(g, bad)).toThrow(RangeError);
        },
      ),
      RUNS,
    ),
};

/** The layout's bounds of box b, from its text: c ∓ |e| rounded outward; infinite where a bound is NaN. */
function boxBounds(boxes: Float32Array) {
  return (b: number) => {
    const v = Array.from(boxes.subarray(6 * b, 6 * b + 6));
    const lo = [0, 1, 2].map((a) => v[a]! - Math.abs(v[a + 3]!));
    const hi = [0, 1, 2].map((a) => v[a]! + Math.abs(v[a + 3]!));
    if ([...lo, ...hi].some(Number.isNaN)) return [-Infinity, -Infinity, -Infinity, Infinity, Infinity, Infinity];
    return lo.map(floorToFloat32).concat(hi.map(ceilToFloat32));
  };
}

describe("glmx/bvh properties", () => {
  it("every exported function has a property (derived from the export list)", () => {
    const functions = Object.entries(bvh)
      .filter(([, v]) => typeof v === "function")
      .map(([k]) => k)
      .sort();
    expect(Object.keys(PROPERTIES).sort()).toEqual(functions);
  });
  it.each(Object.keys(PROPERTIES))("%s", (name) => PROPERTIES[name]!());
});
