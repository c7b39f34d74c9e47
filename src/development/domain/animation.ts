/**
 * Domain checks of `glmx/animation` (and of `batch.packClip`, which takes the same channels) for the development build (the convention of issue 19:
 * keyed by public name, each returns a message or undefined). They reject only what production
 * samples meaninglessly: no keyframes, times that do not strictly increase (the interval search
 * assumes order), a `values` whose length does not match the times (production silently uses
 * the keyframes that fit), NaN keyframes, an unknown interpolation string (production takes
 * LINEAR), and a `width` that is not a positive integer; for packClip, a target that production
 * leaves out (below 0, NaN) or that its Int32Array header cannot hold (2³¹ and above: 1e300 would
 * animate node 0). A target production reads as a node all the same, a fraction (node 1 for 1.5:
 * it rounds down, on both backends) or a numeric string, warns.
 * @internal
 * @module development/domain/animation
 */

type Warn = (problem: string) => void;

const INTERPOLATIONS = ["STEP", "LINEAR", "CUBICSPLINE"];

/** The message for a channel's times, values and interpolation; undefined when they are fine. */
function channel(times: unknown, values: unknown, width: number, interpolation: unknown): string | undefined {
  if (typeof interpolation !== "string" || !INTERPOLATIONS.includes(interpolation)) {
    return `interpolation ${JSON.stringify(interpolation)} is not "STEP", "LINEAR" or "CUBICSPLINE" (glTF's strings, in capitals)`;
  }
  const ts = times as ArrayLike<number>;
  const vs = values as ArrayLike<number>;
  if (ts.length === 0) return "times is empty: a channel needs at least one keyframe";
  for (let i = 1; i < ts.length; i++) {
    const a = ts[i - 1] as number;
    const b = ts[i] as number;
    if (!(b > a))
      return `times[${i}] = ${b} is not after times[${i - 1}] = ${a}: keyframe times must be strictly increasing`;
  }
  if (Number.isNaN(ts[0])) return "times[0] is NaN";
  const per = interpolation === "CUBICSPLINE" ? 3 * width : width;
  const layout = interpolation === "CUBICSPLINE" ? `3 × ${width} (in-tangent, value, out-tangent)` : `${width}`;
  if (vs.length !== ts.length * per) {
    return `values has ${vs.length} numbers for ${ts.length} keyframes: ${interpolation} needs ${layout} per keyframe, ${ts.length * per} in all`;
  }
  for (let i = 0; i < vs.length; i++) {
    if (Number.isNaN(vs[i])) return `values[${i}] (keyframe ${Math.floor(i / per)}) is NaN`;
  }
  return undefined;
}

/** The largest node index a packed clip's header (an Int32Array) holds. */
const MAX_TARGET = 2 ** 31 - 1;

/**
 * A channel's target as packClip reads it: `target >= 0` keeps the channel, `Math.floor(target)`
 * is its node, stored in the header's Int32Array (both convert a string as a number).
 */
function targetProblem(i: number, target: unknown, warn: Warn): string | undefined {
  let v: number;
  try {
    v = typeof target === "symbol" ? Number.NaN : Number(target);
  } catch {
    v = Number.NaN; // an object whose valueOf throws
  }
  if (!(v >= 0)) return `channels[${i}].target = ${String(target)} is not a node index (an integer ≥ 0)`;
  const node = Math.floor(v);
  if (node > MAX_TARGET) {
    return `channels[${i}].target = ${String(target)} is past the largest node index, 2³¹ − 1: the packed clip's Int32Array header holds it as ${node | 0}`;
  }
  if (typeof target !== "number") {
    const shown = typeof target === "string" ? `the string ${JSON.stringify(target)}` : String(target);
    warn(`channels[${i}].target is ${shown}, not a number (production converts it: node ${node})`);
  } else if (node !== v) {
    warn(`channels[${i}].target = ${v} is not an integer: production animates node ${node} (it rounds down)`);
  }
  return undefined;
}

export const domainChecks: Readonly<Record<string, (args: readonly unknown[], warn?: Warn) => string | undefined>> = {
  "animation.sampleVec3": (args) => channel(args[1], args[2], 3, args[4]),
  "animation.sampleQuat": (args) => channel(args[1], args[2], 4, args[4]),
  "batch.packClip": (args, warn = () => undefined) => {
    const channels = args[0] as ArrayLike<{
      target?: unknown;
      path?: unknown;
      times?: unknown;
      values?: unknown;
      interpolation?: unknown;
    }>;
    for (let i = 0; i < channels.length; i++) {
      const c = channels[i]!;
      const width = c.path === "rotation" ? 4 : c.path === "translation" || c.path === "scale" ? 3 : 0;
      if (width === 0)
        return `channels[${i}].path = ${JSON.stringify(c.path)} is not "translation", "rotation" or "scale"`;
      const target = targetProblem(i, c.target, warn);
      if (target !== undefined) return target;
      const message = channel(c.times, c.values, width, c.interpolation);
      if (message !== undefined) return `channels[${i}]: ${message}`;
    }
    return undefined;
  },
  "animation.sampleScalars": (args) => {
    const width = args[3];
    if (typeof width !== "number" || !Number.isInteger(width) || width < 1) {
      return `width = ${String(width)} is not a positive integer (the number of scalars per keyframe)`;
    }
    return channel(args[1], args[2], width, args[5]);
  },
};

/**
 * What sampleScalars writes of its out: `min(width, out.length)` values from 0 (none for a width
 * below 1), so that a NaN past them is no result of the call.
 */
export const readExtents: Readonly<Record<string, (args: readonly unknown[]) => ReadonlyArray<number[] | undefined>>> =
  {
    "animation.sampleScalars": (args) => {
      const width = Math.floor(args[3] as number);
      const n = width >= 1 ? Math.min(width, (args[0] as ArrayLike<unknown>).length) : 0;
      return [n > 0 ? [0, n, n, 1] : []];
    },
  };
