/// <reference types="@webgpu/types" />
/**
 * glmx's matrices through real WebGPU: the pinned headless Chromium of test/browser/chromium.ts
 * with WebGPU on SwiftShader (WEBGPU_ARGS), a blank page served from localhost (a secure
 * context, which navigator.gpu needs). Matrices are computed here with glmx (src/), sent to
 * the page, drawn, and the colour and depth32float attachments read back. Shows that
 * (a) the GPU puts points where glmx's projection says, at the depth it says (ZO and
 *     reverse-Z), (b) mat3.normalFromMat4Padded's 12 floats arrive intact as a WGSL
 *     mat3x3<f32> through a uniform buffer (and 9 packed floats would not), and
 * (c) reverse-Z with depth compare "greater" keeps two surfaces apart at a distance where
 *     the standard ZO mapping with the same depth32float buffer cannot tell them apart.
 * Then the playground on WebGPU: it says so, draws what its WebGL renderer draws, its depth
 * view shows glmx's figures, and a screenshot goes to test-results/playground-webgpu.png; and,
 * in a browser whose GPU process has Vulkan (WEBGPU_CANVAS_ARGS), its visible WebGPU canvas
 * presents: the composited pixels (test-results/playground-webgpu-canvas.png) are its frame.
 */
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { type Browser, chromium, type Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { depthStep, projections } from "../../docs/playground/src/depth-view.js";
import { buildPlayground } from "../../scripts/build-playground.mjs";
import { serve } from "../../scripts/serve.mjs";
import * as glMatrix from "../../src/common.js";
import * as mat3 from "../../src/mat3.js";
import * as mat4 from "../../src/mat4.js";
import * as quat from "../../src/quat.js";
import { seeded } from "../harness/seeded.js";
import { ulpDistance } from "../harness/ulp.js";
import { browserLaunchOptions, WEBGPU_ARGS, WEBGPU_CANVAS_ARGS } from "./chromium.js";

const HERE = fileURLToPath(new URL(".", import.meta.url));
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
  await page.goto(`${server.url}webgpu.html`);
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

// ---------------------------------------------------------------------------------------------
// What runs in the page. One self-contained function (page.evaluate sends its source text).

/** A draw: vertices (x, y, z) and a colour index per vertex, through `mvp`, into a size² target. */
interface DrawJob {
  kind: "draw";
  size: number;
  mvp: number[];
  vertices: number[];
  colors: number[];
  topology: "point-list" | "triangle-list";
  /** Reverse-Z: depth cleared to 0, compare "greater"; else cleared to 1, compare "less". */
  reverse: boolean;
}
/** 12 floats into a uniform buffer read by WGSL as mat3x3<f32>; the shader writes back n[j][i]. */
interface Mat3Job {
  kind: "mat3";
  uniform: number[];
}
type Job = { kind: "adapter" } | DrawJob | Mat3Job;
interface AdapterInfo {
  vendor: string;
  architecture: string;
  description: string;
}
/** Colour index (r + 256 g + 65536 b) and depth of each pixel, row 0 at the top. */
interface Frame {
  color: number[];
  depth: number[];
}

async function runOnGpu(job: Job): Promise<AdapterInfo | Frame | number[]> {
  const adapter = await navigator.gpu.requestAdapter();
  if (!adapter) throw new Error("navigator.gpu.requestAdapter() gave no adapter");
  if (job.kind === "adapter") {
    const { vendor, architecture, description } = adapter.info;
    return { vendor, architecture, description };
  }
  const device = await adapter.requestDevice();
  const read = async (source: GPUBuffer, bytes: number): Promise<ArrayBuffer> => {
    const staging = device.createBuffer({ size: bytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    const enc = device.createCommandEncoder();
    enc.copyBufferToBuffer(source, 0, staging, 0, bytes);
    device.queue.submit([enc.finish()]);
    await staging.mapAsync(GPUMapMode.READ);
    const copy = staging.getMappedRange().slice(0);
    staging.unmap();
    return copy;
  };
  if (job.kind === "mat3") {
    const module = device.createShaderModule({
      code: `
        @group(0) @binding(0) var<uniform> n: mat3x3<f32>;
        @group(0) @binding(1) var<storage, read_write> result: array<f32, 9>;
        @compute @workgroup_size(1) fn main() {
          for (var j = 0u; j < 3u; j++) { for (var i = 0u; i < 3u; i++) { result[3u * j + i] = n[j][i]; } }
        }`,
    });
    const pipeline = device.createComputePipeline({ layout: "auto", compute: { module, entryPoint: "main" } });
    const uniform = device.createBuffer({ size: 48, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(uniform, 0, new Float32Array(job.uniform));
    const result = device.createBuffer({ size: 36, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    const bind = device.createBindGroup({
      layout: pipeline.getBindGroupLayout(0),
      entries: [
        { binding: 0, resource: { buffer: uniform } },
        { binding: 1, resource: { buffer: result } },
      ],
    });
    const enc = device.createCommandEncoder();
    const pass = enc.beginComputePass();
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, bind);
    pass.dispatchWorkgroups(1);
    pass.end();
    device.queue.submit([enc.finish()]);
    return Array.from(new Float32Array(await read(result, 36)));
  }
  const { size } = job;
  const module = device.createShaderModule({
    code: `
      @group(0) @binding(0) var<uniform> mvp: mat4x4<f32>;
      struct Out { @builtin(position) position: vec4<f32>, @location(0) @interpolate(flat) color: u32 }
      @vertex fn vs(@location(0) p: vec3<f32>, @location(1) color: u32) -> Out {
        return Out(mvp * vec4<f32>(p, 1.0), color);
      }
      @fragment fn fs(@location(0) @interpolate(flat) color: u32) -> @location(0) vec4<f32> {
        return vec4<f32>(vec3<f32>(f32(color & 255u), f32((color >> 8u) & 255u), f32(color >> 16u)) / 255.0, 1.0);
      }`,
  });
  const pipeline = device.createRenderPipeline({
    layout: "auto",
    vertex: {
      module,
      entryPoint: "vs",
      buffers: [
        { arrayStride: 12, attributes: [{ shaderLocation: 0, offset: 0, format: "float32x3" }] },
        { arrayStride: 4, attributes: [{ shaderLocation: 1, offset: 0, format: "uint32" }] },
      ],
    },
    fragment: { module, entryPoint: "fs", targets: [{ format: "rgba8unorm" }] },
    primitive: { topology: job.topology },
    depthStencil: { format: "depth32float", depthWriteEnabled: true, depthCompare: job.reverse ? "greater" : "less" },
  });
  const buffer = (data: Float32Array<ArrayBuffer> | Uint32Array<ArrayBuffer>, usage: number) => {
    const b = device.createBuffer({ size: Math.max(4, data.byteLength), usage: usage | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(b, 0, data);
    return b;
  };
  const vertices = buffer(new Float32Array(job.vertices), GPUBufferUsage.VERTEX);
  const colors = buffer(new Uint32Array(job.colors), GPUBufferUsage.VERTEX);
  const mvp = buffer(new Float32Array(job.mvp), GPUBufferUsage.UNIFORM);
  const bind = device.createBindGroup({
    layout: pipeline.getBindGroupLayout(0),
    entries: [{ binding: 0, resource: { buffer: mvp } }],
  });
  const usage = GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC;
  const color = device.createTexture({ size: [size, size], format: "rgba8unorm", usage });
  const depth = device.createTexture({ size: [size, size], format: "depth32float", usage });
  const enc = device.createCommandEncoder();
  const pass = enc.beginRenderPass({
    colorAttachments: [{ view: color.createView(), clearValue: [0, 0, 0, 1], loadOp: "clear", storeOp: "store" }],
    depthStencilAttachment: {
      view: depth.createView(),
      depthClearValue: job.reverse ? 0 : 1,
      depthLoadOp: "clear",
      depthStoreOp: "store",
    },
  });
  pass.setPipeline(pipeline);
  pass.setBindGroup(0, bind);
  pass.setVertexBuffer(0, vertices);
  pass.setVertexBuffer(1, colors);
  pass.draw(job.vertices.length / 3);
  pass.end();
  const bytes = size * size * 4; // rows of size · 4 bytes: size a multiple of 64 keeps them 256-byte aligned
  const colorOut = device.createBuffer({ size: bytes, usage: GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST });
  const depthOut = device.createBuffer({ size: bytes, usage: GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST });
  enc.copyTextureToBuffer({ texture: color }, { buffer: colorOut, bytesPerRow: size * 4 }, [size, size]);
  enc.copyTextureToBuffer({ texture: depth, aspect: "depth-only" }, { buffer: depthOut, bytesPerRow: size * 4 }, [
    size,
    size,
  ]);
  device.queue.submit([enc.finish()]);
  const rgba = new Uint8Array(await read(colorOut, bytes));
  const index: number[] = [];
  for (let i = 0; i < rgba.length; i += 4) index.push(rgba[i]! + 256 * rgba[i + 1]! + 65536 * rgba[i + 2]!);
  return { color: index, depth: Array.from(new Float32Array(await read(depthOut, bytes))) };
}

/** Runs a job in the page; `R` is what that kind of job returns. */
const gpu = <R>(job: Job) => page.evaluate(runOnGpu, job) as Promise<R>;
const draw = (job: Omit<DrawJob, "kind">) => gpu<Frame>({ kind: "draw", ...job });

// ---------------------------------------------------------------------------------------------

describe("WebGPU in headless Chromium", () => {
  it("has a SwiftShader adapter", async () => {
    const info = await gpu<AdapterInfo>({ kind: "adapter" });
    console.log(`WebGPU adapter: ${JSON.stringify(info)}`);
    expect(`${info.architecture} ${info.description}`.toLowerCase()).toContain("swiftshader");
    expect(errors).toEqual([]);
  });

  it("(a) puts points at the pixels and depths glmx computes, ZO and reverse-Z", async () => {
    const size = 128;
    const view = mat4.lookAt(new Float32Array(16), [2, 1.5, 7], [0, 0, 0], [0, 1, 0]);
    const q = quat.fromEuler(quat.create(), 20, 30, 0);
    const model = mat4.fromRotationTranslationScale(new Float32Array(16), q, [0.2, -0.1, 0.3], [1.2, 0.8, 1]);
    const fovy = glMatrix.toRadian(50);
    const projections: Record<string, Float32Array> = {
      "perspectiveZO, far 50": mat4.perspectiveZO(new Float32Array(16), fovy, 1, 0.5, 50) as Float32Array,
      "perspectiveReverseZ, far Infinity": mat4.perspectiveReverseZ(new Float32Array(16), fovy, 1, 0.5),
      "frustumZO, far 50": mat4.frustumZO(new Float32Array(16), -0.25, 0.2, -0.22, 0.24, 0.5, 50),
      "frustumReverseZ, far 50": mat4.frustumReverseZ(new Float32Array(16), -0.25, 0.2, -0.22, 0.24, 0.5, 50),
    };
    const random = seeded(13);
    for (const [name, proj] of Object.entries(projections)) {
      const mvp = mat4.multiply(new Float32Array(16), proj, mat4.multiply(new Float32Array(16), view, model));
      // Points whose projection lies in the view, away from pixel edges (≥ 0.2 px), one per pixel.
      const kept: Array<{ p: number[]; px: number; py: number; depth: number; scale: number }> = [];
      const taken = new Set<number>();
      for (let k = 0; k < 600 && kept.length < 300; k++) {
        const p = [0, 1, 2].map(() => Math.fround(random() * 3 - 1.5));
        const row = (r: number) => mvp[r]! * p[0]! + mvp[r + 4]! * p[1]! + mvp[r + 8]! * p[2]! + mvp[r + 12]!;
        const abs = (r: number) =>
          Math.abs(mvp[r]! * p[0]!) +
          Math.abs(mvp[r + 4]! * p[1]!) +
          Math.abs(mvp[r + 8]! * p[2]!) +
          Math.abs(mvp[r + 12]!);
        const w = row(3);
        const [x, y, z] = [row(0) / w, row(1) / w, row(2) / w];
        const fx = ((x + 1) / 2) * size;
        const fy = ((1 - y) / 2) * size;
        const px = Math.floor(fx);
        const py = Math.floor(fy);
        const edge = (f: number) => f - Math.floor(f) < 0.2 || f - Math.floor(f) > 0.8;
        if (!(w > 0 && z > 0 && z < 1 && px >= 0 && px < size && py >= 0 && py < size) || edge(fx) || edge(fy))
          continue;
        if (taken.has(py * size + px)) continue;
        taken.add(py * size + px);
        // float32 rounding scale of z / w on the GPU: the z row's terms, and z times the w row's
        kept.push({ p, px, py, depth: z, scale: (abs(2) + Math.abs(z) * abs(3)) / Math.abs(w) });
      }
      expect(kept.length, name).toBeGreaterThan(150);
      const frame = await draw({
        size,
        mvp: Array.from(mvp),
        vertices: kept.flatMap((k) => k.p),
        colors: kept.map((_, i) => i + 1),
        topology: "point-list",
        reverse: name.includes("Reverse"),
      });
      let misplaced = 0;
      let worstDepth = 0;
      let worstRatio = 0;
      kept.forEach((k, i) => {
        const at = k.py * size + k.px;
        if (frame.color[at] !== i + 1) misplaced++;
        const diff = Math.abs(frame.depth[at]! - k.depth);
        worstDepth = Math.max(worstDepth, diff);
        // allowed: 4 float32 roundings of the scale in the GPU's dot products and divide, and the store
        worstRatio = Math.max(worstRatio, diff / (2 ** -24 * (4 * k.scale + 1)));
      });
      const drawn = frame.color.filter((c) => c !== 0).length;
      console.log(
        `(a) ${name}: ${kept.length} points, ${misplaced} misplaced, ${drawn} pixels drawn, ` +
          `largest |GPU depth − glmx depth| ${worstDepth.toExponential(2)} (${worstRatio.toFixed(3)} of the bound)`,
      );
      expect(misplaced, name).toBe(0);
      expect(drawn, name).toBe(kept.length);
      expect(worstRatio, name).toBeLessThanOrEqual(1);
    }
    expect(errors).toEqual([]);
  });

  it("(b) mat3.normalFromMat4Padded arrives intact as a WGSL mat3x3<f32> through a uniform buffer", async () => {
    const model = mat4.fromRotationTranslationScale(
      new Float32Array(16),
      quat.fromEuler(quat.create(), 35, -20, 10),
      [1, 2, 3],
      [2, 0.5, 1.5],
    );
    const normal = mat3.normalFromMat4(new Float32Array(9), model)!;
    const padded = mat3.normalFromMat4Padded(new Float32Array(12), model)!;
    const seen = await gpu<number[]>({ kind: "mat3", uniform: Array.from(padded) });
    console.log(`(b) normal matrix sent ${Array.from(normal)}, read back by the shader ${seen}`);
    expect(seen).toEqual(Array.from(normal)); // exact: float32 in, float32 out
    // The same 9 floats packed, as a mat3 is in memory, are read wrongly: the padding matters.
    const packed = [...Array.from(normal), 0, 0, 0];
    const garbled = await gpu<number[]>({ kind: "mat3", uniform: packed });
    expect(garbled).not.toEqual(Array.from(normal));
    expect(mat3.fromPadded(new Float32Array(9), padded)).toEqual(normal); // and reads back on the CPU
    expect(errors).toEqual([]);
  });

  describe("(c) two parallel surfaces δ apart at distance d, near 0.1, far 10000, depth32float", () => {
    const size = 64;
    const near = 0.1;
    const far = 10_000;
    const fovy = glMatrix.toRadian(60);
    /**
     * A square covering the whole view at z = −(distance + TILT · x): turned slightly (≈ 1°) so
     * that the depth varies across the pixels, which then round at different places.
     */
    const TILT = 0.02;
    const square = (distance: number) => {
      const s = distance * Math.tan(fovy / 2) * 1.5;
      const corners = [-s, -s, s, -s, s, s, -s, -s, s, s, -s, s];
      return corners.flatMap((v, i) => (i % 2 ? [v, -(distance + TILT * (corners[i - 1] as number))] : [v]));
    };
    const NEAR_COLOR = 1;
    const FAR_COLOR = 2;
    const centre = (size / 2) * size + size / 2;
    /**
     * Draws the far square first, then the near one: the share of pixels showing the near one,
     * and the depth each gets alone at the centre pixel.
     */
    async function nearShare(proj: Float32Array, reverse: boolean, d: number, delta: number) {
      const job = { size, mvp: Array.from(proj), topology: "triangle-list", reverse } as const;
      const vertices = [...square(d + delta), ...square(d)];
      const colors = [...Array(6).fill(FAR_COLOR), ...Array(6).fill(NEAR_COLOR)];
      const both = await draw({ ...job, vertices, colors });
      const alone = async (dist: number) =>
        (await draw({ ...job, vertices: square(dist), colors: Array(6).fill(NEAR_COLOR) })).depth[centre] as number;
      const nearDepth = await alone(d);
      const farDepth = await alone(d + delta);
      return {
        share: both.color.filter((c) => c === NEAR_COLOR).length / both.color.length,
        nearDepth,
        farDepth,
        apart: ulpDistance(nearDepth, farDepth, "f32"),
      };
    }
    const describeRun = (r: Awaited<ReturnType<typeof nearShare>>) =>
      `near surface on ${(100 * r.share).toFixed(1)}% of pixels; alone, depths ${r.nearDepth} (near) and ` +
      `${r.farDepth} (far), ${r.apart} float32 ulps apart`;
    const standard = mat4.perspectiveZO(new Float32Array(16), fovy, 1, near, far) as Float32Array;
    const reversed = mat4.perspectiveReverseZ(new Float32Array(16), fovy, 1, near, far);

    it("at d = 50, δ = 0.25 both mappings draw the near surface in front (the control)", async () => {
      for (const [name, proj, reverse] of [
        ["standard ZO, compare less", standard, false],
        ["reverse-Z, compare greater", reversed, true],
      ] as const) {
        const r = await nearShare(proj, reverse, 50, 0.25);
        console.log(`(c) d = 50, δ = 0.25, ${name}: ${describeRun(r)}`);
        expect(r.share, name).toBe(1);
      }
    });

    it("at d = 5000, δ = 0.25 standard ZO cannot tell the surfaces apart (the far one shows); reverse-Z can", async () => {
      const std = await nearShare(standard, false, 5000, 0.25);
      const rev = await nearShare(reversed, true, 5000, 0.25);
      console.log(`(c) d = 5000, δ = 0.25, standard ZO, compare less: ${describeRun(std)}`);
      console.log(`(c) d = 5000, δ = 0.25, reverse-Z, compare greater: ${describeRun(rev)}`);
      // Standard: depth ≈ 1 − near/d, where float32's spacing is 6e-8 and the surfaces differ
      // by 1e-9: their depths are the same float32 or neighbours, and the far one shows through.
      expect(std.apart).toBeLessThanOrEqual(1);
      expect(std.share).toBeLessThan(0.5);
      // Reverse-Z: depth ≈ near · (far/d − 1) / (far − near) = 1e-5, where float32's spacing is
      // 9e-13: the same 1e-9 is about a thousand ulps.
      expect(rev.apart).toBeGreaterThan(100);
      expect(rev.nearDepth).toBeGreaterThan(rev.farDepth);
      expect(rev.share).toBe(1);
      expect(errors).toEqual([]);
    });
  });
});

describe("the playground on WebGPU", () => {
  let docs: Awaited<ReturnType<typeof serve>>;
  beforeAll(async () => {
    await buildPlayground();
    docs = await serve({ port: 0 });
  });
  afterAll(async () => {
    await docs?.close();
  });
  const HASH = "#Ra:-1,0,1,1,2,1,60/E:30,90,10";

  /** Opens the playground with the URL query `query` (`?webgpu=off`: WebGL; `?webgpu=readback`). */
  async function open(query: string) {
    const p = await browser.newPage({ viewport: { width: 1440, height: 900 } });
    const pageErrors: string[] = [];
    p.on("console", (m) => {
      if (m.type() === "error") pageErrors.push(m.text());
    });
    p.on("pageerror", (e) => pageErrors.push(String(e)));
    await p.goto(`${docs.url}playground/${query}${HASH}`);
    await p.waitForFunction(() => Number(document.body.dataset.frame) > 0);
    return { p, pageErrors };
  }

  /** The 3D view's pixels as mean colours of 8 × 8 blocks, rows from the top. */
  const BLOCK = 8;
  async function blocks(p: Page): Promise<{ width: number; height: number; means: number[]; drawn: number }> {
    return p.evaluate(async (block) => {
      const canvas = document.querySelector<HTMLCanvasElement>("#gl")!;
      let width: number;
      let height: number;
      let rgba: Uint8Array;
      const scene = (window as unknown as { glmxPlayground: { scene: { backend: string } } }).glmxPlayground.scene;
      if (scene.backend === "webgpu") {
        ({ width, height, rgba } = await (
          scene as unknown as { capture(): Promise<{ width: number; height: number; rgba: Uint8Array }> }
        ).capture());
      } else {
        const gl = canvas.getContext(scene.backend as "webgl2" | "webgl") as WebGLRenderingContext;
        width = gl.drawingBufferWidth;
        height = gl.drawingBufferHeight;
        const up = new Uint8Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, up);
        rgba = new Uint8Array(up.length);
        for (let y = 0; y < height; y++)
          rgba.set(up.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
      }
      const means: number[] = [];
      const bg = [rgba[0]!, rgba[1]!, rgba[2]!];
      let drawn = 0;
      for (let i = 0; i < rgba.length; i += 4) {
        if (Math.abs(rgba[i]! - bg[0]!) + Math.abs(rgba[i + 1]! - bg[1]!) + Math.abs(rgba[i + 2]! - bg[2]!) > 12)
          drawn++;
      }
      for (let by = 0; by + block <= height; by += block) {
        for (let bx = 0; bx + block <= width; bx += block) {
          for (let c = 0; c < 3; c++) {
            let sum = 0;
            for (let y = by; y < by + block; y++)
              for (let x = bx; x < bx + block; x++) sum += rgba[(y * width + x) * 4 + c]!;
            means.push(sum / (block * block));
          }
        }
      }
      return { width, height, means, drawn };
    }, BLOCK);
  }

  it("renders through WebGPU with reverse-Z and says so; the frame matches its WebGL renderer's; screenshot saved", async () => {
    // Headless Chromium 143 on SwiftShader draws with WebGPU but loses the page's WebGPU
    // instance when a WebGPU canvas presents (see the last test), so this page shows the
    // WebGPU frames by readback into a 2D canvas: ?webgpu=readback.
    const gpu = await open("?webgpu=readback");
    expect(await gpu.p.evaluate(() => document.body.dataset.renderer)).toBe("webgpu");
    expect(await gpu.p.isVisible("#renderer")).toBe(true);
    expect(await gpu.p.textContent("#renderer")).toBe(
      "WebGPU (swiftshader), reverse-Z depth32float, shown by readback",
    );
    expect(await gpu.p.evaluate(() => document.body.dataset.presentation)).toBe("readback");
    const ours = await blocks(gpu.p);

    const gl = await open("?webgpu=off");
    expect(await gl.p.evaluate(() => document.body.dataset.renderer)).toBe("webgl2");
    expect(await gl.p.textContent("#renderer")).toContain("WebGL 2");
    const theirs = await blocks(gl.p);

    expect([ours.width, ours.height]).toEqual([theirs.width, theirs.height]);
    expect(ours.drawn).toBeGreaterThan(ours.width * ours.height * 0.03);
    // Same scene, same x/y projection: blocks differ only where antialiasing differs (edges).
    let differing = 0;
    for (let i = 0; i < ours.means.length; i += 3) {
      const d = [0, 1, 2].reduce((sum, c) => sum + Math.abs(ours.means[i + c]! - theirs.means[i + c]!), 0);
      if (d > 24) differing++;
    }
    const share = differing / (ours.means.length / 3);
    console.log(
      `playground: WebGPU drew ${ours.drawn} pixels, WebGL ${theirs.drawn}; ` +
        `${(100 * share).toFixed(2)}% of ${BLOCK}×${BLOCK} blocks differ by more than 24 in mean colour`,
    );
    expect(share).toBeLessThan(0.02);

    // The depth view: glmx's figures for this camera, reverse-Z the finer.
    await gpu.p.click("#depth-box summary");
    await gpu.p.waitForFunction(() => document.querySelector<HTMLElement>("#depth-caption")?.dataset.standardStep);
    const { standard, reverse } = projections();
    const shown = await gpu.p.$eval("#depth-caption", (e) => ({ ...(e as HTMLElement).dataset }));
    expect(Number(shown.standardStep)).toBe(depthStep(standard, 11.5).step);
    expect(Number(shown.reverseStep)).toBe(depthStep(reverse, 11.5).step);
    expect(Number(shown.reverseStep)).toBeLessThan(Number(shown.standardStep) / 10);

    // Opening the depth view resized the canvas, which clears it: wait until the visible
    // canvas shows a read-back WebGPU frame again (as many drawn pixels as a captured frame).
    await gpu.p.waitForFunction((least) => {
      const canvas = document.querySelector<HTMLCanvasElement>("#gl")!;
      const { data } = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height);
      let drawn = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (Math.abs(data[i]! - data[0]!) + Math.abs(data[i + 1]! - data[1]!) + Math.abs(data[i + 2]! - data[2]!) > 12)
          drawn++;
      }
      return drawn > least;
    }, ours.drawn / 2);
    mkdirSync(RESULTS, { recursive: true });
    await gpu.p.screenshot({ path: join(RESULTS, "playground-webgpu.png") });
    console.log(`playground screenshot on WebGPU: ${join(RESULTS, "playground-webgpu.png")}`);
    expect([...gpu.pageErrors, ...gl.pageErrors]).toEqual([]);
    // The pages stay open: closing a page that used WebGPU can take this single-process
    // headless browser down with it; afterAll closes the browser.
  });

  /** Mean colours of BLOCK × BLOCK blocks of a PNG (a screenshot), decoded in `p`, as blocks() gives them. */
  async function pngBlocks(
    p: Page,
    png: Buffer,
  ): Promise<{ width: number; height: number; means: number[]; drawn: number }> {
    return p.evaluate(
      async ([base64, block]) => {
        const image = new Image();
        image.src = `data:image/png;base64,${base64}`;
        await image.decode();
        const scratch = document.createElement("canvas");
        scratch.width = image.width;
        scratch.height = image.height;
        const g = scratch.getContext("2d")!;
        g.drawImage(image, 0, 0);
        const { width, height, data: rgba } = g.getImageData(0, 0, image.width, image.height);
        const bg = [rgba[0]!, rgba[1]!, rgba[2]!];
        let drawn = 0;
        for (let i = 0; i < rgba.length; i += 4) {
          if (Math.abs(rgba[i]! - bg[0]!) + Math.abs(rgba[i + 1]! - bg[1]!) + Math.abs(rgba[i + 2]! - bg[2]!) > 12)
            drawn++;
        }
        const means: number[] = [];
        for (let by = 0; by + block <= height; by += block) {
          for (let bx = 0; bx + block <= width; bx += block) {
            for (let c = 0; c < 3; c++) {
              let sum = 0;
              for (let y = by; y < by + block; y++)
                for (let x = bx; x < bx + block; x++) sum += rgba[(y * width + x) * 4 + c]!;
              means.push(sum / (block * block));
            }
          }
        }
        return { width, height, means, drawn };
      },
      [png.toString("base64"), BLOCK] as const,
    );
  }

  /** The share of blocks whose mean colours differ by more than 24 (summed over r, g, b). */
  function differingShare(a: { means: number[] }, b: { means: number[] }): number {
    let differing = 0;
    for (let i = 0; i < a.means.length; i += 3) {
      const d = [0, 1, 2].reduce((sum, c) => sum + Math.abs(a.means[i + c]! - b.means[i + c]!), 0);
      if (d > 24) differing++;
    }
    return differing / (a.means.length / 3);
  }

  it("presents on its visible WebGPU canvas where the GPU process has Vulkan (WEBGPU_CANVAS_ARGS): the composited pixels are the WebGPU frame; screenshot saved", async () => {
    // A browser of its own: a separate GPU process with Vulkan on SwiftShader lets a WebGPU
    // canvas present (test/browser/chromium.ts, WEBGPU_CANVAS_ARGS; docs/webgpu.md lists what was tried).
    const canvasBrowser = await chromium.launch({
      ...(await browserLaunchOptions(WEBGPU_CANVAS_ARGS, { gpuProcess: true })),
      headless: true,
    });
    try {
      const p = await canvasBrowser.newPage({ viewport: { width: 1440, height: 900 } });
      const pageErrors: string[] = [];
      p.on("console", (m) => {
        if (m.type() === "error") pageErrors.push(m.text());
      });
      p.on("pageerror", (e) => pageErrors.push(String(e)));
      await p.goto(`${docs.url}playground/${HASH}`); // no query: the default, a WebGPU canvas
      await p.waitForFunction(() => Number(document.body.dataset.frame) > 0);
      expect(await p.evaluate(() => document.body.dataset.renderer)).toBe("webgpu");
      expect(await p.evaluate(() => document.body.dataset.presentation)).toBe("canvas");
      expect(await p.textContent("#renderer")).toBe("WebGPU (swiftshader), reverse-Z depth32float");
      // The visible canvas holds a WebGPU context: neither a 2D nor a WebGL one can be taken from it.
      expect(
        await p.evaluate(() => {
          const canvas = document.querySelector<HTMLCanvasElement>("#gl")!;
          const kinds = [canvas.getContext("2d"), canvas.getContext("webgl2"), canvas.getContext("webgl")];
          return [canvas.getContext("webgpu") instanceof GPUCanvasContext, ...kinds];
        }),
      ).toEqual([true, null, null, null]);
      // Two animation frames for the compositor to take the last one, then the visible pixels:
      // a screenshot of the canvas's box, with the overlays (labels, legend, renderer line) hidden.
      await p.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      mkdirSync(RESULTS, { recursive: true });
      const path = join(RESULTS, "playground-webgpu-canvas.png");
      // The box is clipped to the canvas's own pixels (at device pixel ratio 1), from its top left:
      // its CSS box can be a fraction of a pixel larger.
      const box = await p.$eval("#gl", (e) => {
        const r = e.getBoundingClientRect();
        const c = e as HTMLCanvasElement;
        return { x: r.x, y: r.y, width: c.width, height: c.height, ratio: window.devicePixelRatio };
      });
      expect(box.ratio).toBe(1);
      const png = await p.screenshot({
        path,
        clip: { x: box.x, y: box.y, width: box.width, height: box.height },
        style: "#labels, #banner, #renderer, .legend { visibility: hidden !important; }",
      });
      console.log(`playground screenshot of the visible WebGPU canvas: ${path}`);
      const shown = await pngBlocks(p, png);
      expect(shown.drawn).toBeGreaterThan(shown.width * shown.height * 0.03);
      // Pixel by pixel, in the page: the screenshot against the same frame drawn again by the
      // page's WebGPU device into a texture and read back (GpuScene.capture).
      const pixels = await p.evaluate(async (base64) => {
        const image = new Image();
        image.src = `data:image/png;base64,${base64}`;
        await image.decode();
        const scratch = document.createElement("canvas");
        scratch.width = image.width;
        scratch.height = image.height;
        const g = scratch.getContext("2d")!;
        g.drawImage(image, 0, 0);
        const seen = g.getImageData(0, 0, image.width, image.height).data;
        type Capture = { capture(): Promise<{ width: number; height: number; rgba: Uint8Array }> };
        const scene = (window as unknown as { glmxPlayground: { scene: Capture } }).glmxPlayground.scene;
        const { width, height, rgba } = await scene.capture();
        let differing = 0;
        let worst = 0;
        for (let i = 0; i < rgba.length; i += 4) {
          const d = Math.max(...[0, 1, 2].map((c) => Math.abs(seen[i + c]! - rgba[i + c]!)));
          worst = Math.max(worst, d);
          if (d > 2) differing++;
        }
        return { size: [image.width, image.height, width, height], total: rgba.length / 4, differing, worst };
      }, png.toString("base64"));
      const [w, h] = pixels.size;
      expect(pixels.size).toEqual([w, h, w, h]);
      // And the WebGL renderer's frame of the same scene, in this browser.
      const gl = await canvasBrowser.newPage({ viewport: { width: 1440, height: 900 } });
      await gl.goto(`${docs.url}playground/?webgpu=off${HASH}`);
      await gl.waitForFunction(() => Number(document.body.dataset.frame) > 0);
      expect(await gl.evaluate(() => document.body.dataset.renderer)).toBe("webgl2");
      const againstWebgl = differingShare(shown, await blocks(gl));
      console.log(
        `playground on its WebGPU canvas: the screenshot has ${shown.drawn} drawn pixels of ${pixels.total}; ` +
          `${pixels.differing} differ from the capture by more than 2 levels (worst ${pixels.worst}); ` +
          `${(100 * againstWebgl).toFixed(2)}% of ${BLOCK}×${BLOCK} blocks differ from the WebGL renderer's frame`,
      );
      // Seen: 0 pixels, worst 0, on the pinned Chromium; a GPU's compositor may round a little.
      expect(pixels.differing / pixels.total).toBeLessThan(0.001);
      expect(againstWebgl).toBeLessThan(0.02);
      expect(await p.textContent("#renderer")).not.toContain("device lost");
      expect(pageErrors).toEqual([]);
    } finally {
      await canvasBrowser.close();
    }
  });

  it("by default tries a WebGPU canvas on a scratch canvas first, and falls back to WebGL where it cannot present (here)", async () => {
    const { p, pageErrors } = await open("");
    // With WEBGPU_ARGS alone (no Vulkan in the GPU process, which runs in the browser process)
    // this headless browser loses the device when a WebGPU canvas presents: the probe sees
    // it, and the visible canvas gets WebGL, with a drawn frame, instead of a blank view.
    // (WebGL 1 or 2: after the lost WebGPU instance, this single-process browser may refuse WebGL 2.)
    expect(await p.evaluate(() => document.body.dataset.renderer)).toMatch(/^webgl2?$/);
    expect(await p.textContent("#renderer")).toContain("WebGL");
    expect((await blocks(p)).drawn).toBeGreaterThan(1000);
    expect(pageErrors.filter((e) => !e.includes("external Instance"))).toEqual([]);
  });
});
