/// <reference types="@webgpu/types" />
/**
 * The playground's BVH step (issue 25): a mesh of a million triangles made in the page (a torus
 * knot, or a scanned-looking blob), its tree built with bvh.buildMesh (timed), picked at every
 * mouse move with bvh.raycast (the hit's triangle, point and weights, and the time per ray), and
 * the tree's boxes drawn to a chosen depth, with the boxes that hold the picked triangle in red.
 * Where the browser has WebGPU, each pick is cast on the GPU as well, by bvh.WGSL_RAYCAST over the
 * tree's own arrays, and both answers are shown. The mesh is drawn with WebGL 2 (flat shading from screen-space derivatives), the boxes and the
 * hit on a 2D canvas over it, projected with vec3.projectNO. The camera and the box lists are pure
 * functions, so the browser test recomputes them; main.ts mounts the step as an overlay.
 */
import * as batch from "../../../src/batch.js";
import { CHILD_WORDS, EMPTY, LEAF, NODE_WORDS } from "../../../src/bvh/layout.js";
import * as bvh from "../../../src/bvh.js";
import * as mat4 from "../../../src/mat4.js";
import type { mat4 as Mat4, vec3 as Vec3 } from "../../../src/types.js";
import * as vec3 from "../../../src/vec3.js";
import { type Mesh, scannedBlob, torusKnot } from "./bvh-meshes.js";

/** The view's size in CSS pixels, the camera's viewport. */
export const BVH_VIEW_W = 720;
export const BVH_VIEW_H = 480;

/** The meshes to choose from, a million triangles each. */
export const BVH_MESHES = {
  knot: {
    label: "Torus knot, 1,000,000 triangles (TorusKnotGeometry(1, 0.3, 10000, 50))",
    make: () => torusKnot(1, 0.3, 10000, 50),
  },
  blob: {
    label: "Scanned-looking blob, 1,000,000 triangles (uneven, long thin ones)",
    make: () => scannedBlob(501, 1000, 25),
  },
} as const;
export type BvhMeshName = keyof typeof BVH_MESHES;

export interface BvhCamera {
  eye: Vec3;
  viewProjection: Mat4;
  inverse: Mat4;
  viewport: [number, number, number, number];
}

/** The camera: on a circle of radius 4.6 at height 1.8, turned by `yaw` (radians), looking at the origin. */
export function bvhCamera(yaw: number): BvhCamera {
  const eye = [4.6 * Math.sin(yaw), 1.8, 4.6 * Math.cos(yaw)] as Vec3;
  const view = mat4.lookAt(mat4.create(), eye, [0, 0, 0], [0, 1, 0]);
  const projection = mat4.perspectiveNO(mat4.create(), (40 * Math.PI) / 180, BVH_VIEW_W / BVH_VIEW_H, 0.1, 20);
  const viewProjection = mat4.multiply(mat4.create(), projection, view);
  return {
    eye,
    viewProjection,
    inverse: mat4.invert(mat4.create(), viewProjection)!,
    viewport: [0, 0, BVH_VIEW_W, BVH_VIEW_H],
  };
}

export interface BvhPick {
  origin: Vec3;
  direction: Vec3;
  /** The triangle hit first, or −1. */
  triangle: number;
  /** `[t, u, v, w]` of the hit. */
  hit: Float64Array;
  point: Vec3 | null;
}

/** The ray through window point `(x, y)` (y from the bottom) and its nearest hit, by bvh.raycast. */
export function bvhPick(cam: BvhCamera, tree: bvh.Tree, mesh: Mesh, x: number, y: number): BvhPick | null {
  const origin = vec3.create();
  const direction = vec3.create();
  if (!vec3.screenRayNO(origin, direction, x, y, cam.inverse, cam.viewport)) return null;
  const hit = new Float64Array(4);
  const triangle = bvh.raycast(hit, origin, direction, tree, mesh.positions, mesh.indices);
  const point = triangle < 0 ? null : vec3.scaleAndAdd(vec3.create(), origin, direction, hit[0]!);
  return { origin, direction, triangle, hit, point };
}

