/// <reference types="@webgpu/types" />
/**
 * The 3D view through WebGPU: the same meshes, draw list and camera as the WebGL
 * renderer (scene.ts), with reverse-Z depth — `mat4.perspectiveReverseZ`, a
 * depth32float buffer cleared to 0 and depth compare "greater" (docs/webgpu.md) — and
 * each draw's normal matrix written into its uniforms by `mat3.normalFromMat4Padded`,
 * WGSL's 12-float mat3x3<f32>.
 *
 * Frames go to the canvas's WebGPU context, or, with presentation "readback"
 * (`?webgpu=readback` in the URL), are read back and put into the canvas's 2D context:
 * still drawn by WebGPU, only shown another way, for browsers that cannot show a WebGPU
 * canvas (headless Chromium 143 on SwiftShader loses the page's WebGPU instance at the first
 * `getCurrentTexture`). Without `?webgpu=readback`, such a browser is found out on a scratch
 * canvas first and gets the WebGL renderer.
 */
import * as mat3 from "../../../src/mat3.js";
import * as mat4 from "../../../src/mat4.js";
import type { ReadonlyVec3 } from "../../../src/types.js";
import {
  type Camera,
  defaultCamera,
  drawCalls,
  eyeOf,
  type Frame,
  fitCanvas,
  LENS,
  type MeshName,
  meshGeometry,
  projectTo,
  type Renderer,
} from "./scene.js";

const SHADER = /* wgsl */ `
struct Draw {
  viewProj: mat4x4<f32>,
  model: mat4x4<f32>,
  normal: mat3x3<f32>,
  tint: vec4<f32>,
  alpha: f32,
  lit: f32,
}
@group(0) @binding(0) var<uniform> u: Draw;

struct Varyings {
  @builtin(position) position: vec4<f32>,
  @location(0) normal: vec3<f32>,
  @location(1) color: vec3<f32>,
}

@vertex fn vs(@location(0) pos: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) color: vec3<f32>) -> Varyings {
  return Varyings(u.viewProj * u.model * vec4<f32>(pos, 1.0), u.normal * normal, color);
}

@fragment fn fs(v: Varyings) -> @location(0) vec4<f32> {
  let n = length(v.normal);
  let d = select(0.6, abs(dot(v.normal / n, vec3<f32>(0.37, 0.84, 0.4))), n > 1e-6);
  let light = mix(1.0, 0.38 + 0.62 * d, u.lit);
  return vec4<f32>(mix(v.color, u.tint.rgb, u.tint.a) * light, u.alpha);
}`;

/**
 * Whether a WebGPU canvas context presents on this browser without losing the device: one
 * cleared frame on a scratch canvas, then two animation frames for the compositor to take it.
 */
async function presentsToCanvas(painter: Painter): Promise<boolean> {
  const context = document.createElement("canvas").getContext("webgpu");
  if (!context) return false;
  const { device } = painter;
  let lost = false;
  void device.lost.then(() => {
    lost = true;
  });
  context.configure({ device, format: painter.format, alphaMode: "opaque" });
  const encoder = device.createCommandEncoder();
  encoder
    .beginRenderPass({
      colorAttachments: [{ view: context.getCurrentTexture().createView(), loadOp: "clear", storeOp: "store" }],
    })
    .end();
  device.queue.submit([encoder.finish()]);
  const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
  await Promise.race([device.queue.onSubmittedWorkDone().then(frame).then(frame), device.lost]);
  context.unconfigure();
  return !lost;
}

/** Bytes between two draws' uniforms: WebGPU's minimum uniform offset alignment. */
const SLOT = 256;
/** Floats in one Draw struct (208 bytes: 200 rounded up to its 16-byte alignment). */
const DRAW_FLOATS = 52;
/** Float offsets of the Draw members. */
const AT = { viewProj: 0, model: 16, normal: 32, tint: 44, alpha: 48, lit: 49 } as const;
const SAMPLES = 4;
const BACKGROUND = { r: 0.105, g: 0.122, b: 0.157, a: 1 };

