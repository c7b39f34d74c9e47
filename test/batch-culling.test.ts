/**
 * Batch frustum culling (src/batch/culling.ts, culling.wat): both backends against three.js
 * 0.187's Frustum.intersectsSphere / intersectsBox on the same planes, against each other, and
 * the API's edges (counts, lengths, NaN, touching objects, the infinite far plane).
 */
import fc from "fast-check";
import { Box3, Frustum, Matrix4, Plane, Sphere, Vector3 } from "three";
import { afterEach, describe, expect, it } from "vitest";
import * as culling from "../src/batch/culling.js";
import * as batch from "../src/batch.js";
import * as geometry from "../src/geometry.js";
import * as mat4 from "../src/mat4.js";
import { seeded } from "./harness/seeded.js";

afterEach(() => batch.setBackend("auto"));

function scene(seed: number, n: number, infinite = false) {
  const rnd = seeded(seed);
  const proj = mat4.perspectiveNO(
    new Float32Array(16),
    0.8 + rnd(),
    1 + rnd(),
    0.1 + rnd(),
    infinite ? Number.POSITIVE_INFINITY : 50 + 100 * rnd(),
  );
  const view = mat4.lookAt(
    new Float32Array(16),
    [rnd() * 10, rnd() * 10, rnd() * 10],
    [rnd() * 10 - 5, rnd() * 2, -20],
    [0, 1, 0],
  );
  const vp = mat4.multiply(new Float32Array(16), proj, view);
  const planes = mat4.getFrustumPlanesNO(new Float32Array(24), vp);
  const spheres = new Float32Array(4 * n);
  const boxes = new Float32Array(6 * n);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 3; k++) {
      spheres[4 * i + k] = (rnd() - 0.5) * 200;
      boxes[6 * i + k] = (rnd() - 0.5) * 200;
      boxes[6 * i + 3 + k] = rnd() * 8;
    }
    spheres[4 * i + 3] = rnd() * 8;
  }
  return { planes, spheres, boxes };
}

function threeFrustum(planes: Float32Array): Frustum {
  const f = new Frustum();
  for (let i = 0; i < 6; i++)
    f.planes[i] = new Plane(new Vector3(planes[4 * i], planes[4 * i + 1], planes[4 * i + 2]), planes[4 * i + 3]);
  return f;
}

/** Whether the object is within float32 rounding of touching a plane (where the backends may differ). */
function nearAPlane(planes: Float32Array, c: ArrayLike<number>, reach: number): boolean {
  for (let j = 0; j < 24; j += 4) {
    const d = planes[j]! * c[0]! + planes[j + 1]! * c[1]! + planes[j + 2]! * c[2]! + planes[j + 3]! + reach;
    const scale =
      Math.abs(planes[j]! * c[0]!) +
      Math.abs(planes[j + 1]! * c[1]!) +
      Math.abs(planes[j + 2]! * c[2]!) +
      Math.abs(planes[j + 3]!) +
      Math.abs(reach);
    if (Math.abs(d) <= 2 ** -20 * scale) return true;
  }
  return false;
}

describe("exports", () => {
  it("batch carries every culling export; this list is checked against the module", () => {
    expect(Object.keys(culling).sort()).toEqual([
      "cullBoxes",
      "cullBoxesToIndices",
      "cullBoxesWorld",
      "cullSpheres",
      "cullSpheresToIndices",
      "cullSpheresWorld",
    ]);
    for (const [k, v] of Object.entries(culling)) expect((batch as Record<string, unknown>)[k], k).toBe(v);
  });
});

