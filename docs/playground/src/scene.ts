/**
 * The 3D view: a small airplane with its own axes, the world axes, a ground
 * grid and the helpers of the current steps (axes, fixed points, planes,
 * gimbal rings). Every matrix here is computed with glmx. What to draw (the
 * meshes, the draw list, the camera) is shared by two renderers: WebGL here,
 * and WebGPU with reverse-Z in scene-webgpu.ts (renderer.ts picks one).
 */
import * as glMatrix from "../../../src/common.js";
import * as mat3 from "../../../src/mat3.js";
import * as mat4 from "../../../src/mat4.js";
import * as quat from "../../../src/quat.js";
import type { mat4 as Mat4, ReadonlyMat4, ReadonlyVec3, vec3 as Vec3 } from "../../../src/types.js";
import * as vec3 from "../../../src/vec3.js";
import * as vec4 from "../../../src/vec4.js";

export type RGB = readonly [number, number, number];

export interface Rod {
  a: ReadonlyVec3;
  b: ReadonlyVec3;
  color: RGB;
}
export interface Marker {
  p: ReadonlyVec3;
  color: RGB;
  /** Half the cube's edge, world units (default 0.11). */
  size?: number;
}
export interface Tinted {
  model: ReadonlyMat4;
  color: RGB;
}

/** What to draw in one frame. */
export interface Frame {
  /** M: the object and its axes. */
  model: ReadonlyMat4;
  /** Faint copies of the object's axes (the two ends of a slerp). */
  ghosts: ReadonlyMat4[];
  rods: Rod[];
  markers: Marker[];
  /** Unit rings in the xy plane, placed by their model matrix. */
  rings: Tinted[];
  /** Translucent 5 × 5 squares in the xy plane, placed by their model matrix. */
  planes: Tinted[];
}

/** Orbit camera, radians and world units. */
export interface Camera {
  azimuth: number;
  elevation: number;
  distance: number;
  target: Vec3;
}

/** The camera's lens: vertical field of view (radians) and the near and far planes. */
export const LENS = { fovy: glMatrix.toRadian(40), near: 0.1, far: 200 } as const;

/** What main.ts draws with: the WebGL or the WebGPU renderer. */
export interface Renderer {
  /** Which API draws. */
  readonly backend: "webgpu" | "webgl2" | "webgl";
  /** How the view says which one runs, e.g. "WebGPU (swiftshader), reverse-Z depth32float". */
  readonly label: string;
  camera: Camera;
  render(frame: Frame): void;
  /** Where a world point lands on the canvas, in CSS pixels; null behind the camera. */
  project(p: ReadonlyVec3): { x: number; y: number } | null;
}

export function defaultCamera(): Camera {
  return { azimuth: 0.95, elevation: 0.4, distance: 11.5, target: [0, 0.7, 0] };
}

/** The eye position of an orbit camera. */
export function eyeOf(c: Camera): Vec3 {
  return [
    c.target[0] + c.distance * Math.cos(c.elevation) * Math.sin(c.azimuth),
    c.target[1] + c.distance * Math.sin(c.elevation),
    c.target[2] + c.distance * Math.cos(c.elevation) * Math.cos(c.azimuth),
  ];
}

/** Projects with `viewProj` to CSS pixels of a canvas `width` × `height`; null behind the camera. */
export function projectTo(viewProj: ReadonlyMat4, p: ReadonlyVec3, width: number, height: number) {
  const v = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], viewProj);
  if (v[3] <= 0.01) return null;
  return { x: (v[0] / v[3] / 2 + 0.5) * width, y: (0.5 - v[1] / v[3] / 2) * height };
}

/** Resizes a canvas's drawing buffer to its CSS size × devicePixelRatio (at most 2). */
export function fitCanvas(canvas: HTMLCanvasElement): void {
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
  const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
}

export type MeshName = "plane" | "axes" | "world" | "grid" | "ring" | "cube" | "quad";

/** One draw: a mesh, its model matrix, a tint mixed in by `amount`, its opacity. */
export interface DrawCall {
  mesh: MeshName;
  model: ReadonlyMat4;
  tint: RGB | null;
  amount: number;
  alpha: number;
  /** Drawn after the opaque ones, blended, without writing depth. */
  translucent: boolean;
}

