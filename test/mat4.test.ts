import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import fc from "fast-check";
import * as gl from "gl-matrix";
import { describe, expect, it } from "vitest";
import * as glMatrix from "../src/common.js";
import * as frustumExtensions from "../src/extensions/frustum.js";
import * as mat4Extensions from "../src/extensions/mat4.js";
import * as webgpuExtensions from "../src/extensions/webgpu.js";
import * as mat4 from "../src/mat4.js";
import { show } from "./harness/bits.js";
import { arbitraryFor, MODES, unitQuat } from "./harness/kinds.js";
import { describeNamespace, type Signatures } from "./harness/oracle.js";
import { writeSummaryAfterAll } from "./harness/summary.js";

type Numbers = ArrayLike<number>;

/** Scales as getRotation computes them: column lengths, stored in an ARRAY_TYPE(3) scratch. */
function scratchScales(m: Numbers, into: { [i: number]: number }): [number, number, number] {
  for (let c = 0; c < 3; c++) {
    const x = m[4 * c] as number;
    const y = m[4 * c + 1] as number;
    const z = m[4 * c + 2] as number;
    into[c] = Math.sqrt(x * x + y * y + z * z);
  }
  return [into[0] as number, into[1] as number, into[2] as number];
}

/** True where the three inverse scales differ: only there does PR #501 change the result. */
function nonUniform([s1, s2, s3]: [number, number, number]): boolean {
  return !(Object.is(1 / s1, 1 / s2) && Object.is(1 / s2, 1 / s3));
}

/** frustum at far = +Infinity with a finite near: 3.4.4 gives NaN, glmx the limit. */
const infiniteFar = (args: unknown[]): boolean =>
  args[6] === Number.POSITIVE_INFINITY && Number.isFinite(args[5] as number);

const box = ["out:mat4", "number", "number", "number", "number", "number", "positive"] as const;
const sixteen = new Array(16).fill("number") as "number"[];

const signatures: Signatures = {
  add: { args: ["out:mat4", "mat4", "mat4"] },
  adjoint: { args: ["out:mat4", "mat4"] },
  clone: { args: ["mat4"] },
  copy: { args: ["out:mat4", "mat4"] },
  create: { args: [] },
  decompose: {
    args: ["out:quat", "out:vec3", "out:vec3", "mat4"],
    // out_s is a fresh container of the case's type: the scales are read back from it.
    deviatesOn: (args) => nonUniform(scratchScales(args[3] as Numbers, args[2] as number[])),
  },
  determinant: { args: ["mat4"] },
  equals: { args: ["mat4", "mat4"] },
  exactEquals: { args: ["mat4", "mat4"] },
  frob: { args: ["mat4"] },
  fromQuat: { args: ["out:mat4", "quat"] },
  fromQuat2: { args: ["out:mat4", "quat2"] },
  fromRotation: { args: ["out:mat4", "angle", "vec3"] },
  fromRotationTranslation: { args: ["out:mat4", "quat", "vec3"] },
  fromRotationTranslationScale: { args: ["out:mat4", "quat", "vec3", "vec3"] },
  fromRotationTranslationScaleOrigin: { args: ["out:mat4", "quat", "vec3", "vec3", "vec3"] },
  fromScaling: { args: ["out:mat4", "vec3"] },
  fromTranslation: { args: ["out:mat4", "vec3"] },
  fromValues: { args: sixteen },
  fromXRotation: { args: ["out:mat4", "angle"] },
  fromYRotation: { args: ["out:mat4", "angle"] },
  fromZRotation: { args: ["out:mat4", "angle"] },
  frustum: {
    args: ["out:mat4", "number", "number", "number", "number", "positive", "positive"],
    deviatesOn: infiniteFar,
  },
  getRotation: {
    args: ["out:quat", "mat4"],
    deviatesOn: (args) => nonUniform(scratchScales(args[1] as Numbers, new gl.glMatrix.ARRAY_TYPE(3))),
  },
  getScaling: { args: ["out:vec3", "mat4"] },
  getTranslation: { args: ["out:vec3", "mat4"] },
  identity: { args: ["out:mat4"] },
  invert: { args: ["out:mat4", "mat4"] },
  lookAt: { args: ["out:mat4", "vec3", "vec3", "vec3"] },
  mul: { args: ["out:mat4", "mat4", "mat4"] },
  multiply: { args: ["out:mat4", "mat4", "mat4"] },
  multiplyScalar: { args: ["out:mat4", "mat4", "number"] },
  multiplyScalarAndAdd: { args: ["out:mat4", "mat4", "mat4", "number"] },
  ortho: { args: box },
  orthoNO: { args: box },
  orthoZO: { args: box },
  perspective: { args: ["out:mat4", "angle", "positive", "positive", "positive"] },
  perspectiveNO: { args: ["out:mat4", "angle", "positive", "positive", "positive"] },
  perspectiveZO: { args: ["out:mat4", "angle", "positive", "positive", "positive"] },
  rotate: { args: ["out:mat4", "mat4", "angle", "vec3"] },
  rotateX: { args: ["out:mat4", "mat4", "angle"] },
  rotateY: { args: ["out:mat4", "mat4", "angle"] },
  rotateZ: { args: ["out:mat4", "mat4", "angle"] },
  scale: { args: ["out:mat4", "mat4", "vec3"] },
  set: { args: ["out:mat4", ...sixteen] },
  str: { args: ["mat4"] },
  sub: { args: ["out:mat4", "mat4", "mat4"] },
  subtract: { args: ["out:mat4", "mat4", "mat4"] },
  targetTo: { args: ["out:mat4", "vec3", "vec3", "vec3"] },
  translate: { args: ["out:mat4", "mat4", "vec3"] },
  transpose: { args: ["out:mat4", "mat4"] },
};

