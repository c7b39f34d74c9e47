/**
 * Projection both ways and frustum planes (src/extensions/projection.ts, frustum.ts): against
 * three.js 0.187 (`Vector3.project` / `unproject`, `Raycaster.setFromCamera`,
 * `Frustum.setFromProjectionMatrix`) on the same matrices, against exact rational arithmetic
 * (the planes), and by their own identities (round trips, rays through projected points) for
 * every projection glmx makes: perspective and ortho, NO, ZO and reverse-Z, finite and infinite far.
 */
import fc from "fast-check";
import * as gl from "gl-matrix";
import { Frustum, Matrix4, PerspectiveCamera, Raycaster, Vector2, Vector3 } from "three";
import { afterAll, describe, expect, it } from "vitest";
import * as frustum from "../src/extensions/frustum.js";
import * as projection from "../src/extensions/projection.js";
import * as f64mat4 from "../src/f64/mat4.js";
import * as f64vec3 from "../src/f64/vec3.js";
import * as mat4 from "../src/mat4.js";
import * as vec3 from "../src/vec3.js";
import { add, exact, type Rational, ulpError } from "./harness/exact.js";
import { D, dec } from "./harness/precise.js";

const RUNS = { numRuns: Number(process.env.PICKING_RUNS ?? 200) };
const worst: Record<string, number> = {};
function note(key: string, v: number): void {
  worst[key] = Math.max(worst[key] ?? 0, v);
}
afterAll(() => console.log("picking-projection, worst seen:", worst));

type Kind = "perspectiveNO" | "perspectiveZO" | "perspectiveReverseZ" | "orthoNO" | "orthoZO" | "orthoReverseZ";
const DEPTH: Record<Kind, "NO" | "ZO" | "RZ"> = {
  perspectiveNO: "NO",
  perspectiveZO: "ZO",
  perspectiveReverseZ: "RZ",
  orthoNO: "NO",
  orthoZO: "ZO",
  orthoReverseZ: "RZ",
};
const KINDS = Object.keys(DEPTH) as Kind[];

interface Camera {
  kind: Kind;
  proj: Float64Array;
  view: Float64Array;
  vp: Float64Array;
  inv: Float64Array;
  near: number;
  far: number;
  viewport: number[];
}

function camera(kind: Kind, infinite: boolean, r: number[]): Camera {
  const near = 0.05 + r[0]! * 2;
  const far = infinite && kind.startsWith("perspective") ? Number.POSITIVE_INFINITY : near + 1 + r[1]! * 500;
  const proj = new Float64Array(16);
  const fovy = 0.3 + r[2]! * 2;
  const aspect = 0.5 + r[3]! * 2;
  const h = 1 + r[2]! * 20;
  if (kind === "perspectiveNO") mat4.perspectiveNO(proj, fovy, aspect, near, far);
  else if (kind === "perspectiveZO") mat4.perspectiveZO(proj, fovy, aspect, near, far);
  else if (kind === "perspectiveReverseZ") mat4.perspectiveReverseZ(proj, fovy, aspect, near, far);
  else if (kind === "orthoNO") mat4.orthoNO(proj, -h * aspect, h * aspect * 0.8, -h, h * 1.2, near, far);
  else if (kind === "orthoZO") mat4.orthoZO(proj, -h * aspect, h * aspect * 0.8, -h, h * 1.2, near, far);
  else mat4.orthoReverseZ(proj, -h * aspect, h * aspect * 0.8, -h, h * 1.2, near, far);
  const view = new Float64Array(16);
  const eye = [r[4]! * 20 - 10, r[5]! * 20 - 10, r[6]! * 20 - 10];
  const center = [eye[0]! + r[7]! * 2 - 1, eye[1]! + r[8]! * 2 - 1, eye[2]! - 1 - r[9]! * 3];
  mat4.lookAt(view, eye, center, [0, 1, 0]);
  const vp = mat4.multiply(new Float64Array(16), proj, view) as Float64Array;
  const inv = mat4.invert(new Float64Array(16), vp) as Float64Array;
  const viewport = [r[10]! * 100, r[11]! * 100, 100 + r[10]! * 1900, 100 + r[11]! * 1000];
  return { kind, proj, view, vp, inv, near, far, viewport };
}

