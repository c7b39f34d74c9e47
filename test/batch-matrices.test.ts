/**
 * glmx/batch's matrix functions against gl-matrix 3.4.4, item by item, on both
 * backends: the js backend bit for bit (gl-matrix called on subarray views of the same
 * buffers), the wasm backend within MATRIX_WASM_MAX_ULPS float32 ulps of each
 * component's magnitude scale (the sum of the absolute values of its terms).
 */

import * as fc from "fast-check";
import * as gl from "gl-matrix";
import { afterAll, afterEach, describe, expect, it, vi } from "vitest";
import * as batch from "../src/batch.js";
import { ulp } from "./harness/ulp.js";

const BOUND = batch.MATRIX_WASM_MAX_ULPS;
const RUNS = Number(process.env.BATCH_RUNS ?? 200);
const F32_MAX = 3.4028234663852886e38;

/** A view of item i of `width` floats. */
const item = (a: Float32Array, i: number, width: number) => a.subarray(i * width, (i + 1) * width);

/**
 * What gl-matrix gives for one item; for each component the sum of the absolute values
 * of its terms, and the factor it is scaled by last (compose: |s|; multiply: 1); and
 * which components are exact (compose: the last row and the translation).
 */
interface Want {
  value: Float32Array;
  terms: number[];
  factor: number[];
  exact: boolean[];
}

/**
 * One unit of the bound for a component: the float32 ulp of its scale (terms × factor),
 * or the ulp of the terms times the factor where that is larger (where the terms are
 * subnormal, their absolute rounding error of up to 2⁻¹⁵⁰ is multiplied by the factor).
 */
function unitOf(w: Want, k: number): number {
  return Math.max(ulp(w.terms[k]! * w.factor[k]!, "f32"), ulp(w.terms[k]!, "f32") * w.factor[k]!);
}

type Op = "multiply" | "multiplyLeft" | "multiplyRight" | "compose" | "composeSharedScale";
const OPS: Op[] = ["multiply", "multiplyLeft", "multiplyRight", "compose", "composeSharedScale"];

function productScale(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const s: number[] = [];
  for (let j = 0; j < 4; j++) {
    for (let r = 0; r < 4; r++) {
      let t = 0;
      for (let k = 0; k < 4; k++) t += Math.abs(a[4 * k + r]! * b[4 * j + k]!);
      s.push(t);
    }
  }
  return s;
}

function composeScale(q: ArrayLike<number>): number[] {
  const [x = 0, y = 0, z = 0, w = 0] = Array.from(q);
  const A = Math.abs;
  const xx = A(x * 2 * x),
    yy = A(y * 2 * y),
    zz = A(z * 2 * z);
  const xy = A(x * 2 * y),
    xz = A(x * 2 * z),
    yz = A(y * 2 * z);
  const wx = A(w * 2 * x),
    wy = A(w * 2 * y),
    wz = A(w * 2 * z);
  // a component above 2¹²⁷ doubles to Infinity in float32 (x + x), not in float64: out of range
  if (Math.max(A(x), A(y), A(z), A(w)) > F32_MAX / 2) return Array(16).fill(Number.POSITIVE_INFINITY);
  return [
    1 + yy + zz,
    xy + wz,
    xz + wy,
    0,
    xy + wz,
    1 + xx + zz,
    yz + wx,
    0,
    xz + wy,
    yz + wx,
    1 + xx + yy,
    0,
    0,
    0,
    0,
    0,
  ];
}

const COMPOSE_EXACT = Array.from({ length: 16 }, (_, k) => k % 4 === 3 || k >= 12);

function composeFactor(s: ArrayLike<number>): number[] {
  return Array.from({ length: 16 }, (_, k) => (k < 12 && k % 4 < 3 ? Math.abs(s[k >> 2]!) : 1));
}

/** One case: the inputs of an op (flat arrays, or one shared mat4 / vec3) and a count. */
interface Case {
  n: number;
  inputs: Float32Array[];
  count: number | undefined;
}

/** Widths of each input per item (0: one shared value of that many floats, given as `-width`). */
const WIDTHS: Record<Op, number[]> = {
  multiply: [16, 16],
  multiplyLeft: [-16, 16],
  multiplyRight: [16, -16],
  compose: [4, 3, 3],
  composeSharedScale: [4, 3, -3],
};