for (const backend of ["js", "wasm"] as const) {
  describe(`${backend} backend`, () => {
    it("cullSpheres agrees with three.js Frustum.intersectsSphere on the same planes (off the rounding band), and counts", () => {
      fc.assert(
        fc.property(fc.integer(), fc.boolean(), (seed, inf) => {
          batch.setBackend(backend);
          const { planes, spheres } = scene(seed, 3000, inf);
          const out = new Uint8Array(3000);
          const n = batch.cullSpheres(out, spheres, planes);
          const f = threeFrustum(planes);
          const s = new Sphere();
          let ones = 0;
          let disagree = 0;
          for (let i = 0; i < 3000; i++) {
            ones += out[i]!;
            s.center.fromArray(spheres, 4 * i);
            s.radius = spheres[4 * i + 3]!;
            const t = f.intersectsSphere(s) ? 1 : 0;
            if (t !== out[i] && !nearAPlane(planes, spheres.subarray(4 * i), spheres[4 * i + 3]!)) disagree++;
          }
          expect(disagree).toBe(0);
          expect(n).toBe(ones);
          expect(n).toBeGreaterThan(0);
          expect(n).toBeLessThan(3000);
        }),
        { numRuns: 20 },
      );
    });
    it("cullBoxes agrees with three.js Frustum.intersectsBox on the same planes (off the rounding band), and counts", () => {
      fc.assert(
        fc.property(fc.integer(), fc.boolean(), (seed, inf) => {
          batch.setBackend(backend);
          const { planes, boxes } = scene(seed, 3000, inf);
          const out = new Uint8Array(3000);
          const n = batch.cullBoxes(out, boxes, planes);
          const f = threeFrustum(planes);
          const b = new Box3();
          let ones = 0;
          let disagree = 0;
          for (let i = 0; i < 3000; i++) {
            ones += out[i]!;
            const c = boxes.subarray(6 * i, 6 * i + 3);
            const e = boxes.subarray(6 * i + 3, 6 * i + 6);
            b.min.set(c[0]! - e[0]!, c[1]! - e[1]!, c[2]! - e[2]!);
            b.max.set(c[0]! + e[0]!, c[1]! + e[1]!, c[2]! + e[2]!);
            const t = f.intersectsBox(b) ? 1 : 0;
            if (t !== out[i] && !nearAPlane(planes, c, Math.hypot(e[0]!, e[1]!, e[2]!))) disagree++;
          }
          expect(disagree).toBe(0);
          expect(n).toBe(ones);
        }),
        { numRuns: 20 },
      );
    });
    it("touching is visible: a sphere or box exactly tangent to a plane from outside is kept", () => {
      batch.setBackend(backend);
      // the box [-1, 1]³ as planes
      const planes = new Float32Array([1, 0, 0, 1, -1, 0, 0, 1, 0, 1, 0, 1, 0, -1, 0, 1, 0, 0, 1, 1, 0, 0, -1, 1]);
      const spheres = new Float32Array(4 * 40);
      const boxes = new Float32Array(6 * 40);
      for (let i = 0; i < 40; i++) {
        const axis = i % 3;
        const side = i % 2 ? 1 : -1;
        const r = 0.25 * (1 + (i % 5));
        spheres[4 * i + axis] = side * (1 + r); // tangent from outside
        spheres[4 * i + 3] = r;
        boxes[6 * i + axis] = side * (1 + r);
        boxes[6 * i + 3 + axis] = r;
        boxes[6 * i + 3 + ((axis + 1) % 3)] = 0.5;
      }
      expect(batch.cullSpheres(new Uint8Array(40), spheres, planes)).toBe(40);
      expect(batch.cullBoxes(new Uint8Array(40), boxes, planes)).toBe(40);
      // and just beyond: culled
      for (let i = 0; i < 40; i++) {
        spheres[4 * i + (i % 3)]! *= 1.01;
        boxes[6 * i + (i % 3)]! *= 1.01;
      }
      expect(batch.cullSpheres(new Uint8Array(40), spheres, planes)).toBe(0);
      expect(batch.cullBoxes(new Uint8Array(40), boxes, planes)).toBe(0);
    });
    it("count is clamped to what fits; nothing past outVisible is written; NaN objects are kept; [0, 0, 0, 1] keeps all", () => {
      batch.setBackend(backend);
      const { planes, spheres, boxes } = scene(7, 100);
      const guard = new Uint8Array(60).fill(7);
      const head = guard.subarray(0, 50);
      batch.cullSpheres(head, spheres, planes);
      expect(Array.from(guard.subarray(50))).toEqual(new Array(10).fill(7));
      guard.fill(7);
      expect(batch.cullBoxes(head, boxes, planes, 20)).toBe(
        Array.from(head.subarray(0, 20)).reduce((a, b) => a + b, 0),
      );
      expect(Array.from(guard.subarray(20))).toEqual(new Array(40).fill(7));
      expect(batch.cullSpheres(head, spheres, planes, -3)).toBe(0);
      // a NaN count is the default (all that fit), as in the other batch kernels
      expect(batch.cullSpheres(head, spheres, planes, Number.NaN)).toBe(batch.cullSpheres(head, spheres, planes));
      const nan = new Float32Array(4 * 40).fill(Number.NaN);
      expect(batch.cullSpheres(new Uint8Array(40), nan, planes)).toBe(40);
      expect(batch.cullBoxes(new Uint8Array(40), new Float32Array(240).fill(Number.NaN), planes)).toBe(40);
      const all = new Float32Array(24);
      for (let i = 0; i < 6; i++) all[4 * i + 3] = 1;
      expect(batch.cullSpheres(new Uint8Array(100), spheres, all)).toBe(100);
      expect(batch.cullBoxes(new Uint8Array(100), boxes, all)).toBe(100);
    });
    it("long inputs run in chunks: the same flags as per-chunk calls", () => {
      batch.setBackend(backend);
      const { planes, spheres, boxes } = scene(11, 20000);
      const a = new Uint8Array(20000);
      const b = new Uint8Array(20000);
      const na = batch.cullSpheres(a, spheres, planes);
      let nb = 0;
      for (let i = 0; i < 20000; i += 3000)
        nb += batch.cullSpheres(b.subarray(i), spheres.subarray(4 * i), planes, 3000);
      expect(nb).toBe(na);
      expect(b).toEqual(a);
      const nc = batch.cullBoxes(a, boxes, planes);
      expect(a.reduce((s, x) => s + x, 0)).toBe(nc);
    });
  });
}

