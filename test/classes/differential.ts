/**
 * Runs a class method of glmx and the same method of a reference (gl-matrix 4 beta.2, or
 * gl-matrix 3.4.4 where glmx keeps 3.4.4's result) on the same generated arguments, in
 * Float32Array, Float64Array and number[] containers and with `out` aliasing each
 * same-sized input, and compares returns and every written array bit for bit.
 */
import fc from "fast-check";
import { show } from "../harness/bits.js";
import { argumentsFor, type Kind, MODES, type Mode, type Value } from "../harness/kinds.js";
import { aliasPairs, CONTAINERS, type Container, materialize } from "../harness/oracle.js";

// biome-ignore lint/suspicious/noExplicitAny: methods are called generically
export type AnyFunction = (...args: any[]) => unknown;

export { CONTAINERS, type Container } from "../harness/oracle.js";

/** Cases per mode (random, structured, special); GLMX_RUNS overrides. */
export const RUNS = Number(process.env.GLMX_RUNS ?? 25);

function isArrayLike(x: unknown): x is ArrayLike<number> & object {
  return ArrayBuffer.isView(x) || Array.isArray(x);
}

/** The class name of a typed array (a beta.2 Vec3 and a glmx Vec3 are both "Vec3"). */
function typeName(x: object): string {
  return (x.constructor as { name: string }).name;
}

function sameArray(label: string, ours: unknown, theirs: ArrayLike<number> & object): void {
  if (!isArrayLike(ours)) throw new Error(`${label}: glmx ${show(ours)}, reference an array ${show(theirs)}`);
  if (typeName(ours) !== typeName(theirs) || ours.length !== theirs.length) {
    throw new Error(`${label}: glmx ${typeName(ours)}(${show(ours)}) vs ${typeName(theirs)}(${show(theirs)})`);
  }
  for (let i = 0; i < theirs.length; i++) {
    if (!Object.is(ours[i], theirs[i]))
      throw new Error(`${label}[${i}]: glmx ${show(ours)} vs reference ${show(theirs)}`);
  }
}

/** Compares returns: by argument identity where the reference returned an argument. */
export function sameReturn(
  label: string,
  ours: unknown,
  theirs: unknown,
  ourArgs: unknown[],
  theirArgs: unknown[],
): void {
  const at = typeof theirs === "object" && theirs !== null ? theirArgs.indexOf(theirs) : -1;
  if (at >= 0) {
    if (ours !== ourArgs[at]) throw new Error(`${label}: the reference returns argument ${at}, glmx does not`);
    return;
  }
  if (Array.isArray(theirs) && theirs.some((t) => typeof t === "object")) {
    if (!Array.isArray(ours) || ours.length !== theirs.length) throw new Error(`${label}: array shape differs`);
    theirs.forEach((t, i) => {
      sameReturn(`${label}[${i}]`, ours[i], t, ourArgs, theirArgs);
    });
    return;
  }
  if (isArrayLike(theirs)) {
    sameArray(label, ours, theirs);
    return;
  }
  if (!Object.is(ours, theirs)) throw new Error(`${label}: glmx ${show(ours)} vs reference ${show(theirs)}`);
}

function attempt(fn: AnyFunction, args: unknown[]): { returned?: unknown; threw?: string } {
  try {
    return { returned: fn(...args) };
  } catch (e) {
    return { threw: String(e) };
  }
}

/** One case: same arguments, both calls, everything compared; false if both threw the same error. */
export function compareCase(
  ours: AnyFunction,
  theirs: AnyFunction,
  kinds: readonly Kind[],
  values: readonly Value[],
  container: Container,
  alias: [number, number] | undefined,
): boolean {
  const prepared = alias === undefined ? values : values.map((v, i) => (i === alias[0] ? values[alias[1]] : v));
  const ourArgs = materialize(prepared, kinds, container);
  const theirArgs = materialize(prepared, kinds, container);
  if (alias !== undefined) {
    ourArgs[alias[1]] = ourArgs[alias[0]];
    theirArgs[alias[1]] = theirArgs[alias[0]];
  }
  const label = `${container}${alias ? ` out=arg${alias[1]}` : ""} args=${prepared.map(show).join(" ")}`;
  const o = attempt(ours, ourArgs);
  const t = attempt(theirs, theirArgs);
  if (o.threw !== undefined || t.threw !== undefined) {
    if (o.threw !== t.threw) throw new Error(`${label}: glmx threw ${o.threw}, reference threw ${t.threw}`);
    return false;
  }
  sameReturn(`${label} return`, o.returned, t.returned, ourArgs, theirArgs);
  theirArgs.forEach((a, i) => {
    if (isArrayLike(a)) sameArray(`${label} arg${i}`, ourArgs[i], a);
  });
  return true;
}

/**
 * The property: every mode, container and aliasing; throws on the first difference.
 * @returns how many cases compared results (both sides returning); at least one, or it throws
 */
export function compareAll(
  ours: AnyFunction,
  theirs: AnyFunction,
  kinds: readonly Kind[],
  runs = RUNS,
  containers: readonly Container[] = CONTAINERS,
  modes: readonly Mode[] = MODES,
): number {
  let cases = 0;
  const aliases: Array<[number, number] | undefined> = [undefined, ...aliasPairs(kinds)];
  for (const mode of modes) {
    fc.assert(
      fc.property(argumentsFor(kinds, mode), (values) => {
        for (const container of containers) {
          for (const alias of aliases) {
            if (compareCase(ours, theirs, kinds, values, container, alias)) cases++;
          }
        }
      }),
      { numRuns: runs },
    );
  }
  // Both sides throwing the same error is agreement, but not a comparison of results.
  if (cases === 0) throw new Error("compareAll: every case threw on both sides; nothing was compared");
  return cases;
}

/** An instance method as a function of (receiver values, ...args): runs it on `new Cls(values)`. */
export function asFunction(cls: new (values: ArrayLike<number>) => object, name: string): AnyFunction {
  return (self: ArrayLike<number>, ...args: unknown[]) => {
    const receiver = new cls(Array.from(self)) as Record<string, AnyFunction> & object;
    const returned = receiver[name]?.(...args);
    // `this` becomes a tagged copy so the comparison sees both identity and contents.
    return returned === receiver
      ? ["this", Array.from(receiver as unknown as ArrayLike<number>)]
      : [returned, Array.from(receiver as unknown as ArrayLike<number>)];
  };
}