type GL = WebGLRenderingContext | WebGL2RenderingContext;

interface Mesh {
  buffer: WebGLBuffer;
  count: number;
  mode: number;
}

const VS = `
attribute vec3 aPos;
attribute vec3 aNormal;
attribute vec3 aColor;
uniform mat4 uViewProj;
uniform mat4 uModel;
uniform mat3 uNormal;
varying vec3 vNormal;
varying vec3 vColor;
void main() {
  vNormal = uNormal * aNormal;
  vColor = aColor;
  gl_Position = uViewProj * uModel * vec4(aPos, 1.0);
}`;

const FS = `
precision mediump float;
varying vec3 vNormal;
varying vec3 vColor;
uniform vec4 uTint;
uniform float uAlpha;
uniform float uLit;
void main() {
  float n = length(vNormal);
  float d = n > 1e-6 ? abs(dot(vNormal / n, vec3(0.37, 0.84, 0.4))) : 0.6;
  float light = mix(1.0, 0.38 + 0.62 * d, uLit);
  gl_FragColor = vec4(mix(vColor, uTint.rgb, uTint.a) * light, uAlpha);
}`;

/** Interleaved position, normal, colour: 9 floats a vertex. */
class Geometry {
  data: number[] = [];
  vertex(p: ReadonlyVec3, n: ReadonlyVec3, c: RGB): void {
    this.data.push(p[0], p[1], p[2], n[0], n[1], n[2], c[0], c[1], c[2]);
  }
  quad(a: Vec3, b: Vec3, c: Vec3, d: Vec3, n: ReadonlyVec3, color: RGB): void {
    for (const p of [a, b, c, a, c, d]) this.vertex(p, n, color);
  }
  triangle(a: Vec3, b: Vec3, c: Vec3, color: RGB): void {
    const n = vec3.cross(vec3.create(), vec3.subtract(vec3.create(), b, a), vec3.subtract(vec3.create(), c, a));
    vec3.normalize(n, n);
    for (const p of [a, b, c]) this.vertex(p, n, color);
  }
  /** An axis-aligned box centred at `c` with half sizes `h`. */
  box(c: ReadonlyVec3, h: ReadonlyVec3, color: RGB): void {
    const corner = (sx: number, sy: number, sz: number): Vec3 => [c[0] + sx * h[0], c[1] + sy * h[1], c[2] + sz * h[2]];
    this.quad(corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1), [1, 0, 0], color);
    this.quad(corner(-1, -1, 1), corner(-1, 1, 1), corner(-1, 1, -1), corner(-1, -1, -1), [-1, 0, 0], color);
    this.quad(corner(-1, 1, -1), corner(-1, 1, 1), corner(1, 1, 1), corner(1, 1, -1), [0, 1, 0], color);
    this.quad(corner(-1, -1, 1), corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), [0, -1, 0], color);
    this.quad(corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1), [0, 0, 1], color);
    this.quad(corner(1, -1, -1), corner(-1, -1, -1), corner(-1, 1, -1), corner(1, 1, -1), [0, 0, -1], color);
  }
  /** An arrow from the origin along the unit axis `axis` (0, 1, 2). */
  arrow(axis: number, length: number, thickness: number, color: RGB): void {
    const along = (t: number, u: number, v: number): Vec3 => {
      const p: Vec3 = [0, 0, 0];
      p[axis] = t;
      p[(axis + 1) % 3] = u;
      p[(axis + 2) % 3] = v;
      return p;
    };
    const shaft = length * 0.86;
    const h: Vec3 = [thickness, thickness, thickness];
    h[axis] = shaft / 2;
    this.box(along(shaft / 2, 0, 0), h, color);
    const w = thickness * 3.2;
    const tip = along(length, 0, 0);
    const base = [along(shaft, w, w), along(shaft, -w, w), along(shaft, -w, -w), along(shaft, w, -w)];
    for (let i = 0; i < 4; i++) this.triangle(base[i], base[(i + 1) % 4], tip, color);
    this.quad(base[3], base[2], base[1], base[0], along(-1, 0, 0), color);
  }
  /** A ring of radius 1 in the xy plane, a tube of radius `r`. */
  torus(r: number, color: RGB): void {
    const N = 96;
    const K = 8;
    const point = (i: number, k: number, n: Vec3): Vec3 => {
      const a = (i / N) * 2 * Math.PI;
      const b = (k / K) * 2 * Math.PI;
      vec3.set(n, Math.cos(a) * Math.cos(b), Math.sin(a) * Math.cos(b), Math.sin(b));
      return [Math.cos(a) + r * n[0], Math.sin(a) + r * n[1], r * n[2]];
    };
    for (let i = 0; i < N; i++) {
      for (let k = 0; k < K; k++) {
        const n = [vec3.create(), vec3.create(), vec3.create(), vec3.create()];
        const p = [point(i, k, n[0]), point(i + 1, k, n[1]), point(i + 1, k + 1, n[2]), point(i, k + 1, n[3])];
        for (const j of [0, 1, 2, 0, 2, 3]) this.vertex(p[j], n[j], color);
      }
    }
  }
}

