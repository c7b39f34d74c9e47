/**
 * glmx/animation: glTF 2.0 sampling (Appendix C) against exact references (BigInt rationals for
 * LINEAR and the Hermite spline, decimal.js for the normalized CUBICSPLINE rotation), round
 * trips at every keyframe time, clamping, the cursor's O(1) playback (index reads counted),
 * bad input without reads out of bounds, every container, three.js 0.187's interpolants on the
 * same data, and the development build's domain checks (src/development/domain/animation.ts).
 */
import type { Decimal } from "decimal.js";
import decimalModule from "decimal.js";
import fc from "fast-check";
import { DiscreteInterpolant, LinearInterpolant, QuaternionLinearInterpolant } from "three";
import { describe, expect, it } from "vitest";
import * as animation from "../src/animation.js";
import { domainChecks } from "../src/development/domain/animation.js";
import * as root from "../src/index.js";
import { slerpAccurate } from "../src/quat.js";
import { sameBits } from "./harness/bits.js";
import { add, exact, mul, type Rational, sub, ulpError } from "./harness/exact.js";
import { seeded } from "./harness/seeded.js";
import { ulpDistance } from "./harness/ulp.js";

type Mode = animation.Interpolation;
const MODES: readonly Mode[] = ["STEP", "LINEAR", "CUBICSPLINE"];
const rand = seeded(2020);

/** A random channel: n strictly increasing float32 times, values per mode (quaternions unit). */
function channel(n: number, width: number, mode: Mode, rotation = false) {
  const times = new Float32Array(n);
  let t = rand() * 2 - 1;
  for (let i = 0; i < n; i++) {
    times[i] = t;
    t = Math.fround(t + 0.01 + rand());
    if (!(t > (times[i] as number))) t = times[i]! + 0.01;
  }
  const per = mode === "CUBICSPLINE" ? 3 : 1;
  const values = new Float32Array(n * width * per);
  for (let k = 0; k < n * per; k++) {
    const isValue = per === 1 || k % 3 === 1;
    const v = Array.from({ length: width }, () => rand() * 4 - 2);
    if (rotation && isValue) {
      const len = Math.hypot(...v);
      for (let i = 0; i < width; i++) v[i] = v[i]! / len;
    }
    values.set(v, k * width);
  }
  return { times, values };
}

/** The index of the last time ≤ t. */
function lastAtOrBefore(times: Float32Array, t: number): number {
  let k = -1;
  for (let i = 0; i < times.length; i++) if ((times[i] as number) <= t) k = i;
  return k;
}

/** A time strictly inside the channel (a random fraction of a random interval). */
function inside(times: Float32Array): number {
  const k = Math.floor(rand() * (times.length - 1));
  return times[k]! + rand() * (times[k + 1]! - times[k]!);
}

describe("glmx/animation: exports", () => {
  it("exports exactly these, each covered below; the root's animation is the module", () => {
    expect(Object.keys(animation).sort()).toEqual(["sampleQuat", "sampleScalars", "sampleVec3"]);
    expect(root.animation.sampleQuat).toBe(animation.sampleQuat);
  });
});

/** Every export as one sampler of `width` components: (out, times, values, t, mode, cursor). */
type Sampler = (
  out: number[] | Float32Array | Float64Array,
  times: ArrayLike<number>,
  values: ArrayLike<number>,
  t: number,
  mode: Mode,
  cursor?: animation.Cursor,
) => ArrayLike<number>;
const SAMPLERS: Record<string, { width: number; rotation: boolean; call: Sampler }> = {
  sampleVec3: { width: 3, rotation: false, call: animation.sampleVec3 as Sampler },
  sampleQuat: { width: 4, rotation: true, call: animation.sampleQuat as Sampler },
  sampleScalars: {
    width: 5,
    rotation: false,
    call: (out, times, values, t, mode, cursor) => animation.sampleScalars(out, times, values, 5, t, mode, cursor),
  },
};

/** The value of keyframe k (for CUBICSPLINE the middle of its triplet). */
function keyframe(values: Float32Array, k: number, width: number, mode: Mode): Float32Array {
  const at = mode === "CUBICSPLINE" ? (3 * k + 1) * width : k * width;
  return values.subarray(at, at + width);
}

