/// <reference types="@webgpu/types" />
/**
 * bvh.WGSL_RAYCAST in real WebGPU: the pinned headless Chromium of test/browser/chromium.ts with
 * WebGPU on SwiftShader, a blank page from localhost. Trees are built here with glmx, uploaded as
 * they are (tree.nodes, tree.items, the positions, the indices), and rays cast in a compute shader
 * are checked against the CPU's hits (bvh.raycast, float64, which gives batch.raycastMesh's js
 * hits bit for bit):
 *
 * - where the CPU's hit is clear of its triangle's edges by more than the float32 bound (its least
 *   weight above WGSL_RAYCAST_MAX_ULPS · 2⁻²⁴ · L / (h · cos)), the GPU reports the same triangle;
 * - wherever both hit, t agrees within WGSL_RAYCAST_MAX_ULPS · 2⁻²⁴ · L / (‖d‖∞ · cos);
 * - near an edge or a vertex (rays aimed at them), the GPU may report a neighbouring triangle (one
 *   that shares a vertex with the CPU's) at the same t within that bound, or, at a silhouette, hit
 *   where the CPU misses or the reverse: counted per kind of ray, and only ever within the bound;
 * - the traversal loses nothing to its box tests: the same WGSL triangle test over every triangle
 *   (brute force in the shader) gives the BVH's hits bit for bit, and so does the traversal with a
 *   4-entry stack (the linear-scan fallback taken all the time);
 * - bvhRaycastAny agrees with the nearest hit's t, and degenerate rays miss.
 */
import { mkdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { type Browser, chromium, type Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { scannedBlob, unindexed } from "../../docs/playground/src/bvh-meshes.js";
import { BVH_MESHES, BVH_VIEW_H, BVH_VIEW_W, bvhCamera, bvhPick } from "../../docs/playground/src/bvh-step.js";
import { buildPlayground } from "../../scripts/build-playground.mjs";
import { serve } from "../../scripts/serve.mjs";
import type { Tree } from "../../src/bvh/layout.js";
import * as bvh from "../../src/bvh.js";
import * as vec3 from "../../src/vec3.js";
import { exact, mul, sub } from "../harness/exact.js";
import { scanned, torusKnot, withDegenerates } from "../harness/meshes.js";
import { seeded } from "../harness/seeded.js";
import { browserLaunchOptions, WEBGPU_ARGS } from "./chromium.js";

const HERE = new URL(".", import.meta.url).pathname;
const RESULTS = fileURLToPath(new URL("../../test-results", import.meta.url));

let browser: Browser;
let server: Awaited<ReturnType<typeof serve>>;
let page: Page;
const errors: string[] = [];

beforeAll(async () => {
  server = await serve({ root: HERE, port: 0 });
  browser = await chromium.launch({ ...(await browserLaunchOptions(WEBGPU_ARGS)), headless: true });
  page = await browser.newPage();
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`${server.url}bvh-webgpu.html`);
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

// ---------------------------------------------------------------------------------------------
// What runs in the page (one self-contained function: page.evaluate sends its source text).

/** A compute job: `code` reads the four bvh buffers at group 0 and rays / hits at group 1. */
interface GpuJob {
  code: string;
  indexFormat: number;
  /** base64 of tree.nodes, tree.items, positions, indices (each padded to 4 bytes, at least 4) */
  buffers: string[];
  /** base64 of 8 floats per ray: origin, tMax, direction, 0 */
  rays: string;
  rayCount: number;
}

async function castOnGpu(job: GpuJob): Promise<string> {
  const decode = (s: string) => {
    const bin = atob(s);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return bytes;
  };
  // one device and one pipeline per shader for the whole page: SwiftShader compiles each for seconds
  const cache = window as unknown as {
    bvhTest?: { device: GPUDevice; layouts: GPUBindGroupLayout[]; pipelines: Map<string, Promise<GPUComputePipeline>> };
  };
  if (!cache.bvhTest) {
    const adapter = await navigator.gpu.requestAdapter();
    if (!adapter) throw new Error("no WebGPU adapter");
    const device = await adapter.requestDevice({
      requiredLimits: {
        maxStorageBufferBindingSize: adapter.limits.maxStorageBufferBindingSize,
        maxBufferSize: adapter.limits.maxBufferSize,
      },
    });
    // explicit layouts: a shader that leaves a buffer unused (brute force reads no nodes) binds the same groups
    const entries = (types: GPUBufferBindingType[]) =>
      types.map((type, binding) => ({ binding, visibility: GPUShaderStage.COMPUTE, buffer: { type } }));
    const layouts = [
      device.createBindGroupLayout({
        entries: entries(["read-only-storage", "read-only-storage", "read-only-storage", "read-only-storage"]),
      }),
      device.createBindGroupLayout({ entries: entries(["read-only-storage", "storage"]) }),
      device.createBindGroupLayout({ entries: entries(["uniform"]) }),
    ];
    cache.bvhTest = { device, layouts, pipelines: new Map() };
  }
  const { device, layouts, pipelines } = cache.bvhTest;
  const key = `${job.indexFormat}\n${job.code}`;
  if (!pipelines.has(key)) {
    pipelines.set(
      key,
      (async () => {
        const module = device.createShaderModule({ code: job.code });
        const info = await module.getCompilationInfo();
        const problems = info.messages.filter((m) => m.type === "error");
        if (problems.length > 0) {
          const lines = job.code.split("\n");
          throw new Error(
            problems.map((m) => `${m.lineNum}:${m.linePos} ${m.message}\n  ${lines[m.lineNum - 1]}`).join("\n"),
          );
        }
        return device.createComputePipelineAsync({
          layout: device.createPipelineLayout({ bindGroupLayouts: layouts }),
          compute: { module, entryPoint: "main", constants: { bvhIndexFormat: job.indexFormat } },
        });
      })(),
    );
  }
  const pipeline = await pipelines.get(key)!;
  device.pushErrorScope("validation");
  const upload = (bytes: Uint8Array<ArrayBuffer>) => {
    const buffer = device.createBuffer({
      size: bytes.byteLength,
      usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST,
    });
    device.queue.writeBuffer(buffer, 0, bytes);
    return buffer;
  };
  const data = job.buffers.map((b) => upload(decode(b)));
  const rays = upload(decode(job.rays));
  const hitBytes = 20 * job.rayCount;
  const hits = device.createBuffer({ size: hitBytes, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
  const group0 = device.createBindGroup({
    layout: layouts[0]!,
    entries: data.map((buffer, binding) => ({ binding, resource: { buffer } })),
  });
  const group1 = device.createBindGroup({
    layout: layouts[1]!,
    entries: [
      { binding: 0, resource: { buffer: rays } },
      { binding: 1, resource: { buffer: hits } },
    ],
  });
  // one submission per 4096 rays, so that no dispatch runs long
  for (let first = 0; first < job.rayCount; first += 4096) {
    const params = device.createBuffer({ size: 4, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(params, 0, new Uint32Array([first]));
    const group2 = device.createBindGroup({
      layout: layouts[2]!,
      entries: [{ binding: 0, resource: { buffer: params } }],
    });
    const enc = device.createCommandEncoder();
    const pass = enc.beginComputePass();
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, group0);
    pass.setBindGroup(1, group1);
    pass.setBindGroup(2, group2);
    pass.dispatchWorkgroups(Math.ceil(Math.min(4096, job.rayCount - first) / 64));
    pass.end();
    device.queue.submit([enc.finish()]);
    await device.queue.onSubmittedWorkDone();
  }
  const staging = device.createBuffer({ size: hitBytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  const enc = device.createCommandEncoder();
  enc.copyBufferToBuffer(hits, 0, staging, 0, hitBytes);
  device.queue.submit([enc.finish()]);
  await staging.mapAsync(GPUMapMode.READ);
  const out = new Uint8Array(staging.getMappedRange().slice(0));
  staging.unmap();
  for (const buffer of [...data, rays, hits, staging]) buffer.destroy();
  const invalid = await device.popErrorScope();
  if (invalid) throw new Error(`WebGPU validation: ${invalid.message}`);
  let bin = "";
  for (let i = 0; i < out.length; i += 0x8000) bin += String.fromCharCode(...out.subarray(i, i + 0x8000));
  return btoa(bin);
}

// ---------------------------------------------------------------------------------------------
// Shaders: the bvh code, then one of three entry points.

const RAYS_AND_HITS = `
struct TestRay { origin: vec3f, tMax: f32, direction: vec3f, unused: f32 }
@group(1) @binding(0) var<storage, read> rays: array<TestRay>;
@group(1) @binding(1) var<storage, read_write> hits: array<BvhHit>;
@group(2) @binding(0) var<uniform> firstRay: u32;
`;

const MAIN = {
  nearest: `
@compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3u) {
  let i = firstRay + id.x;
  if (i >= arrayLength(&rays)) { return; }
  let ray = rays[i];
  hits[i] = bvhRaycast(ray.origin, ray.direction, ray.tMax);
}`,
  any: `
@compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3u) {
  let i = firstRay + id.x;
  if (i >= arrayLength(&rays)) { return; }
  let ray = rays[i];
  hits[i] = BvhHit(0.0, 0.0, 0.0, 0.0, select(-1, 1, bvhRaycastAny(ray.origin, ray.direction, ray.tMax)));
}`,
  // the same triangle test over every triangle in order: what the traversal must reproduce
  brute: `
@compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3u) {
  let i = firstRay + id.x;
  if (i >= arrayLength(&rays)) { return; }
  let ray = rays[i];
  let r = bvhMakeRay(ray.origin, ray.direction, ray.tMax);
  var best = vec4f(r.limit, 0.0, 0.0, 0.0);
  var triangle = -1;
  if (r.valid) {
    let n = arrayLength(&bvhItems);
    for (var k = 0u; k < n; k = k + 1u) {
      let h = bvhIntersect(r, k);
      if (h.x >= 0.0 && (h.x < best.x || (h.x == best.x && triangle < 0))) {
        best = h;
        triangle = i32(k);
      }
    }
  }
  if (triangle < 0) {
    hits[i] = BvhHit(0.0, 0.0, 0.0, 0.0, -1);
  } else {
    hits[i] = BvhHit(best.x * r.scale, best.y, best.z, best.w, triangle);
  }
}`,
};

type Mode = keyof typeof MAIN;

function shader(mode: Mode, raycast = bvh.WGSL_RAYCAST): string {
  return `${bvh.wgslBindings(0, 0)}${raycast}${RAYS_AND_HITS}${MAIN[mode]}`;
}

/** The same WGSL with a stack of 4 entries: every node with two or more children entered scans its subtree. */
function smallStack(): string {
  const line = `const BVH_STACK_SIZE = ${bvh.WGSL_STACK_SIZE}u;`;
  expect(bvh.WGSL_RAYCAST).toContain(line);
  return bvh.WGSL_RAYCAST.replace(line, "const BVH_STACK_SIZE = 4u;");
}

// ---------------------------------------------------------------------------------------------
// Meshes, rays and the CPU's answers.

interface Mesh {
  name: string;
  positions: Float32Array;
  /** undefined: every three vertices a triangle */
  indices: Uint16Array | Uint32Array | undefined;
  /** points inside the closed mesh, for rays from inside (none for an open one) */
  inside?: () => number[];
}

/** The bytes of an array as base64; the array must be what a buffer takes (a multiple of 4 bytes, at least 4). */
function base64(a: ArrayBufferView): string {
  if (a.byteLength === 0 || a.byteLength % 4 !== 0) throw new Error(`${a.byteLength} bytes: not a buffer's size`);
  return Buffer.from(a.buffer, a.byteOffset, a.byteLength).toString("base64");
}

function vertexOf(mesh: Mesh, triangle: number, k: number): number {
  return mesh.indices === undefined ? 3 * triangle + k : mesh.indices[3 * triangle + k]!;
}

function corners(mesh: Mesh, triangle: number): number[][] {
  return [0, 1, 2].map((k) => {
    const i = vertexOf(mesh, triangle, k);
    return [mesh.positions[3 * i]!, mesh.positions[3 * i + 1]!, mesh.positions[3 * i + 2]!];
  });
}

const KINDS = ["interior", "vertex", "edge", "random", "inside", "axis", "insideVertex", "insideEdge"] as const;
type Kind = (typeof KINDS)[number];

interface Rays {
  kinds: Kind[];
  /** 8 floats per ray: origin, tMax, direction, 0 */
  data: Float32Array;
}

/** Rays of every kind at the mesh, float32 origins and directions (the CPU and the GPU see the same). */
function makeRays(mesh: Mesh, count: Record<Kind, number>, seed: number): Rays {
  const random = seeded(seed);
  const nt = mesh.indices === undefined ? mesh.positions.length / 9 : mesh.indices.length / 3;
  const kinds: Kind[] = [];
  const data: number[] = [];
  const fromOutside = () => {
    const z = 2 * random() - 1;
    const a = 2 * Math.PI * random();
    const s = Math.sqrt(1 - z * z);
    return [4 * s * Math.cos(a), 4 * s * Math.sin(a), 4 * z];
  };
  const push = (kind: Kind, o: number[], d: number[], tMax = 3.4e38) => {
    kinds.push(kind);
    data.push(o[0]!, o[1]!, o[2]!, tMax, d[0]!, d[1]!, d[2]!, 0);
  };
  const aimAt = (kind: Kind, target: number[]) => {
    const o = fromOutside().map(Math.fround);
    push(
      kind,
      o,
      target.map((x, k) => Math.fround(x - o[k]!)),
    );
  };
  for (const kind of KINDS) {
    for (let n = 0; n < count[kind]; n++) {
      const t = Math.floor(random() * nt);
      const [a, b, c] = corners(mesh, t) as [number[], number[], number[]];
      if (kind === "interior") {
        // barycentric weights of at least 0.05 each
        let u = random();
        let v = random();
        if (u + v > 1) [u, v] = [1 - u, 1 - v];
        u = 0.05 + 0.85 * u;
        v = 0.05 + 0.85 * v;
        const w = Math.max(0.05, 1 - u - v);
        const s = u + v + w;
        aimAt(
          kind,
          a.map((x, k) => (u * x + v * b[k]! + w * c[k]!) / s),
        );
      } else if (kind === "vertex") aimAt(kind, [a, b, c][Math.floor(random() * 3)]!);
      else if (kind === "edge") {
        const s = random();
        const [p, q] = [
          [a, b],
          [b, c],
          [c, a],
        ][Math.floor(random() * 3)]!;
        aimAt(
          kind,
          p!.map((x, k) => x + s * (q![k]! - x)),
        );
      } else if (kind === "random")
        aimAt(
          kind,
          [0, 1, 2].map(() => 3 * random() - 1.5),
        );
      else if (kind === "insideVertex" || kind === "insideEdge") {
        // from inside a closed mesh through a vertex or an edge: a watertight test hits every one
        if (!mesh.inside) continue;
        const o = mesh.inside().map(Math.fround);
        const s = random();
        const [p, q] = [
          [a, b],
          [b, c],
          [c, a],
        ][Math.floor(random() * 3)]!;
        const target = kind === "insideVertex" ? p! : p!.map((x, k) => x + s * (q![k]! - x));
        push(
          kind,
          o,
          target.map((x, k) => Math.fround(x - o[k]!)),
        );
      } else if (kind === "inside") {
        if (!mesh.inside) continue;
        const z = 2 * random() - 1;
        const an = 2 * Math.PI * random();
        const s = Math.sqrt(1 - z * z);
        push(kind, mesh.inside().map(Math.fround), [s * Math.cos(an), s * Math.sin(an), z].map(Math.fround));
      } else {
        // axis-parallel directions (one or two components 0) and one component 1e-20 of the others
        const o = fromOutside().map(Math.fround);
        const target = a.map((x, k) => (x + b[k]! + c[k]!) / 3);
        const d = target.map((x, k) => Math.fround(x - o[k]!));
        const pick = n % 4;
        if (pick === 0) d[n % 3] = 0;
        else if (pick === 1) {
          d[n % 3] = 0;
          d[(n + 1) % 3] = 0;
          o[n % 3] = Math.fround(target[n % 3]!);
          o[(n + 1) % 3] = Math.fround(target[(n + 1) % 3]!);
        } else if (pick === 2) d[n % 3] = Math.fround(1e-20 * Math.sign(d[n % 3]! || 1));
        push(kind, o, d);
      }
    }
  }
  return { kinds, data: Float32Array.from(data) };
}

interface Hit {
  triangle: number;
  t: number;
  u: number;
  v: number;
  w: number;
}

/** The CPU's nearest hits: bvh.raycast (float64; brute force's, batch.raycastMesh's js backend, bit for bit). */
function cpuHits(mesh: Mesh, tree: Tree, rays: Rays): Hit[] {
  const out = new Float64Array(4);
  const hits: Hit[] = [];
  for (let r = 0; r < rays.kinds.length; r++) {
    const d = rays.data.subarray(8 * r, 8 * r + 8);
    const triangle = bvh.raycast(out, [d[0]!, d[1]!, d[2]!], [d[4]!, d[5]!, d[6]!], tree, mesh.positions, mesh.indices);
    hits.push(
      triangle < 0
        ? { triangle, t: 0, u: 0, v: 0, w: 0 }
        : { triangle, t: out[0]!, u: out[1]!, v: out[2]!, w: out[3]! },
    );
  }
  return hits;
}

function decodeHits(b64: string, n: number): Hit[] {
  const bytes = Buffer.from(b64, "base64");
  const f = new Float32Array(bytes.buffer, bytes.byteOffset, 5 * n);
  const i = new Int32Array(bytes.buffer, bytes.byteOffset, 5 * n);
  return Array.from({ length: n }, (_, k) => ({
    t: f[5 * k]!,
    u: f[5 * k + 1]!,
    v: f[5 * k + 2]!,
    w: f[5 * k + 3]!,
    triangle: i[5 * k + 4]!,
  }));
}

/** The GPU's hits: the arrays of bvh.wgslArrays (or, for a tree that does not fit the mesh, the same four by hand). */
async function gpuHits(mesh: Mesh, tree: Tree, rays: Rays, code: string): Promise<Hit[]> {
  let arrays: Pick<bvh.WgslArrays, "nodes" | "items" | "positions" | "indices" | "indexFormat">;
  try {
    arrays = bvh.wgslArrays(tree, mesh.positions, mesh.indices);
  } catch {
    const indexFormat = mesh.indices === undefined ? 0 : mesh.indices instanceof Uint16Array ? 16 : 32;
    arrays = { ...tree, positions: mesh.positions, indices: mesh.indices ?? new Uint32Array(1), indexFormat };
  }
  const job: GpuJob = {
    code,
    indexFormat: arrays.indexFormat,
    buffers: [arrays.nodes, arrays.items, arrays.positions, arrays.indices].map(base64),
    rays: base64(rays.data),
    rayCount: rays.kinds.length,
  };
  return decodeHits(await page.evaluate(castOnGpu, job), rays.kinds.length);
}

// ---------------------------------------------------------------------------------------------
// The float32 bounds.

const ULP = 2 ** -24;

/** The triangle's unit normal, its least height and longest edge, and the largest |coordinate| of its corners. */
function shape(mesh: Mesh, triangle: number): { n: number[]; h: number; longest: number; size: number } {
  const [a, b, c] = corners(mesh, triangle) as [number[], number[], number[]];
  const e1 = b.map((x, k) => x - a[k]!);
  const e2 = c.map((x, k) => x - a[k]!);
  const e3 = c.map((x, k) => x - b[k]!);
  const n = [e1[1]! * e2[2]! - e1[2]! * e2[1]!, e1[2]! * e2[0]! - e1[0]! * e2[2]!, e1[0]! * e2[1]! - e1[1]! * e2[0]!];
  const area2 = Math.hypot(...n);
  const longest = Math.max(Math.hypot(...e1), Math.hypot(...e2), Math.hypot(...e3));
  return {
    n: n.map((x) => x / area2),
    h: area2 / longest,
    longest,
    size: Math.max(...a.map(Math.abs), ...b.map(Math.abs), ...c.map(Math.abs)),
  };
}

/**
 * |Δt| and |Δweight| allowed for ray r on triangle, as WGSL_RAYCAST_MAX_ULPS states them: with
 * δ = WGSL_RAYCAST_MAX_ULPS · 2⁻²⁴ · L, |Δt| ≤ δ / (‖d‖∞ · cos'), cos' the cosine between the ray and
 * the normal less the angle δ / h the normal can turn by (h the least height), and never more than
 * the triangle's size, (longest edge + 2δ) / ‖d‖; |Δweight| ≤ δ / (h · cos').
 */
function bounds(mesh: Mesh, rays: Rays, r: number, triangle: number): { t: number; weight: number } {
  const d = rays.data.subarray(8 * r, 8 * r + 8);
  const o = [d[0]!, d[1]!, d[2]!];
  const dir = [d[4]!, d[5]!, d[6]!];
  const { n, h, longest, size } = shape(mesh, triangle);
  const delta = bvh.WGSL_RAYCAST_MAX_ULPS * ULP * (Math.max(...o.map(Math.abs)) + size);
  const cos = Math.abs(n[0]! * dir[0]! + n[1]! * dir[1]! + n[2]! * dir[2]!) / Math.hypot(...dir) - delta / h;
  const t = cos > 0 ? delta / (Math.max(...dir.map(Math.abs)) * cos) : Number.POSITIVE_INFINITY;
  return {
    t: Math.min(t, (longest + 2 * delta) / Math.hypot(...dir)),
    weight: cos > 0 ? delta / (h * cos) : Number.POSITIVE_INFINITY,
  };
}

/** Whether triangles a and b share a corner (within 2⁻²⁰ of its size: seams repeat vertices a rounding apart). */
function sharesVertex(mesh: Mesh, a: number, b: number): boolean {
  const ours = corners(mesh, a);
  return corners(mesh, b).some((p) =>
    ours.some((q) => Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!, p[2]! - q[2]!) <= 2 ** -20 * (1 + Math.hypot(...q))),
  );
}

interface KindCounts {
  rays: number;
  cpuHits: number;
  /** the same triangle */
  same: number;
  /** another triangle sharing a corner, at the same t within the bound */
  neighbour: number;
  /** another triangle elsewhere: the nearer of the two hits was at an edge the other side passed */
  other: number;
  /** one side hit (at an edge), the other missed */
  hitMiss: number;
  /** the largest |Δt| on the same triangle or a neighbour, as a share of the bound */
  worstT: number;
}

/**
 * Compares the GPU's hits with the CPU's ray by ray, and fails on what the float32 bounds exclude:
 * on the same triangle, t must agree within the bound; where the triangles differ, or one side
 * misses, the nearer hit must lie within the weight bound of its triangle's edges (a hit that
 * float32 and float64 may see on either side of an edge; a neighbour then takes the ray, or, at a
 * silhouette, the surface behind or nothing).
 */
function compare(mesh: Mesh, rays: Rays, cpu: Hit[], gpu: Hit[]): Record<string, KindCounts> {
  const counts: Record<string, KindCounts> = {};
  const fail: string[] = [];
  const marginal = (r: number, hit: Hit) => Math.min(hit.u, hit.v, hit.w) <= bounds(mesh, rays, r, hit.triangle).weight;
  for (let r = 0; r < cpu.length; r++) {
    const kind = rays.kinds[r]!;
    counts[kind] ??= { rays: 0, cpuHits: 0, same: 0, neighbour: 0, other: 0, hitMiss: 0, worstT: 0 };
    const c = counts[kind];
    c.rays++;
    const h = cpu[r]!;
    const g = gpu[r]!;
    if (h.triangle >= 0) c.cpuHits++;
    const say = (what: string) =>
      fail.push(`${mesh.name}, ${kind} ray ${r}: ${what}; cpu ${JSON.stringify(h)}, gpu ${JSON.stringify(g)}`);
    if (h.triangle < 0 && g.triangle < 0) continue;
    if (h.triangle < 0 || g.triangle < 0) {
      c.hitMiss++;
      if (!marginal(r, h.triangle >= 0 ? h : g)) say("a hit against a miss, away from the hit's edges");
      continue;
    }
    const bc = bounds(mesh, rays, r, h.triangle);
    if (g.triangle === h.triangle) {
      c.same++;
      const ratio = Math.abs(g.t - h.t) / bc.t;
      c.worstT = Math.max(c.worstT, ratio);
      if (!(ratio <= 1)) say(`t off by ${ratio.toFixed(2)} of the bound`);
      continue;
    }
    const nearer = g.t < h.t ? g : h;
    if (!marginal(r, nearer)) {
      say(`another triangle, where the nearer hit (${nearer === g ? "gpu" : "cpu"}) is clear of its edges`);
      continue;
    }
    const ratio = Math.abs(g.t - h.t) / Math.max(bc.t, bounds(mesh, rays, r, g.triangle).t);
    if (sharesVertex(mesh, h.triangle, g.triangle) && ratio <= 1) {
      c.neighbour++;
      c.worstT = Math.max(c.worstT, ratio);
    } else c.other++;
  }
  expect(fail.slice(0, 10)).toEqual([]);
  return counts;
}

function report(mesh: Mesh, tree: Tree, counts: Record<string, KindCounts>): void {
  const rows = Object.entries(counts).map(
    ([kind, c]) =>
      `${kind}: ${c.rays} rays, ${c.cpuHits} CPU hits; same triangle ${c.same}, neighbour ${c.neighbour}, ` +
      `other ${c.other}, hit vs miss ${c.hitMiss}; largest |Δt| ${c.worstT.toFixed(3)} of the bound`,
  );
  console.log(`${mesh.name} (${tree.itemCount} triangles, ${tree.nodes.length / 28} nodes):\n  ${rows.join("\n  ")}`);
}

function sameBits(a: Hit[], b: Hit[]): number {
  let differ = 0;
  for (let k = 0; k < a.length; k++) {
    const x = a[k]!;
    const y = b[k]!;
    if (
      x.triangle !== y.triangle ||
      !Object.is(x.t, y.t) ||
      !Object.is(x.u, y.u) ||
      !Object.is(x.v, y.v) ||
      !Object.is(x.w, y.w)
    )
      differ++;
  }
  return differ;
}

// ---------------------------------------------------------------------------------------------

const knotSmall = torusKnot(100, 16);
const knotLarge = torusKnot(1000, 50);
const blob = scannedBlob(120, 200, 5);
const field = scanned(260, 200, 11);
const degenerate = withDegenerates(3);

/** Points on the knot's centre curve (three.js's TorusKnotGeometry(1, 0.3, …, 2, 3)): inside the tube. */
function knotInside(seed: number): () => number[] {
  const random = seeded(seed);
  return () => {
    const u = 4 * Math.PI * random();
    const r = (2 + Math.cos(1.5 * u)) * 0.5;
    return [r * Math.cos(u), r * Math.sin(u), Math.sin(1.5 * u) * 0.5];
  };
}

function blobInside(seed: number): () => number[] {
  const random = seeded(seed);
  return () => [0, 1, 2].map(() => 0.6 * random() - 0.3);
}

const MESHES: Mesh[] = [
  {
    name: "torus knot 100×16, Uint16 indices",
    positions: knotSmall.positions,
    indices: Uint16Array.from(knotSmall.indices),
    inside: knotInside(1),
  },
  {
    name: "torus knot 1000×50, Uint32 indices",
    positions: knotLarge.positions,
    indices: knotLarge.indices,
    inside: knotInside(2),
  },
  {
    name: "scanned blob 120×200, Uint16 indices",
    positions: blob.positions,
    indices: blob.indices,
    inside: blobInside(3),
  },
  {
    name: "scanned field 260×200, no indices",
    positions: unindexed(field),
    indices: undefined,
  },
  {
    name: "sphere with degenerate triangles, Uint32 indices",
    positions: degenerate.positions,
    indices: degenerate.indices,
    inside: blobInside(4),
  },
];

const COUNTS: Record<Kind, number> = {
  interior: 800,
  vertex: 400,
  edge: 400,
  random: 400,
  inside: 200,
  axis: 200,
  insideVertex: 300,
  insideEdge: 300,
};

/** Each mesh's tree, rays, and the CPU's and the GPU's nearest hits, computed once. */
interface Cast {
  tree: Tree;
  rays: Rays;
  cpu: Hit[];
  gpu: Hit[];
}
const casts = new Map<Mesh, Cast>();

async function cast(mesh: Mesh): Promise<Cast> {
  const done = casts.get(mesh);
  if (done) return done;
  const tree = bvh.buildMesh(mesh.positions, mesh.indices);
  const rays = makeRays(mesh, COUNTS, 100 + MESHES.indexOf(mesh));
  let start = performance.now();
  const cpu = cpuHits(mesh, tree, rays);
  const cpuMs = performance.now() - start;
  start = performance.now();
  const gpu = await gpuHits(mesh, tree, rays, shader("nearest"));
  console.log(
    `${mesh.name}: ${rays.kinds.length} rays, CPU ${cpuMs.toFixed(0)} ms, GPU ${(performance.now() - start).toFixed(0)} ms`,
  );
  const result = { tree, rays, cpu, gpu };
  casts.set(mesh, result);
  return result;
}

/** About n rays spread over a set (every kind), and their numbers in it. */
function sampleRays(rays: Rays, n: number): { rays: Rays; at: number[] } {
  const step = Math.max(1, Math.ceil(rays.kinds.length / n));
  const at = rays.kinds.map((_, r) => r).filter((r) => r % step === 0);
  const data = new Float32Array(8 * at.length);
  at.forEach((r, k) => {
    data.set(rays.data.subarray(8 * r, 8 * r + 8), 8 * k);
  });
  return { rays: { kinds: at.map((r) => rays.kinds[r]!), data }, at };
}

describe("bvh.WGSL_RAYCAST in WebGPU (headless Chromium, SwiftShader)", () => {
  for (const mesh of MESHES) {
    it(`${mesh.name}: the CPU's hits, within the float32 bounds`, async () => {
      const { tree, rays, cpu, gpu } = await cast(mesh);
      const counts = compare(mesh, rays, cpu, gpu);
      report(mesh, tree, counts);
      // rays aimed at interiors, and from inside a closed mesh, hit where the CPU does
      expect(counts.interior!.same).toBeGreaterThan(0.95 * counts.interior!.cpuHits);
      // from inside a closed mesh, every ray hits: through vertices and edges too (watertight)
      if (mesh.inside) expect(gpu.filter((g, r) => rays.kinds[r]!.startsWith("inside") && g.triangle < 0)).toEqual([]);
      expect(errors).toEqual([]);
    });
  }

  for (const mesh of MESHES) {
    it(`${mesh.name}: loses no hit to its box tests (brute force with the same triangle test gives the same bits), nor with a 4-entry stack (its linear-scan fallback)`, async () => {
      const { tree, rays, gpu } = await cast(mesh);
      // brute force costs rays × triangles: a few dozen rays on the large meshes
      const some = sampleRays(rays, Math.floor(3e6 / tree.itemCount));
      const few = sampleRays(rays, 1200);
      let start = performance.now();
      const brute = await gpuHits(mesh, tree, some.rays, shader("brute"));
      const bruteMs = performance.now() - start;
      start = performance.now();
      const small = await gpuHits(
        mesh,
        tree,
        few.rays,
        `${bvh.wgslBindings()}${smallStack()}${RAYS_AND_HITS}${MAIN.nearest}`,
      );
      const smallMs = performance.now() - start;
      const bruteDiffer = sameBits(
        brute,
        some.at.map((r) => gpu[r]!),
      );
      const smallDiffer = sameBits(
        small,
        few.at.map((r) => gpu[r]!),
      );
      console.log(
        `${mesh.name}: brute force on ${some.at.length} rays (${bruteMs.toFixed(0)} ms) differs from the BVH on ` +
          `${bruteDiffer}; a 4-entry stack on ${few.at.length} rays (${smallMs.toFixed(0)} ms) differs on ${smallDiffer}`,
      );
      expect(bruteDiffer).toBe(0);
      expect(smallDiffer).toBe(0);
      expect(errors).toEqual([]);
    });
  }

  it("bvhRaycastAny: true with tMax at the nearest hit's t, false just below it and for rays that miss", async () => {
    for (const mesh of MESHES.slice(0, 3)) {
      const { tree, rays, gpu } = await cast(mesh);
      const at = { kinds: rays.kinds, data: rays.data.slice() };
      const below = { kinds: rays.kinds, data: rays.data.slice() };
      const expected: boolean[][] = [[], []];
      for (let r = 0; r < gpu.length; r++) {
        const t = gpu[r]!.triangle >= 0 ? gpu[r]!.t : 3.4e38;
        at.data[8 * r + 3] = t;
        // the next float32 below t (t > 0 here: origins are off the surface)
        below.data[8 * r + 3] = t;
        const bits = new Uint32Array(below.data.buffer, 4 * (8 * r + 3), 1);
        bits[0]! -= 1;
        expected[0]!.push(gpu[r]!.triangle >= 0);
        expected[1]!.push(false);
      }
      const anyAt = await gpuHits(mesh, tree, at, shader("any"));
      const anyBelow = await gpuHits(mesh, tree, below, shader("any"));
      expect(anyAt.map((h) => h.triangle >= 0)).toEqual(expected[0]);
      expect(anyBelow.map((h) => h.triangle >= 0)).toEqual(expected[1]);
    }
    expect(errors).toEqual([]);
  });

  it("a direction scaled by 2¹⁰ or 2⁻¹⁰ gives the same triangle and weights, and t scaled exactly", async () => {
    const mesh = MESHES[0]!;
    const { tree, rays, gpu } = await cast(mesh);
    for (const factor of [1024, 1 / 1024]) {
      const scaled = { kinds: rays.kinds, data: rays.data.slice() };
      for (let r = 0; r < gpu.length; r++) for (let k = 4; k < 7; k++) scaled.data[8 * r + k]! *= factor;
      const hits = await gpuHits(mesh, tree, scaled, shader("nearest"));
      expect(
        sameBits(
          hits.map((h) => ({ ...h, t: Math.fround(h.t * factor) })),
          gpu,
        ),
      ).toBe(0);
    }
  });

  it("degenerate rays miss: a zero, NaN or infinite direction, a NaN or infinite origin, a NaN or negative tMax, a direction out of 2⁻⁶⁰ … 2⁶⁰; tMax 0 misses from off the surface", async () => {
    const mesh = MESHES[0]!;
    const { tree } = await cast(mesh);
    const good = { o: [3, 0.2, 0.1], d: [-1, 0, 0] };
    const cases: Array<{ o: number[]; d: number[]; tMax?: number; name: string; hit: boolean }> = [
      { ...good, name: "the good ray", hit: true },
      { o: good.o, d: [0, 0, 0], name: "zero direction", hit: false },
      { o: good.o, d: [Number.NaN, 0, 0], name: "NaN direction", hit: false },
      { o: good.o, d: [-Infinity, 0, 0], name: "infinite direction", hit: false },
      { o: [Number.NaN, 0.2, 0.1], d: good.d, name: "NaN origin", hit: false },
      { o: [Infinity, 0.2, 0.1], d: good.d, name: "infinite origin", hit: false },
      { ...good, tMax: Number.NaN, name: "NaN tMax", hit: false },
      { ...good, tMax: -1, name: "negative tMax", hit: false },
      { ...good, tMax: 0, name: "tMax 0", hit: false },
      { o: good.o, d: [-1e-19, 0, 0], name: "direction 1e-19", hit: false },
      { o: good.o, d: [-1e19, 0, 0], name: "direction 1e19", hit: false },
      { o: good.o, d: [-1e-17, 0, 0], name: "direction 1e-17", hit: true },
      { o: good.o, d: [-1e18, 0, 0], name: "direction 1e18", hit: true },
    ];
    const rays: Rays = {
      kinds: cases.map(() => "random"),
      data: Float32Array.from(cases.flatMap((c) => [...c.o, c.tMax ?? 3.4e38, ...c.d, 0])),
    };
    const nearest = await gpuHits(mesh, tree, rays, shader("nearest"));
    const any = await gpuHits(mesh, tree, rays, shader("any"));
    expect(cases.map((c, k) => [c.name, nearest[k]!.triangle >= 0, any[k]!.triangle >= 0])).toEqual(
      cases.map((c) => [c.name, c.hit, c.hit]),
    );
    // a miss gives zeros
    expect(nearest.filter((h) => h.triangle < 0).every((h) => h.t === 0 && h.u === 0 && h.v === 0 && h.w === 0)).toBe(
      true,
    );
  });

  it("ends on a tree built for other positions and on a buffer of random words, with triangle numbers in range or −1", async () => {
    const mesh = MESHES[0]!;
    const { rays } = await cast(mesh);
    const other = bvh.buildMesh(MESHES[2]!.positions, MESHES[2]!.indices);
    const random = seeded(9);
    const words = Uint32Array.from({ length: 28 * 200 }, () => Math.floor(random() * 2 ** 32));
    // words of every kind: small child indices, leaves, empty slots
    for (let k = 0; k < words.length; k++) {
      if (k % 28 >= 24) words[k] = [k % 300, 0x80000000 | (k % 97), 0x80000000, words[k]!][k % 4]!;
    }
    const garbage: Tree = { ...other, nodes: new Float32Array(words.buffer), links: words, items: other.items };
    for (const tree of [other, garbage]) {
      const hits = await gpuHits(mesh, tree, rays, shader("nearest"));
      const triangles = mesh.indices!.length / 3;
      expect(hits.every((h) => h.triangle >= -1 && h.triangle < Math.max(triangles, tree.itemCount))).toBe(true);
    }
    expect(errors).toEqual([]);
  });

  it("edge functions have the exact sign (integer arithmetic where float32 cannot tell), and edge(q, p) the opposite one", async () => {
    const random = seeded(17);
    const f = Math.fround;
    const magnitude = (lo: number, hi: number) =>
      f((random() < 0.5 ? -1 : 1) * 2 ** (lo + (hi - lo) * random()) * (1 + random()));
    const cases: number[][] = [];
    const nudge = (x: number, k: number) => {
      const a = new Float32Array([x]);
      new Int32Array(a.buffer)[0]! += k;
      return a[0]!;
    };
    for (let n = 0; n < 6000; n++) {
      const kind = n % 6;
      if (kind < 3) {
        // products equal after rounding, or a few ulps apart: where float32's difference says nothing
        const lo = kind === 2 ? -66 : -40;
        const hi = kind === 2 ? -60 : 40;
        const [px, qy, py] = [magnitude(lo, hi), magnitude(lo, hi), magnitude(lo, hi)];
        cases.push([px, py, nudge(f((px * qy) / py), Math.floor(random() * 5) - 2), qy]);
      } else if (kind === 3) {
        // exactly equal products from swapped factors, and zeros of either sign
        const [a, b] = [magnitude(-40, 40), magnitude(-40, 40)];
        cases.push(random() < 0.5 ? [a, b, a, b] : [a, random() < 0.5 ? 0 : -0, b, 0]);
      } else {
        cases.push([magnitude(-40, 40), magnitude(-40, 40), magnitude(-40, 40), magnitude(-40, 40)]);
      }
    }
    const data = Float32Array.from(cases.flatMap((c) => [...c, 0, 0, 0, 0]));
    const code = `${bvh.wgslBindings()}${bvh.WGSL_RAYCAST}${RAYS_AND_HITS}
@compute @workgroup_size(64) fn main(@builtin(global_invocation_id) id: vec3u) {
  let i = firstRay + id.x;
  if (i >= arrayLength(&rays)) { return; }
  let c = rays[i];
  hits[i] = BvhHit(bvh_edge(c.origin.x, c.origin.y, c.origin.z, c.tMax), bvh_edge(c.origin.z, c.tMax, c.origin.x, c.origin.y), 0.0, 0.0, 0);
}`;
    const job: GpuJob = {
      code,
      indexFormat: 32,
      buffers: [new Float32Array(28), new Uint32Array(1), new Float32Array(3), new Uint32Array(1)].map(base64),
      rays: base64(data),
      rayCount: cases.length,
    };
    const out = decodeHits(await page.evaluate(castOnGpu, job), cases.length);
    let wrong = 0;
    let unsure = 0;
    for (let k = 0; k < cases.length; k++) {
      const [px, py, qx, qy] = cases[k]!.map((x) => Math.fround(x)) as [number, number, number, number];
      const d = sub(mul(exact(px), exact(qy)), mul(exact(py), exact(qx)));
      const want = Math.sign(Number(d.n)) * Math.sign(Number(d.d));
      if (Math.sign(out[k]!.t) !== want || Math.sign(out[k]!.u) !== -want) wrong++;
      // cases where the plain float32 difference has not the exact sign: the integer path decided
      const e = Math.fround(Math.fround(px * qy) - Math.fround(py * qx));
      if (Math.sign(e) !== want) unsure++;
    }
    console.log(
      `edge signs: ${cases.length} cases, ${unsure} where float32's own difference has another sign, ${wrong} wrong`,
    );
    expect(unsure).toBeGreaterThan(500);
    expect(wrong).toBe(0);
    expect(errors).toEqual([]);
  });

  it("the compute shader of docs/bvh-webgpu.md, as it is there, gives bvhRaycast's hits", async () => {
    const doc = readFileSync(new URL("../../docs/bvh-webgpu.md", import.meta.url), "utf8");
    const example = doc.match(/```wgsl\n([\s\S]*?)```/)![1]!;
    expect(example).toContain("bvhRaycast(ray.origin, ray.direction, ray.tMax)");
    const mesh = MESHES[0]!;
    const { tree, rays, gpu } = await cast(mesh);
    expect(rays.kinds.length).toBeLessThanOrEqual(4096); // one dispatch: the example has no first-ray offset
    const hits = await gpuHits(mesh, tree, rays, bvh.wgslBindings(0, 0) + bvh.WGSL_RAYCAST + example);
    expect(sameBits(hits, gpu)).toBe(0);
    expect(errors).toEqual([]);
  });

  it("an empty mesh misses everything; one triangle, and all triangles in one point, give the CPU's answers", async () => {
    const one = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const point = new Float32Array(27).fill(0.25);
    const meshes: Mesh[] = [
      { name: "empty", positions: new Float32Array(0), indices: new Uint32Array(0) },
      { name: "one triangle", positions: one, indices: undefined },
      { name: "one triangle, Uint16", positions: one, indices: new Uint16Array([0, 1, 2]) },
      { name: "three triangles in one point", positions: point, indices: undefined },
    ];
    const rays: Rays = { kinds: [], data: new Float32Array(0) };
    const data: number[] = [];
    const random = seeded(21);
    for (let k = 0; k < 64; k++) {
      rays.kinds.push("random");
      const target = [random(), random(), 0];
      data.push(0.25, 0.25, 2, 3.4e38, target[0]! - 0.25, target[1]! - 0.25, -2, 0);
    }
    rays.data = Float32Array.from(data);
    for (const mesh of meshes) {
      const tree = bvh.buildMesh(mesh.positions, mesh.indices);
      const gpu = await gpuHits(mesh, tree, rays, shader("nearest"));
      const cpu = cpuHits(mesh, tree, rays);
      expect(
        gpu.map((h) => h.triangle),
        mesh.name,
      ).toEqual(cpu.map((h) => h.triangle));
      if (mesh.name === "empty" || mesh.name.startsWith("three")) expect(gpu.every((h) => h.triangle < 0)).toBe(true);
      else expect(gpu.some((h) => h.triangle === 0)).toBe(true);
    }
    expect(errors).toEqual([]);
  });

  it("the playground's BVH step casts each pick on the GPU too: the CPU's triangle where the hit is clear of edges", async () => {
    await buildPlayground();
    const docs = await serve({ port: 0 });
    const p = await browser.newPage({ viewport: { width: 1440, height: 1000 } });
    const pageErrors: string[] = [];
    p.on("pageerror", (e) => pageErrors.push(String(e)));
    try {
      await p.goto(`${docs.url}playground/`);
      await p.click("#bvh-open");
      const state = () => p.$eval("#bvh-step", (e) => ({ ...(e as HTMLElement).dataset }) as Record<string, string>);
      await p.waitForFunction(() => document.querySelector<HTMLElement>("#bvh-step")!.dataset.gpu, null, {
        timeout: 120_000,
      });
      expect((await state()).gpu).toBe("ready");
      const knot = BVH_MESHES.knot.make();
      const tree = bvh.buildMesh(knot.positions, knot.indices);
      const cam = bvhCamera(Number((await state()).yaw));
      const box = (await p.locator("#bvh-overlay").boundingBox())!;
      let same = 0;
      let clear = 0;
      for (let k = 0; k < 12; k++) {
        const v = Math.floor(((k + 0.5) / 12) * (knot.positions.length / 3));
        const w = vec3.projectNO(
          vec3.create(),
          knot.positions.subarray(3 * v, 3 * v + 3) as never,
          cam.viewProjection,
          cam.viewport,
        );
        if (!w || w[0] < 20 || w[0] > BVH_VIEW_W - 20 || w[1] < 20 || w[1] > BVH_VIEW_H - 20) continue;
        const before = Number((await state()).gpuPicks ?? 0);
        await p.mouse.move(box.x + w[0], box.y + BVH_VIEW_H - w[1]);
        await p.waitForFunction(
          (n) => Number(document.querySelector<HTMLElement>("#bvh-step")!.dataset.gpuPicks ?? 0) > n,
          before,
        );
        const d = await state();
        if (d.gpuWindow !== d.window) continue; // a later move overtook this cast
        const [x, y] = JSON.parse(d.window!) as [number, number];
        const cpu = bvhPick(cam, tree, knot, x, y)!;
        expect(Number(d.triangle)).toBe(cpu.triangle);
        if (cpu.triangle < 0) continue;
        if (Math.min(cpu.hit[1]!, cpu.hit[2]!, cpu.hit[3]!) > 1e-3) {
          clear++;
          expect(Number(d.gpuTriangle)).toBe(cpu.triangle);
          const t = (JSON.parse(d.gpuHit!) as number[])[0]!;
          // within WGSL_RAYCAST_MAX_ULPS as bounds() states it for this ray
          const ray: Rays = { kinds: [], data: Float32Array.from([...cpu.origin, 0, ...cpu.direction, 0]) };
          const mesh: Mesh = { name: "knot", positions: knot.positions, indices: knot.indices };
          expect(Math.abs(t - cpu.hit[0]!)).toBeLessThanOrEqual(bounds(mesh, ray, 0, cpu.triangle).t);
        }
        if (Number(d.gpuTriangle) === cpu.triangle) same++;
      }
      console.log(
        `playground BVH step on WebGPU: ${same} GPU picks the CPU's triangle, ${clear} of them clear of edges`,
      );
      expect(clear).toBeGreaterThan(3);
      expect(await p.textContent("#bvh-gpu")).toContain("On the GPU (bvh.WGSL_RAYCAST, float32): triangle");
      mkdirSync(RESULTS, { recursive: true });
      await p.locator("#bvh-step").screenshot({ path: join(RESULTS, "playground-bvh-webgpu.png") });
      expect(pageErrors).toEqual([]);
    } finally {
      await docs.close();
    }
  });
});