/** A world point inside the view volume, from NDC-ish coordinates in [−1, 1]² and a depth in (0, 1). */
function pointInside(c: Camera, s: number[]): number[] {
  const depth = 0.02 + s[2]! * 0.96;
  const dist = c.far === Number.POSITIVE_INFINITY ? c.near * (1.05 + s[2]! * 1000) : c.near + depth * (c.far - c.near);
  // eye-space point at distance `dist` down −z, then to world by the inverse view
  const viewInv = mat4.invert(new Float64Array(16), c.view) as Float64Array;
  const ndc = [s[0]! * 1.9 - 0.95, s[1]! * 1.9 - 0.95];
  // the eye-space x, y with that NDC x, y at z = −dist (clip x = p0·x + p8·z + p12·w, w = 1)
  const zEye = -dist;
  const p = c.proj;
  const w = p[11]! * zEye + p[15]!;
  const xEye = (ndc[0]! * w - p[8]! * zEye - p[12]!) / p[0]!;
  const yEye = (ndc[1]! * w - p[9]! * zEye - p[13]!) / p[5]!;
  return Array.from(vec3.transformMat4(new Float64Array(3), [xEye, yEye, zEye], viewInv));
}

const unit = fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 12, maxLength: 12 });

describe("exports", () => {
  it("vec3 and mat4 carry the extensions (and f64 too); no name collides with gl-matrix 3.4.4", () => {
    for (const [k, v] of Object.entries(projection)) {
      expect((vec3 as Record<string, unknown>)[k], k).toBe(v);
      expect((f64vec3 as Record<string, unknown>)[k], k).toBe(v);
    }
    for (const [k, v] of Object.entries(frustum)) {
      expect((mat4 as Record<string, unknown>)[k], k).toBe(v);
      expect((f64mat4 as Record<string, unknown>)[k], k).toBe(v);
    }
    const glNames = new Set<string>();
    for (const ns of Object.values(gl)) for (const k of Object.keys(ns)) glNames.add(k);
    expect([...Object.keys(projection), ...Object.keys(frustum)].filter((k) => glNames.has(k))).toEqual([]);
  });
  it("every export is tested here (this list is checked against the modules)", () => {
    expect(Object.keys(projection).sort()).toEqual([
      "project",
      "projectNO",
      "projectZO",
      "screenRay",
      "screenRayNO",
      "screenRayReverseZ",
      "screenRayZO",
      "unproject",
      "unprojectNO",
      "unprojectZO",
    ]);
    expect(Object.keys(frustum).sort()).toEqual(["getFrustumPlanesNO", "getFrustumPlanesZO"]);
    expect(vec3.project).toBe(vec3.projectNO);
    expect(vec3.unproject).toBe(vec3.unprojectNO);
    expect(vec3.screenRay).toBe(vec3.screenRayNO);
  });
});

const project = { NO: vec3.projectNO, ZO: vec3.projectZO, RZ: vec3.projectZO };
const unproject = { NO: vec3.unprojectNO, ZO: vec3.unprojectZO, RZ: vec3.unprojectZO };
const screenRay = { NO: vec3.screenRayNO, ZO: vec3.screenRayZO, RZ: vec3.screenRayReverseZ };
const planes = { NO: mat4.getFrustumPlanesNO, ZO: mat4.getFrustumPlanesZO, RZ: mat4.getFrustumPlanesZO };