describe("glTF semantics", () => {
  for (const [name, s] of Object.entries(SAMPLERS)) {
    for (const mode of MODES) {
      it(`${name} ${mode}: every keyframe back bit for bit at its own time; clamped outside; NaN t gives the first`, () => {
        for (let rep = 0; rep < 30; rep++) {
          const n = 1 + Math.floor(rand() * 12);
          const { times, values } = channel(n, s.width, mode, s.rotation);
          const cursor = { index: 0 };
          for (let k = 0; k < n; k++) {
            const want = keyframe(values, k, s.width, mode);
            const out = new Float32Array(s.width);
            s.call(out, times, values, times[k]!, mode);
            expect(sameBits(out, want), `${k} of ${n}`).toBe(true);
            s.call(out.fill(0), times, values, times[k]!, mode, cursor);
            expect(sameBits(out, want), `${k} of ${n}, with a cursor`).toBe(true);
          }
          const first = keyframe(values, 0, s.width, mode);
          const last = keyframe(values, n - 1, s.width, mode);
          for (const [t, want] of [
            [times[0]! - 1, first],
            [-Infinity, first],
            [Number.NaN, first],
            [times[n - 1]! + 1, last],
            [Infinity, last],
          ] as const) {
            expect(sameBits(s.call(new Float32Array(s.width), times, values, t, mode), want), String(t)).toBe(true);
          }
        }
      });
    }
  }
  it("STEP holds the keyframe at or before t", () => {
    const { times, values } = channel(8, 3, "STEP");
    for (let rep = 0; rep < 200; rep++) {
      const t = inside(times);
      const k = lastAtOrBefore(times, t);
      expect(Array.from(animation.sampleVec3(new Float32Array(3), times, values, t, "STEP"))).toEqual(
        Array.from(keyframe(values, k, 3, "STEP")),
      );
    }
  });
  it("LINEAR rotation is quat.slerpAccurate of the two keyframes, bit for bit (the shorter arc), unit length", () => {
    const { times, values } = channel(10, 4, "LINEAR", true);
    for (let rep = 0; rep < 300; rep++) {
      const t = inside(times);
      const k = lastAtOrBefore(times, t);
      const u = (t - times[k]!) / (times[k + 1]! - times[k]!);
      const want = slerpAccurate(
        new Float64Array(4),
        keyframe(values, k, 4, "LINEAR"),
        keyframe(values, k + 1, 4, "LINEAR"),
        u,
      );
      const got = animation.sampleQuat(new Float64Array(4), times, values, t, "LINEAR");
      expect(sameBits(got, want)).toBe(true);
      expect(Math.abs(Math.hypot(...got) - 1)).toBeLessThan(1e-7);
    }
  });
});

/** Exact value of the LINEAR / CUBICSPLINE formula on the float inputs, component i. */
function exactSample(
  times: Float32Array,
  values: Float32Array,
  width: number,
  mode: "LINEAR" | "CUBICSPLINE",
  t: number,
  i: number,
) {
  const k = lastAtOrBefore(times, t);
  const t0 = exact(times[k]!);
  const td = sub(exact(times[k + 1]!), t0);
  const s: Rational = { n: sub(exact(t), t0).n * td.d, d: sub(exact(t), t0).d * td.n };
  const one: Rational = { n: 1n, d: 1n };
  const r = sub(one, s);
  const v = (j: number) => exact(values[j]!);
  if (mode === "LINEAR") {
    const a = mul(v(k * width + i), r);
    const b = mul(v((k + 1) * width + i), s);
    return { value: add(a, b), scale: Math.abs(toNumber(a)) + Math.abs(toNumber(b)) };
  }
  const at = (3 * k + 1) * width + i;
  const bt = (3 * (k + 1) + 1) * width + i;
  const ss = mul(s, s);
  const two: Rational = { n: 2n, d: 1n };
  const three: Rational = { n: 3n, d: 1n };
  const terms = [
    mul(mul(mul(r, r), add(one, mul(two, s))), v(at)),
    mul(mul(mul(mul(s, r), r), td), v(at + width)),
    mul(mul(ss, sub(three, mul(two, s))), v(bt)),
    mul(mul(mul(ss, sub(s, one)), td), v(bt - width)),
  ];
  return { value: terms.reduce(add), scale: terms.reduce((x, q) => x + Math.abs(toNumber(q)), 0) };
}
/** A rational as the nearest-ish float (for scales and errors: both parts cut to ~64 bits first). */
function toNumber(q: Rational): number {
  const shift = BigInt(Math.max(0, q.d.toString(2).length - 64));
  return Number(q.n >> shift) / Number(q.d >> shift);
}

