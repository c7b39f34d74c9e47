/**
 * The playground's picking and visibility step (issue 21): the pipeline run backward. A scene of
 * boxes seen by a first camera (click to pick: vec3.screenRayNO, then geometry.rayAABB on the
 * boxes batch.cullBoxes kept) and by a second camera that shows the first one's frustum (its
 * corners unprojected with vec3.unprojectNO), the ray and the hit point, with the culled boxes
 * greyed and the visible counts of batch.cullBoxes and batch.cullSpheres. 2D canvases, drawn
 * with vec3.projectNO (painter's order); main.ts mounts it as an overlay opened from the header.
 * The scene and the cameras are pure functions, so the browser test recomputes them.
 */
import * as batch from "../../../src/batch.js";
import * as geometry from "../../../src/geometry.js";
import * as mat4 from "../../../src/mat4.js";
import type { mat4 as Mat4, ReadonlyVec3, vec3 as Vec3 } from "../../../src/types.js";
import * as vec3 from "../../../src/vec3.js";

/** Each canvas's size in CSS pixels, the viewport of both cameras (the backing store has devicePixelRatio times more). */
export const VIEW_W = 560;
export const VIEW_H = 400;
/** The first camera's projection: perspectiveNO, a finite far plane so that the frustum closes. */
export const FOVY = (50 * Math.PI) / 180;
export const NEAR = 0.5;
export const FAR = 16;

/** A deterministic scene: `[cx, cy, cz, ex, ey, ez]` per box on a jittered 9 × 9 grid. */
export function sceneBoxes(): Float32Array {
  const boxes: number[] = [];
  let seed = 21;
  const random = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed / 2147483648;
  };
  for (let i = 0; i < 9; i++) {
    for (let j = 0; j < 9; j++) {
      const ex = 0.35 + 0.35 * random();
      const ey = 0.3 + 0.9 * random();
      const ez = 0.35 + 0.35 * random();
      const x = (i - 4) * 2.6 + (random() - 0.5) * 0.8;
      const z = (j - 4) * 2.6 + (random() - 0.5) * 0.8;
      boxes.push(x, ey, z, ex, ey, ez);
    }
  }
  return new Float32Array(boxes);
}

/** The bounding sphere of each box: its centre and the half-diagonal. */
export function boundingSpheres(boxes: Float32Array): Float32Array {
  const n = boxes.length / 6;
  const spheres = new Float32Array(4 * n);
  for (let i = 0; i < n; i++) {
    const b = boxes.subarray(6 * i, 6 * i + 6);
    spheres.set([b[0] as number, b[1] as number, b[2] as number, Math.hypot(b[3]!, b[4]!, b[5]!)], 4 * i);
  }
  return spheres;
}

export interface Camera {
  eye: Vec3;
  view: Mat4;
  projection: Mat4;
  viewProjection: Mat4;
  inverse: Mat4;
  viewport: [number, number, number, number];
}

function camera(eye: ReadonlyVec3, target: ReadonlyVec3, fovy: number, near: number, far: number): Camera {
  const view = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
  const projection = mat4.perspectiveNO(mat4.create(), fovy, VIEW_W / VIEW_H, near, far);
  const viewProjection = mat4.multiply(mat4.create(), projection, view);
  return {
    eye: vec3.clone(eye),
    view,
    projection,
    viewProjection,
    inverse: mat4.invert(mat4.create(), viewProjection)!,
    viewport: [0, 0, VIEW_W, VIEW_H],
  };
}

/** The first camera, turned by `yaw` (radians) about the scene's vertical axis, from off-centre. */
export function firstCamera(yaw: number): Camera {
  const eye = [3 + 6 * Math.sin(yaw), 2.2, 3 + 6 * Math.cos(yaw)] as Vec3;
  const target = [3 - 4 * Math.sin(yaw), 0.6, 3 - 4 * Math.cos(yaw)] as Vec3;
  return camera(eye, target, FOVY, NEAR, FAR);
}