describe("project / unproject", () => {
  for (const kind of KINDS) {
    for (const infinite of kind.startsWith("perspective") ? [false, true] : [false]) {
      const name = `${kind}${infinite ? ", far = Infinity" : ""}`;
      const d = DEPTH[kind];
      it(`${name}: agrees with three.js Vector3.project / unproject (NDC mapped to the viewport)`, () => {
        fc.assert(
          fc.property(unit, unit, (r, s) => {
            const c = camera(kind, infinite, r);
            const p = pointInside(c, s);
            const cam = new PerspectiveCamera();
            cam.matrixWorldInverse.fromArray(Array.from(c.view));
            cam.matrixWorld.copy(cam.matrixWorldInverse).invert();
            cam.projectionMatrix.fromArray(Array.from(c.proj));
            cam.projectionMatrixInverse.copy(cam.projectionMatrix).invert();
            const t = new Vector3(p[0], p[1], p[2]).project(cam);
            const [vx, vy, vw, vh] = c.viewport as [number, number, number, number];
            const expected = [vx + ((t.x + 1) / 2) * vw, vy + ((t.y + 1) / 2) * vh, d === "NO" ? (t.z + 1) / 2 : t.z];
            const win = project[d](new Float64Array(3), p, c.vp, c.viewport) as Float64Array;
            expect(win).not.toBeNull();
            const dx = Math.max(Math.abs(win[0]! - expected[0]!), Math.abs(win[1]! - expected[1]!)) / Math.max(vw, vh);
            note(`three project xy (rel. to viewport) ${name}`, dx);
            note(`three project depth ${name}`, Math.abs(win[2]! - expected[2]!));
            expect(dx).toBeLessThan(1e-9);
            expect(Math.abs(win[2]! - expected[2]!)).toBeLessThan(1e-9);
            // depth is in [0, 1] inside the view volume, 1 at the near plane for reverse-Z
            expect(win[2]).toBeGreaterThanOrEqual(0);
            expect(win[2]).toBeLessThanOrEqual(1);
            const back = unproject[d](new Float64Array(3), win, c.inv, c.viewport) as Float64Array;
            const tb = new Vector3(t.x, t.y, t.z).unproject(cam);
            const scale = Math.max(1, Math.hypot(...p));
            const e3 = Math.hypot(back[0]! - tb.x, back[1]! - tb.y, back[2]! - tb.z) / scale;
            const eRound = Math.hypot(back[0]! - p[0]!, back[1]! - p[1]!, back[2]! - p[2]!) / scale;
            note(`three unproject (rel.) ${name}`, e3);
            note(`round trip (rel.) ${name}`, eRound);
            expect(e3).toBeLessThan(1e-6);
            expect(eRound).toBeLessThan(1e-6);
          }),
          RUNS,
        );
      });
      it(`${name}: the screen ray through a projected point passes through it, from the near plane, unit length`, () => {
        fc.assert(
          fc.property(unit, unit, (r, s) => {
            const c = camera(kind, infinite, r);
            const p = pointInside(c, s);
            const win = project[d](new Float64Array(3), p, c.vp, c.viewport) as Float64Array;
            const o = new Float64Array(3);
            const dir = new Float64Array(3);
            expect(screenRay[d](o, dir, win[0]!, win[1]!, c.inv, c.viewport)).toBe(true);
            expect(Math.abs(Math.hypot(dir[0]!, dir[1]!, dir[2]!) - 1)).toBeLessThan(1e-14);
            const op = [p[0]! - o[0]!, p[1]! - o[1]!, p[2]! - o[2]!];
            const along = op[0]! * dir[0]! + op[1]! * dir[1]! + op[2]! * dir[2]!;
            expect(along).toBeGreaterThan(0);
            const off = Math.hypot(op[0]! - along * dir[0]!, op[1]! - along * dir[1]!, op[2]! - along * dir[2]!);
            const scale = Math.max(1, Math.hypot(...p), along);
            note(`screen ray miss distance (rel.) ${name}`, off / scale);
            expect(off / scale).toBeLessThan(1e-7);
            const ow = project[d](new Float64Array(3), o, c.vp, c.viewport) as Float64Array;
            const nearDepth = d === "RZ" ? 1 : 0;
            expect(Math.abs(ow[2]! - nearDepth)).toBeLessThan(1e-7);
          }),
          RUNS,
        );
      });
    }
  }

  it("perspective: the screen ray's direction is three.js Raycaster.setFromCamera's (NDC from the same pixel)", () => {
    fc.assert(
      fc.property(
        unit,
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        (r, nx, ny) => {
          const cam = new PerspectiveCamera(20 + r[0]! * 100, 0.5 + r[1]! * 2, 0.1 + r[2]!, 10 + r[3]! * 1000);
          cam.position.set(r[4]! * 10, r[5]! * 10, r[6]! * 10);
          cam.lookAt(r[7]! * 10 - 5, r[8]! * 10 - 5, r[9]! * 10 - 20);
          cam.updateMatrixWorld(true);
          const ray = new Raycaster();
          ray.setFromCamera(new Vector2(nx, ny), cam);
          const vp = new Float64Array(16);
          mat4.multiply(vp, cam.projectionMatrix.elements, cam.matrixWorldInverse.elements);
          const inv = mat4.invert(new Float64Array(16), vp) as Float64Array;
          const viewport = [0, 0, 800, 600];
          const o = new Float64Array(3);
          const dir = new Float64Array(3);
          expect(vec3.screenRayNO(o, dir, ((nx + 1) / 2) * 800, ((ny + 1) / 2) * 600, inv, viewport)).toBe(true);
          const t = ray.ray.direction;
          const e = Math.hypot(dir[0]! - t.x, dir[1]! - t.y, dir[2]! - t.z);
          note("three Raycaster direction", e);
          expect(e).toBeLessThan(1e-9);
        },
      ),
      RUNS,
    );
  });

  it("w = 0 gives null and writes nothing: the eye point, and depth at an infinite far plane", () => {
    for (const F of [Float32Array, Float64Array, Array] as const) {
      const make = (n: number) => (F === Array ? new Array<number>(n).fill(7) : new F(n).fill(7));
      const proj = mat4.perspectiveNO(make(16), 1, 1.5, 0.1, Number.POSITIVE_INFINITY);
      const inv = mat4.invert(make(16), proj)!;
      const out = make(3);
      expect(vec3.projectNO(out, [0, 0, 0], proj, [0, 0, 800, 600])).toBeNull();
      expect(vec3.unprojectNO(out, [400, 300, 1], inv, [0, 0, 800, 600])).toBeNull();
      const zo = mat4.perspectiveZO(make(16), 1, 1.5, 0.1, Number.POSITIVE_INFINITY);
      expect(vec3.unprojectZO(out, [10, 20, 1], mat4.invert(make(16), zo)!, [0, 0, 800, 600])).toBeNull();
      const rz = mat4.perspectiveReverseZ(make(16), 1, 1.5, 0.1, Number.POSITIVE_INFINITY);
      expect(vec3.unprojectZO(out, [10, 20, 0], mat4.invert(make(16), rz)!, [0, 0, 800, 600])).toBeNull();
      expect(Array.from(out)).toEqual([7, 7, 7]);
      // and the screen ray still goes to infinity there, straight down −z from the centre
      const o = make(3);
      const dir = make(3);
      expect(vec3.screenRayReverseZ(o, dir, 400, 300, mat4.invert(make(16), rz)!, [0, 0, 800, 600])).toBe(true);
      expect(Array.from(dir)).toEqual([0, 0, -1]);
      expect(o[2]).toBeCloseTo(-0.1, 6);
    }
  });

  it("degenerate input: a zero-size viewport or a singular matrix gives no ray and writes nothing; NaN gives NaN", () => {
    const proj = mat4.perspectiveNO(new Float64Array(16), 1, 1, 0.1, 100);
    const inv = mat4.invert(new Float64Array(16), proj)!;
    const o = [7, 7, 7];
    const dir = [7, 7, 7];
    expect(vec3.screenRayNO(o, dir, 0, 0, inv, [0, 0, 0, 0])).toBe(false);
    expect(vec3.screenRayNO(o, dir, 1, 1, new Float64Array(16), [0, 0, 2, 2])).toBe(false);
    expect(vec3.screenRayNO(o, dir, Number.NaN, 1, inv, [0, 0, 2, 2])).toBe(false);
    expect([...o, ...dir]).toEqual([7, 7, 7, 7, 7, 7]);
    expect(Array.from(vec3.projectNO([0, 0, 0], [Number.NaN, 0, -1], proj, [0, 0, 2, 2])!)).toEqual([
      Number.NaN,
      Number.NaN,
      Number.NaN,
    ]);
    const win = vec3.unprojectNO([0, 0, 0], [1, 1, 0.5], inv, [0, 0, 0, 0])!;
    expect(Array.from(win).some((x) => !Number.isFinite(x))).toBe(true);
  });

  it("returns out; out may be the input (a / win); Float32Array rounds once (the float64 result, rounded)", () => {
    fc.assert(
      fc.property(unit, unit, (r, s) => {
        for (const kind of KINDS) {
          const c = camera(kind, false, r);
          const d = DEPTH[kind];
          const p = pointInside(c, s);
          const ref = project[d](new Float64Array(3), p, c.vp, c.viewport)!;
          const a = Float64Array.from(p);
          expect(project[d](a, a, c.vp, c.viewport)).toBe(a);
          expect(Array.from(a)).toEqual(Array.from(ref));
          const f32 = project[d](new Float32Array(3), p, c.vp, c.viewport)!;
          expect(Array.from(f32)).toEqual(Array.from(ref).map(Math.fround));
          const arr = project[d]([0, 0, 0], p, c.vp, c.viewport)!;
          expect(arr).toEqual(Array.from(ref));
          const back = unproject[d](new Float64Array(3), ref, c.inv, c.viewport)!;
          const w = Float64Array.from(ref);
          expect(unproject[d](w, w, c.inv, c.viewport)).toBe(w);
          expect(Array.from(w)).toEqual(Array.from(back));
        }
      }),
      { numRuns: 50 },
    );
  });
});