/** |x − exact| in ulps of the float64 spacing at `scale`. */
function ulps64OfScale(x: number, q: Rational, scale: number): number {
  const err = Math.abs(toNumber(sub(exact(x), q)));
  return err / 2 ** (Math.floor(Math.log2(scale)) - 52);
}

const accuracy: Record<string, { f32: number; f64: number }> = {};

describe("against exact references (BigInt rationals)", () => {
  for (const mode of ["LINEAR", "CUBICSPLINE"] as const) {
    it(`${mode} vec3 and scalars: float32 within 1 ulp32 of the value, float64 within 4 ulp64 of the terms' scale`, () => {
      let f32 = 0;
      let f64 = 0;
      for (let rep = 0; rep < 400; rep++) {
        const width = rep % 2 ? 3 : 5;
        const { times, values } = channel(6, width, mode);
        const t = rep % 10 === 0 ? Math.fround(inside(times)) : inside(times);
        const o32 = animation.sampleScalars(new Float32Array(width), times, values, width, t, mode);
        const o64 = animation.sampleScalars(new Float64Array(width), times, values, width, t, mode);
        for (let i = 0; i < width; i++) {
          const { value, scale } = exactSample(times, values, width, mode, t, i);
          f64 = Math.max(f64, ulps64OfScale(o64[i]!, value, scale));
          // float32: 1 ulp of the value where the terms do not cancel below 2^-20 of their scale
          if (Math.abs(toNumber(value)) > scale * 2 ** -20) f32 = Math.max(f32, ulpError(o32[i]!, value, "f32"));
        }
      }
      accuracy[`${mode} vec3/scalars`] = { f32, f64 };
      expect(f32).toBeLessThanOrEqual(1);
      expect(f64).toBeLessThanOrEqual(4);
    });
  }
  it("CUBICSPLINE rotation: within 1 ulp32 of the exact spline normalized (decimal.js, 50 digits)", () => {
    const D = (decimalModule as unknown as typeof Decimal).clone({ precision: 50 });
    const toD = (q: Rational) => new D(q.n.toString()).div(q.d.toString());
    let f32 = 0;
    for (let rep = 0; rep < 300; rep++) {
      const { times, values } = channel(5, 4, "CUBICSPLINE", true);
      const t = inside(times);
      const p = [0, 1, 2, 3].map((i) => toD(exactSample(times, values, 4, "CUBICSPLINE", t, i).value));
      const len = p.reduce((s, x) => s.plus(x.times(x)), new D(0)).sqrt();
      const out = animation.sampleQuat(new Float32Array(4), times, values, t, "CUBICSPLINE");
      for (let i = 0; i < 4; i++) {
        const want = p[i]!.div(len);
        const err = new D(out[i]!.toPrecision(30)).minus(want).abs();
        const e = Math.floor(Math.log2(Math.max(Math.abs(want.toNumber()), 2 ** -126)));
        // components far below the quaternion's length carry its rounding: bound them by 2^-24 of 1
        const unit = Math.abs(want.toNumber()) < 2 ** -4 ? -4 : e;
        f32 = Math.max(f32, err.div(2 ** (unit - 23)).toNumber());
      }
      expect(Math.abs(Math.hypot(...out) - 1)).toBeLessThan(2e-7);
    }
    accuracy["CUBICSPLINE rotation"] = { f32, f64: Number.NaN };
    expect(f32).toBeLessThanOrEqual(1);
  });
});

/** times wrapped so that every index read is counted, and a read past the end throws. */
function counted(a: Float32Array) {
  const stats = { reads: 0 };
  const proxy = new Proxy(a, {
    get(target, key) {
      if (typeof key === "string" && /^\d+$/.test(key)) {
        const i = Number(key);
        if (i >= target.length) throw new RangeError(`read past the end: ${i} of ${target.length}`);
        stats.reads++;
        return target[i];
      }
      const v = Reflect.get(target, key, target);
      return typeof v === "function" ? v.bind(target) : v;
    },
  });
  return { proxy, stats };
}