writeSummaryAfterAll("mat4");
describeNamespace(
  "mat4",
  mat4,
  gl.mat4,
  signatures,
  ["perspectiveFromFieldOfView"],
  [...Object.keys(mat4Extensions), ...Object.keys(webgpuExtensions), ...Object.keys(frustumExtensions)],
);

const CONTAINERS = [
  ["Float32Array", (n: number) => new Float32Array(n)],
  ["Float64Array", (n: number) => new Float64Array(n)],
  ["Array", (n: number) => new Array<number>(n).fill(0)],
] as const;

/** Every entry the same value, bit for bit (−0 is not 0; any NaN is NaN). */
function expectSameBits(ours: Numbers, theirs: Numbers, label = ""): void {
  expect(ours.length, label).toBe(theirs.length);
  for (let i = 0; i < theirs.length; i++) {
    if (!Object.is(ours[i], theirs[i])) {
      throw new Error(`${label}[${i}]: glmx ${show(ours[i])} vs gl-matrix ${show(theirs[i])}`);
    }
  }
}

/**
 * Quaternion → scaled matrix → quaternion: float32 rounding of the stored scales and of
 * the result (measured worst: 0.77 · 2⁻²³ over 200 000 random rotations and scales).
 */
const QUAT_ROUND_TRIP = 4 * 2 ** -23;

/** `got` is the rotation `q` (as `q` or `−q`: the same rotation) within QUAT_ROUND_TRIP. */
function expectSameRotation(got: Numbers, q: Numbers, label: string): void {
  let dot = 0;
  for (let i = 0; i < 4; i++) dot += (got[i] as number) * (q[i] as number);
  const sign = dot < 0 ? -1 : 1;
  for (let i = 0; i < 4; i++) {
    const err = Math.abs((got[i] as number) * sign - (q[i] as number));
    if (!(err <= QUAT_ROUND_TRIP)) {
      throw new Error(`${label}[${i}] off by ${err} (allowed ${QUAT_ROUND_TRIP}): ${show(got)} vs ${show(q)}`);
    }
  }
}