/** The second camera: high above, looking down on the whole scene. */
export function secondCamera(): Camera {
  return camera([-6, 30, 22], [1, 0, 1], (45 * Math.PI) / 180, 1, 100);
}

/** Culls the boxes and their bounding spheres against `cam`'s frustum planes (world space). */
export function cull(
  cam: Camera,
  boxes: Float32Array,
): { planes: Float32Array; visible: Uint8Array; count: number; sphereCount: number } {
  const planes = mat4.getFrustumPlanesNO(new Float32Array(24), cam.viewProjection);
  const n = boxes.length / 6;
  const visible = new Uint8Array(n);
  const count = batch.cullBoxes(visible, boxes, planes);
  const sphereCount = batch.cullSpheres(new Uint8Array(n), boundingSpheres(boxes), planes);
  return { planes, visible, count, sphereCount };
}

export interface Pick {
  origin: Vec3;
  direction: Vec3;
  /** The box hit first, or −1. */
  index: number;
  t: number;
  hit: Vec3 | null;
}

/**
 * The box under window point `(x, y)` (y from the bottom): the ray through it, then the nearest
 * rayAABB hit among the boxes the culling kept (a culled box cannot be on screen).
 */
export function pick(cam: Camera, boxes: Float32Array, visible: Uint8Array, x: number, y: number): Pick | null {
  const origin = vec3.create();
  const direction = vec3.create();
  if (!vec3.screenRayNO(origin, direction, x, y, cam.inverse, cam.viewport)) return null;
  let index = -1;
  let t = Number.POSITIVE_INFINITY;
  const aabb = new Float64Array(6);
  for (let i = 0; i < visible.length; i++) {
    if (visible[i] !== 1) continue;
    for (let k = 0; k < 3; k++) {
      aabb[k] = (boxes[6 * i + k] as number) - (boxes[6 * i + 3 + k] as number);
      aabb[k + 3] = (boxes[6 * i + k] as number) + (boxes[6 * i + 3 + k] as number);
    }
    const ti = geometry.rayAABB(origin, direction, aabb);
    if (ti !== null && ti < t) {
      t = ti;
      index = i;
    }
  }
  const hit = index < 0 ? null : vec3.scaleAndAdd(vec3.create(), origin, direction, t);
  return { origin, direction, index, t, hit };
}

/** The culled boxes' grey, before shading. */
const GREY = 0.82;
const LIGHT = vec3.normalize(vec3.create(), [0.4, 1, 0.6]);
/** The box faces: axis, sign, and the corner bits (x = 1, y = 2, z = 4) in drawing order. */
const FACES: readonly [number, number, readonly number[]][] = [
  [0, -1, [0, 4, 6, 2]],
  [0, 1, [1, 3, 7, 5]],
  [1, -1, [0, 1, 5, 4]],
  [1, 1, [2, 6, 7, 3]],
  [2, -1, [0, 2, 3, 1]],
  [2, 1, [4, 5, 7, 6]],
];

function hue(i: number): [number, number, number] {
  const h = (i * 137.508) % 360;
  // an HSL colour at s = 55 %, l = 55 %, as RGB
  const f = (n: number) => {
    const k = (n + h / 30) % 12;
    return 0.55 - 0.55 * 0.45 * Math.max(-1, Math.min(k - 3, 9 - k, 1));
  };
  return [f(0), f(8), f(4)];
}

/** Canvas coordinates of a world point through `cam` (y down), or null behind the eye plane. */
function toCanvas(cam: Camera, p: ReadonlyVec3): [number, number] | null {
  const w = vec3.projectNO(vec3.create(), p, cam.viewProjection, cam.viewport);
  return w === null ? null : [w[0], VIEW_H - w[1]];
}

/** In front of the near plane of `cam`: its view-space z below −near. */
function inFront(cam: Camera, p: ReadonlyVec3, near: number): boolean {
  return vec3.transformMat4(vec3.create(), p, cam.view)[2] < -near;
}

