/**
 * What the WGSL layout functions of `mat3` (src/extensions/wgsl.ts) read and write of a padded
 * buffer, for the development build: 12 floats from `offset` (11 read: the last padding float
 * need not be there), or none where production returns null for an `offset` and length that do
 * not fit (production's own test, `fits`). A uniform buffer may hold anything around the matrix.
 * @internal
 * @module development/domain/webgpu
 */
import { WGSL_MAT3_FLOATS } from "../../extensions/wgsl.js";
import { fits } from "../../internal.js";

type Runs = number[];
const offsetOf = (x: unknown): number => (x === undefined ? 0 : (x as number));

/** toPadded / normalFromMat4Padded (out, …, offset): the 12 floats written from offset. */
function written(args: readonly unknown[]): Array<Runs | undefined> {
  const offset = offsetOf(args[2]);
  const out = args[0] as ArrayLike<number>;
  return [fits(out, offset, WGSL_MAT3_FLOATS) ? [offset, WGSL_MAT3_FLOATS, WGSL_MAT3_FLOATS, 1] : []];
}

/** The elements that calls read or write, where an offset decides (see src/development/check.ts, ReadExtents). */
export const readExtents: Readonly<Record<string, (args: readonly unknown[]) => ReadonlyArray<Runs | undefined>>> = {
  "mat3.toPadded": written,
  "mat3.normalFromMat4Padded": written,
  // the three columns of 3 from offset, every 4 floats
  "mat3.fromPadded": (args) => {
    const offset = offsetOf(args[2]);
    return [undefined, fits(args[1] as ArrayLike<number>, offset, WGSL_MAT3_FLOATS - 1) ? [offset, 4, 3, 3] : []];
  },
};