/**
 * The boxes of the tree's levels 1 … depth (level 1: the root's children), `[minX, minY, minZ,
 * maxX, maxY, maxZ]` each, with their levels; empty slots have none.
 */
export function boxesToDepth(tree: bvh.Tree, depth: number): { boxes: Float32Array; levels: Uint8Array } {
  const boxes: number[] = [];
  const levels: number[] = [];
  const { nodes, links } = tree;
  const stack: number[] = [0, 1];
  while (stack.length > 0) {
    const level = stack.pop()!;
    const node = stack.pop()!;
    if (level > depth) continue;
    const o = NODE_WORDS * node;
    for (let k = 0; k < 4; k++) {
      const word = links[o + CHILD_WORDS + k]!;
      if (word === EMPTY) continue;
      for (let a = 0; a < 6; a++) boxes.push(nodes[o + 4 * a + k]!);
      levels.push(level);
      if ((word & LEAF) === 0) stack.push(word, level + 1);
    }
  }
  return { boxes: Float32Array.from(boxes), levels: Uint8Array.from(levels) };
}

/** For each triangle, the node and slot of the leaf that holds it (`4 · node + slot`); for each node, its parent's. */
function leafIndex(tree: bvh.Tree): { leafOf: Uint32Array; parentOf: Int32Array } {
  const { links, items } = tree;
  const count = links.length / NODE_WORDS;
  const leafOf = new Uint32Array(tree.itemCount);
  const parentOf = new Int32Array(count).fill(-1);
  for (let n = 0; n < count; n++) {
    for (let k = 0; k < 4; k++) {
      const word = links[NODE_WORDS * n + CHILD_WORDS + k]!;
      if (word === EMPTY) continue;
      if ((word & LEAF) === 0) parentOf[word] = 4 * n + k;
      else {
        const first = word & 0x7ffffff;
        const size = (word >>> 27) & 15;
        for (let i = first; i < first + size; i++) leafOf[items[i]!] = 4 * n + k;
      }
    }
  }
  return { leafOf, parentOf };
}

/** A 32-bit FNV-1a hash of the tree's node words: the test checks that the page built the same tree. */
export function treeHash(tree: bvh.Tree): number {
  let h = 0x811c9dc5;
  for (const w of tree.links) h = Math.imul(h ^ w, 0x01000193) >>> 0;
  return h;
}

/** Rays a side of the grid timed after a build. */
const GRID = 64;

const LEVEL_COLOURS = ["#3867d6", "#20a39e", "#8e44ad", "#e67e22", "#16a085", "#c0392b", "#2c3e50", "#d35400"];

