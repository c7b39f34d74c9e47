/**
 * Box trees (src/bvh/boxes.ts): the outward rounding against exact comparison; buildBoxes laid
 * out as src/bvh/layout.ts says; cullBoxes is batch.cullBoxes (js backend) bit for bit, in
 * 0s and 1s and count, on frusta of every kind and on boxes placed on, just inside and just
 * outside the planes; raycastBoxes is the nearest of geometry.rayAABB over every box (lowest
 * number among equal t), also from inside boxes and with zero direction components;
 * refitBoxes keeps both exact; bad input.
 */
import fc from "fast-check";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import { ceilToFloat32, floorToFloat32 } from "../src/bvh/boxes.js";
import { DEFAULT_LEAF_SIZE } from "../src/bvh/build.js";
import * as bvh from "../src/bvh.js";
import * as geometry from "../src/geometry.js";
import * as mat4 from "../src/mat4.js";
import { bandScene, checkTree, frusta, type ItemBox, randomBoxes } from "./harness/bvh.js";
import { seeded } from "./harness/seeded.js";

beforeAll(() => batch.setBackend("js"));
afterAll(() => batch.setBackend("auto"));

/** The layout's bounds of box b, written from its text: c ∓ |e| rounded outward, infinite for NaN. */
function boxItemBox(boxes: Float32Array): ItemBox {
  return (b) => {
    const v = Array.from(boxes.subarray(6 * b, 6 * b + 6));
    if (v.some(Number.isNaN)) return [-Infinity, -Infinity, -Infinity, Infinity, Infinity, Infinity];
    const out: number[] = [];
    for (let a = 0; a < 3; a++) out[a] = floorToFloat32(v[a]! - Math.abs(v[a + 3]!));
    for (let a = 0; a < 3; a++) out[a + 3] = ceilToFloat32(v[a]! + Math.abs(v[a + 3]!));
    return out;
  };
}

function expectCullsAsBatch(
  tree: bvh.Tree,
  boxes: Float32Array,
  planes: ArrayLike<number>,
  outLength = tree.itemCount,
): void {
  const got = new Uint8Array(outLength).fill(7);
  const want = new Uint8Array(outLength).fill(7);
  const a = bvh.cullBoxes(got, tree, boxes, planes);
  const b = batch.cullBoxes(want, boxes, planes, tree.itemCount);
  expect(a).toBe(b);
  let first = -1;
  for (let i = 0; i < outLength && first < 0; i++) if (got[i] !== want[i]) first = i;
  expect(first).toBe(-1);
}

describe("outward rounding to float32", () => {
  const nextUp32 = (f: number) => {
    const v = new Float32Array([f]);
    const u = new Uint32Array(v.buffer);
    if (f === 0) return 2 ** -149;
    u[0] = f > 0 ? u[0]! + 1 : u[0]! - 1;
    return v[0]!;
  };
  it("floorToFloat32(v) is the largest float32 ≤ v, ceilToFloat32(v) the smallest ≥ v", () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.double({ noNaN: true }),
          fc.double({ min: -1e-40, max: 1e-40, noNaN: true }),
          fc.double({ min: -4e38, max: 4e38, noNaN: true }),
        ),
        (v) => {
          const f = floorToFloat32(v);
          expect(Math.fround(f)).toBe(f);
          expect(f <= v).toBe(true);
          if (v < 3.4028234663852886e38) expect(nextUp32(f) > v).toBe(true);
          const c = ceilToFloat32(v);
          expect(Math.fround(c)).toBe(c);
          expect(c >= v).toBe(true);
          expect(-floorToFloat32(-v)).toBe(c);
        },
      ),
      { numRuns: 20000 },
    );
    expect(floorToFloat32(Number.NaN)).toBeNaN();
  });
});

describe("buildBoxes", () => {
  it("lays the tree out as the layout says, NaN boxes and negative extents included", () => {
    const boxes = randomBoxes(5000, 1);
    boxes[6 * 17 + 2] = Number.NaN;
    boxes[6 * 99 + 4] = -3;
    boxes[6 * 1000 + 3] = Number.POSITIVE_INFINITY;
    const tree = bvh.buildBoxes(boxes);
    expect(tree.kind).toBe("boxes");
    expect(tree.itemCount).toBe(5000);
    checkTree(tree, boxItemBox(boxes), DEFAULT_LEAF_SIZE);
    const part = bvh.buildBoxes(boxes, 1234, { leafSize: 3, strategy: "center" });
    expect(part.itemCount).toBe(1234);
    checkTree(part, boxItemBox(boxes), 3);
    expect(bvh.buildBoxes(boxes, -4).itemCount).toBe(0);
  });
});