describe("mat4.perspectiveFromFieldOfView (custom: its fov argument is an object)", () => {
  const degrees = fc.oneof(
    { weight: 4, arbitrary: fc.double({ min: -89, max: 89, noNaN: true }) },
    {
      weight: 1,
      arbitrary: fc.constantFrom(0, -0, 45, -45, 90, -90, 180, 1e-30, Number.NaN, Number.POSITIVE_INFINITY),
    },
  );
  const distance = fc.oneof(
    { weight: 4, arbitrary: fc.double({ min: 0.001, max: 1e4, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(0, -0, 1, Number.NaN, Number.POSITIVE_INFINITY, -1) },
  );
  const fieldOfView = fc.record({
    upDegrees: degrees,
    downDegrees: degrees,
    leftDegrees: degrees,
    rightDegrees: degrees,
  });

  it("matches gl-matrix bit for bit over random and edge fields of view, in every container", () => {
    fc.assert(
      fc.property(
        fieldOfView,
        distance,
        distance,
        fc.array(fc.double(), { minLength: 16, maxLength: 16 }),
        (fov, near, far, junk) => {
          for (const [name, make] of CONTAINERS) {
            const ours = make(16);
            const theirs = make(16);
            for (let i = 0; i < 16; i++) {
              ours[i] = junk[i] as number;
              theirs[i] = junk[i] as number;
            }
            const before = { ...fov };
            expect(mat4.perspectiveFromFieldOfView(ours, fov, near, far)).toBe(ours);
            gl.mat4.perspectiveFromFieldOfView(theirs as gl.mat4, fov, near, far);
            expectSameBits(ours, theirs, `${name} ${JSON.stringify(fov)} near=${near} far=${far}`);
            expect(fov).toEqual(before);
          }
        },
      ),
      { numRuns: 500 },
    );
  });

  it("gives the symmetric WebVR projection for 45° on every side", () => {
    const out = mat4.perspectiveFromFieldOfView(
      new Float64Array(16),
      {
        upDegrees: 45,
        downDegrees: 45,
        leftDegrees: 45,
        rightDegrees: 45,
      },
      1,
      3,
    );
    expect(out[0]).toBeCloseTo(1, 12);
    expect(out[5]).toBeCloseTo(1, 12);
    expect(out[10]).toBe(-1.5);
    expect(out[14]).toBe(-1.5);
    expect(out[11]).toBe(-1);
  });
});

describe("mat4.perspective*: far = null, undefined, omitted or Infinity is the infinite projection, as gl-matrix", () => {
  type Projection = (
    out: Float32Array | Float64Array | number[],
    fovy: number,
    aspect: number,
    near: number,
    far?: number | null,
  ) => unknown;
  const fns: ReadonlyArray<readonly [string, Projection, Projection, number]> = [
    ["perspective", mat4.perspective, gl.mat4.perspective as Projection, -0.2],
    ["perspectiveNO", mat4.perspectiveNO, gl.mat4.perspectiveNO as Projection, -0.2],
    ["perspectiveZO", mat4.perspectiveZO, gl.mat4.perspectiveZO as Projection, -0.1],
  ];
  for (const [fn, ourFn, theirFn, infiniteZ] of fns) {
    it(fn, () => {
      for (const [name, make] of CONTAINERS) {
        for (const far of [undefined, null, Number.POSITIVE_INFINITY, "omitted"] as const) {
          const ours = make(16);
          const theirs = make(16);
          if (far === "omitted") {
            ourFn(ours, Math.PI / 3, 1.5, 0.1);
            theirFn(theirs, Math.PI / 3, 1.5, 0.1);
          } else {
            ourFn(ours, Math.PI / 3, 1.5, 0.1, far);
            theirFn(theirs, Math.PI / 3, 1.5, 0.1, far);
          }
          expectSameBits(ours, theirs, `${fn} ${name} far=${String(far)}`);
          expect(ours[10]).toBe(-1);
          expect(ours[14]).toBeCloseTo(infiniteZ, 7);
        }
      }
    });
  }
});

describe("mat4.lookAt and targetTo with eye = center", () => {
  it("lookAt returns the identity, like gl-matrix, also for eye within EPSILON of center", () => {
    for (const [name, make] of CONTAINERS) {
      for (const [eye, center] of [
        [
          [1, 2, 3],
          [1, 2, 3],
        ],
        [
          [1, 2, 3],
          [1 + 5e-7, 2 - 5e-7, 3],
        ],
        [
          [0, 0, 0],
          [0, 0, 0],
        ],
      ] as const) {
        const ours = make(16).fill(7);
        const theirs = make(16).fill(7);
        expect(mat4.lookAt(ours, eye, center, [0, 1, 0])).toBe(ours);
        gl.mat4.lookAt(theirs as gl.mat4, eye, center, [0, 1, 0]);
        expectSameBits(ours, theirs, name);
        expectSameBits(ours, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], name);
      }
    }
  });

  it("targetTo has no such fallback: a zero z axis, bit for bit as gl-matrix", () => {
    const ours = mat4.targetTo(new Float32Array(16), [1, 2, 3], [1, 2, 3], [0, 1, 0]);
    const theirs = gl.mat4.targetTo(new Float32Array(16), [1, 2, 3], [1, 2, 3], [0, 1, 0]);
    expectSameBits(ours, theirs);
    expect(Array.from(ours.subarray(8, 11))).toEqual([0, 0, 0]);
  });
});

describe("mat4: scratch vectors follow glMatrix.ARRAY_TYPE, as gl-matrix's", () => {
  for (const type of [Float64Array, Array, Float32Array] as const) {
    it(`fromQuat2, getRotation, create, clone and fromValues with ARRAY_TYPE = ${type.name}`, () => {
      try {
        glMatrix.setMatrixArrayType(type);
        gl.glMatrix.setMatrixArrayType(type as Float32ArrayConstructor);
        let compared = 0;
        fc.assert(
          fc.property(
            fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 8, maxLength: 8 }),
            unitQuat,
            fc.double({ min: 0.5, max: 3, noNaN: true }),
            (dq, q, s) => {
              const m = gl.mat4.fromRotationTranslationScale(new Float64Array(16), q, [1, 2, 3], [s, s, s]);
              // Only where the stored scales are equal is getRotation unaffected by the PR #501 fix.
              const uniform = !nonUniform(scratchScales(m, new type(3)));
              if (uniform) compared++;
              for (const [name, make] of CONTAINERS) {
                expectSameBits(
                  mat4.fromQuat2(make(16), dq),
                  gl.mat4.fromQuat2(make(16) as gl.mat4, dq),
                  `fromQuat2 ${name}`,
                );
                if (uniform)
                  expectSameBits(
                    mat4.getRotation(make(4), m),
                    gl.mat4.getRotation(make(4) as gl.quat, m),
                    `getRotation ${name}`,
                  );
              }
              const ours = [
                mat4.create(),
                mat4.clone(m),
                mat4.fromValues(...(Array.from(m) as Parameters<typeof mat4.fromValues>)),
              ];
              const theirs = [
                gl.mat4.create(),
                gl.mat4.clone(m),
                gl.mat4.fromValues(...(Array.from(m) as Parameters<typeof gl.mat4.fromValues>)),
              ];
              ours.forEach((o, i) => {
                expect(o.constructor).toBe(type);
                expectSameBits(o, theirs[i] as Numbers, `new ${i}`);
              });
            },
          ),
          { numRuns: 200 },
        );
        expect(compared).toBeGreaterThan(20);
      } finally {
        glMatrix.setMatrixArrayType(Float32Array);
        gl.glMatrix.setMatrixArrayType(Float32Array);
      }
    });
  }
});

