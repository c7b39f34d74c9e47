/**
 * What the domain checks of src/development/domain/*.ts share: the shape of a check, the test
 * for an array argument, and the combination of several checks of one function.
 * @internal
 * @module development/domain-kit
 */

/** A domain check without warnings: a message naming the argument, or undefined. */
export type Check = (args: readonly unknown[]) => string | undefined;

/** Whether `x` is an array, a typed array or another object with a numeric length. */
export const isArrayLike = (x: unknown): x is ArrayLike<number> =>
  x !== null && typeof x === "object" && typeof (x as { length?: unknown }).length === "number";

/** The checks in turn: the first message, or undefined. */
export function all(...checks: Check[]): Check {
  return (args) => {
    for (const c of checks) {
      const m = c(args);
      if (m !== undefined) return m;
    }
    return undefined;
  };
}