interface GpuMesh {
  buffer: GPUBuffer;
  count: number;
  lines: boolean;
}

/** Frame pixels read back: RGBA rows from the top. */
export interface Pixels {
  width: number;
  height: number;
  rgba: Uint8Array;
}

/** A device and everything made on it: meshes, pipelines, uniforms, attachments. */
class Painter {
  private readonly meshes: Record<MeshName, GpuMesh>;
  private readonly pipelines: { triangles: GPURenderPipeline; lines: GPURenderPipeline; blended: GPURenderPipeline };
  private readonly layout: GPUBindGroupLayout;
  /** Each draw's uniforms, one slot of SLOT bytes per draw; staged here, then written at once. */
  private uniforms: { buffer: GPUBuffer; staging: Float32Array<ArrayBuffer>; bindGroup: GPUBindGroup };
  private targets: { width: number; height: number; color: GPUTexture; depth: GPUTexture } | null = null;
  readonly format = navigator.gpu.getPreferredCanvasFormat();

  constructor(
    // Kept with the device: a collected adapter can take the instance with it.
    readonly adapter: GPUAdapter,
    readonly device: GPUDevice,
  ) {
    const geometry = meshGeometry();
    const upload = (name: MeshName): GpuMesh => {
      const { data, lines } = geometry[name];
      const buffer = device.createBuffer({
        size: data.byteLength,
        usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST,
      });
      device.queue.writeBuffer(buffer, 0, data as Float32Array<ArrayBuffer>);
      return { buffer, count: data.length / 9, lines };
    };
    this.meshes = {
      plane: upload("plane"),
      axes: upload("axes"),
      world: upload("world"),
      grid: upload("grid"),
      ring: upload("ring"),
      cube: upload("cube"),
      quad: upload("quad"),
    };
    this.layout = device.createBindGroupLayout({
      entries: [
        {
          binding: 0,
          visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT,
          buffer: { type: "uniform", hasDynamicOffset: true, minBindingSize: DRAW_FLOATS * 4 },
        },
      ],
    });
    const module = device.createShaderModule({ code: SHADER });
    const pipeline = (topology: GPUPrimitiveTopology, blended: boolean) =>
      device.createRenderPipeline({
        layout: device.createPipelineLayout({ bindGroupLayouts: [this.layout] }),
        vertex: {
          module,
          entryPoint: "vs",
          buffers: [
            {
              arrayStride: 36,
              attributes: [
                { shaderLocation: 0, offset: 0, format: "float32x3" },
                { shaderLocation: 1, offset: 12, format: "float32x3" },
                { shaderLocation: 2, offset: 24, format: "float32x3" },
              ],
            },
          ],
        },
        fragment: {
          module,
          entryPoint: "fs",
          targets: [
            {
              format: this.format,
              blend: blended
                ? {
                    color: { srcFactor: "src-alpha", dstFactor: "one-minus-src-alpha" },
                    alpha: { srcFactor: "one", dstFactor: "one-minus-src-alpha" },
                  }
                : undefined,
            },
          ],
        },
        primitive: { topology, cullMode: "none" }, // reflections turn faces inside out
        // Reverse-Z: nearer is larger; translucent draws test depth but do not write it.
        depthStencil: { format: "depth32float", depthWriteEnabled: !blended, depthCompare: "greater" },
        multisample: { count: SAMPLES },
      });
    this.pipelines = {
      triangles: pipeline("triangle-list", false),
      lines: pipeline("line-list", false),
      blended: pipeline("triangle-list", true),
    };
    this.uniforms = this.uniformSlots(64);
  }