const RED: RGB = [0.93, 0.3, 0.3];
const GREEN: RGB = [0.36, 0.82, 0.4];
const BLUE: RGB = [0.36, 0.56, 1];
const WHITE: RGB = [1, 1, 1];

/** Size of the object: the airplane is about 2·SIZE long and 2.4·SIZE wide. */
export const SIZE = 1.5;

function airplane(): Geometry {
  const g = new Geometry();
  const body: RGB = [0.86, 0.88, 0.92];
  const box = (c: Vec3, h: Vec3, color: RGB) => g.box(vec3.scale(c, c, SIZE), vec3.scale(h, h, SIZE), color);
  box([0, 0, 0.05], [0.15, 0.15, 0.75], body); // fuselage, nose towards −z
  box([0, -0.02, -0.78], [0.1, 0.1, 0.08], [0.98, 0.78, 0.3]); // nose
  box([0, 0.16, -0.38], [0.1, 0.045, 0.16], [0.2, 0.32, 0.55]); // cockpit, on top
  box([-0.68, 0, -0.05], [0.53, 0.03, 0.22], [0.85, 0.27, 0.27]); // port wing (−x), red
  box([0.68, 0, -0.05], [0.53, 0.03, 0.22], [0.25, 0.7, 0.36]); // starboard wing (+x), green
  box([0, 0.04, 0.68], [0.34, 0.025, 0.1], body); // tailplane
  box([0, 0.33, 0.7], [0.025, 0.2, 0.12], [0.98, 0.78, 0.3]); // fin, on top
  return g;
}

/** Every mesh's vertices (position, normal, colour: 9 floats each) and whether it is lines. */
export function meshGeometry(): Record<MeshName, { data: Float32Array; lines: boolean }> {
  const axes = new Geometry();
  axes.arrow(0, 1.4 * SIZE, 0.03, RED);
  axes.arrow(1, 1.4 * SIZE, 0.03, GREEN);
  axes.arrow(2, 1.4 * SIZE, 0.03, BLUE);
  const world = new Geometry();
  world.arrow(0, 4.5, 0.016, [0.75, 0.32, 0.32]);
  world.arrow(1, 4, 0.016, [0.33, 0.65, 0.36]);
  world.arrow(2, 4.5, 0.016, [0.35, 0.5, 0.85]);
  const grid = new Geometry();
  for (let i = -5; i <= 5; i++) {
    const c: RGB = i === 0 ? [0.36, 0.4, 0.48] : [0.25, 0.28, 0.34];
    grid.vertex([i, 0, -5], [0, 1, 0], c);
    grid.vertex([i, 0, 5], [0, 1, 0], c);
    grid.vertex([-5, 0, i], [0, 1, 0], c);
    grid.vertex([5, 0, i], [0, 1, 0], c);
  }
  const ring = new Geometry();
  ring.torus(0.012, WHITE);
  const cube = new Geometry();
  cube.box([0, 0, 0], [1, 1, 1], WHITE);
  const quad = new Geometry();
  quad.quad([-2.5, -2.5, 0], [2.5, -2.5, 0], [2.5, 2.5, 0], [-2.5, 2.5, 0], [0, 0, 1], WHITE);
  const mesh = (g: Geometry, lines = false) => ({ data: new Float32Array(g.data), lines });
  return {
    plane: mesh(airplane()),
    axes: mesh(axes),
    world: mesh(world),
    grid: mesh(grid, true),
    ring: mesh(ring),
    cube: mesh(cube),
    quad: mesh(quad),
  };
}