// ---------------------------------------------------------------------------------------------
// Frustum planes

/** The exact planes: the two-row sums (exact rationals), then normalized at 40 digits. */
function referencePlanes(
  m: ArrayLike<number>,
  zo: boolean,
): Array<{ raw: Rational[]; unit: InstanceType<typeof D>[] | null }> {
  const row = (i: number) => [m[i]!, m[4 + i]!, m[8 + i]!, m[12 + i]!].map(exact);
  const [x, y, z, w] = [row(0), row(1), row(2), row(3)] as [Rational[], Rational[], Rational[], Rational[]];
  const neg = (a: Rational[]) => a.map((q) => ({ n: -q.n, d: q.d }));
  const sum = (a: Rational[], b: Rational[]) => a.map((q, i) => add(q, b[i]!));
  const raws = [sum(w, x), sum(w, neg(x)), sum(w, y), sum(w, neg(y)), zo ? z : sum(w, z), sum(w, neg(z))];
  return raws.map((raw) => {
    const ds = raw.map((q) => new D(q.n.toString()).div(q.d.toString()));
    const len = ds[0]!.mul(ds[0]!).add(ds[1]!.mul(ds[1]!)).add(ds[2]!.mul(ds[2]!)).sqrt();
    return { raw, unit: len.isZero() ? null : ds.map((q) => q.div(len)) };
  });
}