function run(op: Op, out: Float32Array, x: Float32Array[], count?: number): Float32Array {
  if (op === "multiply") return batch.multiplyMatrices(out, x[0]!, x[1]!, count);
  if (op === "multiplyLeft") return batch.multiplyMatricesLeft(out, x[0]!, x[1]!, count);
  if (op === "multiplyRight") return batch.multiplyMatricesRight(out, x[0]!, x[1]!, count);
  if (op === "compose") return batch.composeMatrices(out, x[0]!, x[1]!, x[2]!, count);
  return batch.composeMatricesSharedScale(out, x[0]!, x[1]!, x[2]!, count);
}

/** Input j of item i (the shared value itself for a shared input). */
function part(op: Op, x: Float32Array[], j: number, i: number): Float32Array {
  const w = WIDTHS[op][j]!;
  return w < 0 ? x[j]! : item(x[j]!, i, w);
}

function oracle(op: Op, x: Float32Array[], i: number): Want {
  const value = new Float32Array(16);
  const p = (j: number) => part(op, x, j, i);
  if (op === "compose" || op === "composeSharedScale") {
    gl.mat4.fromRotationTranslationScale(value, p(0), p(1), p(2));
    return { value, terms: composeScale(p(0)), factor: composeFactor(p(2)), exact: COMPOSE_EXACT };
  }
  gl.mat4.multiply(value, p(0), p(1));
  return { value, terms: productScale(p(0), p(1)), factor: Array(16).fill(1), exact: Array(16).fill(false) };
}

// --- generators ---

/** Float32 values of moderate size, with zeros, signed zeros and tiny values. */
const moderate = fc.oneof(
  { weight: 8, arbitrary: fc.float({ min: -100, max: 100, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, -0, 1, -1, 1e-30, -3e-39, 0.5) },
);
/** Any float32, NaN and infinities included, and the special values. */
const wild = fc.oneof(
  fc.float(),
  fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY, 0, -0, 1.4e-45, 1e30, -1e-30),
);
const unitQuat = fc
  .array(fc.float({ min: -1, max: 1, noNaN: true }), { minLength: 4, maxLength: 4 })
  .map((q) => Array.from(gl.quat.normalize(new Float32Array(4), q)));

function caseArb(op: Op, values: fc.Arbitrary<number>): fc.Arbitrary<Case> {
  const widths = WIDTHS[op];
  return fc.integer({ min: 0, max: 23 }).chain((n) =>
    fc.record({
      n: fc.constant(n),
      inputs: fc.tuple(
        ...widths.map((w, j) => {
          const len = w < 0 ? -w : w * n;
          if (j === 0 && w === 4) {
            // quaternions: mostly unit, some arbitrary
            return fc
              .array(fc.oneof(unitQuat, fc.array(values, { minLength: 4, maxLength: 4 })), {
                minLength: n,
                maxLength: n,
              })
              .map((qs) => new Float32Array(qs.flat()));
          }
          return fc.array(values, { minLength: len, maxLength: len }).map((a) => new Float32Array(a));
        }),
      ),
      count: fc.option(fc.integer({ min: 0, max: 30 }), { nil: undefined }),
    }),
  );
}

const worst: Record<string, number> = {};

