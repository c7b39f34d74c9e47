/**
 * The oracle: the same generated inputs go through glmx and through gl-matrix
 * 3.4.4, in each container type and with `out` aliasing each same-sized input,
 * and the results are compared bit for bit (or within a documented ulp bound).
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { precisionOf, show } from "./bits.js";
import { ARRAY_SIZES, argumentsFor, arrayKindOf, isOut, type Kind, MODES, type Mode, type Value } from "./kinds.js";
import { record } from "./summary.js";
import { ulpDistance } from "./ulp.js";

// biome-ignore lint/suspicious/noExplicitAny: library functions are called generically
export type AnyFunction = (...args: any[]) => unknown;
export type Namespace = Record<string, unknown>;

/** How one export is tested against gl-matrix. */
export interface Signature {
  /** The kind of each parameter, in order. */
  args: readonly Kind[];
  /**
   * Largest allowed distance in ulps, where glmx uses a different, faster or more
   * accurate formula (docs/compat.md lists each); 0, bit-identical, by default.
   */
  ulps?: number;
  /**
   * Inputs where glmx deliberately differs from gl-matrix 3.4.4 (a fixed upstream
   * bug, or a NaN where a finite answer exists). Those cases are not compared
   * here; a dedicated test in the namespace's suite checks them. Called with the
   * materialized arguments before the call.
   */
  deviatesOn?: (args: unknown[]) => boolean;
}

export type Signatures = Record<string, Signature>;

export type Container = "Float32Array" | "Float64Array" | "Array";
export const CONTAINERS: readonly Container[] = ["Float32Array", "Float64Array", "Array"];

/** The arguments of one case, arrays made as `container`s. */
export function materialize(values: readonly Value[], kinds: readonly Kind[], container: Container): unknown[] {
  return values.map((v, i) => {
    if (arrayKindOf(kinds[i] as Kind) === undefined) return v;
    const arr = v as number[];
    if (container === "Float32Array") return new Float32Array(arr);
    if (container === "Float64Array") return new Float64Array(arr);
    return arr.slice();
  });
}

/** Each (out index, input index) pair where the two have the same length. */
export function aliasPairs(kinds: readonly Kind[]): Array<[number, number]> {
  const pairs: Array<[number, number]> = [];
  kinds.forEach((o, oi) => {
    if (!isOut(o)) return;
    const n = ARRAY_SIZES[arrayKindOf(o) as keyof typeof ARRAY_SIZES];
    kinds.forEach((k, ki) => {
      const ak = arrayKindOf(k);
      if (ki !== oi && !isOut(k) && ak !== undefined && ARRAY_SIZES[ak] === n) pairs.push([oi, ki]);
    });
  });
  return pairs;
}

interface Outcome {
  returned?: unknown;
  threw?: string;
}

function call(fn: AnyFunction, args: unknown[]): Outcome {
  try {
    return { returned: fn(...args) };
  } catch (e) {
    return { threw: String(e) };
  }
}

function arrayLike(x: unknown): x is ArrayLike<number> {
  return x instanceof Float32Array || x instanceof Float64Array || Array.isArray(x);
}

function compareNumbers(label: string, ours: number, theirs: number, precision: "f32" | "f64", ulps: number): number {
  const d = ulpDistance(ours, theirs, precision);
  if (d > ulps) {
    throw new Error(
      `${label}: glmx ${show(ours)} vs gl-matrix ${show(theirs)} (${d} ulp ${precision}, allowed ${ulps})`,
    );
  }
  return d;
}

function compareArrays(label: string, ours: unknown, theirs: ArrayLike<number>, ulps: number): number {
  if (!arrayLike(ours)) throw new Error(`${label}: glmx gave ${show(ours)}, gl-matrix an array ${show(theirs)}`);
  if (ours.constructor !== theirs.constructor || ours.length !== theirs.length) {
    throw new Error(`${label}: glmx ${show(ours)} vs gl-matrix ${show(theirs)} (container or length)`);
  }
  let worst = 0;
  const precision = precisionOf(theirs);
  for (let i = 0; i < theirs.length; i++) {
    const d = compareNumbers(`${label}[${i}]`, ours[i] as number, theirs[i] as number, precision, ulps);
    worst = Math.max(worst, d);
  }
  return worst;
}

/** Compares what gl-matrix returned with what glmx returned, by identity where gl-matrix returned an argument. */
function compareReturn(
  ours: unknown,
  theirs: unknown,
  ourArgs: unknown[],
  theirArgs: unknown[],
  ulps: number,
  label: string,
): number {
  const argIndex = theirArgs.findIndex((a) => a === theirs && typeof a === "object" && a !== null);
  if (argIndex >= 0) {
    if (ours !== ourArgs[argIndex]) throw new Error(`${label}: gl-matrix returns argument ${argIndex}, glmx does not`);
    return 0;
  }
  if (typeof theirs === "number") {
    if (typeof ours !== "number") throw new Error(`${label}: glmx returned ${show(ours)}, gl-matrix ${show(theirs)}`);
    return compareNumbers(label, ours, theirs, "f64", ulps);
  }
  if (Array.isArray(theirs) && theirs.some((t) => typeof t === "object")) {
    // mat2.LDU: an array of argument arrays
    if (!Array.isArray(ours) || ours.length !== theirs.length) throw new Error(`${label}: array shape differs`);
    return Math.max(0, ...theirs.map((t, i) => compareReturn(ours[i], t, ourArgs, theirArgs, ulps, `${label}[${i}]`)));
  }
  if (arrayLike(theirs)) return compareArrays(label, ours, theirs, ulps);
  if (!Object.is(ours, theirs)) throw new Error(`${label}: glmx returned ${show(ours)}, gl-matrix ${show(theirs)}`);
  return 0;
}

