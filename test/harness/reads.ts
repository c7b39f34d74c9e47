/**
 * The development build's table of what each function reads and writes of its arrays
 * (src/development/reads.generated.json, written by scripts/gen-reads.mjs from the production
 * build), for the tests: the elements a parameter's check covers and the length below which it
 * throws, as src/development/check.ts reads the table.
 */
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { ARRAY_SIZES } from "./kinds.js";

/** One parameter's entry (ParamReads in src/development/check.ts). */
export interface ParamReads {
  reads?: string;
  writes?: string;
  varies?: boolean;
}
type FunctionReads = Record<string, ParamReads>;

/** The table: functions by module and name, classes' statics and methods by module, class and name. */
export const READS: {
  functions: Record<string, Record<string, FunctionReads>>;
  classes: Record<
    string,
    Record<string, { statics?: Record<string, FunctionReads>; methods?: Record<string, FunctionReads> }>
  >;
} = JSON.parse(
  readFileSync(fileURLToPath(new URL("../../src/development/reads.generated.json", import.meta.url)), "utf8"),
);

/** The indices of ranges `"0-2,4"` (none for ""). */
export function indices(ranges: string): number[] {
  if (ranges === "") return [];
  return ranges.split(",").flatMap((part) => {
    const [from, to = from] = part.split("-").map(Number) as [number, number?];
    return Array.from({ length: to - from + 1 }, (_, k) => from + k);
  });
}

/** The elements of the kind's length (`vec3`, `out:mat4`), undefined for an array of any length. */
export function declared(kind: string): number[] | undefined {
  const n = (ARRAY_SIZES as Record<string, number>)[kind.replace(/^(out|in):/, "")];
  return n === undefined ? undefined : Array.from({ length: n }, (_, k) => k);
}

/** The elements a fixed-kind parameter is read at (an input) or written at (an out), as the table narrows them. */
export function extentOf(kind: string, spec: ParamReads | undefined): number[] | undefined {
  const out = kind.startsWith("out:");
  const listed = out ? spec?.writes : spec?.reads;
  return listed !== undefined ? indices(listed) : declared(kind);
}