/** Runs one case on the current backend; `alias`: out is that input (same array). */
function check(op: Op, c: Case, exact: boolean, alias: number | null): void {
  const x = c.inputs.map((a) => a.slice());
  const before = x.map((a) => a.slice());
  const out = alias === null ? new Float32Array(16 * c.n + 5).fill(7) : x[alias]!;
  const outBefore = out.slice();
  expect(run(op, out, x, c.count)).toBe(out);
  x.forEach((a, j) => {
    if (j !== alias) expect(a).toEqual(before[j]);
  });
  const done = c.count === undefined ? c.n : Math.min(c.count, c.n);
  for (let i = 0; i < done; i++) {
    const want = oracle(op, before, i);
    for (let k = 0; k < 16; k++) {
      const have = out[16 * i + k]!;
      const w = want.value[k]!;
      if (exact || want.exact[k]) {
        if (!Object.is(have, w)) throw new Error(`${op} item ${i} [${k}]: got ${have}, gl-matrix ${w}`);
        continue;
      }
      if (have === w || (Number.isNaN(have) && Number.isNaN(w))) continue;
      // beyond float32's range (documented): intermediate overflow where float64 has none
      if (!(want.terms[k]! <= F32_MAX && want.terms[k]! * want.factor[k]! <= F32_MAX)) continue;
      const unit = unitOf(want, k);
      const d = Number.isFinite(have) && Number.isFinite(w) ? Math.abs(have - w) / unit : Infinity;
      if (d > (worst[op] ?? 0)) worst[op] = d;
      if (!(d <= BOUND)) {
        throw new Error(
          `${op} item ${i} [${k}]: wasm ${have}, gl-matrix ${w}, ${d} ulps of ${unit} > ${BOUND}; inputs ${before.map((a) => Array.from(a)).join(" | ")}`,
        );
      }
    }
  }
  // nothing past the items done, nor past out's length, was written
  for (let j = 16 * done; j < out.length; j++) {
    if (!Object.is(out[j], outBefore[j])) throw new Error(`${op}: float ${j} written past the ${done} items`);
  }
}

/** The inputs that out may be: multiply's factor arrays (the same array, in place). */
const ALIASES: Record<Op, number[]> = {
  multiply: [0, 1],
  multiplyLeft: [1],
  multiplyRight: [0],
  compose: [],
  composeSharedScale: [],
};

afterEach(() => batch.setBackend("auto"));
afterAll(() => {
  console.log(
    `batch matrices wasm vs gl-matrix, worst seen (float32 ulps of scale; bound ${BOUND}): ${[...OPS, "world"].map((o) => `${o} ${(worst[o] ?? 0).toFixed(2)}`).join(", ")}`,
  );
});

describe("batch matrices: js backend is bit-identical to gl-matrix", () => {
  for (const op of OPS) {
    for (const [label, values] of [
      ["moderate", moderate],
      ["NaN, infinities, any float32", wild],
    ] as const) {
      it(`${op}: ${label}`, () => {
        batch.setBackend("js");
        fc.assert(
          fc.property(caseArb(op, values), (c) => check(op, c, true, null)),
          { numRuns: RUNS },
        );
      });
    }
    for (const alias of ALIASES[op]) {
      it(`${op}: out is input ${alias}`, () => {
        batch.setBackend("js");
        fc.assert(
          fc.property(caseArb(op, moderate), (c) => check(op, c, true, alias)),
          { numRuns: RUNS },
        );
      });
    }
  }
});

describe.skipIf(!batch.hasWasmSimd())(`batch matrices: wasm backend is within ${BOUND} ulps of gl-matrix`, () => {
  for (const op of OPS) {
    for (const [label, values] of [
      ["moderate", moderate],
      ["NaN, infinities, any float32", wild],
    ] as const) {
      it(`${op}: ${label}`, () => {
        batch.setBackend("wasm");
        fc.assert(
          fc.property(caseArb(op, values), (c) => check(op, c, false, null)),
          { numRuns: RUNS },
        );
      });
    }
    for (const alias of ALIASES[op]) {
      it(`${op}: out is input ${alias}`, () => {
        batch.setBackend("wasm");
        fc.assert(
          fc.property(caseArb(op, moderate), (c) => check(op, c, false, alias)),
          { numRuns: RUNS },
        );
      });
    }
  }
});

/** Seeded inputs for n items of op (unit quaternions, moderate values). */
function bigInputs(op: Op, n: number): Float32Array[] {
  let s = 12345;
  const rnd = () => {
    s = (Math.imul(s, 1103515245) + 12345) >>> 0;
    return s / 2 ** 32 - 0.5;
  };
  return WIDTHS[op].map((w, j) => {
    const a = new Float32Array(w < 0 ? -w : w * n);
    for (let i = 0; i < a.length; i++) a[i] = 8 * rnd();
    if (j === 0 && w === 4) for (let i = 0; i < n; i++) gl.quat.normalize(item(a, i, 4), item(a, i, 4));
    return a;
  });
}

