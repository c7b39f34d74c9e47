/**
 * src/watertight.ts, the ray–triangle test shared by geometry.rayTriangle, batch.raycastMesh
 * and glmx/bvh: the edge function's sign against exact rationals (random inputs, and products
 * that nearly or exactly cancel, where float64 alone gets the sign wrong), its exact
 * antisymmetry, and a hit only where the sheared origin is in the sheared triangle, exactly.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { edge, hitWeights, shearedHit } from "../src/watertight.js";
import { exact, mul, type Rational, sub } from "./harness/exact.js";

const sign = (q: Rational) => (q.n > 0n ? 1 : q.n < 0n ? -1 : 0);
const exactEdge = (px: number, py: number, qx: number, qy: number) =>
  sign(sub(mul(exact(px), exact(qy)), mul(exact(py), exact(qx))));

/** No product of two under- or overflows (the documented range): below 1e-100 is 0. */
const inRange = (x: number) => (Math.abs(x) < 1e-100 ? 0 : x);
const coord = fc
  .oneof(
    fc.double({ min: -1e6, max: 1e6, noNaN: true }),
    fc.double({ min: -1e-3, max: 1e-3, noNaN: true }),
    fc.integer({ min: -20, max: 20 }),
  )
  .map(inRange);

/**
 * Four coordinates whose products nearly cancel: q is p scaled by s, moved by a few ulps, so
 * that px·qy and py·qx agree to about 2⁻⁵⁰ (float64 alone often has the wrong sign there).
 */
const nearlyParallel = fc
  .tuple(
    coord,
    coord,
    fc.double({ min: -4, max: 4, noNaN: true }),
    fc.integer({ min: -3, max: 3 }),
    fc.integer({ min: -3, max: 3 }),
  )
  .map(([px, py, s, dx, dy]) => {
    const qx = s * px * (1 + dx * 2 ** -52);
    const qy = s * py * (1 + dy * 2 ** -52);
    return [px, py, inRange(qx), inRange(qy)] as const;
  });

describe("edge", () => {
  it("has the exact sign of px·qy − py·qx, is 0 exactly when that is, and edge(q, p) = −edge(p, q)", () => {
    let wrongInFloat64 = 0;
    let zeros = 0;
    fc.assert(
      fc.property(
        fc.oneof(
          { arbitrary: fc.tuple(coord, coord, coord, coord), weight: 1 },
          { arbitrary: nearlyParallel, weight: 4 },
        ),
        ([px, py, qx, qy]) => {
          const e = edge(px, py, qx, qy);
          const want = exactEdge(px, py, qx, qy);
          if (Math.sign(px * qy - py * qx) !== want) wrongInFloat64++;
          if (want === 0) zeros++;
          expect(Math.sign(e)).toBe(want);
          expect(edge(qx, qy, px, py)).toBe(-e === 0 ? 0 : -e);
        },
      ),
      // a fixed seed: the count of cases float64 alone gets wrong is then the same in every run
      { numRuns: 20000, seed: 2525 },
    );
    // the cases that need the exact path were generated
    expect(wrongInFloat64).toBeGreaterThan(50);
    expect(zeros).toBeGreaterThan(100);
  });
  it("is the float64 difference where its sign is certain", () => {
    fc.assert(
      fc.property(coord, coord, coord, coord, (px, py, qx, qy) => {
        const f = px * qy - py * qx;
        if (Math.abs(f) > 1e-12 * (Math.abs(px * qy) + Math.abs(py * qx))) expect(edge(px, py, qx, qy)).toBe(f);
      }),
      { numRuns: 5000 },
    );
  });
});

describe("shearedHit", () => {
  it("hits exactly where the exact edge signs agree (the origin in the sheared triangle), weights summing to 1", () => {
    let hits = 0;
    fc.assert(
      fc.property(
        fc.oneof(fc.tuple(coord, coord, coord, coord), nearlyParallel),
        coord,
        coord,
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        ([ax, ay, bx, by], cx, cy, z) => {
          const t = shearedHit(ax, ay, z, bx, by, z, cx, cy, z, 1);
          const u = exactEdge(cx, cy, bx, by);
          const v = exactEdge(ax, ay, cx, cy);
          const w = exactEdge(bx, by, ax, ay);
          const mixed = (u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0);
          if (mixed || (u === 0 && v === 0 && w === 0)) expect(t).toBe(-1);
          if (t >= 0) {
            hits++;
            expect(t).toBeCloseTo(z, 12);
            expect(hitWeights[0]! + hitWeights[1]! + hitWeights[2]!).toBeCloseTo(1, 12);
            expect(Math.min(hitWeights[0]!, hitWeights[1]!, hitWeights[2]!)).toBeGreaterThanOrEqual(0);
          }
        },
      ),
      { numRuns: 20000 },
    );
    expect(hits).toBeGreaterThan(100);
  });
});