function line(ctx: CanvasRenderingContext2D, cam: Camera, a: ReadonlyVec3, b: ReadonlyVec3): void {
  const pa = toCanvas(cam, a);
  const pb = toCanvas(cam, b);
  if (!pa || !pb) return;
  ctx.beginPath();
  ctx.moveTo(pa[0], pa[1]);
  ctx.lineTo(pb[0], pb[1]);
  ctx.stroke();
}

function dot(ctx: CanvasRenderingContext2D, cam: Camera, p: ReadonlyVec3, r: number, fill: string): void {
  const c = toCanvas(cam, p);
  if (!c) return;
  ctx.fillStyle = fill;
  ctx.strokeStyle = "#ffffff";
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(c[0], c[1], r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}

/** Draws the boxes through `cam`, far to near, shaded by face; `only` skips the boxes it rejects. */
function drawBoxes(
  ctx: CanvasRenderingContext2D,
  cam: Camera,
  near: number,
  boxes: Float32Array,
  visible: Uint8Array,
  picked: number,
  only: (i: number) => boolean,
): void {
  const n = boxes.length / 6;
  const order = Array.from({ length: n }, (_, i) => i).filter(only);
  const distance = (i: number) => vec3.distance(cam.eye, [boxes[6 * i]!, boxes[6 * i + 1]!, boxes[6 * i + 2]!]);
  order.sort((a, b) => distance(b) - distance(a));
  const corner = vec3.create();
  for (const i of order) {
    const b = boxes.subarray(6 * i, 6 * i + 6);
    const corners: [number, number][] = [];
    let front = true;
    for (let c = 0; c < 8; c++) {
      for (let k = 0; k < 3; k++) corner[k] = (b[k] as number) + ((c >> k) & 1 ? 1 : -1) * (b[k + 3] as number);
      const p = inFront(cam, corner, near) ? toCanvas(cam, corner) : null;
      if (!p) front = false;
      else corners.push(p);
    }
    if (!front) continue;
    const rgb = hue(i);
    for (const [axis, sign, ids] of FACES) {
      const faceCentre = [b[0] as number, b[1] as number, b[2] as number] as Vec3;
      faceCentre[axis] += sign * (b[axis + 3] as number);
      if (sign * ((faceCentre[axis] as number) - (cam.eye[axis] as number)) >= 0) continue; // faces away
      const light = 0.55 + 0.45 * Math.max(0, sign * (LIGHT[axis] as number));
      const shade = (v: number) => Math.round(255 * Math.min(1, v * light));
      // culled: a neutral grey (r = g = b), shaded as the others
      ctx.fillStyle =
        visible[i] === 1 ? `rgb(${rgb.map(shade).join(",")})` : `rgb(${Array(3).fill(shade(GREY)).join(",")})`;
      ctx.beginPath();
      for (const id of ids) ctx.lineTo(corners[id]![0], corners[id]![1]);
      ctx.closePath();
      ctx.fill();
      ctx.strokeStyle = i === picked ? "#1f2633" : "rgb(255 255 255 / 50%)";
      ctx.lineWidth = i === picked ? 2.5 : 1;
      ctx.stroke();
    }
  }
}

function drawFirst(
  ctx: CanvasRenderingContext2D,
  cam: Camera,
  boxes: Float32Array,
  visible: Uint8Array,
  p: Pick | null,
) {
  ctx.fillStyle = "#f4f6fa";
  ctx.fillRect(0, 0, VIEW_W, VIEW_H);
  // only what survived the culling is drawn (and can be picked)
  drawBoxes(ctx, cam, NEAR, boxes, visible, p?.index ?? -1, (i) => visible[i] === 1);
  if (p?.hit) dot(ctx, cam, p.hit, 5, "#e0312b");
}

function drawSecond(
  ctx: CanvasRenderingContext2D,
  cam: Camera,
  first: Camera,
  boxes: Float32Array,
  visible: Uint8Array,
  p: Pick | null,
) {
  ctx.fillStyle = "#f4f6fa";
  ctx.fillRect(0, 0, VIEW_W, VIEW_H);
  ctx.strokeStyle = "#dde2ea";
  ctx.lineWidth = 1;
  for (let g = -13; g <= 13; g += 2.6) {
    line(ctx, cam, [g, 0, -13], [g, 0, 13]);
    line(ctx, cam, [-13, 0, g], [13, 0, g]);
  }
  drawBoxes(ctx, cam, 1, boxes, visible, p?.index ?? -1, () => true);
  // the first camera's frustum: the viewport's corners at depth 0 (near) and 1 (far), unprojected
  const corners: Vec3[] = [];
  for (let c = 0; c < 8; c++) {
    const win = [c & 1 ? VIEW_W : 0, c & 2 ? VIEW_H : 0, c & 4 ? 1 : 0] as Vec3;
    corners.push(vec3.unprojectNO(vec3.create(), win, first.inverse, first.viewport)!);
  }
  ctx.strokeStyle = "#3867d6";
  ctx.lineWidth = 1.5;
  for (let c = 0; c < 8; c++) {
    for (const bit of [1, 2, 4]) if (!(c & bit)) line(ctx, cam, corners[c]!, corners[c | bit]!);
  }
  ctx.setLineDash([4, 3]);
  for (let c = 0; c < 4; c++) line(ctx, cam, first.eye, corners[c]!);
  ctx.setLineDash([]);
  dot(ctx, cam, first.eye, 4, "#3867d6");
  if (p) {
    const end = p.hit ?? vec3.scaleAndAdd(vec3.create(), p.origin, p.direction, FAR);
    ctx.strokeStyle = "#e0312b";
    ctx.lineWidth = 2;
    line(ctx, cam, p.origin, end);
    if (p.hit) dot(ctx, cam, p.hit, 5, "#e0312b");
  }
}

/**
 * Adds a "Picking and culling" button to the header that opens the step as an overlay (hidden, it
 * takes no space and no clicks). The section's data attributes carry the state for the browser
 * test: yaw, the first camera's view-projection, the counts, the last click's window point, pick
 * and hit.
 */
export function mountPickingStep(): void {
  const section = document.createElement("section");
  section.id = "picking-step";
  section.className = "panel picking-step";
  section.hidden = true;
  section.setAttribute("role", "dialog");
  section.setAttribute("aria-label", "Picking and visibility");
  section.innerHTML = `
    <button type="button" id="picking-close" class="picking-close">Close</button>
    <h2>Picking and visibility: the pipeline backward</h2>
    <p class="picking-text">The lecture composes a sequence of transforms into one matrix, the rightmost
    applied first; a camera adds two more, <b>P · V</b>, from world space to clip space, then the divide
    by w and the viewport. Picking runs it backward: <b>unprojection</b> multiplies window coordinates
    (mapped back to NDC) by the inverse <b>(P · V)⁻¹</b>, and the two points it gives at the near plane
    and between near and far make the ray through the pixel (<code>vec3.screenRayNO</code>, which never
    unprojects a far plane at infinity); <code>geometry.rayAABB</code> finds the box it meets first.
    Culling runs the frustum the other way: a point is inside when −w ≤ x, y, z ≤ w in clip space, so
    each plane is a sum or difference of two <b>rows</b> of P · V (Gribb–Hartmann,
    <code>mat4.getFrustumPlanesNO</code>): left = row 4 + row 1, right = row 4 − row 1, and so on, in
    world space because the matrix maps from it (a plane is a covector: it moves by the inverse transpose,
    the lecture's rule for normals). <code>batch.cullBoxes</code> drops a box only when it is wholly
    outside one plane. The test is <b>conservative</b>: it never drops a visible box, but a box just beyond
    a corner of the frustum, outside the frustum yet on the inner side of each plane alone, is kept: a
    false positive costs a draw call, a false negative would be a hole in the picture. Bounding
    spheres (<code>batch.cullSpheres</code>) are looser still.</p>
    <div class="picking-controls">
      <label>Turn the first camera <input type="range" id="picking-yaw" min="-3.14" max="3.14" step="0.01" value="0.35"></label>
      <output id="picking-count" class="picking-count"></output>
    </div>
    <div class="picking-views">
      <figure><canvas id="picking-first" width="${VIEW_W}" height="${VIEW_H}" aria-label="The first camera's view: click to pick"></canvas>
        <figcaption>First camera: what survived culling. <b>Click a box to pick it.</b> <span id="picking-result"></span></figcaption></figure>
      <figure><canvas id="picking-second" width="${VIEW_W}" height="${VIEW_H}" aria-label="The second camera: the first one's frustum, the ray and the culled boxes"></canvas>
        <figcaption>Second camera: the first one's frustum (blue), the pick ray and hit point (red), culled boxes grey.</figcaption></figure>
    </div>`;
  document.body.append(section);
  const open = document.createElement("button");
  open.type = "button";
  open.id = "picking-open";
  open.textContent = "Picking and culling";
  (document.querySelector("header nav") ?? document.body).append(open);
  const first = section.querySelector<HTMLCanvasElement>("#picking-first")!;
  /** A 2D context drawing in CSS pixels (the viewport's units) on a backing store of device pixels. */
  const context2d = (canvas: HTMLCanvasElement) => {
    const ratio = Math.max(1, devicePixelRatio || 1);
    Object.assign(canvas, { width: Math.round(VIEW_W * ratio), height: Math.round(VIEW_H * ratio) });
    Object.assign(canvas.style, { width: `${VIEW_W}px`, height: `${VIEW_H}px` });
    const ctx = canvas.getContext("2d")!;
    ctx.setTransform(canvas.width / VIEW_W, 0, 0, canvas.height / VIEW_H, 0, 0);
    return ctx;
  };
  const firstCtx = context2d(first);
  const secondCtx = context2d(section.querySelector<HTMLCanvasElement>("#picking-second")!);
  const yaw = section.querySelector<HTMLInputElement>("#picking-yaw")!;
  const countOut = section.querySelector<HTMLOutputElement>("#picking-count")!;
  const result = section.querySelector<HTMLElement>("#picking-result")!;
  const boxes = sceneBoxes();
  const overview = secondCamera();
  let cam = firstCamera(Number(yaw.value));
  let culled = cull(cam, boxes);
  let picked: Pick | null = null;
  const draw = () => {
    drawFirst(firstCtx, cam, boxes, culled.visible, picked);
    drawSecond(secondCtx, overview, cam, boxes, culled.visible, picked);
    const n = boxes.length / 6;
    countOut.value = `Visible: ${culled.count} of ${n} boxes (cullBoxes); ${culled.sphereCount} bounding spheres (cullSpheres)`;
    result.textContent =
      picked === null
        ? ""
        : picked.index < 0
          ? "Missed: the ray meets no box."
          : `Picked box ${picked.index} at t = ${picked.t.toFixed(3)}, hit (${Array.from(picked.hit!, (v) => v.toFixed(2)).join(", ")}).`;
    Object.assign(section.dataset, {
      yaw: yaw.value,
      viewProjection: JSON.stringify(Array.from(cam.viewProjection)),
      visible: String(culled.count),
      visibleSpheres: String(culled.sphereCount),
      picked: String(picked?.index ?? ""),
      hit: picked?.hit ? JSON.stringify(Array.from(picked.hit)) : "",
      frame: String(Number(section.dataset.frame ?? 0) + 1),
    });
  };
  yaw.addEventListener("input", () => {
    cam = firstCamera(Number(yaw.value));
    culled = cull(cam, boxes);
    picked = null;
    draw();
  });
  first.addEventListener("click", (e) => {
    // window coordinates: canvas pixels from the content box's corner, y from the bottom
    const x = (e.offsetX * VIEW_W) / first.clientWidth;
    const y = VIEW_H - (e.offsetY * VIEW_H) / first.clientHeight;
    section.dataset.window = JSON.stringify([x, y]);
    picked = pick(cam, boxes, culled.visible, x, y);
    draw();
  });
  open.addEventListener("click", () => {
    section.hidden = false;
    draw();
  });
  section.querySelector("#picking-close")!.addEventListener("click", () => {
    section.hidden = true;
  });
}