describe.skipIf(!batch.hasWasmSimd())("batch matrices: zero copy on allocated buffers", () => {
  it("allocateGroup arrays give the copying path's results bit for bit, over several chunks", () => {
    batch.setBackend("wasm");
    const n = 5003; // several chunks on the copying path, and a partial group of 4
    for (const op of OPS) {
      const x = bigInputs(op, n);
      const want = run(op, new Float32Array(16 * n), x);
      const layout: Record<string, number> = { out: 16 * n };
      x.forEach((a, j) => {
        layout[`in${j}`] = a.length;
      });
      const g = batch.allocateGroup(layout);
      const gx = x.map((a, j) => {
        const v = g[`in${j}`]!;
        v.set(a);
        return WIDTHS[op][j]! < 0 ? a : v; // a shared operand may be any array
      });
      expect(run(op, g.out!, gx)).toBe(g.out);
      if (!g.out!.every((v, i) => Object.is(v, want[i]))) throw new Error(`${op}: differs from the copying path`);
      // and within the bound of gl-matrix (spot checks)
      for (const i of [0, 1, 2, 3, 4, 1000, n - 1]) {
        const o = oracle(op, x, i);
        for (let k = 0; k < 16; k++) {
          expect(Math.abs(g.out![16 * i + k]! - o.value[k]!)).toBeLessThanOrEqual(BOUND * unitOf(o, k));
        }
      }
    }
  });

  it("multiply in place on one allocated array (out = b) and on group arrays (out = a)", () => {
    batch.setBackend("wasm");
    const n = 301;
    const [m, b] = bigInputs("multiplyLeft", n) as [Float32Array, Float32Array];
    const want = batch.multiplyMatricesLeft(new Float32Array(16 * n), m, b);
    const buf = batch.allocate(16 * n);
    buf.set(b);
    batch.multiplyMatricesLeft(buf, m, buf);
    expect(Array.from(buf)).toEqual(Array.from(want));
    const g = batch.allocateGroup({ a: 16 * n, b: 16 * n });
    g.a.set(want);
    g.b.set(b);
    const pairs = batch.multiplyMatrices(new Float32Array(16 * n), want, b);
    batch.multiplyMatrices(g.a, g.a, g.b);
    expect(Array.from(g.a)).toEqual(Array.from(pairs));
  });

  it("allocateGroup: typed arrays of the asked types and lengths, zeroed, 16-byte aligned, one memory that never grows", () => {
    const grow = vi.spyOn(WebAssembly.Memory.prototype, "grow");
    try {
      const g = batch.allocateGroup({ m: 33, p: ["int32", 5], j: ["uint16", 7], k: ["uint8", 3], e: -2 });
      expect(g.m).toBeInstanceOf(Float32Array);
      expect(g.p).toBeInstanceOf(Int32Array);
      expect(g.j).toBeInstanceOf(Uint16Array);
      expect(g.k).toBeInstanceOf(Uint8Array);
      expect([g.m.length, g.p.length, g.j.length, g.k.length, g.e.length]).toEqual([33, 5, 7, 3, 0]);
      for (const a of [g.m, g.p, g.j, g.k]) {
        expect(a.buffer).toBe(g.m.buffer);
        expect(a.byteOffset % 16).toBe(0);
        expect(Array.from(a).every((v) => v === 0)).toBe(true);
      }
      expect(grow).not.toHaveBeenCalled();
    } finally {
      grow.mockRestore();
    }
  });
});

describe("batch matrices: API", () => {
  it("count is clamped to the whole items of every array; nothing past out is written", () => {
    for (const backend of ["js", "wasm"] as const) {
      if (backend === "wasm" && !batch.hasWasmSimd()) continue;
      batch.setBackend(backend);
      const [q, t, s] = bigInputs("compose", 40) as [Float32Array, Float32Array, Float32Array];
      const big = new Float32Array(16 * 41).fill(9);
      const out = big.subarray(0, 16 * 10 + 15); // room for 10 whole matrices
      batch.composeMatrices(out, q, t, s);
      expect(big.subarray(16 * 10).every((v) => v === 9)).toBe(true);
      big.fill(9);
      batch.composeMatrices(big, q, t.subarray(0, 3 * 7 + 2), s, 100);
      expect(big[16 * 7]).toBe(9);
      expect(big[16 * 7 - 1]).toBe(1);
      big.fill(9);
      batch.multiplyMatrices(big, big.subarray(16), new Float32Array(16 * 3), -4);
      expect(big.every((v) => v === 9)).toBe(true);
    }
  });

  it("auto takes js below 32 items (bit-identical) and, where there is SIMD, wasm from 32 on", () => {
    const [q, t, s] = bigInputs("compose", 40) as [Float32Array, Float32Array, Float32Array];
    const composeWith = (backend: "auto" | "js" | "wasm", n: number) => {
      batch.setBackend(backend);
      return Array.from(batch.composeMatrices(new Float32Array(16 * n), q, t, s));
    };
    expect(composeWith("auto", 31)).toEqual(composeWith("js", 31));
    if (batch.hasWasmSimd()) {
      expect(composeWith("auto", 32)).toEqual(composeWith("wasm", 32));
      expect(composeWith("wasm", 32)).not.toEqual(composeWith("js", 32)); // the inputs do tell the backends apart
    }
  });
});