describe("backends agree", () => {
  it("wasm and js give the same flags off the float32 rounding band (5003: the SoA loop and its tail)", () => {
    for (let seed = 0; seed < 10; seed++) {
      const { planes, spheres, boxes } = scene(seed, 5003);
      const js = new Uint8Array(5003);
      const wasm = new Uint8Array(5003);
      batch.setBackend("js");
      batch.cullSpheres(js, spheres, planes);
      batch.setBackend("wasm");
      batch.cullSpheres(wasm, spheres, planes);
      for (let i = 0; i < 5003; i++) {
        if (js[i] !== wasm[i]) expect(nearAPlane(planes, spheres.subarray(4 * i), spheres[4 * i + 3]!)).toBe(true);
      }
      // negative radii too (a smaller sphere)
      for (let i = 3; i < spheres.length; i += 8) spheres[i] = -spheres[i]! * 20;
      batch.setBackend("js");
      batch.cullSpheres(js, spheres, planes);
      batch.setBackend("wasm");
      batch.cullSpheres(wasm, spheres, planes);
      for (let i = 0; i < 5003; i++) {
        if (js[i] !== wasm[i]) expect(nearAPlane(planes, spheres.subarray(4 * i), spheres[4 * i + 3]!)).toBe(true);
      }
      batch.setBackend("js");
      batch.cullBoxes(js, boxes, planes);
      batch.setBackend("wasm");
      batch.cullBoxes(wasm, boxes, planes);
      for (let i = 0; i < 5003; i++) {
        const e = boxes.subarray(6 * i + 3, 6 * i + 6);
        if (js[i] !== wasm[i])
          expect(nearAPlane(planes, boxes.subarray(6 * i), Math.hypot(e[0]!, e[1]!, e[2]!))).toBe(true);
      }
    }
  });
});