describe("cursor: O(1) sequential playback", () => {
  it("forward playback through 10,000 keyframes reads at most 7 entries of times per sample with a cursor (O(1)), more than 12 without; same results", () => {
    const times = new Float32Array(Array.from({ length: 10_000 }, (_, i) => i * 0.5));
    const { values } = channel(10_000, 3, "LINEAR");
    const { proxy, stats } = counted(times);
    const cursor = { index: 0 };
    const a = new Float32Array(3);
    const b = new Float32Array(3);
    let worst = 0;
    const t0 = times[0]!;
    const span = times[9999]! - t0;
    for (let f = 0; f <= 20_000; f++) {
      const t = t0 + (span * f) / 20_000;
      stats.reads = 0;
      animation.sampleVec3(a, proxy, values, t, "LINEAR", cursor);
      worst = Math.max(worst, stats.reads);
      animation.sampleVec3(b, times, values, t, "LINEAR");
      expect(sameBits(a, b)).toBe(true);
    }
    expect(worst).toBeLessThanOrEqual(7); // 2 clamp tests, 3 for the hint and the next interval, 2 for the interval found
    stats.reads = 0;
    animation.sampleVec3(a, proxy, values, inside(times), "LINEAR");
    expect(stats.reads).toBeGreaterThan(12);
  });
  it("a seek (backwards, or far ahead) falls back to the binary search and gives the same result", () => {
    const { times, values } = channel(50, 4, "CUBICSPLINE", true);
    const cursor = { index: 0 };
    for (let rep = 0; rep < 500; rep++) {
      const t = inside(times);
      const a = animation.sampleQuat(new Float32Array(4), times, values, t, "CUBICSPLINE", cursor);
      const b = animation.sampleQuat(new Float32Array(4), times, values, t, "CUBICSPLINE");
      expect(sameBits(a, b)).toBe(true);
    }
  });
});

describe("bad input in production: documented results, never a read out of bounds", () => {
  it("values shorter than the times need: only the keyframes that fit are used, nothing past the end is read", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 20 }),
        fc.integer({ min: 0, max: 40 }),
        fc.double({ min: -3, max: 30, noNaN: true }),
        fc.constantFrom(...MODES),
        (n, m, t, mode) => {
          const times = new Float32Array(Array.from({ length: n }, (_, i) => i));
          const vals = counted(new Float32Array(Array.from({ length: m }, (_, i) => i)));
          const tms = counted(times);
          for (const width of [3, 4, 5]) {
            const out = new Float32Array([7, 7, 7, 7, 7]);
            if (width === 3) animation.sampleVec3(out, tms.proxy, vals.proxy, t, mode);
            else if (width === 4) animation.sampleQuat(out, tms.proxy, vals.proxy, t, mode);
            else animation.sampleScalars(out, tms.proxy, vals.proxy, 5, t, mode);
            const usable = Math.min(n, Math.floor(m / ((mode === "CUBICSPLINE" ? 3 : 1) * width)));
            if (usable === 0) expect(Array.from(out)).toEqual([7, 7, 7, 7, 7]);
            else expect(out.subarray(0, width).every(Number.isFinite)).toBe(true);
          }
        },
      ),
      { numRuns: 400, seed: 7 },
    );
  });
  it("no keyframes leave out as it was; width below 1 writes nothing; out shorter than width is not grown", () => {
    const out = [1, 2, 3];
    animation.sampleVec3(out, [], [], 0, "LINEAR");
    expect(out).toEqual([1, 2, 3]);
    animation.sampleScalars(out, [0, 1], [5, 6], 0, 0.5, "LINEAR");
    expect(out).toEqual([1, 2, 3]);
    const short = [0, 0];
    animation.sampleScalars(short, [0, 1], [1, 2, 3, 4, 5, 6], 3, 0.5, "LINEAR");
    expect(short).toEqual([2.5, 3.5]);
  });
  it("an unknown interpolation string is taken as LINEAR", () => {
    const { times, values } = channel(4, 3, "LINEAR");
    const t = inside(times);
    const want = animation.sampleVec3(new Float32Array(3), times, values, t, "LINEAR");
    expect(Array.from(animation.sampleVec3(new Float32Array(3), times, values, t, "linear" as Mode))).toEqual(
      Array.from(want),
    );
  });
});

describe("containers", () => {
  it("Float32Array, Float64Array and number[] for out, times and values: the float64 result, rounded once", () => {
    const makes = [
      (v: ArrayLike<number>) => new Float32Array(v),
      (v: ArrayLike<number>) => new Float64Array(v),
      (v: ArrayLike<number>) => Array.from(v),
    ];
    for (const [name, s] of Object.entries(SAMPLERS)) {
      for (const mode of MODES) {
        const { times, values } = channel(5, s.width, mode, s.rotation);
        const t = inside(times);
        const ref = s.call(new Float64Array(s.width), times, values, t, mode);
        for (const mo of makes) {
          for (const mi of makes) {
            const out = s.call(mo(new Array(s.width).fill(0)), mi(times), mi(values), t, mode);
            const want = out instanceof Float32Array ? new Float32Array(ref) : ref;
            expect(sameBits(Array.from(out), Array.from(want)), `${name} ${mode}`).toBe(true);
          }
        }
      }
    }
  });
});