describe("mat4 deviation: getRotation and decompose divide each column by its own scale (upstream PR #501)", () => {
  const q = [0, 0, Math.SQRT1_2, Math.SQRT1_2]; // 90° about z
  const m = gl.mat4.fromRotationTranslationScale(gl.mat4.create(), q, [1, 2, 3], [2, 3, 4]);

  it("90° about z with scale (2, 3, 4): glmx recovers the unit quaternion, gl-matrix 3.4.4 does not", () => {
    const theirs = gl.mat4.getRotation(gl.quat.create(), m);
    // gl-matrix 3.4.4: [0, 0, 0.766032338142395, 0.7071067690849304], length 1.0425
    expect(Array.from(theirs)).toEqual([0, 0, Math.fround(0.766032338142395), Math.fround(Math.SQRT1_2)]);
    expect(Math.hypot(...theirs)).toBeGreaterThan(1.04);

    const ours = mat4.getRotation(new Float32Array(4), m);
    ours.forEach((x, i) => {
      expect(Math.abs(x - (q[i] as number))).toBeLessThanOrEqual(QUAT_ROUND_TRIP);
    });
    expect(Math.abs(Math.hypot(...ours) - 1)).toBeLessThanOrEqual(QUAT_ROUND_TRIP);

    const r = new Float32Array(4);
    const t = new Float32Array(3);
    const s = new Float32Array(3);
    expect(mat4.decompose(r, t, s, m)).toBe(r);
    expectSameBits(r, ours, "decompose rotation");
    expect(Array.from(t)).toEqual([1, 2, 3]);
    expect(Array.from(s)).toEqual([2, 3, 4]);
    const theirR = gl.quat.create();
    gl.mat4.decompose(theirR, gl.vec3.create(), gl.vec3.create(), m);
    expectSameBits(theirR, theirs, "gl-matrix decompose rotation");
  });

  it("round-trips any unit quaternion through any positive scale, up to sign and rounding", () => {
    const scale = fc.array(fc.double({ min: 0.1, max: 10, noNaN: true }), { minLength: 3, maxLength: 3 });
    fc.assert(
      fc.property(unitQuat, scale, (q0, s0) => {
        const built = mat4.fromRotationTranslationScale(new Float64Array(16), q0, [4, 5, 6], s0);
        for (const [name, make] of CONTAINERS) {
          expectSameRotation(mat4.getRotation(make(4), built), q0, `getRotation ${name}`);
          const r = make(4);
          mat4.decompose(r, make(3), make(3), built);
          expectSameRotation(r, q0, `decompose ${name}`);
        }
      }),
      { numRuns: 300 },
    );
  });

  it("equals gl-matrix 3.4.4's own code with PR #501's six-line change, bit for bit, on every input", () => {
    // The reference: 3.4.4's getRotation and decompose, text-patched exactly as PR #501 does.
    const file = createRequire(import.meta.url).resolve("gl-matrix/esm/mat4.js");
    const source = readFileSync(file, "utf8");
    const extract = (name: string): string => {
      const start = source.indexOf(`export function ${name}(`);
      return source.slice(start, source.indexOf("\n}\n", start) + 3).replace("export ", "");
    };
    let patched = `${extract("getRotation")}\n${extract("decompose")}`;
    for (const [from, to] of [
      ["mat[1] * is2", "mat[1] * is1"],
      ["mat[2] * is3", "mat[2] * is1"],
      ["mat[4] * is1", "mat[4] * is2"],
      ["mat[6] * is3", "mat[6] * is2"],
      ["mat[8] * is1", "mat[8] * is3"],
      ["mat[9] * is2", "mat[9] * is3"],
      ["m12 * is2", "m12 * is1"],
      ["m13 * is3", "m13 * is1"],
      ["m21 * is1", "m21 * is2"],
      ["m23 * is3", "m23 * is2"],
      ["m31 * is1", "m31 * is3"],
      ["m32 * is2", "m32 * is3"],
    ] as const) {
      expect(patched.split(from).length, from).toBe(2);
      patched = patched.replace(from, to);
    }
    type Fixed = [(out: Numbers, m: Numbers) => unknown, (r: Numbers, t: Numbers, s: Numbers, m: Numbers) => unknown];
    // Test-only evaluation of upstream's own (patched) text; src/ never generates code.
    const [getRotation, decompose] = new Function(
      "glMatrix",
      "getScaling",
      `${patched}\nreturn [getRotation, decompose];`,
    )(gl.glMatrix, gl.mat4.getScaling) as Fixed;
    for (const mode of MODES) {
      fc.assert(
        fc.property(arbitraryFor("mat4", mode), (m) => {
          for (const [name, make] of CONTAINERS) {
            const src = make(16);
            for (let i = 0; i < 16; i++) src[i] = (m as number[])[i] as number;
            const theirs = make(4);
            getRotation(theirs, src);
            expectSameBits(mat4.getRotation(make(4), src), theirs, `${mode} ${name} getRotation`);
            const ours = [make(4), make(3), make(3)] as const;
            const ref = [make(4), make(3), make(3)] as const;
            mat4.decompose(...ours, src);
            decompose(...ref, src);
            for (let i = 0; i < 3; i++) expectSameBits(ours[i], ref[i], `${mode} ${name} decompose ${i}`);
          }
        }),
        { numRuns: 1000 },
      );
    }
  });

  it("with uniform scale (equal stored column lengths) the results are gl-matrix 3.4.4's bits", () => {
    let compared = 0;
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 0.01, max: 100, noNaN: true }), (q0, k) => {
        const built = gl.mat4.fromRotationTranslationScale(new Float64Array(16), q0, [1, -2, 3], [k, k, k]);
        if (!nonUniform(scratchScales(built, new gl.glMatrix.ARRAY_TYPE(3)))) {
          for (const [name, make] of CONTAINERS) {
            expectSameBits(mat4.getRotation(make(4), built), gl.mat4.getRotation(make(4) as gl.quat, built), name);
          }
        }
        for (const [name, make] of CONTAINERS) {
          // decompose inverts the scales as stored in out_s, i.e. in the container's precision
          if (nonUniform(scratchScales(built, make(3)))) continue;
          compared++;
          const ours = [make(4), make(3), make(3)] as const;
          const theirs = [make(4), make(3), make(3)] as const;
          mat4.decompose(...ours, built);
          gl.mat4.decompose(theirs[0] as gl.quat, theirs[1] as gl.vec3, theirs[2] as gl.vec3, built);
          for (let i = 0; i < 3; i++) expectSameBits(ours[i], theirs[i], `${name} decompose ${i}`);
        }
      }),
      { numRuns: 300 },
    );
    expect(compared).toBeGreaterThan(300);
  });

  it("exactly uniform scales (k times a signed permutation) give gl-matrix 3.4.4's bits in every container", () => {
    const k = 0.7;
    // k times a 90° turn about z: every column has length exactly k
    const m = [0, k, 0, 0, -k, 0, 0, 0, 0, 0, k, 0, 5, 6, 7, 1];
    for (const [name, make] of CONTAINERS) {
      const src = make(16);
      for (let i = 0; i < 16; i++) src[i] = m[i] as number;
      expectSameBits(mat4.getRotation(make(4), src), gl.mat4.getRotation(make(4) as gl.quat, src), name);
      const r = make(4);
      const theirR = make(4);
      mat4.decompose(r, make(3), make(3), src);
      gl.mat4.decompose(theirR as gl.quat, make(3) as gl.vec3, make(3) as gl.vec3, src);
      expectSameBits(r, theirR, name);
    }
  });
});