/** Runs one generated case in one container, optionally with out aliasing an input. */
export function runCase(
  ours: AnyFunction,
  theirs: AnyFunction,
  sig: Signature,
  values: readonly Value[],
  container: Container,
  alias: [number, number] | undefined,
): "identical" | "within" | "deviation" {
  const kinds = sig.args;
  const ulps = sig.ulps ?? 0;
  const prepared = alias === undefined ? values : values.map((v, i) => (i === alias[0] ? values[alias[1]] : v));
  const ourArgs = materialize(prepared, kinds, container);
  const theirArgs = materialize(prepared, kinds, container);
  if (alias !== undefined) {
    ourArgs[alias[1]] = ourArgs[alias[0]];
    theirArgs[alias[1]] = theirArgs[alias[0]];
  }
  if (sig.deviatesOn?.(materialize(prepared, kinds, container))) return "deviation";
  const untouched = ourArgs.map((a, i) => (isOut(kinds[i] as Kind) || !arrayLike(a) ? undefined : Array.from(a)));

  const label = `${container}${alias ? ` out=arg${alias[1]}` : ""} args=${prepared.map(show).join(" ")}`;
  const o = call(ours, ourArgs);
  const t = call(theirs, theirArgs);
  if (t.threw !== undefined || o.threw !== undefined) {
    if (o.threw !== t.threw) throw new Error(`${label}: glmx threw ${o.threw}, gl-matrix threw ${t.threw}`);
    return "identical";
  }
  let worst = compareReturn(o.returned, t.returned, ourArgs, theirArgs, ulps, `${label} return`);
  untouched.forEach((before, i) => {
    if (before === undefined || (alias && alias[1] === i)) return;
    const after = Array.from(ourArgs[i] as ArrayLike<number>);
    if (!before.every((x, j) => Object.is(x, after[j]))) throw new Error(`${label}: glmx modified input arg${i}`);
  });
  theirArgs.forEach((a, i) => {
    if (arrayLike(a)) worst = Math.max(worst, compareArrays(`${label} arg${i}`, ourArgs[i], a, ulps));
  });
  return worst === 0 ? "identical" : "within";
}

export interface OracleOptions {
  /** Cases per mode; GLMX_RUNS overrides. */
  numRuns?: number;
}

/** Checks one export against gl-matrix in every mode, container and aliasing. */
export function checkExport(
  namespace: string,
  name: string,
  ours: AnyFunction,
  theirs: AnyFunction,
  sig: Signature,
  options: OracleOptions = {},
): void {
  const numRuns = Number(process.env.GLMX_RUNS ?? options.numRuns ?? 200);
  const aliases: Array<[number, number] | undefined> = [undefined, ...aliasPairs(sig.args)];
  for (const mode of MODES) {
    it(`matches gl-matrix on ${mode} inputs`, () => {
      const tally = { identical: 0, within: 0, deviation: 0 };
      fc.assert(
        fc.property(argumentsFor(sig.args, mode as Mode), (values) => {
          for (const container of CONTAINERS) {
            for (const alias of aliases) tally[runCase(ours, theirs, sig, values, container, alias)]++;
          }
        }),
        { numRuns },
      );
      record(`${namespace}.${name}`, mode, tally);
    });
  }
}

/**
 * The whole contract suite for one namespace: the export set equals gl-matrix's
 * (extensions listed), each function has gl-matrix's arity and aliases, and
 * every function gl-matrix exports is either in `signatures` (checked by the
 * oracle) or in `custom` (checked by a named test in the namespace's suite).
 */
export function describeNamespace(
  namespace: string,
  ours: Namespace,
  theirs: Namespace,
  signatures: Signatures,
  custom: readonly string[],
  extensions: readonly string[] = [],
): void {
  describe(`${namespace}: exports`, () => {
    it("has every gl-matrix export, and only the listed extensions beside them", () => {
      const theirNames = Object.keys(theirs).sort();
      const ourNames = Object.keys(ours).filter((n) => !extensions.includes(n));
      expect(ourNames.sort()).toEqual(theirNames);
      for (const ext of extensions) expect(ours[ext], ext).toBeDefined();
    });
    it("gives each function gl-matrix's number of parameters", () => {
      for (const [name, fn] of Object.entries(theirs)) {
        if (typeof fn === "function") expect((ours[name] as AnyFunction).length, name).toBe(fn.length);
      }
    });
    it("keeps gl-matrix's aliases the same function", () => {
      const entries = Object.entries(theirs);
      for (const [a, fa] of entries) {
        for (const [b, fb] of entries) {
          if (a < b && typeof fa === "function" && fa === fb) expect(ours[a], `${a} = ${b}`).toBe(ours[b]);
        }
      }
    });
    it("tests every export: by the oracle, or by a named custom test", () => {
      const untested = Object.keys(theirs).filter((n) => !(n in signatures) && !custom.includes(n));
      expect(untested).toEqual([]);
      const unknown = [...Object.keys(signatures), ...custom].filter((n) => !(n in theirs));
      expect(unknown).toEqual([]);
    });
  });
  for (const [name, sig] of Object.entries(signatures)) {
    describe(`${namespace}.${name}`, () => {
      checkExport(namespace, name, ours[name] as AnyFunction, theirs[name] as AnyFunction, sig);
    });
  }
}