// --- scene graph ---

interface Tree {
  n: number;
  parents: Int32Array;
  local: Float32Array;
  q: Float32Array;
  t: Float32Array;
  s: Float32Array;
}

/** Random trees: each parent an earlier node, or −1, or (bad input) a later node or one past the end. */
const treeArb = (values: fc.Arbitrary<number>): fc.Arbitrary<Tree> =>
  fc.integer({ min: 0, max: 40 }).chain((n) =>
    fc.record({
      n: fc.constant(n),
      parents: fc
        .array(
          fc.oneof(
            { weight: 6, arbitrary: fc.double({ min: 0, max: 1, noNaN: true, maxExcluded: true }) },
            { weight: 1, arbitrary: fc.constantFrom(-1, -7, 2, 1e9) },
          ),
          { minLength: n, maxLength: n },
        )
        .map((ps) => Int32Array.from(ps, (p, i) => (p >= 0 && p < 1 ? Math.floor(p * i) - (i === 0 ? 1 : 0) : p))),
      local: fc.array(values, { minLength: 16 * n, maxLength: 16 * n }).map((a) => new Float32Array(a)),
      q: fc.array(unitQuat, { minLength: n, maxLength: n }).map((qs) => new Float32Array(qs.flat())),
      t: fc.array(values, { minLength: 3 * n, maxLength: 3 * n }).map((a) => new Float32Array(a)),
      s: fc.array(values, { minLength: 3 * n, maxLength: 3 * n }).map((a) => new Float32Array(a)),
    }),
  );

/** The gl-matrix loop that worldMatrices replaces, on subarray views. */
function glWorld(world: Float32Array, local: Float32Array, parents: Int32Array, n: number): void {
  for (let i = 0; i < n; i++) {
    const p = parents[i]!;
    if (p >= 0 && p < i) gl.mat4.multiply(item(world, i, 16), item(world, p, 16), item(local, i, 16));
    else gl.mat4.copy(item(world, i, 16), item(local, i, 16));
  }
}

/** Checks each node of a wasm result against gl-matrix's step from the same parent (the error compounds down the tree). */
function checkWorldSteps(world: Float32Array, local: Float32Array, parents: Int32Array, n: number): void {
  for (let i = 0; i < n; i++) {
    const p = parents[i]!;
    const want = new Float32Array(16);
    const root = !(p >= 0 && p < i);
    if (root) gl.mat4.copy(want, item(local, i, 16));
    else gl.mat4.multiply(want, item(world, p, 16), item(local, i, 16));
    const terms = root ? Array(16).fill(0) : productScale(item(world, p, 16), item(local, i, 16));
    for (let k = 0; k < 16; k++) {
      const have = world[16 * i + k]!;
      const w = want[k]!;
      if (have === w || (Number.isNaN(have) && Number.isNaN(w))) continue;
      if (!(terms[k]! <= F32_MAX)) continue;
      const d = Number.isFinite(have) && Number.isFinite(w) ? Math.abs(have - w) / ulp(terms[k]!, "f32") : Infinity;
      if (d > (worst.world ?? 0)) worst.world = d;
      if (!(d <= BOUND)) throw new Error(`world node ${i} [${k}]: wasm ${have}, gl-matrix step ${w}, ${d} ulps`);
    }
  }
}