describe("mat4 deviation: frustum with far = Infinity gives the finite limit; ortho keeps 3.4.4's NaN", () => {
  it("frustum: out[10] NaN → −1 and out[14] NaN → −2·near; the other entries unchanged", () => {
    for (const [name, make] of CONTAINERS) {
      const theirs = gl.mat4.frustum(make(16) as gl.mat4, -1, 1, -0.5, 0.5, 0.1, Number.POSITIVE_INFINITY);
      expect(theirs[10], name).toBeNaN();
      expect(theirs[14], name).toBeNaN();
      const ours = mat4.frustum(make(16), -1, 1, -0.5, 0.5, 0.1, Number.POSITIVE_INFINITY);
      expect(ours[10]).toBe(-1);
      expect(ours[14]).toBe(name === "Float32Array" ? Math.fround(-0.2) : -0.2);
      for (let i = 0; i < 16; i++)
        if (i !== 10 && i !== 14) expect(Object.is(ours[i], theirs[i]), `${name}[${i}]`).toBe(true);
      // the limit: a huge finite far gives the same entries through gl-matrix's own formula
      const far = gl.mat4.frustum(make(16) as gl.mat4, -1, 1, -0.5, 0.5, 0.1, 1e300);
      expectSameBits(ours, far, `${name} far=1e300`);
    }
  });

  it("frustum's infinite form equals perspective's for the same symmetric frustum", () => {
    const near = 0.25;
    const top = near * Math.tan(Math.PI / 6);
    const f = mat4.frustum(new Float64Array(16), -1.5 * top, 1.5 * top, -top, top, near, Number.POSITIVE_INFINITY);
    const p = mat4.perspective(new Float64Array(16), Math.PI / 3, 1.5, near, Number.POSITIVE_INFINITY);
    expect(f[10]).toBe(p[10]);
    expect(f[14]).toBe(p[14]);
    for (let i = 0; i < 16; i++) expect(f[i]).toBeCloseTo(p[i] as number, 12);
  });

  it("orthoNO / ortho at far = Infinity: 3.4.4's bits, out[14] NaN (its limit would put every depth at the near plane)", () => {
    for (const [ourFn, theirFn] of [
      [mat4.ortho, gl.mat4.ortho],
      [mat4.orthoNO, gl.mat4.orthoNO],
    ] as const) {
      for (const [name, make] of CONTAINERS) {
        for (const near of [0.1, 0, -2]) {
          const theirs = theirFn(make(16) as gl.mat4, -1, 1, -1, 1, near, Number.POSITIVE_INFINITY);
          expect(theirs[14]).toBeNaN();
          expectSameBits(ourFn(make(16), -1, 1, -1, 1, near, Number.POSITIVE_INFINITY), theirs, name);
        }
      }
    }
  });

  it("orthoZO at far = Infinity: 3.4.4's finite entries, unchanged", () => {
    for (const [name, make] of CONTAINERS) {
      for (const near of [0.1, 0, -2]) {
        const theirs = gl.mat4.orthoZO(make(16) as gl.mat4, -1, 1, -1, 1, near, Number.POSITIVE_INFINITY);
        expect(Array.from(theirs).some(Number.isNaN), name).toBe(false);
        expectSameBits(mat4.orthoZO(make(16), -1, 1, -1, 1, near, Number.POSITIVE_INFINITY), theirs, name);
      }
    }
  });

  it("a non-finite near keeps gl-matrix's NaN (there is no limit to give)", () => {
    for (const near of [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY]) {
      const args = [-1, 1, -1, 1, near, Number.POSITIVE_INFINITY] as const;
      expectSameBits(mat4.frustum(new Float64Array(16), ...args), gl.mat4.frustum(new Float64Array(16), ...args));
      expectSameBits(mat4.orthoNO(new Float64Array(16), ...args), gl.mat4.orthoNO(new Float64Array(16), ...args));
    }
  });
});
