/** Functions that gl-matrix shares between namespaces (quat.normalize is vec4.normalize) are shared in glmx too. */
import * as gl from "gl-matrix";
import { expect, it } from "vitest";
import * as glmx from "../src/index.js";

type Namespaces = Record<string, Record<string, unknown>>;

it("shares every function gl-matrix shares across namespaces", () => {
  const theirs = gl as unknown as Namespaces;
  const ours = glmx as unknown as Namespaces;
  const seen = new Map<unknown, string>();
  let shared = 0;
  for (const [ns, mod] of Object.entries(theirs)) {
    for (const [name, fn] of Object.entries(mod)) {
      if (typeof fn !== "function") continue;
      const first = seen.get(fn);
      if (first === undefined) {
        seen.set(fn, `${ns}.${name}`);
        continue;
      }
      const [ns0, name0] = first.split(".") as [string, string];
      if (ns0 === ns) continue; // aliases within a namespace: checked by each namespace's suite
      shared++;
      expect(ours[ns]?.[name], `${ns}.${name} is ${first}`).toBe(ours[ns0]?.[name0]);
    }
  }
  expect(shared).toBeGreaterThan(0);
});