const agreement: Record<string, number> = {};

/** Rewrites unit keyframes so that each is within 0.06 rad (rotation angle) of the one before. */
function closeRotations(values: Float32Array): void {
  for (let k = 4; k < values.length; k += 4) {
    const angle = 0.06 * rand();
    const axis = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
    const n = Math.hypot(...axis);
    const sin = Math.sin(angle / 2) / n;
    const r = [axis[0]! * sin, axis[1]! * sin, axis[2]! * sin, Math.cos(angle / 2)];
    const [ax, ay, az, aw] = Array.from(values.subarray(k - 4, k));
    const [bx, by, bz, bw] = r as [number, number, number, number];
    const q = [
      aw! * bx + ax! * bw + ay! * bz - az! * by,
      aw! * by - ax! * bz + ay! * bw + az! * bx,
      aw! * bz + ax! * by - ay! * bx + az! * bw,
      aw! * bw - ax! * bx - ay! * by - az! * bz,
    ];
    const len = Math.hypot(...q);
    values.set(
      q.map((x) => x / len),
      k,
    );
  }
}

describe("three.js 0.187's interpolants on the same data (float32 results)", () => {
  const cases = [
    ["STEP vec3 / DiscreteInterpolant", "STEP", 3, false, DiscreteInterpolant],
    ["LINEAR vec3 / LinearInterpolant", "LINEAR", 3, false, LinearInterpolant],
    ["LINEAR quat / QuaternionLinearInterpolant", "LINEAR", 4, true, QuaternionLinearInterpolant],
    [
      "LINEAR quat, keyframes < 0.06 rad apart / QuaternionLinearInterpolant",
      "LINEAR",
      4,
      true,
      QuaternionLinearInterpolant,
    ],
  ] as const;
  for (const [name, mode, width, rotation, Interp] of cases) {
    it(`${name}: agreement in ulp32`, () => {
      let worst = 0;
      for (let rep = 0; rep < 40; rep++) {
        const { times, values } = channel(12, width, mode, rotation);
        if (name.includes("apart")) closeRotations(values);
        const theirs = new Interp(times, values, width, new Float32Array(width));
        for (let j = 0; j < 50; j++) {
          const t = j % 10 === 0 ? times[j % 12]! : inside(times);
          const r = theirs.evaluate(t) as Float32Array;
          const ours = rotation
            ? animation.sampleQuat(new Float32Array(4), times, values, t, mode)
            : animation.sampleVec3(new Float32Array(3), times, values, t, mode);
          for (let i = 0; i < width; i++) {
            // vectors: ulp32 of the value; unit quaternions: units of 2^-24, ulp32 at their largest components
            const d = rotation ? Math.abs(ours[i]! - r[i]!) / 2 ** -24 : ulpDistance(ours[i]!, r[i]!, "f32");
            worst = Math.max(worst, d);
          }
        }
      }
      agreement[name] = worst;
      if (mode === "STEP" || !rotation) expect(worst).toBe(0);
      // three's slerpFlat lerps and normalizes where a·b > 0.9995 (θ < 0.063 rad): off the exact slerp there
      else expect(worst).toBeLessThanOrEqual(name.includes("apart") ? 64 : 4);
    });
  }
});