/** The frame as a list of draws: the opaque ones first, then the translucent ones. */
export function drawCalls(frame: Frame): DrawCall[] {
  const calls: DrawCall[] = [];
  const opaque = (mesh: MeshName, model: ReadonlyMat4, tint: RGB | null = null) =>
    calls.push({ mesh, model, tint, amount: tint ? 1 : 0, alpha: 1, translucent: false });
  const I = mat4.create();
  opaque("grid", I);
  opaque("world", I);
  opaque("plane", frame.model);
  opaque("axes", frame.model);
  for (const marker of frame.markers) {
    const m = mat4.fromTranslation(mat4.create(), marker.p);
    const size = marker.size ?? 0.11;
    opaque("cube", mat4.scale(m, m, [size, size, size]), marker.color);
  }
  const dir = vec3.create();
  const mid = vec3.create();
  const q = quat.create();
  for (const rod of frame.rods) {
    vec3.subtract(dir, rod.b, rod.a);
    const length = vec3.length(dir);
    if (length < 1e-9) continue;
    vec3.scale(dir, dir, 1 / length);
    vec3.lerp(mid, rod.a, rod.b, 0.5);
    quat.rotationTo(q, [0, 0, 1], dir);
    // Extend the axis well past both points.
    opaque(
      "cube",
      mat4.fromRotationTranslationScale(mat4.create(), q, mid, [0.025, 0.025, length / 2 + 3.5]),
      rod.color,
    );
  }
  for (const ring of frame.rings) opaque("ring", ring.model, ring.color);
  for (const ghost of frame.ghosts) {
    calls.push({ mesh: "axes", model: ghost, tint: null, amount: 0, alpha: 0.4, translucent: true });
  }
  for (const plane of frame.planes) {
    calls.push({ mesh: "quad", model: plane.model, tint: plane.color, amount: 1, alpha: 0.12, translucent: true });
  }
  return calls;
}

export class Scene implements Renderer {
  readonly gl: GL;
  readonly backend: "webgl2" | "webgl";
  readonly label: string;
  private readonly program: WebGLProgram;
  private readonly loc: Record<string, WebGLUniformLocation | null>;
  private readonly attrib: { pos: number; normal: number; color: number };
  private readonly meshes: Record<MeshName, Mesh>;
  private readonly view = mat4.create();
  private readonly proj = mat4.create();
  private readonly viewProj = mat4.create();
  private readonly normal = mat3.create();
  camera = defaultCamera();

  /** Returns null when the browser gives no WebGL context. */
  static create(canvas: HTMLCanvasElement): Scene | null {
    const options = { antialias: true, preserveDrawingBuffer: true };
    const gl2 = canvas.getContext("webgl2", options) as WebGL2RenderingContext | null;
    if (gl2) return new Scene(gl2, true);
    const gl1 = canvas.getContext("webgl", options) as WebGLRenderingContext | null;
    return gl1 ? new Scene(gl1, false) : null;
  }

  private constructor(gl: GL, webgl2: boolean) {
    this.gl = gl;
    this.backend = webgl2 ? "webgl2" : "webgl";
    this.label = `${webgl2 ? "WebGL 2" : "WebGL"}, standard depth (perspectiveNO)`;
    this.program = link(gl, VS, FS);
    const uniform = (name: string) => gl.getUniformLocation(this.program, name);
    this.loc = {
      viewProj: uniform("uViewProj"),
      model: uniform("uModel"),
      normal: uniform("uNormal"),
      tint: uniform("uTint"),
      alpha: uniform("uAlpha"),
      lit: uniform("uLit"),
    };
    this.attrib = {
      pos: gl.getAttribLocation(this.program, "aPos"),
      normal: gl.getAttribLocation(this.program, "aNormal"),
      color: gl.getAttribLocation(this.program, "aColor"),
    };
    const geometry = meshGeometry();
    const upload = (name: MeshName) => this.upload(geometry[name].data, geometry[name].lines ? gl.LINES : gl.TRIANGLES);
    this.meshes = {
      plane: upload("plane"),
      axes: upload("axes"),
      world: upload("world"),
      grid: upload("grid"),
      ring: upload("ring"),
      cube: upload("cube"),
      quad: upload("quad"),
    };
  }