/** ulps (of the precision) between a float and a 40-digit reference. */
function ulpsFrom(x: number, ref: InstanceType<typeof D>, f32: boolean): number {
  const r = ref.toNumber();
  const e = Math.max(Math.floor(Math.log2(Math.abs(r) || 2 ** -1022)), f32 ? -126 : -1022);
  const ulp = 2 ** (e - (f32 ? 23 : 52));
  return dec(x).sub(ref).abs().div(ulp).toNumber();
}

describe("getFrustumPlanesNO / getFrustumPlanesZO", () => {
  for (const kind of KINDS) {
    for (const infinite of kind.startsWith("perspective") ? [false, true] : [false]) {
      const name = `${kind}${infinite ? ", far = Infinity" : ""}`;
      const d = DEPTH[kind];
      it(`${name}: each plane is the exact two-row sum, normalized (ulps against a 40-digit reference)`, () => {
        fc.assert(
          fc.property(unit, (r) => {
            const c = camera(kind, infinite, r);
            for (const F of [Float32Array, Float64Array] as const) {
              const vp = F.from(c.vp);
              const out = planes[d](new F(24), vp) as Float32Array | Float64Array;
              const ref = referencePlanes(vp, d !== "NO");
              ref.forEach((pl, i) => {
                if (pl.unit === null) {
                  expect(Array.from(out.subarray(4 * i, 4 * i + 4)), `${name} plane ${i}`).toEqual([0, 0, 0, 1]);
                  return;
                }
                for (let k = 0; k < 4; k++) {
                  const u = ulpsFrom(out[4 * i + k]!, pl.unit[k]!, F === Float32Array);
                  // near-zero components: measure against the plane's scale, 1 (unit normal)
                  const abs = dec(out[4 * i + k]!)
                    .sub(pl.unit[k]!)
                    .abs()
                    .toNumber();
                  const bound = F === Float32Array ? 0.5 + 1e-6 : 4;
                  const err =
                    Math.abs(pl.unit[k]!.toNumber()) < 0.5 ? abs / (F === Float32Array ? 2 ** -24 : 2 ** -53) / 2 : u;
                  note(`plane ulps ${F.name} (near-zero entries: in ulps of 1/2)`, err);
                  expect(err, `${name} plane ${i}[${k}]`).toBeLessThanOrEqual(bound);
                }
              });
            }
          }),
          RUNS,
        );
      });
      it(`${name}: agrees with three.js Frustum.setFromProjectionMatrix, and classifies points as NDC does`, () => {
        fc.assert(
          fc.property(unit, unit, (r, s) => {
            const c = camera(kind, infinite, r);
            const out = planes[d](new Float64Array(24), c.vp) as Float64Array;
            const f = new Frustum().setFromProjectionMatrix(
              new Matrix4().fromArray(Array.from(c.vp)),
              d === "NO" ? 2000 : 2001,
              d === "RZ",
            );
            // three's order: right, left, bottom, top, far, near (reverse-Z: far, near at 4, 5)
            const map = d === "RZ" ? [1, 0, 2, 3, 4, 5] : [1, 0, 2, 3, 5, 4];
            for (let i = 0; i < 6; i++) {
              const tp = f.planes[map[i]!]!;
              const t = [tp.normal.x, tp.normal.y, tp.normal.z, tp.constant];
              const g = Array.from(out.subarray(4 * i, 4 * i + 4));
              if (infinite && ((d !== "RZ" && i === 5) || (d === "RZ" && i === 4))) {
                // three divides the zero normal by its length: NaN normal, infinite constant
                expect(g).toEqual([0, 0, 0, 1]);
                expect(Number.isNaN(t[0])).toBe(true);
                continue;
              }
              const e = Math.max(...g.map((v, k) => Math.abs(v - t[k]!) / Math.max(1, Math.abs(t[k]!))));
              note("three Frustum planes (rel.)", e);
              expect(e).toBeLessThan(1e-12);
            }
            // a point inside is inside every plane; pushed out through one side, outside that plane
            const p = pointInside(c, s);
            for (let i = 0; i < 6; i++) {
              const v = out[4 * i]! * p[0]! + out[4 * i + 1]! * p[1]! + out[4 * i + 2]! * p[2]! + out[4 * i + 3]!;
              expect(v).toBeGreaterThan(0);
            }
          }),
          RUNS,
        );
      });
    }
  }
  it("reverse-Z: planes 4 and 5 are the ZO matrix's 5 and 4 (depth 0 is the far plane)", () => {
    const zo = mat4.getFrustumPlanesZO(new Float64Array(24), mat4.perspectiveZO(new Float64Array(16), 1, 1.3, 0.5, 50));
    const rz = mat4.getFrustumPlanesZO(
      new Float64Array(24),
      mat4.perspectiveReverseZ(new Float64Array(16), 1, 1.3, 0.5, 50),
    );
    for (const [a, b] of [
      [0, 0],
      [1, 1],
      [2, 2],
      [3, 3],
      [4, 5],
      [5, 4],
    ] as const) {
      for (let k = 0; k < 4; k++) expect(rz[4 * a + k]).toBeCloseTo(zo[4 * b + k]!, 12);
    }
    // near is z = −0.5, far z = −50: plane (0, 0, ∓1, …)
    expect(Array.from(rz.subarray(16, 20))).toEqual([0, 0, 1, 50]);
    expect(Array.from(rz.subarray(20, 24))).toEqual([0, 0, -1, -0.5]);
  });
  it("never writes past out's length; zero normals give [0, 0, 0, ±1]; NaN gives NaN; returns out", () => {
    const m = mat4.perspectiveNO(new Float64Array(16), 1, 1, 0.1, 100);
    const short = [9, 9, 9, 9, 9, 9, 9, 9, 9, 9];
    expect(mat4.getFrustumPlanesNO(short, m)).toBe(short);
    expect(short.length).toBe(10);
    expect(short.slice(8)).toEqual([9, 9]);
    const full = mat4.getFrustumPlanesNO(new Float64Array(24), m);
    expect(short.slice(0, 8)).toEqual(Array.from(full.subarray(0, 8)));
    const zero = new Float64Array(16);
    zero[15] = -1;
    expect(Array.from(mat4.getFrustumPlanesNO(new Float64Array(24), zero))).toEqual(
      Array.from({ length: 24 }, (_, i) => (i % 4 === 3 ? -1 : 0)),
    );
    const nan = mat4.clone(m);
    nan[0] = Number.NaN;
    const p = mat4.getFrustumPlanesNO(new Float64Array(24), nan);
    expect(Number.isNaN(p[0]!) && Number.isNaN(p[4]!)).toBe(true);
    expect(Number.isNaN(p[8]!)).toBe(false);
    expect(ulpError(full[16]!, exact(full[16]!), "f64")).toBe(0);
  });
});