describe("indices and world-matrix variants", () => {
  it("cull*ToIndices list the indices of cull*'s ones, ascending, and return their number", () => {
    const { planes, spheres, boxes } = scene(3, 2000);
    for (const [flagsOf, indicesOf, src] of [
      [batch.cullSpheres, batch.cullSpheresToIndices, spheres],
      [batch.cullBoxes, batch.cullBoxesToIndices, boxes],
    ] as const) {
      const flags = new Uint8Array(2000);
      const n = flagsOf(flags, src, planes);
      const idx = new Uint32Array(2000).fill(0xffffffff);
      expect(indicesOf(idx, src, planes)).toBe(n);
      const expected = [...flags.keys()].filter((i) => flags[i] === 1);
      expect(Array.from(idx.subarray(0, n))).toEqual(expected);
      expect(idx[n]).toBe(0xffffffff);
    }
  });
  it("cullSpheresWorld / cullBoxesWorld equal culling the moved spheres (radius × largest scale) and Arvo boxes", () => {
    const { planes, spheres, boxes } = scene(5, 500);
    const rnd = seeded(9);
    const mats = new Float32Array(16 * 500);
    const movedS = new Float32Array(4 * 500);
    const movedB = new Float32Array(6 * 500);
    for (let i = 0; i < 500; i++) {
      const q = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5, rnd() - 0.5];
      const l = Math.hypot(...q);
      const m = mat4.fromRotationTranslationScale(
        new Float64Array(16),
        q.map((x) => x / l),
        [rnd() * 20 - 10, rnd() * 20 - 10, rnd() * 20 - 10],
        [0.5 + rnd(), 0.5 + rnd(), 0.5 + rnd()],
      );
      mats.set(m, 16 * i);
      const m32 = mats.subarray(16 * i, 16 * i + 16);
      const c = spheres.subarray(4 * i, 4 * i + 3);
      for (let k = 0; k < 3; k++)
        movedS[4 * i + k] = m32[k]! * c[0]! + m32[4 + k]! * c[1]! + m32[8 + k]! * c[2]! + m32[12 + k]!;
      const s = Math.max(...[0, 4, 8].map((o) => Math.hypot(m32[o]!, m32[o + 1]!, m32[o + 2]!)));
      movedS[4 * i + 3] = spheres[4 * i + 3]! * s;
      const b = boxes.subarray(6 * i, 6 * i + 6);
      const aabb = [b[0]! - b[3]!, b[1]! - b[4]!, b[2]! - b[5]!, b[0]! + b[3]!, b[1]! + b[4]!, b[2]! + b[5]!];
      const w = geometry.transformAABB(new Float64Array(6), aabb, m32);
      for (let k = 0; k < 3; k++) {
        movedB[6 * i + k] = (w[k]! + w[k + 3]!) / 2;
        movedB[6 * i + 3 + k] = (w[k + 3]! - w[k]!) / 2;
      }
    }
    batch.setBackend("js");
    const a = new Uint8Array(500);
    const b = new Uint8Array(500);
    const na = batch.cullSpheresWorld(a, spheres, mats, planes);
    batch.cullSpheres(b, movedS, planes);
    let diff = 0;
    for (let i = 0; i < 500; i++)
      if (a[i] !== b[i] && !nearAPlane(planes, movedS.subarray(4 * i), movedS[4 * i + 3]!)) diff++;
    expect(diff).toBe(0);
    expect(na).toBeGreaterThan(0);
    batch.cullBoxesWorld(a, boxes, mats, planes);
    batch.cullBoxes(b, movedB, planes);
    diff = 0;
    for (let i = 0; i < 500; i++) {
      const e = movedB.subarray(6 * i + 3, 6 * i + 6);
      if (a[i] !== b[i] && !nearAPlane(planes, movedB.subarray(6 * i), Math.hypot(e[0]!, e[1]!, e[2]!))) diff++;
    }
    expect(diff).toBe(0);
    void Matrix4;
  });
});