/** The mesh through WebGL 2: flat shaded by the derivatives of the world position. */
class MeshView {
  private gl: WebGL2RenderingContext;
  private program: WebGLProgram;
  private count = 0;
  private type = 0;
  constructor(canvas: HTMLCanvasElement) {
    const gl = canvas.getContext("webgl2", { antialias: true, preserveDrawingBuffer: true });
    if (!gl) throw new Error("no WebGL 2");
    this.gl = gl;
    const shader = (type: number, source: string) => {
      const s = gl.createShader(type)!;
      gl.shaderSource(s, source);
      gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? "shader");
      return s;
    };
    const program = gl.createProgram()!;
    gl.attachShader(
      program,
      shader(
        gl.VERTEX_SHADER,
        `#version 300 es
        uniform mat4 viewProjection;
        in vec3 position;
        out vec3 world;
        void main() { world = position; gl_Position = viewProjection * vec4(position, 1.0); }`,
      ),
    );
    gl.attachShader(
      program,
      shader(
        gl.FRAGMENT_SHADER,
        `#version 300 es
        precision highp float;
        in vec3 world;
        out vec4 colour;
        void main() {
          vec3 n = normalize(cross(dFdx(world), dFdy(world)));
          float light = 0.3 + 0.7 * abs(dot(n, normalize(vec3(0.4, 1.0, 0.6))));
          colour = vec4(vec3(0.33, 0.5, 0.78) * light + 0.06, 1.0);
        }`,
      ),
    );
    gl.bindAttribLocation(program, 0, "position");
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program) ?? "link");
    this.program = program;
  }
  upload(mesh: Mesh): void {
    const gl = this.gl;
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const vertices = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, vertices);
    gl.bufferData(gl.ARRAY_BUFFER, mesh.positions, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    const elements = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, elements);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
    this.count = mesh.indices.length;
    this.type = mesh.indices instanceof Uint16Array ? gl.UNSIGNED_SHORT : gl.UNSIGNED_INT;
  }
  draw(cam: BvhCamera): void {
    const gl = this.gl;
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.clearColor(0.957, 0.965, 0.98, 1);
    gl.enable(gl.DEPTH_TEST);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.useProgram(this.program);
    gl.uniformMatrix4fv(
      gl.getUniformLocation(this.program, "viewProjection"),
      false,
      cam.viewProjection as Float32Array,
    );
    gl.drawElements(gl.TRIANGLES, this.count, this.type, 0);
  }
}

/** The GPU's answer for one ray: bvhRaycast's BvhHit. */
export interface GpuHit {
  triangle: number;
  t: number;
  u: number;
  v: number;
  w: number;
}

/** The compute shader of the GPU pick: one ray from a uniform, its BvhHit into a buffer. */
const PICK_SHADER = `
struct PickRay { origin: vec3f, tMax: f32, direction: vec3f, unused: f32 }
@group(1) @binding(0) var<uniform> pickRay: PickRay;
@group(1) @binding(1) var<storage, read_write> pickHit: BvhHit;
@compute @workgroup_size(1) fn main() {
  pickHit = bvhRaycast(pickRay.origin, pickRay.direction, pickRay.tMax);
}`;