describe("cullBoxes", () => {
  const boxes = randomBoxes(20000, 2);
  const tree = bvh.buildBoxes(boxes);
  it("is batch.cullBoxes bit for bit on 40 frusta", () => {
    for (const planes of frusta()) expectCullsAsBatch(tree, boxes, planes);
  });
  it("on boxes whose positive or negative vertex lies on a plane, or 1 ulp either side", () => {
    const rnd = seeded(5);
    for (const planes of frusta().slice(0, 12)) {
      const b = randomBoxes(3000, 6);
      // move boxes so that a plane passes through a corner, exactly or nearly (float32 steps)
      for (let i = 0; i < 3000; i++) {
        const j = 4 * Math.floor(rnd() * 6);
        const [a, bb, c, d] = [planes[j]!, planes[j + 1]!, planes[j + 2]!, planes[j + 3]!];
        const q = 6 * i;
        const n2 = a * a + bb * bb + c * c;
        if (!(n2 > 0)) continue;
        const f =
          a * b[q]! +
          bb * b[q + 1]! +
          c * b[q + 2]! +
          d +
          (Math.abs(a) * b[q + 3]! + Math.abs(bb) * b[q + 4]! + Math.abs(c) * b[q + 5]!);
        // along the normal by −f / |n|²: the positive vertex onto the plane (rounded to float32)
        for (let k = 0; k < 3; k++) b[q + k] = b[q + k]! - (f * [a, bb, c][k]!) / n2;
        const steps = Math.floor(rnd() * 5) - 2;
        for (let s = 0; s < Math.abs(steps); s++) {
          const k = Math.floor(rnd() * 3);
          const v = new Float32Array([b[q + k]!]);
          const u = new Int32Array(v.buffer);
          u[0] = u[0]! + (steps > 0 ? 1 : -1);
          b[q + k] = v[0]!;
        }
      }
      const t = bvh.buildBoxes(b);
      expectCullsAsBatch(t, b, planes);
    }
  });
  it("on dyadic planes through boxes exactly (f = 0 in exact arithmetic), and 2⁻²⁰ either side", () => {
    // planes with few-bit coefficients and boxes on a dyadic grid: every product and sum exact
    const planes = new Float64Array([
      1, 0, 0, 8, -1, 0, 0, 8, 0, 0.5, 0.5, 6, 0, -1, 0, 7.5, 0.25, 0, -1, 9, 0, 0, 1, 10,
    ]);
    const rnd = seeded(14);
    const n = 4000;
    const b = new Float32Array(6 * n);
    for (let i = 0; i < n; i++) {
      const q = 6 * i;
      for (let a = 0; a < 3; a++) b[q + a] = Math.round((rnd() * 32 - 16) * 64) / 64;
      for (let a = 0; a < 3; a++) b[q + 3 + a] = Math.round(rnd() * 2 * 64) / 64;
      // put the positive vertex of plane j exactly on it (or 2⁻²⁰ off): shift along the axis with a nonzero coefficient
      const j = 4 * Math.floor(rnd() * 6);
      const axis = [0, 1, 2].find((k) => planes[j + k] !== 0)!;
      const coef = planes[j + axis]!;
      const f =
        planes[j]! * b[q]! +
        planes[j + 1]! * b[q + 1]! +
        planes[j + 2]! * b[q + 2]! +
        planes[j + 3]! +
        (Math.abs(planes[j]!) * b[q + 3]! +
          Math.abs(planes[j + 1]!) * b[q + 4]! +
          Math.abs(planes[j + 2]!) * b[q + 5]!);
      const off = [0, 0, 2 ** -20, -(2 ** -20)][i % 4]!;
      b[q + axis] = b[q + axis]! - f / coef + off;
    }
    const t = bvh.buildBoxes(b);
    expectCullsAsBatch(t, b, planes);
    const v = new Uint8Array(n);
    const visible = bvh.cullBoxes(v, t, b, planes);
    expect(visible).toBeGreaterThan(n / 10);
    expect(visible).toBeLessThan(n);
  });
  it("keeps boxes outside a plane by less than the js backend's band (CULL_JS_SLACK), as batch.cullBoxes does", () => {
    const { planes, boxes: b, inBand } = bandScene();
    const want = new Uint8Array(b.length / 6);
    batch.cullBoxes(want, b, planes);
    for (const i of inBand) expect(want[i]).toBe(1);
    expectCullsAsBatch(bvh.buildBoxes(b), b, planes);
  });
  it("2% visible, all visible, none visible", () => {
    const view = mat4.lookAt(new Float64Array(16), [0, 0, 0], [1, 0, 0], [0, 1, 0]);
    const narrow = mat4.multiply(
      new Float64Array(16),
      mat4.perspectiveNO(new Float64Array(16), 0.25, 1, 0.1, 1000),
      view,
    );
    const planes = new Float64Array(24);
    mat4.getFrustumPlanesNO(planes, narrow);
    const v = new Uint8Array(tree.itemCount);
    const some = bvh.cullBoxes(v, tree, boxes, planes);
    expect(some).toBeGreaterThan(0);
    expect(some).toBeLessThan(tree.itemCount / 10);
    expectCullsAsBatch(tree, boxes, planes);
    const all = new Float64Array([
      1, 0, 0, 1e6, -1, 0, 0, 1e6, 0, 1, 0, 1e6, 0, -1, 0, 1e6, 0, 0, 1, 1e6, 0, 0, -1, 1e6,
    ]);
    expect(bvh.cullBoxes(v, tree, boxes, all)).toBe(tree.itemCount);
    expectCullsAsBatch(tree, boxes, all);
    const none = all.slice();
    none[3] = -1e6;
    expect(bvh.cullBoxes(v, tree, boxes, none)).toBe(0);
    expectCullsAsBatch(tree, boxes, none);
  });
  it("NaN boxes are kept, NaN planes keep everything, an infinite far plane [0, 0, 0, 1] keeps all; a short outVisible is not overrun", () => {
    const b = randomBoxes(3000, 8);
    for (let i = 0; i < 3000; i += 97) b[6 * i + (i % 6)] = Number.NaN;
    b[6 * 5 + 3] = -2;
    const t = bvh.buildBoxes(b);
    for (const planes of frusta().slice(0, 6)) expectCullsAsBatch(t, b, planes);
    const nanPlanes = frusta()[0]!.slice();
    nanPlanes[9] = Number.NaN;
    expectCullsAsBatch(t, b, nanPlanes);
    const far = frusta()[0]!.slice();
    far.set([0, 0, 0, 1], 20);
    expectCullsAsBatch(t, b, far);
    const short = new Uint8Array(1000).fill(9);
    const planes = frusta()[1]!;
    const n = bvh.cullBoxes(short.subarray(0, 500), t, b, planes);
    expect(short.subarray(500).every((x) => x === 9)).toBe(true);
    const want = new Uint8Array(500);
    expect(n).toBe(batch.cullBoxes(want, b, planes, t.itemCount));
    expect(short.subarray(0, 500)).toEqual(want);
  });
  it("a tree over more boxes than given: 0, nothing written", () => {
    const out = new Uint8Array(tree.itemCount).fill(4);
    expect(bvh.cullBoxes(out, tree, boxes.subarray(6), frusta()[0]!)).toBe(0);
    expect(out.every((x) => x === 4)).toBe(true);
    expect(bvh.cullBoxes(out, bvh.buildMesh(new Float32Array(9)), boxes, frusta()[0]!)).toBe(0);
  });
});

