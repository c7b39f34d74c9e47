/**
 * glmx/batch inverses and normal matrices against gl-matrix 3.4.4, matrix by matrix:
 * js bit for bit (mat4.invert, mat3.normalFromMat4 on subarray views), wasm within
 * INVERSE_WASM_MAX_ULPS of each element's scale, singular matrices flagged and left
 * untouched.
 */

import * as fc from "fast-check";
import * as gl from "gl-matrix";
import { afterAll, afterEach, describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import { ulp } from "./harness/ulp.js";

const BOUND = batch.INVERSE_WASM_MAX_ULPS;
const RUNS = Number(process.env.BATCH_RUNS ?? 200);
const F32_MAX = 3.4028234663852886e38;

type Kind = "invert" | "normal" | "padded";
const WIDTH: Record<Kind, number> = { invert: 16, normal: 9, padded: 12 };

function run(kind: Kind, out: Float32Array, a: Float32Array, flags?: Uint8Array, count?: number): number {
  if (kind === "invert") return batch.invertMatrices(out, a, flags, count);
  if (kind === "normal") return batch.normalFromMat4s(out, a, flags, count);
  return batch.normalFromMat4sPadded(out, a, flags, count);
}

/** gl-matrix on views: the result, or null where it returns null. */
function glResult(kind: Kind, m: Float32Array): Float32Array | null {
  if (kind === "invert") return gl.mat4.invert(new Float32Array(16), m) as Float32Array | null;
  const n = gl.mat3.normalFromMat4(new Float32Array(9), m) as Float32Array | null;
  if (n === null || kind === "normal") return n;
  return new Float32Array([n[0]!, n[1]!, n[2]!, 0, n[3]!, n[4]!, n[5]!, 0, n[6]!, n[7]!, n[8]!, 0]);
}

// --- magnitude scales: gl-matrix's expressions, term by term (from its mat4.invert source) ---
const B: Record<string, [number, number, number, number]> = {
  b00: [0, 5, 1, 4],
  b01: [0, 6, 2, 4],
  b02: [0, 7, 3, 4],
  b03: [1, 6, 2, 5],
  b04: [1, 7, 3, 5],
  b05: [2, 7, 3, 6],
  b06: [8, 13, 9, 12],
  b07: [8, 14, 10, 12],
  b08: [8, 15, 11, 12],
  b09: [9, 14, 10, 13],
  b10: [9, 15, 11, 13],
  b11: [10, 15, 11, 14],
};
const INV = [
  "a11 b11 a12 b10 a13 b09",
  "a02 b10 a01 b11 a03 b09",
  "a31 b05 a32 b04 a33 b03",
  "a22 b04 a21 b05 a23 b03",
  "a12 b08 a10 b11 a13 b07",
  "a00 b11 a02 b08 a03 b07",
  "a32 b02 a30 b05 a33 b01",
  "a20 b05 a22 b02 a23 b01",
  "a10 b10 a11 b08 a13 b06",
  "a01 b08 a00 b10 a03 b06",
  "a30 b04 a31 b02 a33 b00",
  "a21 b02 a20 b04 a23 b00",
  "a11 b07 a10 b09 a12 b06",
  "a00 b09 a01 b07 a02 b06",
  "a31 b01 a30 b03 a32 b00",
  "a20 b03 a21 b01 a22 b00",
];
const NORMAL = [0, 4, 8, 1, 5, 9, 2, 6, 10]; // mat3.normalFromMat4's out[k] is INV's element NORMAL[k]

/** Per output element the sum of |terms| over |det|, plus |result| × det's sum of |terms| / |det|; and det (float64). */
function scales(kind: Kind, m: Float32Array, result: Float32Array): { unit: number[]; det: number; range: boolean } {
  const A = (i: number) => m[i]!;
  const bAbs = (b: string) => {
    const [p, q, r, s] = B[b]!;
    return Math.abs(A(p) * A(q)) + Math.abs(A(r) * A(s));
  };
  const bVal = (b: string) => {
    const [p, q, r, s] = B[b]!;
    return A(p) * A(q) - A(r) * A(s);
  };
  const det =
    bVal("b00") * bVal("b11") -
    bVal("b01") * bVal("b10") +
    bVal("b02") * bVal("b09") +
    bVal("b03") * bVal("b08") -
    bVal("b04") * bVal("b07") +
    bVal("b05") * bVal("b06");
  const D =
    bAbs("b00") * bAbs("b11") +
    bAbs("b01") * bAbs("b10") +
    bAbs("b02") * bAbs("b09") +
    bAbs("b03") * bAbs("b08") +
    bAbs("b04") * bAbs("b07") +
    bAbs("b05") * bAbs("b06");
  const terms = INV.map((e) => {
    const t = e.split(" ");
    let s = 0;
    for (let i = 0; i < 6; i += 2) {
      const name = t[i]!;
      s += Math.abs(A(4 * Number(name[1]) + Number(name[2]))) * bAbs(t[i + 1]!);
    }
    return s;
  });
  const index = kind === "invert" ? INV.map((_, i) => i) : NORMAL;
  const unit: number[] = [];
  const at = kind === "padded" ? [0, 1, 2, 4, 5, 6, 8, 9, 10] : index.map((_, k) => k);
  index.forEach((e, k) => {
    unit[at[k]!] = ulp((terms[e]! + Math.abs(result[at[k]!]!) * D) / Math.abs(det), "f32");
  });
  // float32's normal range: every product of gl-matrix's expressions (entries × entries in
  // the minors, minors × minors in det, entries × minors in the cofactors), the minors
  // and det must be 0 or normal float32 magnitudes, else underflow or overflow
  // (documented) takes the wasm result outside the bound
  const normal = (x: number) => x === 0 || (Math.abs(x) >= 2 ** -126 && Math.abs(x) <= F32_MAX);
  const minors = Object.keys(B);
  let range = normal(det) && det !== 0 && D <= F32_MAX;
  for (const b of minors) {
    const [p, q, r, t] = B[b]!;
    range &&= normal(A(p) * A(q)) && normal(A(r) * A(t)) && normal(bVal(b));
  }
  for (const x of minors) for (const y of minors) range &&= normal(bVal(x) * bVal(y));
  for (let i = 0; i < 16; i++) for (const b of minors) range &&= normal(A(i) * bVal(b));
  return { unit, det, range };
}

// --- generators ---
const entry = fc.oneof(
  { weight: 8, arbitrary: fc.float({ min: -10, max: 10, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, -0, 1, -1, 0.5, 1e-3) },
);
const wild = fc.oneof(fc.float(), fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, 0, -0, 1e30, 1e-30, 1.4e-45));
const matOf = (values: fc.Arbitrary<number>) => fc.array(values, { minLength: 16, maxLength: 16 });
/** Rank-deficient matrices: a zero column, or two equal columns. */
const singular = fc.tuple(matOf(entry), fc.integer({ min: 0, max: 4 })).map(([m, k]) => {
  const s = m.slice();
  if (k < 4) s.fill(0, 4 * k, 4 * k + 4);
  else for (let r = 0; r < 4; r++) s[4 + r] = s[r]!;
  return s;
});
/** Rigid transforms with scale: what normal matrices meet in practice. */
const trs = fc
  .tuple(
    fc.array(fc.float({ min: -1, max: 1, noNaN: true }), { minLength: 4, maxLength: 4 }),
    fc.array(fc.float({ min: -100, max: 100, noNaN: true }), { minLength: 3, maxLength: 3 }),
    fc.array(fc.float({ min: Math.fround(0.01), max: 100, noNaN: true }), { minLength: 3, maxLength: 3 }),
  )
  .map(([q, t, s]) =>
    Array.from(gl.mat4.fromRotationTranslationScale(new Float32Array(16), gl.quat.normalize([0, 0, 0, 1], q), t, s)),
  );
const matrices = (m: fc.Arbitrary<number[]>) =>
  fc.array(m, { minLength: 0, maxLength: 23 }).map((ms) => new Float32Array(ms.flat()));
const mixed = matrices(fc.oneof({ weight: 3, arbitrary: matOf(entry) }, trs, singular));
const special = matrices(fc.oneof(matOf(wild), singular));

const worst: Record<string, number> = {};

function check(kind: Kind, a: Float32Array, exact: boolean, inPlace: boolean, withFlags: boolean): void {
  const w = WIDTH[kind];
  const n = a.length / 16;
  const src = a.slice();
  const out = inPlace ? src : new Float32Array(w * n + 3).fill(7);
  const before = out.slice();
  const flags = withFlags ? new Uint8Array(n).fill(9) : undefined;
  const count = run(kind, out, src, flags);
  let expected = 0;
  for (let i = 0; i < n; i++) {
    const m = a.subarray(16 * i, 16 * i + 16);
    const want = glResult(kind, m);
    const got = out.subarray(w * i, w * i + w);
    if (want === null) {
      expected++;
      if (flags) expect(flags[i]).toBe(1);
      if (!got.every((v, k) => Object.is(v, before[w * i + k]))) throw new Error(`${kind} ${i}: singular, but written`);
      continue;
    }
    if (exact) {
      if (flags) expect(flags[i]).toBe(0);
      if (!got.every((v, k) => Object.is(v, want[k]))) {
        throw new Error(`${kind} ${i}: got ${Array.from(got)}, gl-matrix ${Array.from(want)}`);
      }
      continue;
    }
    const { unit, range } = scales(kind, m, want);
    if (!range) continue; // det or its terms outside float32's normal range (documented)
    if (flags) expect(flags[i]).toBe(0);
    for (let k = 0; k < w; k++) {
      const have = got[k]!;
      const wk = want[k]!;
      if (have === wk || (Number.isNaN(have) && Number.isNaN(wk))) continue;
      const d = Number.isFinite(have) && Number.isFinite(wk) ? Math.abs(have - wk) / unit[k]! : Infinity;
      if (d > (worst[kind] ?? 0)) worst[kind] = d;
      if (!(d <= BOUND)) throw new Error(`${kind} ${i} [${k}]: wasm ${have}, gl-matrix ${wk}, ${d} ulps of ${unit[k]}`);
    }
  }
  if (exact) expect(count).toBe(expected);
  if (!inPlace) for (let j = w * n; j < out.length; j++) expect(out[j]).toBe(7);
}

afterEach(() => batch.setBackend("auto"));
afterAll(() => {
  console.log(
    `batch inverse wasm vs gl-matrix, worst seen (float32 ulps of scale; bound ${BOUND}): ${(["invert", "normal", "padded"] as Kind[]).map((k) => `${k} ${(worst[k] ?? 0).toFixed(2)}`).join(", ")}`,
  );
});

for (const kind of ["invert", "normal", "padded"] as Kind[]) {
  describe(`batch ${kind === "invert" ? "invertMatrices" : kind === "normal" ? "normalFromMat4s" : "normalFromMat4sPadded"}`, () => {
    for (const [label, arb] of [
      ["random, rigid and singular matrices", mixed],
      ["NaN, infinities, any float32", special],
    ] as const) {
      it(`js: bit-identical to gl-matrix, singular ones flagged and untouched (${label})`, () => {
        batch.setBackend("js");
        fc.assert(
          fc.property(arb, fc.boolean(), fc.boolean(), (a, inPlace, withFlags) =>
            check(kind, a, true, inPlace && kind === "invert", withFlags),
          ),
          { numRuns: RUNS },
        );
      });
      it.skipIf(!batch.hasWasmSimd())(`wasm: within ${BOUND} ulps of gl-matrix (${label})`, () => {
        batch.setBackend("wasm");
        fc.assert(
          fc.property(arb, fc.boolean(), fc.boolean(), (a, inPlace, withFlags) =>
            check(kind, a, false, inPlace && kind === "invert", withFlags),
          ),
          { numRuns: RUNS },
        );
      });
    }

    it.skipIf(!batch.hasWasmSimd())(
      "wasm: an allocated group (zero copy) gives the copying path's bits, several chunks",
      () => {
        batch.setBackend("wasm");
        const n = 6001;
        const w = WIDTH[kind];
        const a = new Float32Array(16 * n);
        let seed = 7;
        for (let i = 0; i < a.length; i++) {
          seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
          a[i] = (seed / 2 ** 32 - 0.5) * 8;
        }
        for (let i = 0; i < n; i += 13) a.fill(0, 16 * i, 16 * i + 4); // some singular ones
        const flags = new Uint8Array(n);
        const out = new Float32Array(w * n).fill(3);
        const count = run(kind, out, a, flags);
        expect(count).toBe(Math.ceil(n / 13));
        const g = batch.allocateGroup({ a: 16 * n, out: w * n, flags: ["uint8", n] });
        g.a.set(a);
        g.out.fill(3);
        expect(run(kind, g.out, g.a, g.flags)).toBe(count);
        expect(Array.from(g.out)).toEqual(Array.from(out));
        expect(Array.from(g.flags)).toEqual(Array.from(flags));
        // without flags, and (invert) in place
        if (kind === "invert") {
          const inPlace = a.slice();
          expect(run(kind, inPlace, inPlace)).toBe(count);
          g.out.set(a);
          expect(run(kind, g.out, g.out)).toBe(count);
          expect(Array.from(g.out)).toEqual(Array.from(inPlace));
        }
      },
    );
  });
}
