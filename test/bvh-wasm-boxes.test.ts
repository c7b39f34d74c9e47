/**
 * Box trees on wasm SIMD (src/bvh/wasm.ts placeBoxes, src/bvh/traverse.wat cullBoxes): on boxes
 * placed by placeBoxes, bvh.cullBoxes gives batch.cullBoxes' js answers (0s and 1s, and the
 * count) bit for bit, through both of the kernel's modes (a view that keeps most boxes, and one
 * that keeps few): frusta of every kind, boxes on the planes and one float32 step either side,
 * dyadic planes exactly through boxes, NaN boxes and planes, huge and tiny scenes, a short
 * outVisible, planes in any array; after refitBoxes on the placed arrays; garbage trees never
 * trap; batch.setBackend("js") takes them off the wasm path.
 */
import { afterEach, describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import { residentBoxesOf } from "../src/bvh/wasm.js";
import * as bvh from "../src/bvh.js";
import * as mat4 from "../src/mat4.js";
import { bandScene, frusta, randomBoxes } from "./harness/bvh.js";
import { seeded } from "./harness/seeded.js";

afterEach(() => batch.setBackend("auto"));

/** bvh.cullBoxes on the placed arrays against batch.cullBoxes on the js backend. */
function expectCullsAsBatch(
  placed: { tree: bvh.Tree; boxes: Float32Array },
  boxes: Float32Array,
  planes: ArrayLike<number>,
  outLength = placed.tree.itemCount,
): number {
  expect(residentBoxesOf(placed.tree, placed.boxes)).toBeDefined();
  const got = new Uint8Array(outLength + 8).fill(7);
  const want = new Uint8Array(outLength).fill(7);
  const a = bvh.cullBoxes(got.subarray(0, outLength), placed.tree, placed.boxes, planes);
  batch.setBackend("js");
  const b = batch.cullBoxes(want, boxes, planes, Math.min(outLength, placed.tree.itemCount));
  batch.setBackend("auto");
  expect(a).toBe(b);
  let first = -1;
  for (let i = 0; i < outLength && first < 0; i++) if (got[i] !== want[i]) first = i;
  expect(first).toBe(-1);
  expect([...got.subarray(outLength)]).toEqual(new Array(8).fill(7));
  return a;
}

describe("placeBoxes + the wasm cull", () => {
  const boxes = randomBoxes(20000, 2, 100, 1, true);
  const tree = bvh.buildBoxes(boxes);
  const placed = bvh.placeBoxes(tree, boxes);

  it("is batch.cullBoxes bit for bit on 32 frusta, planes as Float64Array, Float32Array and number[]", () => {
    for (const planes of frusta()) {
      expectCullsAsBatch(placed, boxes, planes);
      expectCullsAsBatch(placed, boxes, Float32Array.from(planes));
      expectCullsAsBatch(placed, boxes, Array.from(planes));
    }
  });

  it("keeps boxes outside a plane by less than the js backend's band, as batch.cullBoxes does", () => {
    const { planes, boxes: b, inBand } = bandScene();
    const t = bvh.buildBoxes(b);
    const got = new Uint8Array(b.length / 6);
    bvh.cullBoxes(got, t, b, planes);
    for (const i of inBand) expect(got[i]).toBe(1);
    expectCullsAsBatch(bvh.placeBoxes(t, b), b, planes);
  });

  it("both modes: a view that keeps most boxes and one that keeps few, all and none", () => {
    const wide = mat4.multiply(
      new Float64Array(16),
      mat4.perspectiveNO(new Float64Array(16), 2.6, 1, 0.1, 1000),
      mat4.lookAt(new Float64Array(16), [0, 0, 300], [0, 0, 0], [0, 1, 0]),
    );
    const most = expectCullsAsBatch(placed, boxes, mat4.getFrustumPlanesNO(new Float64Array(24), wide));
    expect(most).toBeGreaterThan(0.8 * tree.itemCount);
    const narrow = mat4.multiply(
      new Float64Array(16),
      mat4.perspectiveNO(new Float64Array(16), 0.25, 1, 0.1, 1000),
      mat4.lookAt(new Float64Array(16), [0, 0, 0], [1, 0, 0], [0, 1, 0]),
    );
    const few = expectCullsAsBatch(placed, boxes, mat4.getFrustumPlanesNO(new Float64Array(24), narrow));
    expect(few).toBeGreaterThan(0);
    expect(few).toBeLessThan(0.1 * tree.itemCount);
    const all = [1, 0, 0, 1e6, -1, 0, 0, 1e6, 0, 1, 0, 1e6, 0, -1, 0, 1e6, 0, 0, 1, 1e6, 0, 0, -1, 1e6];
    expect(expectCullsAsBatch(placed, boxes, all)).toBe(tree.itemCount);
    const none = all.slice();
    none[3] = -1e6;
    expect(expectCullsAsBatch(placed, boxes, none)).toBe(0);
  });

  it("boxes whose positive or negative vertex lies on a plane, or one float32 step either side; dyadic planes exactly through boxes", () => {
    const rnd = seeded(5);
    for (const planes of frusta().slice(0, 12)) {
      const b = randomBoxes(3000, 6, 100, 1, true);
      for (let i = 0; i < 3000; i++) {
        const j = 4 * Math.floor(rnd() * 6);
        const [a, bb, c, d] = [planes[j]!, planes[j + 1]!, planes[j + 2]!, planes[j + 3]!];
        const q = 6 * i;
        const n2 = a * a + bb * bb + c * c;
        if (!(n2 > 0)) continue;
        const inner = rnd() < 0.5 ? -1 : 1;
        const f =
          a * b[q]! +
          bb * b[q + 1]! +
          c * b[q + 2]! +
          d +
          inner *
            (Math.abs(a) * Math.abs(b[q + 3]!) +
              Math.abs(bb) * Math.abs(b[q + 4]!) +
              Math.abs(c) * Math.abs(b[q + 5]!));
        for (let k = 0; k < 3; k++) b[q + k] = b[q + k]! - (f * [a, bb, c][k]!) / n2;
        const steps = Math.floor(rnd() * 5) - 2;
        const v = new Float32Array(1);
        const u = new Int32Array(v.buffer);
        for (let s = 0; s < Math.abs(steps); s++) {
          const k = Math.floor(rnd() * 3);
          v[0] = b[q + k]!;
          u[0] = u[0]! + (steps > 0 ? 1 : -1);
          b[q + k] = v[0]!;
        }
      }
      expectCullsAsBatch(bvh.placeBoxes(bvh.buildBoxes(b), b), b, planes);
    }
    const planes = [1, 0, 0, 8, -1, 0, 0, 8, 0, 0.5, 0.5, 6, 0, -1, 0, 7.5, 0.25, 0, -1, 9, 0, 0, 1, 10];
    const n = 4000;
    const b = new Float32Array(6 * n);
    for (let i = 0; i < n; i++) {
      const q = 6 * i;
      for (let a = 0; a < 3; a++) b[q + a] = Math.round((rnd() * 32 - 16) * 64) / 64;
      for (let a = 0; a < 3; a++) b[q + 3 + a] = Math.round(rnd() * 2 * 64) / 64;
      const j = 4 * Math.floor(rnd() * 6);
      const axis = [0, 1, 2].find((k) => planes[j + k] !== 0)!;
      const f =
        planes[j]! * b[q]! +
        planes[j + 1]! * b[q + 1]! +
        planes[j + 2]! * b[q + 2]! +
        planes[j + 3]! +
        (Math.abs(planes[j]!) * b[q + 3]! +
          Math.abs(planes[j + 1]!) * b[q + 4]! +
          Math.abs(planes[j + 2]!) * b[q + 5]!);
      b[q + axis] = b[q + axis]! - f / planes[j + axis]! + [0, 0, 2 ** -20, -(2 ** -20)][i % 4]!;
    }
    const visible = expectCullsAsBatch(bvh.placeBoxes(bvh.buildBoxes(b), b), b, planes);
    expect(visible).toBeGreaterThan(n / 10);
    expect(visible).toBeLessThan(n);
  });

  it("NaN boxes, NaN planes, an infinite far plane, huge and tiny scenes, a short outVisible", () => {
    const b = randomBoxes(3000, 8, 100, 1, true);
    for (let i = 0; i < 3000; i += 97) b[6 * i + (i % 6)] = Number.NaN;
    const p = bvh.placeBoxes(bvh.buildBoxes(b), b);
    for (const planes of frusta().slice(0, 6)) expectCullsAsBatch(p, b, planes);
    const nanPlanes = frusta()[0]!.slice();
    nanPlanes[9] = Number.NaN;
    expectCullsAsBatch(p, b, nanPlanes);
    const far = frusta()[0]!.slice();
    far.set([0, 0, 0, 1], 20);
    expectCullsAsBatch(p, b, far);
    for (const n of [0, 1, 500, 2999]) for (const planes of frusta().slice(0, 4)) expectCullsAsBatch(p, b, planes, n);
    for (const s of [1e-30, 1e-12, 1e12, 1e30]) {
      const scaled = b.map((x) => x * s);
      const planes = frusta()[0]!.map((x, i) => (i % 4 === 3 ? x * s : x));
      expectCullsAsBatch(bvh.placeBoxes(bvh.buildBoxes(scaled), scaled), scaled, planes);
      const big = frusta()[2]!.map((x) => x * 1e35);
      expectCullsAsBatch(bvh.placeBoxes(bvh.buildBoxes(scaled), scaled), scaled, big);
    }
  });

  it("refitBoxes on the placed arrays, then the cull is exact on the moved boxes", () => {
    const b = randomBoxes(5000, 9, 100, 1, true);
    const p = bvh.placeBoxes(bvh.buildBoxes(b), b);
    const rnd = seeded(10);
    for (let i = 0; i < p.boxes.length; i++) p.boxes[i] = p.boxes[i]! + (i % 6 < 3 ? (rnd() - 0.5) * 40 : 0);
    expect(bvh.refitBoxes(p.tree, p.boxes)).toBe(true);
    for (const planes of frusta().slice(0, 8)) expectCullsAsBatch(p, p.boxes.slice(), planes);
  });

  it("garbage trees (random link words, items past the end) never trap nor hang; placeBoxes refuses a tree over more boxes; setBackend('js') takes the arrays off the wasm path", () => {
    const b = randomBoxes(2000, 11, 100, 1, true);
    const rnd = seeded(12);
    for (let trial = 0; trial < 40; trial++) {
      const t = bvh.buildBoxes(b);
      const words = new Uint32Array(t.nodes.buffer);
      for (let i = 0; i < 20; i++) {
        const w = Math.floor(rnd() * words.length);
        words[w] =
          rnd() < 0.5
            ? (rnd() * 2 ** 32) >>> 0
            : rnd() < 0.5
              ? 0x80000000 | Math.floor(rnd() * 64)
              : Math.floor(rnd() * 8);
      }
      for (let i = 0; i < 10; i++) t.items[Math.floor(rnd() * t.items.length)] = (rnd() * 2 ** 32) >>> 0;
      const p = bvh.placeBoxes(t, b);
      const out = new Uint8Array(2000);
      for (const planes of frusta().slice(0, 4)) {
        const n = bvh.cullBoxes(out, p.tree, p.boxes, planes);
        // (a box a corrupted tree lists twice is counted twice, as on the js path)
        expect(n).toBeGreaterThanOrEqual(0);
        expect(out.every((x) => x === 0 || x === 1)).toBe(true);
      }
    }
    expect(() => bvh.placeBoxes(tree, boxes.subarray(6))).toThrow(RangeError);
    batch.setBackend("js");
    expect(residentBoxesOf(placed.tree, placed.boxes)).toBeUndefined();
    const v = new Uint8Array(tree.itemCount);
    expect(bvh.cullBoxes(v, placed.tree, placed.boxes, frusta()[0]!)).toBe(
      batch.cullBoxes(new Uint8Array(tree.itemCount), boxes, frusta()[0]!),
    );
  });
});