/** Brute force: rayAABB over every box, the nearest finite t, the lowest number among equal t. */
function bruteBoxes(
  boxes: Float32Array,
  n: number,
  o: ArrayLike<number>,
  d: ArrayLike<number>,
): { box: number; t: number } {
  let box = -1;
  let best = Number.POSITIVE_INFINITY;
  for (let b = 0; b < n; b++) {
    const q = 6 * b;
    const aabb = [0, 1, 2]
      .map((a) => boxes[q + a]! - boxes[q + 3 + a]!)
      .concat([0, 1, 2].map((a) => boxes[q + a]! + boxes[q + 3 + a]!));
    const t = geometry.rayAABB(o as number[], d as number[], aabb);
    if (t !== null && t < best) {
      best = t;
      box = b;
    }
  }
  return { box, t: best };
}

describe("raycastBoxes", () => {
  it("is the nearest of geometry.rayAABB over every box, on rays at corners, edges, faces, from inside, axis-aligned", () => {
    const boxes = randomBoxes(3000, 11, 40, 2);
    boxes[6 * 3 + 1] = Number.NaN;
    boxes[6 * 7 + 4] = -1;
    const tree = bvh.buildBoxes(boxes);
    const rnd = seeded(12);
    const out = new Float64Array(4);
    let hits = 0;
    let inside = 0;
    for (let r = 0; r < 4000; r++) {
      const b = Math.floor(rnd() * 3000);
      const q = 6 * b;
      // a corner, an edge point, a face point or the centre of box b
      const target = [0, 1, 2].map((a) => {
        const s =
          r % 4 === 0
            ? rnd() < 0.5
              ? -1
              : 1
            : r % 4 === 1
              ? a === 0
                ? rnd() * 2 - 1
                : rnd() < 0.5
                  ? -1
                  : 1
              : r % 4 === 2
                ? a === 0
                  ? 1
                  : rnd() * 2 - 1
                : 0;
        return boxes[q + a]! + s * boxes[q + 3 + a]!;
      });
      const o = r % 7 === 0 ? [boxes[q]!, boxes[q + 1]!, boxes[q + 2]!] : target.map((x) => x + (rnd() * 2 - 1) * 60);
      const d = target.map((x, a) => (r % 7 === 0 ? rnd() - 0.5 : x - o[a]!));
      if (r % 11 === 0) d[r % 3] = 0;
      out.fill(-1);
      const got = bvh.raycastBoxes(out, o, d, tree, boxes);
      const want = bruteBoxes(boxes, 3000, o, d);
      expect(got).toBe(want.box);
      if (got >= 0) {
        hits++;
        if (want.t === 0) inside++;
        expect(out[0]).toBe(want.t);
        expect(Array.from(out.subarray(1))).toEqual([0, 1, 2].map((a) => o[a]! + want.t * d[a]!));
      } else expect(Array.from(out)).toEqual([-1, -1, -1, -1]);
    }
    expect(hits).toBeGreaterThan(2000);
    expect(inside).toBeGreaterThan(100);
  });
  it("a zero direction gives the lowest-numbered box holding the origin; NaN and infinite rays are brute force's", () => {
    const boxes = randomBoxes(500, 13, 5, 2);
    const tree = bvh.buildBoxes(boxes);
    const out = new Float64Array(4);
    for (const [o, d] of [
      [
        [0.1, 0.2, 0.3],
        [0, 0, 0],
      ],
      [
        [0, 0, 0],
        [Number.NaN, 1, 0],
      ],
      [
        [Number.POSITIVE_INFINITY, 0, 0],
        [-1, 0, 0],
      ],
      [
        [0, 0, 0],
        [1e-320, 0, 0],
      ],
    ] as const) {
      expect(bvh.raycastBoxes(out, o, d, tree, boxes)).toBe(bruteBoxes(boxes, 500, o, d).box);
    }
  });
});

describe("refitBoxes", () => {
  it("after moving the boxes: the layout holds, culling and rays are exact; fewer boxes: false", () => {
    const boxes = randomBoxes(8000, 21);
    const tree = bvh.buildBoxes(boxes);
    const moved = boxes.slice();
    const rnd = seeded(22);
    for (let i = 0; i < moved.length; i += 6)
      for (let a = 0; a < 3; a++) moved[i + a] = moved[i + a]! + (rnd() - 0.5) * 30;
    moved[6 * 40] = Number.NaN;
    expect(bvh.refitBoxes(tree, moved)).toBe(true);
    checkTree(tree, boxItemBox(moved), DEFAULT_LEAF_SIZE);
    for (const planes of frusta().slice(0, 10)) expectCullsAsBatch(tree, moved, planes);
    const out = new Float64Array(4);
    for (let r = 0; r < 500; r++) {
      const o = [rnd() * 200 - 100, rnd() * 200 - 100, 120];
      const d = [rnd() - 0.5, rnd() - 0.5, -1];
      expect(bvh.raycastBoxes(out, o, d, tree, moved)).toBe(bruteBoxes(moved, 8000, o, d).box);
    }
    expect(bvh.refitBoxes(tree, moved.subarray(6))).toBe(false);
  });
});
