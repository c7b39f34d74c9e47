/**
 * Counts of oracle cases, per export and mode, written beside the test output
 * so the totals (how many cases were bit-identical) can be reported after a run.
 */
import { mkdirSync, writeFileSync } from "node:fs";
import { afterAll } from "vitest";

export interface Tally {
  identical: number;
  within: number;
  deviation: number;
}

export const SUMMARY_DIR = "test-results/oracle";
const tallies = new Map<string, Record<string, Tally>>();

export function record(fn: string, mode: string, tally: Tally): void {
  const byMode = tallies.get(fn) ?? {};
  byMode[mode] = tally;
  tallies.set(fn, byMode);
}

/** Writes this file's tallies when its tests end (one JSON file per test file). */
export function writeSummaryAfterAll(name: string): void {
  afterAll(() => {
    mkdirSync(SUMMARY_DIR, { recursive: true });
    writeFileSync(`${SUMMARY_DIR}/${name}.json`, `${JSON.stringify(Object.fromEntries(tallies), null, 1)}\n`);
  });
}
