// Generates src/development/reads.generated.json: for every exported function and class method,
// the elements of each array argument that the production build reads, and of each out that it
// writes, where these differ from what its declaration says (an input of a kind read whole, a
// vec3 its 3 elements; an out written whole and not read). The development build checks the
// elements read and no others (docs/debugging.md, "What every call checks"): mat3.fromMat4 reads
// 9 of its mat4's 16, a hole at a[3] computes in production and in gl-matrix.
//
// How: each function is called on the production build many times (structured and seeded random
// values, three array lengths for arrays of any length), every array argument a Proxy over a
// plain Array that records the indices read before the call writes them, and those it writes.
// Where the reads depend on the values or lengths ("varies"), `reads` is their union over the
// probes, given only where that union does not depend on the lengths; calls whose reads follow a
// count or an offset get the elements they read from the read extents of
// src/development/domain/ instead. glmx/batch is probed on its js backend (the wasm backend
// copies whole arrays in; tests/development-rule.test.ts checks that unread elements change
// neither backend's results).
//
// scripts/build-development.mjs runs the check (the table must be what the production build
// gives) and embeds the table in the development modules.
// Usage: node scripts/gen-reads.mjs [--check]   (after a build: it reads dist/esm/development/*.json)
import { readFileSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { format } from "./gen-f64.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const dist = join(root, "dist");
const target = join(root, "src", "development", "reads.generated.json");
const LENGTHS = { vec2: 2, vec3: 3, vec4: 4, quat: 4, quat2: 8, mat2: 4, mat2d: 6, mat3: 9, mat4: 16 };
/** Lengths of an array of any length in the three probe variants (7: a few items, not a multiple of 2, 3, 4 or 6). */
const ANY_LENGTHS = [7, 29, 41];
/** Calls per function and length variant. */
const PROBES = 24;
/** Functions that change global state (the array type, the backend, relaxed SIMD, the prototypes): not called. */
const GLOBAL_STATE = new Set(["setMatrixArrayType", "setBackend", "setRelaxedSimd", "EnableSwizzles"]);
/** Number parameters that count, offset or stride: small integers in the probes. */
const SMALL = /^(count|offset|stride|width|influences|instances|nodes)$/;

/** A seeded source of floats in [0, 1) (mulberry32). */
function seeded(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Element i of an array in probe p: zeros, ones, an identity pattern, −1, NaN, 1e30, ½, then random at three scales. */
function probeValue(p, rand, i) {
  const structured = [0, 1, i % 5 === 0 ? 1 : 0, -1, Number.NaN, 1e30, 0.5];
  if (p < structured.length) return structured[p];
  return (2 * rand() - 1) * [100, 1, 1e-3][p % 3];
}

/** A Proxy over a plain Array of `values` that records the indices read before written, and those written. */
function recorder(values) {
  const reads = new Set();
  const writes = new Set();
  const index = (key) => (typeof key === "string" && /^\d+$/.test(key) ? Number(key) : undefined);
  const proxy = new Proxy(values, {
    get(t, key, receiver) {
      const i = index(key);
      if (i !== undefined && !writes.has(i)) reads.add(i);
      return Reflect.get(t, key, receiver);
    },
    set(t, key, value, receiver) {
      const i = index(key);
      if (i !== undefined) writes.add(i);
      return Reflect.set(t, key, value, receiver);
    },
  });
  return { proxy, reads, writes };
}

/** The array kind of a table kind ("vec3" of "out:vec3"), its length (0: any), whether an out, or undefined: no array probed. */
function arrayKind(kind) {
  const base = kind.replace(/^(out|in):/, "");
  if (base in LENGTHS) return { length: LENGTHS[base], out: kind.startsWith("out:") };
  if (base === "numbers" || base === "f32") return { length: 0, out: kind === "numbers" || kind.startsWith("out:") };
  return undefined; // forEach's strided arrays (checked at the vectors it selects) and batch's integer arrays
}

/** One probe's arguments: recorded arrays, numbers, valid strings and objects; undefined if the function cannot be probed. */
function probeArguments(params, p, variant, rand) {
  const recorded = [];
  const args = [];
  for (const [i, [name, kind, optional]] of params.entries()) {
    const a = arrayKind(kind);
    if (a !== undefined) {
      const n = a.length > 0 ? a.length + (variant === 0 ? 0 : 3) : ANY_LENGTHS[variant];
      const r = recorder(Array.from({ length: n }, (_, k) => probeValue(p, rand, k)));
      recorded[i] = r;
      args.push(r.proxy);
    } else if (kind === "number" || kind === "number|null" || kind === "number|falsy") {
      if (SMALL.test(name)) args.push(optional && p % 4 === 0 ? undefined : (p % 5) + variant);
      else args.push(probeValue(p, rand, i));
    } else if (kind.startsWith("string:")) {
      const choices = kind.slice(7).split("|");
      args.push(choices[(p + variant) % choices.length]);
    } else if (kind.startsWith("object:")) {
      args.push(
        Object.fromEntries(
          kind
            .slice(7)
            .split(",")
            .map((f, k) => [f, 10 + p + k]),
        ),
      );
    } else if (kind.startsWith("typed:")) {
      args.push(new globalThis[kind.slice(6).split("|")[0]](ANY_LENGTHS[variant]));
    } else if (kind === "function") args.push((out) => out);
    else if (kind === "boolean") args.push(p % 2 === 0);
    else if (kind === "rest:number") args.push(probeValue(p, rand, i));
    else if (kind === "any") args.push(undefined);
    else return undefined; // "object" (a packed clip, a layout) or "string": no generic value
  }
  return { args, recorded };
}

/** `0-2,4-6,8-10` for a set of indices ("" for none). */
function ranges(set) {
  const a = [...set].sort((x, y) => x - y);
  const out = [];
  for (let i = 0; i < a.length; ) {
    let j = i;
    while (j + 1 < a.length && a[j + 1] === a[j] + 1) j++;
    out.push(i === j ? `${a[i]}` : `${a[i]}-${a[j]}`);
    i = j + 1;
  }
  return out.join(",");
}

/**
 * What one function reads and writes of each array parameter, as the table lists it: an object by
 * parameter name holding `reads` and `writes` (ranges) where they differ from the declaration and
 * `varies` where the reads depend on the values or lengths; undefined if nothing differs.
 * @param call calls the production function on the arguments (a method: on an instance)
 */
function probe(where, params, call) {
  const seen = params.map(() => ({ reads: [[], [], []], writes: [[], [], []] }));
  let ran = 0;
  let failure;
  for (let variant = 0; variant < ANY_LENGTHS.length; variant++) {
    for (let p = 0; p < PROBES; p++) {
      const rand = seeded(1000 * variant + p);
      const probed = probeArguments(params, p, variant, rand);
      if (probed === undefined) return undefined;
      try {
        call(probed.args, p, rand);
      } catch (e) {
        failure ??= e;
        continue; // a probe the function rejects (its own error): its reads are no call's
      }
      ran++;
      for (const [i, r] of probed.recorded.entries()) {
        if (r === undefined) continue;
        seen[i].reads[variant].push(ranges(r.reads));
        seen[i].writes[variant].push(ranges(r.writes));
      }
    }
  }
  if (ran === 0) throw new Error(`gen-reads: ${where} threw on every probe: ${failure?.message}`);
  const entry = {};
  for (const [i, [name, kind]] of params.entries()) {
    const a = arrayKind(kind);
    if (a === undefined) continue;
    const { reads, writes } = seen[i];
    /**
     * The union over the probes, inside the kind's length for a fixed kind (past it an array is
     * longer than needed: never checked); for any length, undefined where it depends on the lengths.
     */
    const union = (byVariant) => {
      const sets = byVariant.map((list) => {
        const s = new Set(list.flatMap((r) => expand(r)));
        if (a.length > 0) for (const i of s) if (i >= a.length) s.delete(i);
        return s;
      });
      if (a.length === 0 && new Set(sets.map(ranges)).size > 1) return undefined;
      return ranges(new Set(sets.flatMap((s) => [...s])));
    };
    const varies = new Set(reads.flat()).size > 1;
    const r = union(reads);
    const w = union(writes);
    const whole = a.length > 0 ? `0-${a.length - 1}` : undefined;
    const spec = {};
    if (a.out) {
      if (kind.startsWith("out:") && r !== "")
        throw new Error(`gen-reads: ${where} reads its out ${name} (${r}) before writing it: declare it read`);
      // an out no probe wrote: the probes did not reach its writes (a ray that hit nothing), so nothing is known
      if (w === "") unexercised.push(`${where}(${name})`);
      else {
        if (kind === "numbers" && r !== undefined) spec.reads = r;
        if (w !== undefined && w !== whole) spec.writes = w;
      }
    } else {
      // a Readonly array written would be a declaration to fix (batch's f32 buffers are read and written in place)
      if (a.length > 0 && w !== "") throw new Error(`gen-reads: ${where} writes its input ${name} (${w})`);
      // an input no probe read: the probes did not reach its reads (blendPoses on mismatched arrays)
      if (r === "") unexercised.push(`${where}(${name})`);
      else if (r !== undefined && r !== whole) spec.reads = r;
    }
    if (varies) spec.varies = true;
    if (Object.keys(spec).length > 0) entry[name] = spec;
  }
  return Object.keys(entry).length > 0 ? entry : undefined;
}

/**
 * glmx/bvh's queries take a tree (an "object", which is not probed): what their traversal reads of
 * the positions or boxes depends on the query and the tree, so those arrays are listed as varying.
 */
const TRAVERSALS = new Set([
  "bvh.raycast",
  "bvh.raycastAny",
  "bvh.raycastMany",
  "bvh.closestPoint",
  "bvh.cullBoxes",
  "bvh.raycastBoxes",
]);

/** Parameters that no probe read (inputs) or wrote (outs), so the table says nothing of them. */
const unexercised = [];

/** The indices of `0-2,4` (none for ""). */
function expand(r) {
  if (r === "") return [];
  return r.split(",").flatMap((part) => {
    const [from, to = from] = part.split("-").map(Number);
    return Array.from({ length: to - from + 1 }, (_, k) => from + k);
  });
}

/** The table for the signature and class tables of scripts/build-development.mjs, from the production build in dist/. */
export async function probeReads(table, classTable) {
  const batch = await import(pathToFileURL(join(dist, "esm", "batch.js")).href);
  const backend = batch.getBackend();
  batch.setBackend("js");
  const functions = {};
  const classes = {};
  try {
    for (const m of Object.keys(table).sort()) {
      const production = await import(pathToFileURL(join(dist, "esm", `${m}.js`)).href);
      const own = {};
      for (const name of Object.keys(table[m]).sort()) {
        if (GLOBAL_STATE.has(name)) continue;
        const params = table[m][name][0];
        const entry = TRAVERSALS.has(`${m}.${name}`)
          ? Object.fromEntries(params.filter(([, kind]) => kind === "f32").map(([p]) => [p, { varies: true }]))
          : probe(`${m}.${name}`, params, (args) => production[name](...args));
        if (entry !== undefined) own[name] = entry;
      }
      if (Object.keys(own).length > 0) functions[m] = own;
    }
    for (const m of Object.keys(classTable).sort()) {
      const production = await import(pathToFileURL(join(dist, "esm", `${m}.js`)).href);
      for (const cls of Object.keys(classTable[m]).sort()) {
        const C = production[cls];
        const { statics, methods } = classTable[m][cls];
        const own = {};
        for (const [group, members, call] of [
          ["statics", statics, (name, args) => C[name](...args)],
          [
            "methods",
            methods,
            (name, args, p, rand) => {
              // `this`: an instance holding the probe's values
              const self = new C();
              for (let k = 0; k < self.length; k++) self[k] = probeValue(p, rand, k);
              return C.prototype[name].apply(self, args);
            },
          ],
        ]) {
          const list = {};
          for (const name of Object.keys(members).sort()) {
            if (GLOBAL_STATE.has(name)) continue;
            const entry = probe(`${m}.${cls}.${name}`, members[name][0], (args, p, rand) => call(name, args, p, rand));
            if (entry !== undefined) list[name] = entry;
          }
          if (Object.keys(list).length > 0) own[group] = list;
        }
        if (Object.keys(own).length > 0) classes[m] = { ...classes[m], [cls]: own };
      }
    }
  } finally {
    batch.setBackend(backend);
  }
  return {
    "//": "Generated by scripts/gen-reads.mjs from the production build: do not edit (run node scripts/gen-reads.mjs after a build; the build checks it is current).",
    functions,
    classes,
  };
}

/**
 * Probes the production build and writes src/development/reads.generated.json, or with `check`
 * throws if the file is not what the probes give. Returns the table.
 */
export async function generateReads(table, classTable, { check = false } = {}) {
  const reads = await probeReads(table, classTable);
  const text = await format(target, `${JSON.stringify(reads, null, 2)}\n`);
  if (check) {
    let current;
    try {
      current = readFileSync(target, "utf8");
    } catch {
      current = undefined;
    }
    if (current !== text)
      throw new Error(
        "gen-reads: src/development/reads.generated.json is not what the production build reads; run node scripts/gen-reads.mjs",
      );
  } else {
    writeFileSync(target, text);
    console.log("gen-reads: src/development/reads.generated.json");
    if (unexercised.length > 0)
      console.log(`gen-reads: not reached by the probes (left as declared): ${unexercised.join(", ")}`);
  }
  return reads;
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const json = (f) => JSON.parse(readFileSync(join(dist, "esm", "development", f), "utf8"));
  await generateReads(json("signatures.json"), json("classes.json"), { check: process.argv.includes("--check") });
}
