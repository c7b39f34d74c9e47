/** Clears old oracle tallies before a run and prints their totals after it. */
import { existsSync, readdirSync, readFileSync, rmSync } from "node:fs";
import { SUMMARY_DIR, type Tally } from "./harness/summary.js";

export function setup(): void {
  rmSync(SUMMARY_DIR, { recursive: true, force: true });
}

export function teardown(): void {
  if (!existsSync(SUMMARY_DIR)) return;
  let exports = 0;
  const total: Tally = { identical: 0, within: 0, deviation: 0 };
  for (const file of readdirSync(SUMMARY_DIR)) {
    const data = JSON.parse(readFileSync(`${SUMMARY_DIR}/${file}`, "utf8")) as Record<string, Record<string, Tally>>;
    for (const byMode of Object.values(data)) {
      exports++;
      for (const t of Object.values(byMode)) {
        total.identical += t.identical;
        total.within += t.within;
        total.deviation += t.deviation;
      }
    }
  }
  const cases = total.identical + total.within + total.deviation;
  console.log(
    `oracle: ${exports} exports, ${cases} cases against gl-matrix 3.4.4: ${total.identical} bit-identical, ` +
      `${total.within} within their documented ulp bound, ${total.deviation} documented deviations`,
  );
}
