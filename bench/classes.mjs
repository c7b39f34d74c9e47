// The class API's bench: `npm run bench -- --classes` (bench/run.mjs hands over to this file).
//
// The same operations three ways, in place on seeded pools of 4096 inputs cycled by a ring
// index, a component of each result summed into a sink: glmx/classes instance methods
// (`a.multiply(b)`), glmx's functions (`mat4.multiply(a, a, b)`), and three.js 0.187's
// Matrix4/Vector3/Quaternion (`a.multiply(b)`). Rotations and unit quaternions keep the
// in-place results bounded. Each library runs in its own Node process (the class methods
// call the same functions with Mat4s that the function rows call with Float32Arrays: in one
// process each would see both and slow the other), once per round, in an order that rotates;
// each figure is the median over the rounds.

import { spawnSync } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { cpus, tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { build } from "esbuild";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const INNER = 64;
const POOL = 4096;

/** The suite, bundled by esbuild: glmx from src/, three from node_modules. */
const SOURCE = `
import { Mat4, Quat, Vec3 } from ${JSON.stringify(join(root, "src/classes/index.ts"))};
import * as mat4 from ${JSON.stringify(join(root, "src/mat4.ts"))};
import * as quat from ${JSON.stringify(join(root, "src/quat.ts"))};
import * as vec3 from ${JSON.stringify(join(root, "src/vec3.ts"))};
import { Matrix4, Quaternion, Vector3 } from "three";
import { measure } from "mitata";

let seed = 12345;
const random = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 4294967296);
const unitQuat = () => {
  const q = [random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5];
  const l = Math.hypot(...q);
  return q.map((x) => x / l);
};
const N = ${POOL};
const M = N - 1;
const quats = Array.from({ length: N }, unitQuat);
const points = Array.from({ length: N }, () => [random() * 10 - 5, random() * 10 - 5, random() * 10 - 5]);
const rotation = (q, i) => mat4.fromRotationTranslation(new Float32Array(16), q, points[i]);
const rotations = quats.map(rotation);

const pool = (make) => Array.from({ length: N }, (_, i) => make(i));
const classMats = pool((i) => new Mat4(rotations[i]));
const classMats2 = pool((i) => new Mat4(rotations[(i * 7 + 3) & M]));
const fnMats = pool((i) => new Float32Array(rotations[i]));
const fnMats2 = pool((i) => new Float32Array(rotations[(i * 7 + 3) & M]));
const threeMats = pool((i) => new Matrix4().fromArray(rotations[i]));
const threeMats2 = pool((i) => new Matrix4().fromArray(rotations[(i * 7 + 3) & M]));
const classQuats = pool((i) => new Quat(quats[i]));
const classQuats2 = pool((i) => new Quat(quats[(i * 5 + 1) & M]));
const fnQuats = pool((i) => new Float32Array(quats[i]));
const fnQuats2 = pool((i) => new Float32Array(quats[(i * 5 + 1) & M]));
const threeQuats = pool((i) => new Quaternion().fromArray(quats[i]));
const threeQuats2 = pool((i) => new Quaternion().fromArray(quats[(i * 5 + 1) & M]));
const classVecs = pool((i) => new Vec3(points[i]));
const classVecs2 = pool((i) => new Vec3(points[(i * 3 + 2) & M]));
const fnVecs = pool((i) => new Float32Array(points[i]));
const fnVecs2 = pool((i) => new Float32Array(points[(i * 3 + 2) & M]));
const threeVecs = pool((i) => new Vector3().fromArray(points[i]));
const threeVecs2 = pool((i) => new Vector3().fromArray(points[(i * 3 + 2) & M]));
const classOut = new Quat();
const fnOut = new Float32Array(4);
const threeOut = new Quaternion();

let ring = 0;
let ACC = 0;
export const sink = () => ACC;
/** One timed unit: INNER operations on consecutive pool entries. */
const loop = (op) => () => {
  let r = ring;
  let acc = 0;
  for (let k = 0; k < ${INNER}; k++) {
    acc += op(r);
    r = (r + 1) & M;
  }
  ring = r;
  ACC += acc;
};

export const cases = [
  ["mat4 multiply", {
    "glmx class": loop((i) => classMats[i].multiply(classMats2[i])[12]),
    "glmx function": loop((i) => mat4.multiply(fnMats[i], fnMats[i], fnMats2[i])[12]),
    three: loop((i) => threeMats[i].multiply(threeMats2[i]).elements[12]),
  }],
  ["mat4 invert", {
    "glmx class": loop((i) => classMats[i].invert()[12]),
    "glmx function": loop((i) => mat4.invert(fnMats[i], fnMats[i])[12]),
    three: loop((i) => threeMats[i].invert().elements[12]),
  }],
  ["mat4 rotateY (three has no in-place rotate)", {
    "glmx class": loop((i) => classMats[i].rotateY(0.01)[0]),
    "glmx function": loop((i) => mat4.rotateY(fnMats[i], fnMats[i], 0.01)[0]),
  }],
  ["vec3 transformMat4 · applyMatrix4", {
    "glmx class": loop((i) => Vec3.transformMat4(classVecs2[i], classVecs[i], classMats[i])[0]),
    "glmx function": loop((i) => vec3.transformMat4(fnVecs2[i], fnVecs[i], fnMats[i])[0]),
    three: loop((i) => threeVecs2[i].copy(threeVecs[i]).applyMatrix4(threeMats[i]).x),
  }],
  ["vec3 add, scale, normalize (chained)", {
    "glmx class": loop((i) => classVecs[i].add(classVecs2[i]).scale(0.5).normalize()[0]),
    "glmx function": loop((i) => {
      const v = fnVecs[i];
      return vec3.normalize(v, vec3.scale(v, vec3.add(v, v, fnVecs2[i]), 0.5))[0];
    }),
    three: loop((i) => threeVecs[i].add(threeVecs2[i]).multiplyScalar(0.5).normalize().x),
  }],
  ["vec3 transformQuat · applyQuaternion", {
    "glmx class": loop((i) => Vec3.transformQuat(classVecs2[i], classVecs[i], classQuats[i])[0]),
    "glmx function": loop((i) => vec3.transformQuat(fnVecs2[i], fnVecs[i], fnQuats[i])[0]),
    three: loop((i) => threeVecs2[i].copy(threeVecs[i]).applyQuaternion(threeQuats[i]).x),
  }],
  ["quat multiply", {
    "glmx class": loop((i) => classQuats[i].multiply(classQuats2[i])[3]),
    "glmx function": loop((i) => quat.multiply(fnQuats[i], fnQuats[i], fnQuats2[i])[3]),
    three: loop((i) => threeQuats[i].multiply(threeQuats2[i]).w),
  }],
  ["quat slerp · slerpQuaternions", {
    "glmx class": loop((i) => Quat.slerp(classOut, classQuats[i], classQuats2[i], 0.3)[3]),
    "glmx function": loop((i) => quat.slerp(fnOut, fnQuats[i], fnQuats2[i], 0.3)[3]),
    three: loop((i) => threeOut.slerpQuaternions(threeQuats[i], threeQuats2[i], 0.3).w),
  }],
];

// Child process: node suite.mjs <library> <min_cpu_time>: prints { case: ns/op } as JSON.
const [lib, cpuTime] = process.argv.slice(2);
const opts = { min_cpu_time: Number(cpuTime), batch_samples: 128, batch_unroll: 1, min_samples: 8, warmup_samples: 2 };
const result = {};
for (const [name, fns] of cases) {
  const fn = fns[lib];
  if (!fn) continue;
  for (let i = 0; i < 300; i++) fn();
  result[name] = (await measure(fn, opts)).p50 / ${INNER};
}
if (sink() === 0) throw new Error("results not consumed");
console.log(JSON.stringify(result));
`;

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

/** Runs the class rows and prints them; returns them, or with `exit` ends the process (bench/run.mjs --classes). */
export async function runClassesBench({ quick = false, exit = false } = {}) {
  const rounds = quick ? 3 : 7;
  const cpuTime = quick ? 5e6 : 15e6;
  const dir = mkdtempSync(join(tmpdir(), "glmx-bench-classes-"));
  const suite = join(dir, "suite.mjs");
  writeFileSync(join(dir, "entry.mjs"), SOURCE);
  await build({
    entryPoints: [join(dir, "entry.mjs")],
    bundle: true,
    format: "esm",
    platform: "node",
    target: "es2022",
    outfile: suite,
    nodePaths: [join(root, "node_modules")],
    external: ["bun:*"], // mitata's Bun-only import, never reached in Node
    logLevel: "warning",
  });
  const libs = ["glmx class", "glmx function", "three"];
  const samples = {};
  for (let round = 0; round < rounds; round++) {
    for (let j = 0; j < libs.length; j++) {
      const lib = libs[(j + round) % libs.length];
      const r = spawnSync(process.execPath, [suite, lib, String(cpuTime)], { encoding: "utf8" });
      if (r.status !== 0) throw new Error(`bench/classes: ${lib}: ${r.stderr}`);
      for (const [name, ns] of Object.entries(JSON.parse(r.stdout))) {
        samples[name] ??= {};
        samples[name][lib] ??= [];
        samples[name][lib].push(ns);
      }
    }
  }
  const rows = Object.entries(samples).map(([name, s]) => {
    const ns = Object.fromEntries(libs.map((l) => [l, s[l] ? median(s[l]) : null]));
    return {
      name,
      ns,
      classPerFunction: ns["glmx class"] / ns["glmx function"],
      threePerClass: ns.three ? ns.three / ns["glmx class"] : null,
    };
  });
  const f = (x, d = 1) => (x === null ? "—" : x.toFixed(d));
  const w = Math.max(...rows.map((r) => r.name.length));
  console.log(
    `\nclasses: ns/op, median of ${rounds} rounds (${cpus()[0]?.model ?? "?"} × ${cpus().length}, Node ${process.version})`,
  );
  console.log(`${"operation".padEnd(w)}  ${libs.map((l) => l.padStart(13)).join(" ")}  class/function  three/class`);
  for (const r of rows) {
    console.log(
      `${r.name.padEnd(w)}  ${libs.map((l) => f(r.ns[l]).padStart(13)).join(" ")}  ${f(r.classPerFunction, 2).padStart(13)}×  ${f(r.threePerClass, 2).padStart(10)}×`,
    );
  }
  rmSync(dir, { recursive: true, force: true });
  if (exit) process.exit(0);
  return rows;
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  await runClassesBench({ quick: process.argv.includes("--quick") });
}