describe("development domain checks (src/development/domain/animation.ts)", () => {
  const vec = domainChecks["animation.sampleVec3"]!;
  const q = domainChecks["animation.sampleQuat"]!;
  const sc = domainChecks["animation.sampleScalars"]!;
  const out = new Float32Array(4);
  it("are keyed by the public names", () => {
    expect(Object.keys(domainChecks).sort()).toEqual([
      "animation.sampleQuat",
      "animation.sampleScalars",
      "animation.sampleVec3",
      "batch.packClip",
    ]);
  });
  it("batch.packClip: each channel as the samplers, plus its path and target", () => {
    const pack = domainChecks["batch.packClip"]!;
    const good = {
      target: 2,
      path: "rotation",
      times: [0, 1],
      values: [0, 0, 0, 1, 0, 0, 0, 1],
      interpolation: "LINEAR",
    };
    expect(pack([[good, { ...good, path: "scale", values: [1, 1, 1, 2, 2, 2] }]])).toBeUndefined();
    expect(pack([[good, { ...good, times: [0, 0] }]])).toBe(
      "channels[1]: times[1] = 0 is not after times[0] = 0: keyframe times must be strictly increasing",
    );
    expect(pack([[{ ...good, path: "weights" }]])).toBe(
      'channels[0].path = "weights" is not "translation", "rotation" or "scale"',
    );
    expect(pack([[{ ...good, target: -1 }]])).toBe("channels[0].target = -1 is not a node index (an integer ≥ 0)");
    expect(pack([[{ ...good, interpolation: "CUBIC" }]])).toMatch(/^channels\[0\]: interpolation "CUBIC" is not/);
  });

  it("accept what production samples meaningfully", () => {
    for (const mode of MODES) {
      for (const [check, width, args] of [
        [vec, 3, (tm: Float32Array, v: Float32Array) => [out, tm, v, 0.5, mode]],
        [q, 4, (tm: Float32Array, v: Float32Array) => [out, tm, v, 0.5, mode, { index: 0 }]],
        [sc, 2, (tm: Float32Array, v: Float32Array) => [out, tm, v, 2, 0.5, mode]],
      ] as const) {
        const { times, values } = channel(4, width, mode, width === 4);
        expect(check(args(times, values)), mode).toBeUndefined();
      }
    }
  });
  it("reject non-increasing times, length mismatches, NaN keyframes, unknown strings, bad widths, no keyframes", () => {
    const v3 = new Float32Array(9);
    expect(vec([out, [0, 0.5, 0.5], v3, 0, "LINEAR"])).toBe(
      "times[2] = 0.5 is not after times[1] = 0.5: keyframe times must be strictly increasing",
    );
    expect(vec([out, [0, 1, Number.NaN], v3, 0, "LINEAR"])).toMatch(/times\[2\] = NaN is not after/);
    expect(vec([out, [0, 1, 2], new Float32Array(8), 0, "LINEAR"])).toBe(
      "values has 8 numbers for 3 keyframes: LINEAR needs 3 per keyframe, 9 in all",
    );
    expect(q([out, [0, 1], new Float32Array(8), 0, "CUBICSPLINE"])).toBe(
      "values has 8 numbers for 2 keyframes: CUBICSPLINE needs 3 × 4 (in-tangent, value, out-tangent) per keyframe, 24 in all",
    );
    expect(vec([out, [0, 1, 2], [0, 0, 0, 0, Number.NaN, 0, 0, 0, 0], 0, "STEP"])).toBe(
      "values[4] (keyframe 1) is NaN",
    );
    expect(vec([out, [0, 1, 2], v3, 0, "linear"])).toMatch(
      /^interpolation "linear" is not "STEP", "LINEAR" or "CUBICSPLINE"/,
    );
    expect(vec([out, [], [], 0, "STEP"])).toBe("times is empty: a channel needs at least one keyframe");
    expect(sc([out, [0, 1], [1, 2], 0, 0.5, "LINEAR"])).toBe(
      "width = 0 is not a positive integer (the number of scalars per keyframe)",
    );
    expect(sc([out, [0, 1], [1, 2], 1.5, 0.5, "LINEAR"])).toMatch(/^width = 1.5 is not/);
    expect(sc([out, [0, 1], [1, 2, 3], 1, 0.5, "LINEAR"])).toMatch(/^values has 3 numbers for 2 keyframes/);
    expect(vec([out, [Number.NaN], [1, 2, 3], 0, "LINEAR"])).toBe("times[0] is NaN");
  });
});

describe("tables (docs/animation.md)", () => {
  it("prints the measured accuracy and the agreement with three.js", () => {
    console.log(
      [
        "| sampler | float32, ulp32 of the value | float64, ulp64 of the terms |",
        ...Object.entries(accuracy).map(
          ([k, v]) => `| ${k} | ${v.f32.toFixed(3)} | ${Number.isNaN(v.f64) ? "—" : v.f64.toFixed(3)} |`,
        ),
        "",
        "| glmx vs three.js (float32) | max difference (ulp32; quaternions in units of 2^-24) |",
        ...Object.entries(agreement).map(([k, v]) => `| ${k} | ${v} |`),
      ].join("\n"),
    );
    expect(Object.keys(accuracy).length + Object.keys(agreement).length).toBe(7);
  });
});