describe("batch matrices: scene graph", () => {
  it("js worldMatrices is bit-identical to the gl-matrix loop (multiply by the parent, copy for a root)", () => {
    batch.setBackend("js");
    fc.assert(
      fc.property(treeArb(fc.oneof(moderate, wild)), (tr) => {
        const want = new Float32Array(16 * tr.n);
        glWorld(want, tr.local, tr.parents, tr.n);
        const got = batch.worldMatrices(new Float32Array(16 * tr.n), tr.local, tr.parents);
        if (!got.every((v, i) => Object.is(v, want[i]))) throw new Error("differs from gl-matrix");
      }),
      { numRuns: RUNS },
    );
  });

  it("js worldMatricesFromTRS is bit-identical to fromRotationTranslationScale then the world loop", () => {
    batch.setBackend("js");
    fc.assert(
      fc.property(treeArb(fc.oneof(moderate, wild)), (tr) => {
        const wantLocal = new Float32Array(16 * tr.n);
        for (let i = 0; i < tr.n; i++) {
          gl.mat4.fromRotationTranslationScale(
            item(wantLocal, i, 16),
            item(tr.q, i, 4),
            item(tr.t, i, 3),
            item(tr.s, i, 3),
          );
        }
        const want = new Float32Array(16 * tr.n);
        glWorld(want, wantLocal, tr.parents, tr.n);
        const local = new Float32Array(16 * tr.n);
        const got = batch.worldMatricesFromTRS(new Float32Array(16 * tr.n), local, tr.parents, tr.q, tr.t, tr.s);
        if (!got.every((v, i) => Object.is(v, want[i]))) throw new Error("world differs from gl-matrix");
        if (!local.every((v, i) => Object.is(v, wantLocal[i]))) throw new Error("local differs from gl-matrix");
      }),
      { numRuns: RUNS },
    );
  });

  it.skipIf(!batch.hasWasmSimd())(
    `wasm: each node within ${BOUND} ulps of gl-matrix's multiply of its parent's result and its local matrix`,
    () => {
      batch.setBackend("wasm");
      fc.assert(
        fc.property(treeArb(fc.oneof({ weight: 4, arbitrary: moderate }, { weight: 1, arbitrary: wild })), (tr) => {
          const world = batch.worldMatrices(new Float32Array(16 * tr.n), tr.local, tr.parents);
          checkWorldSteps(world, tr.local, tr.parents, tr.n);
          const local = new Float32Array(16 * tr.n);
          const w2 = batch.worldMatricesFromTRS(new Float32Array(16 * tr.n), local, tr.parents, tr.q, tr.t, tr.s);
          // local as composeMatrices' wasm kernel gives it, then the same steps
          const composed = batch.composeMatrices(new Float32Array(16 * tr.n), tr.q, tr.t, tr.s);
          if (!local.every((v, i) => Object.is(v, composed[i]))) throw new Error("local differs from composeMatrices");
          checkWorldSteps(w2, local, tr.parents, tr.n);
        }),
        { numRuns: RUNS },
      );
    },
  );

  it.skipIf(!batch.hasWasmSimd())(
    "wasm: allocated group (zero copy) and copies give the same bits, 5000-node tree",
    () => {
      batch.setBackend("wasm");
      const n = 5000;
      const [q, t, s] = bigInputs("compose", n) as [Float32Array, Float32Array, Float32Array];
      const parents = Int32Array.from({ length: n }, (_, i) => (i % 97 === 0 ? -1 : (i * 7919) % i));
      const g = batch.allocateGroup({
        world: 16 * n,
        local: 16 * n,
        parents: ["int32", n],
        q: 4 * n,
        t: 3 * n,
        s: 3 * n,
      });
      g.parents.set(parents);
      g.q.set(q);
      g.t.set(t);
      g.s.set(s);
      const local = new Float32Array(16 * n);
      const want = batch.worldMatricesFromTRS(new Float32Array(16 * n), local, parents, q, t, s);
      batch.worldMatricesFromTRS(g.world, g.local, g.parents, g.q, g.t, g.s);
      expect(Array.from(g.world)).toEqual(Array.from(want));
      expect(Array.from(g.local)).toEqual(Array.from(local));
      const w2 = batch.worldMatrices(new Float32Array(16 * n), local, parents);
      expect(Array.from(w2)).toEqual(Array.from(want));
      g.world.fill(0);
      batch.worldMatrices(g.world, g.local, g.parents);
      expect(Array.from(g.world)).toEqual(Array.from(want));
    },
  );
});