  /** A uniform buffer with `slots` draw slots, its staging array and its bind group. */
  private uniformSlots(slots: number) {
    const buffer = this.device.createBuffer({
      size: slots * SLOT,
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    const bindGroup = this.device.createBindGroup({
      layout: this.layout,
      entries: [{ binding: 0, resource: { buffer, size: DRAW_FLOATS * 4 } }],
    });
    return { buffer, staging: new Float32Array(slots * (SLOT / 4)), bindGroup };
  }

  /** Makes room for the uniforms of `draws` draws (doubling). */
  private reserve(draws: number): void {
    const slots = this.uniforms.staging.length / (SLOT / 4);
    if (slots >= draws) return;
    this.uniforms.buffer.destroy();
    this.uniforms = this.uniformSlots(Math.max(draws, 2 * slots));
  }

  /** The multisampled colour and the depth attachments, remade when the size changes. */
  private attachments(width: number, height: number): { color: GPUTexture; depth: GPUTexture } {
    if (this.targets && this.targets.width === width && this.targets.height === height) return this.targets;
    this.targets?.color.destroy();
    this.targets?.depth.destroy();
    const usage = GPUTextureUsage.RENDER_ATTACHMENT;
    const size = [width, height];
    this.targets = {
      width,
      height,
      color: this.device.createTexture({ size, format: this.format, sampleCount: SAMPLES, usage }),
      depth: this.device.createTexture({ size, format: "depth32float", sampleCount: SAMPLES, usage }),
    };
    return this.targets;
  }

  /** Draws `frame` through `viewProj`, its resolved colour going to `target`. */
  draw(frame: Frame, viewProj: Float32Array, target: GPUTexture): void {
    const calls = drawCalls(frame);
    this.reserve(calls.length);
    const u = this.uniforms.staging;
    calls.forEach((call, i) => {
      const base = i * (SLOT / 4);
      u.set(viewProj, base + AT.viewProj);
      u.set(call.model, base + AT.model);
      // A singular model (a zero scale) has no normal matrix: shade flat, as in WebGL.
      if (!mat3.normalFromMat4Padded(u, call.model, base + AT.normal)) u.fill(0, base + AT.normal, base + AT.tint);
      const tint = call.tint ?? [0, 0, 0];
      u.set([tint[0], tint[1], tint[2], call.tint ? call.amount : 0], base + AT.tint);
      u[base + AT.alpha] = call.alpha;
      u[base + AT.lit] = this.meshes[call.mesh].lines ? 0 : 1;
    });
    this.device.queue.writeBuffer(this.uniforms.buffer, 0, u, 0, calls.length * (SLOT / 4));
    const { color, depth } = this.attachments(target.width, target.height);
    const encoder = this.device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [
        {
          view: color.createView(),
          resolveTarget: target.createView(),
          clearValue: BACKGROUND,
          loadOp: "clear",
          storeOp: "discard",
        },
      ],
      depthStencilAttachment: {
        view: depth.createView(),
        depthClearValue: 0,
        depthLoadOp: "clear",
        depthStoreOp: "discard",
      },
    });
    calls.forEach((call, i) => {
      const mesh = this.meshes[call.mesh];
      const p = this.pipelines;
      pass.setPipeline(call.translucent ? p.blended : mesh.lines ? p.lines : p.triangles);
      pass.setBindGroup(0, this.uniforms.bindGroup, [i * SLOT]);
      pass.setVertexBuffer(0, mesh.buffer);
      pass.draw(mesh.count);
    });
    pass.end();
    this.device.queue.submit([encoder.finish()]);
  }

  /** Draws `frame` into a texture of its own and reads it back. */
  async read(frame: Frame, viewProj: Float32Array, width: number, height: number): Promise<Pixels> {
    const target = this.device.createTexture({
      size: [width, height],
      format: this.format,
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    this.draw(frame, viewProj, target);
    const row = Math.ceil((width * 4) / 256) * 256;
    const buffer = this.device.createBuffer({
      size: row * height,
      usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ,
    });
    const encoder = this.device.createCommandEncoder();
    encoder.copyTextureToBuffer({ texture: target }, { buffer, bytesPerRow: row }, [width, height]);
    this.device.queue.submit([encoder.finish()]);
    await buffer.mapAsync(GPUMapMode.READ);
    const src = new Uint8Array(buffer.getMappedRange());
    const rgba = new Uint8Array(width * height * 4);
    const [r, b] = this.format === "bgra8unorm" ? [2, 0] : [0, 2];
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const i = y * row + x * 4;
        const o = (y * width + x) * 4;
        rgba[o] = src[i + r]!;
        rgba[o + 1] = src[i + 1]!;
        rgba[o + 2] = src[i + b]!;
        rgba[o + 3] = 255;
      }
    }
    buffer.unmap();
    buffer.destroy();
    target.destroy();
    return { width, height, rgba };
  }
}

