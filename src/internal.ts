/**
 * Helpers shared by the namespace modules; not exported from the package.
 * @internal
 * @module internal
 */

/**
 * `|a − b| ≤ EPSILON · max(1, |a|, |b|)`, the test of every `equals`, as three
 * comparisons: the same boolean (multiplying by EPSILON > 0 is monotonic, also after
 * rounding) without Math.max, and usually decided by the first. EPSILON (1e-6) is a
 * literal: V8 folds it, where a bundled module variable is reloaded at every use.
 */
export function nearlyEqual(a: number, b: number): boolean {
  const d = Math.abs(a - b);
  return d <= 0.000001 || d <= 0.000001 * Math.abs(a) || d <= 0.000001 * Math.abs(b);
}