  private upload(data: Float32Array, mode: number): Mesh {
    const gl = this.gl;
    const buffer = gl.createBuffer();
    if (!buffer) throw new Error("WebGL: createBuffer failed");
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    return { buffer, count: data.length / 9, mode };
  }

  private updateCamera(): void {
    const canvas = this.gl.canvas as HTMLCanvasElement;
    mat4.lookAt(this.view, eyeOf(this.camera), this.camera.target, [0, 1, 0]);
    mat4.perspective(this.proj, LENS.fovy, canvas.width / canvas.height, LENS.near, LENS.far);
    mat4.multiply(this.viewProj, this.proj, this.view);
  }

  project(p: ReadonlyVec3): { x: number; y: number } | null {
    const canvas = this.gl.canvas as HTMLCanvasElement;
    return projectTo(this.viewProj, p, canvas.clientWidth, canvas.clientHeight);
  }

  private draw(mesh: Mesh, model: ReadonlyMat4, tint: RGB | null = null, amount = 1, alpha = 1): void {
    const gl = this.gl;
    gl.uniformMatrix4fv(this.loc.model, false, model as Float32Array);
    // Normals transform by (M⁻¹)ᵀ; a singular M (a zero scale) has none, so shade flat.
    if (!mat3.normalFromMat4(this.normal, model)) mat3.set(this.normal, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    gl.uniformMatrix3fv(this.loc.normal, false, this.normal as Float32Array);
    gl.uniform4f(this.loc.tint, tint ? tint[0] : 0, tint ? tint[1] : 0, tint ? tint[2] : 0, tint ? amount : 0);
    gl.uniform1f(this.loc.alpha, alpha);
    gl.uniform1f(this.loc.lit, mesh.mode === gl.LINES ? 0 : 1);
    gl.bindBuffer(gl.ARRAY_BUFFER, mesh.buffer);
    gl.vertexAttribPointer(this.attrib.pos, 3, gl.FLOAT, false, 36, 0);
    gl.vertexAttribPointer(this.attrib.normal, 3, gl.FLOAT, false, 36, 12);
    gl.vertexAttribPointer(this.attrib.color, 3, gl.FLOAT, false, 36, 24);
    gl.drawArrays(mesh.mode, 0, mesh.count);
  }

  render(frame: Frame): void {
    const gl = this.gl;
    fitCanvas(gl.canvas as HTMLCanvasElement);
    this.updateCamera();
    gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
    gl.clearColor(0.105, 0.122, 0.157, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE); // reflections turn faces inside out
    gl.disable(gl.BLEND);
    gl.depthMask(true);
    gl.useProgram(this.program);
    gl.enableVertexAttribArray(this.attrib.pos);
    gl.enableVertexAttribArray(this.attrib.normal);
    gl.enableVertexAttribArray(this.attrib.color);
    gl.uniformMatrix4fv(this.loc.viewProj, false, this.viewProj as Float32Array);
    let blending = false;
    for (const call of drawCalls(frame)) {
      if (call.translucent && !blending) {
        // Translucent last, without writing depth.
        blending = true;
        gl.enable(gl.BLEND);
        gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
        gl.depthMask(false);
      }
      this.draw(this.meshes[call.mesh], call.model, call.tint, call.amount, call.alpha);
    }
    gl.depthMask(true);
  }
}

function link(gl: GL, vs: string, fs: string): WebGLProgram {
  const program = gl.createProgram();
  if (!program) throw new Error("WebGL: createProgram failed");
  for (const [type, source] of [
    [gl.VERTEX_SHADER, vs],
    [gl.FRAGMENT_SHADER, fs],
  ] as const) {
    const shader = gl.createShader(type);
    if (!shader) throw new Error("WebGL: createShader failed");
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(`shader: ${gl.getShaderInfoLog(shader)}`);
    gl.attachShader(program, shader);
  }
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`link: ${gl.getProgramInfoLog(program)}`);
  return program;
}

export const COLORS = { RED, GREEN, BLUE, WHITE };
export type { Mat4 };