export class GpuScene implements Renderer {
  readonly backend = "webgpu" as const;
  label: string;
  camera: Camera = defaultCamera();
  private readonly view = mat4.create();
  private readonly proj = mat4.create();
  private readonly viewProj = mat4.create();
  private last: Frame | null = null;
  /** Readback presentation: one frame in flight; a newer one waits and is drawn when it lands. */
  private inFlight = false;
  private again = false;

  /**
   * Returns null when the browser has no WebGPU adapter or device (then WebGL is used).
   * @param presentation "canvas": the canvas's WebGPU context; "readback": its 2D context
   */
  static async create(canvas: HTMLCanvasElement, presentation: "canvas" | "readback"): Promise<GpuScene | null> {
    if (typeof navigator === "undefined" || !navigator.gpu) return null;
    try {
      const adapter = await navigator.gpu.requestAdapter();
      if (!adapter) return null;
      const painter = new Painter(adapter, await adapter.requestDevice());
      // Try presenting on a scratch canvas first: a browser that cannot show a WebGPU canvas
      // loses the device there, and the visible canvas stays free for WebGL.
      if (presentation === "canvas" && !(await presentsToCanvas(painter))) return null;
      const context = presentation === "canvas" ? canvas.getContext("webgpu") : canvas.getContext("2d");
      return context ? new GpuScene(canvas, painter, context) : null;
    } catch {
      return null;
    }
  }

  private constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly painter: Painter,
    private readonly context: GPUCanvasContext | CanvasRenderingContext2D,
  ) {
    const info = painter.adapter.info;
    this.label = `WebGPU (${info.architecture || info.vendor || "adapter"}), reverse-Z depth32float`;
    if (context instanceof CanvasRenderingContext2D) this.label += ", shown by readback";
    else context.configure({ device: painter.device, format: painter.format, alphaMode: "opaque" });
    painter.device.lost.then((info) => {
      this.label += ` — device lost: ${info.message}`;
      document.dispatchEvent(new CustomEvent("renderer-changed"));
    });
  }

  get presentation(): "canvas" | "readback" {
    return this.context instanceof CanvasRenderingContext2D ? "readback" : "canvas";
  }

  private updateCamera(): void {
    mat4.lookAt(this.view, eyeOf(this.camera), this.camera.target, [0, 1, 0]);
    const aspect = this.canvas.width / this.canvas.height;
    mat4.perspectiveReverseZ(this.proj, LENS.fovy, aspect, LENS.near, LENS.far);
    mat4.multiply(this.viewProj, this.proj, this.view);
  }

  project(p: ReadonlyVec3): { x: number; y: number } | null {
    // x and y rows are perspectiveZO's (and perspectiveNO's): the same place as in WebGL.
    return projectTo(this.viewProj, p, this.canvas.clientWidth, this.canvas.clientHeight);
  }

  render(frame: Frame): void {
    fitCanvas(this.canvas);
    this.updateCamera();
    this.last = frame;
    const context = this.context;
    if (!(context instanceof CanvasRenderingContext2D)) {
      this.painter.draw(frame, this.viewProj as Float32Array, context.getCurrentTexture());
      return;
    }
    if (this.inFlight) {
      this.again = true;
      return;
    }
    this.inFlight = true;
    this.capture().then(({ width, height, rgba }) => {
      context.putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
      this.inFlight = false;
      if (this.again && this.last) {
        this.again = false;
        this.render(this.last);
      }
    });
  }

  /** The last frame's pixels, drawn again into a texture that is read back (for tests, too). */
  capture(): Promise<Pixels> {
    if (!this.last) return Promise.reject(new Error("capture: nothing drawn yet"));
    return this.painter.read(this.last, this.viewProj as Float32Array, this.canvas.width, this.canvas.height);
  }
}