/** Casts single rays on the GPU with bvh.WGSL_RAYCAST (docs/bvh-webgpu.md), one at a time. */
class GpuCaster {
  private pipeline: GPUComputePipeline | null = null;
  private meshGroup: GPUBindGroup | null = null;
  private buffers: GPUBuffer[] = [];
  private ray: GPUBuffer;
  private hit: GPUBuffer;
  private staging: GPUBuffer;
  private rayGroup: GPUBindGroup | null = null;
  private busy = false;
  private constructor(private device: GPUDevice) {
    this.ray = device.createBuffer({ size: 32, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.hit = device.createBuffer({ size: 20, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    this.staging = device.createBuffer({ size: 20, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
  }
  /** A caster, or why there is none. */
  static async create(): Promise<GpuCaster | string> {
    if (typeof navigator === "undefined" || !navigator.gpu) return "this browser has no WebGPU";
    const adapter = await navigator.gpu.requestAdapter();
    if (!adapter) return "WebGPU gave no adapter";
    return new GpuCaster(
      await adapter.requestDevice({
        requiredLimits: { maxStorageBufferBindingSize: adapter.limits.maxStorageBufferBindingSize },
      }),
    );
  }
  /** Uploads the tree's and the mesh's own arrays (bvh.wgslArrays) and makes the pipeline for their index format. */
  upload(tree: bvh.Tree, mesh: Mesh): void {
    const device = this.device;
    for (const b of this.buffers) b.destroy();
    const arrays = bvh.wgslArrays(tree, mesh.positions, mesh.indices);
    this.buffers = [arrays.nodes, arrays.items, arrays.positions, arrays.indices].map((array) => {
      const buffer = device.createBuffer({
        size: array.byteLength,
        usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST,
      });
      // the typed array's own buffer (its type allows a SharedArrayBuffer, which writeBuffer's does not)
      device.queue.writeBuffer(buffer, 0, array.buffer as ArrayBuffer, array.byteOffset, array.byteLength);
      return buffer;
    });
    const module = device.createShaderModule({ code: bvh.wgslBindings(0, 0) + bvh.WGSL_RAYCAST + PICK_SHADER });
    this.pipeline = device.createComputePipeline({
      layout: "auto",
      compute: { module, entryPoint: "main", constants: { bvhIndexFormat: arrays.indexFormat } },
    });
    this.meshGroup = device.createBindGroup({
      layout: this.pipeline.getBindGroupLayout(0),
      entries: this.buffers.map((buffer, binding) => ({ binding, resource: { buffer } })),
    });
    this.rayGroup = device.createBindGroup({
      layout: this.pipeline.getBindGroupLayout(1),
      entries: [
        { binding: 0, resource: { buffer: this.ray } },
        { binding: 1, resource: { buffer: this.hit } },
      ],
    });
  }
  /** The nearest hit of one ray, or null while the previous cast is still under way. */
  async cast(origin: ArrayLike<number>, direction: ArrayLike<number>): Promise<GpuHit | null> {
    if (this.busy || !this.pipeline) return null;
    this.busy = true;
    try {
      const device = this.device;
      device.queue.writeBuffer(
        this.ray,
        0,
        new Float32Array([origin[0]!, origin[1]!, origin[2]!, 3.4e38, direction[0]!, direction[1]!, direction[2]!, 0]),
      );
      const enc = device.createCommandEncoder();
      const pass = enc.beginComputePass();
      pass.setPipeline(this.pipeline);
      pass.setBindGroup(0, this.meshGroup);
      pass.setBindGroup(1, this.rayGroup);
      pass.dispatchWorkgroups(1);
      pass.end();
      enc.copyBufferToBuffer(this.hit, 0, this.staging, 0, 20);
      device.queue.submit([enc.finish()]);
      await this.staging.mapAsync(GPUMapMode.READ);
      const bytes = this.staging.getMappedRange().slice(0);
      this.staging.unmap();
      const f = new Float32Array(bytes);
      return { t: f[0]!, u: f[1]!, v: f[2]!, w: f[3]!, triangle: new Int32Array(bytes)[4]! };
    } finally {
      this.busy = false;
    }
  }
}

/** Canvas coordinates (CSS pixels, y down) of a world point, or null behind the camera. */
function toCanvas(cam: BvhCamera, p: ArrayLike<number>): [number, number] | null {
  const w = vec3.projectNO(vec3.create(), p as Vec3, cam.viewProjection, cam.viewport);
  return w === null || !(w[2] > -1e-9) ? null : [w[0], BVH_VIEW_H - w[1]];
}

/** Strokes box `[minX, minY, minZ, maxX, maxY, maxZ]` at `o` of `boxes` as its 12 edges. */
function strokeBox(ctx: CanvasRenderingContext2D, cam: BvhCamera, boxes: ArrayLike<number>, o: number): void {
  const corners: [number, number][] = [];
  for (let c = 0; c < 8; c++) {
    const p = toCanvas(cam, [
      boxes[o + (c & 1 ? 3 : 0)]!,
      boxes[o + 1 + (c & 2 ? 3 : 0)]!,
      boxes[o + 2 + (c & 4 ? 3 : 0)]!,
    ]);
    if (!p) return;
    corners.push(p);
  }
  for (let c = 0; c < 8; c++) {
    for (const bit of [1, 2, 4]) {
      if (c & bit) continue;
      ctx.moveTo(corners[c]![0], corners[c]![1]);
      ctx.lineTo(corners[c | bit]![0], corners[c | bit]![1]);
    }
  }
}

/** Renders a duration in ms for people. */
function ms(x: number): string {
  return x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2);
}

/**
 * Adds a "BVH: 1M triangles" button to the header that opens the step as an overlay. The mesh and
 * its tree are made when it is first opened. The section's data attributes carry the state for the
 * browser test: the mesh, its triangle count, the tree's node count and hash, the times, the yaw,
 * the depth and box count drawn, and the last pick's window point, triangle, `[t, u, v, w]`, point
 * and time per ray.
 */
export function mountBvhStep(): void {
  const section = document.createElement("section");
  section.id = "bvh-step";
  section.className = "panel picking-step bvh-step";
  section.hidden = true;
  section.setAttribute("role", "dialog");
  section.setAttribute("aria-label", "Picking a million triangles through a BVH");
  const options = Object.entries(BVH_MESHES)
    .map(([name, m]) => `<option value="${name}">${m.label}</option>`)
    .join("");
  section.innerHTML = `
    <button type="button" id="bvh-close" class="picking-close">Close</button>
    <h2>Picking a million triangles: a bounding volume hierarchy</h2>
    <p class="picking-text">Brute force tests every triangle: a million of them per ray. <code>bvh.buildMesh</code>
    sorts them into a tree of boxes (binned surface-area heuristic, four children a node), and
    <code>bvh.raycast</code> opens only the boxes the ray enters, nearest first, so a ray costs microseconds.
    Each triangle is tested watertight (Woop, Benthin and Wald): a ray through a shared edge or vertex hits exactly
    one triangle; every box is widened by more than rounding can move a point, so no hit is lost in the tree.
    Move the mouse over the mesh: every move casts the ray under the cursor. The slider draws the tree's boxes down
    to a depth; the boxes that hold the picked triangle are red. Where the browser has WebGPU, the same ray is cast
    on the GPU too, by <code>bvh.WGSL_RAYCAST</code> over the tree's own arrays, in float32.</p>
    <div class="picking-controls">
      <label>Mesh <select id="bvh-mesh">${options}</select></label>
      <label>Turn <input type="range" id="bvh-yaw" min="-3.14" max="3.14" step="0.01" value="0.5"></label>
      <label>Boxes to depth <input type="range" id="bvh-depth" min="0" max="8" step="1" value="2"> <output id="bvh-depth-value">2</output></label>
    </div>
    <p id="bvh-info" class="picking-count">Opening…</p>
    <div class="bvh-view" style="width: ${BVH_VIEW_W}px; height: ${BVH_VIEW_H}px">
      <canvas id="bvh-gl" width="${BVH_VIEW_W}" height="${BVH_VIEW_H}" aria-hidden="true"></canvas>
      <canvas id="bvh-overlay" width="${BVH_VIEW_W}" height="${BVH_VIEW_H}" aria-label="The mesh: move the mouse to pick"></canvas>
    </div>
    <p id="bvh-result" class="bvh-result">Move the mouse over the mesh.</p>
    <p id="bvh-gpu" class="bvh-result">On the GPU (bvh.WGSL_RAYCAST): looking for WebGPU…</p>`;
  document.body.append(section);
  const open = document.createElement("button");
  open.type = "button";
  open.id = "bvh-open";
  open.textContent = "BVH: 1M triangles";
  (document.querySelector("header nav") ?? document.body).append(open);

  const glCanvas = section.querySelector<HTMLCanvasElement>("#bvh-gl")!;
  const overlay = section.querySelector<HTMLCanvasElement>("#bvh-overlay")!;
  const ratio = Math.max(1, devicePixelRatio || 1);
  for (const c of [glCanvas, overlay])
    Object.assign(c, { width: Math.round(BVH_VIEW_W * ratio), height: Math.round(BVH_VIEW_H * ratio) });
  const ctx = overlay.getContext("2d")!;
  ctx.setTransform(overlay.width / BVH_VIEW_W, 0, 0, overlay.height / BVH_VIEW_H, 0, 0);
  const meshSelect = section.querySelector<HTMLSelectElement>("#bvh-mesh")!;
  const yaw = section.querySelector<HTMLInputElement>("#bvh-yaw")!;
  const depth = section.querySelector<HTMLInputElement>("#bvh-depth")!;
  const depthValue = section.querySelector<HTMLOutputElement>("#bvh-depth-value")!;
  const info = section.querySelector<HTMLElement>("#bvh-info")!;
  const result = section.querySelector<HTMLElement>("#bvh-result")!;
  const gpuLine = section.querySelector<HTMLElement>("#bvh-gpu")!;
  let gpu: GpuCaster | null = null;
  let gpuWanted: BvhPick | null = null;

  let view: MeshView | null = null;
  let viewError = "";
  let mesh: Mesh | null = null;
  let tree: bvh.Tree | null = null;
  let index: ReturnType<typeof leafIndex> | null = null;
  let cam = bvhCamera(Number(yaw.value));
  let shown: { boxes: Float32Array; levels: Uint8Array } = { boxes: new Float32Array(0), levels: new Uint8Array(0) };
  let picked: BvhPick | null = null;
  let pending: [number, number] | null = null;

  const drawOverlay = () => {
    ctx.clearRect(0, 0, BVH_VIEW_W, BVH_VIEW_H);
    const { boxes, levels } = shown;
    for (let level = 1; level <= 8; level++) {
      ctx.beginPath();
      for (let b = 0; b < levels.length; b++) if (levels[b] === level) strokeBox(ctx, cam, boxes, 6 * b);
      ctx.strokeStyle = LEVEL_COLOURS[level - 1]!;
      ctx.globalAlpha = Math.max(0.25, 0.9 - 0.1 * level);
      ctx.lineWidth = 1;
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
    if (!picked || picked.triangle < 0 || !tree || !mesh || !index) return;
    // the boxes that hold the picked triangle, from its leaf up to the root's child
    ctx.beginPath();
    let at = index.leafOf[picked.triangle]!;
    const box = new Float32Array(6);
    for (;;) {
      const node = at >> 2;
      for (let a = 0; a < 6; a++) box[a] = tree.nodes[NODE_WORDS * node + 4 * a + (at & 3)]!;
      strokeBox(ctx, cam, box, 0);
      if (index.parentOf[node]! < 0) break;
      at = index.parentOf[node]!;
    }
    ctx.strokeStyle = "#e0312b";
    ctx.lineWidth = 1.5;
    ctx.stroke();
    // the triangle and the hit point
    const p = mesh.positions;
    ctx.beginPath();
    for (let k = 0; k < 3; k++) {
      const v = mesh.indices[3 * picked.triangle + k]!;
      const c = toCanvas(cam, p.subarray(3 * v, 3 * v + 3));
      if (c) ctx.lineTo(c[0], c[1]);
    }
    ctx.closePath();
    ctx.strokeStyle = "#e0312b";
    ctx.lineWidth = 2;
    ctx.stroke();
    const c = picked.point && toCanvas(cam, picked.point);
    if (c) {
      ctx.beginPath();
      ctx.arc(c[0], c[1], 4, 0, 2 * Math.PI);
      ctx.fillStyle = "#e0312b";
      ctx.fill();
      ctx.strokeStyle = "#ffffff";
      ctx.stroke();
    }
  };

  const drawAll = () => {
    if (view) view.draw(cam);
    drawOverlay();
    section.dataset.frame = String(Number(section.dataset.frame ?? 0) + 1);
  };

  const setBoxes = () => {
    if (!tree) return;
    shown = boxesToDepth(tree, Number(depth.value));
    depthValue.value = depth.value;
    Object.assign(section.dataset, { depth: depth.value, boxes: String(shown.levels.length) });
  };

  const pickAt = (x: number, y: number) => {
    if (!tree || !mesh) return;
    picked = bvhPick(cam, tree, mesh, x, y);
    if (!picked) return;
    // the time per ray: the same ray cast until 4 ms have passed (a single ray is below the clock's resolution)
    const out = new Float64Array(4);
    let casts = 0;
    const start = performance.now();
    let elapsed = 0;
    for (let n = 8; elapsed < 4; n *= 2) {
      for (let i = 0; i < n; i++) bvh.raycast(out, picked.origin, picked.direction, tree, mesh.positions, mesh.indices);
      casts += n;
      elapsed = performance.now() - start;
    }
    const micros = (1000 * elapsed) / casts;
    const h = picked.hit;
    result.textContent =
      picked.triangle < 0
        ? `Missed: the ray meets no triangle. ${micros.toFixed(2)} µs per ray (${casts} casts of this ray).`
        : `Triangle ${picked.triangle}, point (${Array.from(picked.point!, (v) => v.toFixed(4)).join(", ")}), ` +
          `t = ${h[0]!.toFixed(5)}, weights (${h[1]!.toFixed(3)}, ${h[2]!.toFixed(3)}, ${h[3]!.toFixed(3)}); ` +
          `${micros.toFixed(2)} µs per ray (${casts} casts of this ray).`;
    Object.assign(section.dataset, {
      window: JSON.stringify([x, y]),
      triangle: String(picked.triangle),
      hit: JSON.stringify(Array.from(h)),
      point: picked.point ? JSON.stringify(Array.from(picked.point)) : "",
      rayMicros: String(micros),
      picks: String(Number(section.dataset.picks ?? 0) + 1),
    });
    drawOverlay();
    gpuWanted = picked;
    void castOnGpu();
  };

  /** Casts the latest pick's ray on the GPU, one cast at a time, and shows the answer beside the CPU's. */
  const castOnGpu = async () => {
    const want = gpuWanted;
    if (!gpu || !want) return;
    const h = await gpu.cast(want.origin, want.direction);
    if (!h) return; // a cast is under way; it casts the latest ray when it ends
    const same = h.triangle === want.triangle;
    gpuLine.textContent =
      h.triangle < 0
        ? `On the GPU (bvh.WGSL_RAYCAST): no hit${same ? ", as on the CPU" : ""}.`
        : `On the GPU (bvh.WGSL_RAYCAST, float32): triangle ${h.triangle}${same ? " (the CPU's)" : ""}, t = ${h.t.toFixed(5)}, ` +
          `weights (${h.u.toFixed(3)}, ${h.v.toFixed(3)}, ${h.w.toFixed(3)}).`;
    Object.assign(section.dataset, {
      gpuWindow: section.dataset.window ?? "",
      gpuTriangle: String(h.triangle),
      gpuHit: JSON.stringify([h.t, h.u, h.v, h.w]),
      gpuPicks: String(Number(section.dataset.gpuPicks ?? 0) + 1),
    });
    if (gpuWanted !== want) void castOnGpu();
  };

  const build = (name: BvhMeshName) => {
    info.textContent = "Generating the mesh and building its tree…";
    tree = null;
    section.dataset.built = "";
    // let the message paint before the work
    setTimeout(() => {
      let start = performance.now();
      mesh = BVH_MESHES[name].make();
      const generateMs = performance.now() - start;
      start = performance.now();
      tree = bvh.buildMesh(mesh.positions, mesh.indices);
      const buildMs = performance.now() - start;
      index = leafIndex(tree);
      // a grid of rays across the view, for the time per ray of a warmed-up cast
      const origin = vec3.create();
      const direction = vec3.create();
      const out = new Float64Array(4);
      let rays = 0;
      let gridMs = 0;
      for (let pass = 0; pass < 2; pass++) {
        start = performance.now();
        rays = 0;
        for (let i = 0; i < GRID; i++) {
          for (let j = 0; j < GRID; j++) {
            const x = ((i + 0.5) / GRID) * BVH_VIEW_W;
            const y = ((j + 0.5) / GRID) * BVH_VIEW_H;
            vec3.screenRayNO(origin, direction, x, y, cam.inverse, cam.viewport);
            bvh.raycast(out, origin, direction, tree, mesh.positions, mesh.indices);
            rays++;
          }
        }
        gridMs = performance.now() - start;
      }
      // brute force through the view's centre, for scale: the second call (the first grows wasm memory)
      vec3.screenRayNO(origin, direction, BVH_VIEW_W / 2, BVH_VIEW_H / 2, cam.inverse, cam.viewport);
      let bruteMs = 0;
      for (let pass = 0; pass < 2; pass++) {
        start = performance.now();
        batch.raycastMesh(out, origin, direction, mesh.positions, mesh.indices);
        bruteMs = performance.now() - start;
      }
      const triangles = mesh.indices.length / 3;
      const nodes = tree.nodes.length / NODE_WORDS;
      const bytes = tree.nodes.byteLength + tree.items.byteLength;
      try {
        view ??= new MeshView(glCanvas);
        view.upload(mesh);
      } catch (error) {
        view = null;
        viewError = ` (the mesh is not drawn: ${String(error)})`;
      }
      info.textContent =
        `${triangles.toLocaleString("en")} triangles made in ${ms(generateMs)} ms; bvh.buildMesh: ${ms(buildMs)} ms, ` +
        `${nodes.toLocaleString("en")} nodes, ${(bytes / triangles).toFixed(1)} bytes a triangle. ` +
        `A ${GRID} × ${GRID} grid of rays across the view: ${((1000 * gridMs) / rays).toFixed(2)} µs a ray; ` +
        `brute force (batch.raycastMesh): ${ms(bruteMs)} ms a ray.${viewError}`;
      Object.assign(section.dataset, {
        mesh: name,
        triangles: String(triangles),
        nodes: String(nodes),
        treeHash: String(treeHash(tree)),
        generateMs: String(generateMs),
        buildMs: String(buildMs),
        bruteMs: String(bruteMs),
        gridMicros: String((1000 * gridMs) / rays),
        built: "1",
      });
      picked = null;
      setBoxes();
      drawAll();
      void GpuCaster.create().then(
        (caster) => {
          if (typeof caster === "string") {
            gpuLine.textContent = `On the GPU (bvh.WGSL_RAYCAST): not here, ${caster}.`;
            section.dataset.gpu = "none";
            return;
          }
          gpu ??= caster;
          gpu.upload(tree!, mesh!);
          gpuLine.textContent = "On the GPU (bvh.WGSL_RAYCAST): ready; move the mouse over the mesh.";
          section.dataset.gpu = "ready";
        },
        (error) => {
          gpuLine.textContent = `On the GPU (bvh.WGSL_RAYCAST): WebGPU failed (${String(error)}).`;
          section.dataset.gpu = "none";
        },
      );
    }, 30);
  };

  overlay.addEventListener("mousemove", (e) => {
    // window coordinates: CSS pixels from the content box's corner, y from the bottom
    pending = [
      (e.offsetX * BVH_VIEW_W) / overlay.clientWidth,
      BVH_VIEW_H - (e.offsetY * BVH_VIEW_H) / overlay.clientHeight,
    ];
    // one pick per frame, at the latest position
    requestAnimationFrame(() => {
      if (!pending) return;
      const [x, y] = pending;
      pending = null;
      pickAt(x, y);
    });
  });
  yaw.addEventListener("input", () => {
    cam = bvhCamera(Number(yaw.value));
    section.dataset.yaw = yaw.value;
    picked = null;
    drawAll();
  });
  depth.addEventListener("input", () => {
    setBoxes();
    drawOverlay();
  });
  meshSelect.addEventListener("change", () => build(meshSelect.value as BvhMeshName));
  open.addEventListener("click", () => {
    section.hidden = false;
    section.dataset.yaw = yaw.value;
    if (!mesh) build(meshSelect.value as BvhMeshName);
  });
  section.querySelector("#bvh-close")!.addEventListener("click", () => {
    section.hidden = true;
  });
}
