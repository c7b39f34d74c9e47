/**
 * The playground's animation step (issue 20): the lecture's reason for quaternions, orientations
 * between keyframes. Three keyframes, a scrubbable t, and lerp, nlerp, slerp and a cubic spline as
 * paths on the unit sphere with their angular speed; and a procedural skinned figure played by
 * the batch pipeline (sampleClipInstances → worldMatricesFromTRS → multiplyMatrices → skinPoints)
 * with its time per frame on the JS and wasm backends. 2D canvases only; main.ts mounts it below
 * the playground.
 */
import * as animation from "../../../src/animation.js";
import * as batch from "../../../src/batch.js";
import * as quat from "../../../src/quat.js";
import type { quat as Quat } from "../../../src/types.js";
import * as vec3 from "../../../src/vec3.js";

/** The keyframes: orientations at t = 0, 1, 2. */
const KEYS: Quat[] = [
  quat.setAxisAngle(quat.create(), [0, 1, 0], 0),
  quat.setAxisAngle(quat.create(), vec3.normalize(vec3.create(), [1, 1, 0]), 2.2),
  quat.setAxisAngle(quat.create(), vec3.normalize(vec3.create(), [0.2, -1, 0.6]), 2.6),
];
const TIMES = new Float32Array([0, 1, 2]);
const LINEAR_VALUES = new Float32Array(KEYS.flatMap((q) => Array.from(q)));
/** CUBICSPLINE triplets with Catmull–Rom tangents (zero at the ends), sign-aligned first. */
const CUBIC_VALUES = (() => {
  const q = KEYS.map((k) => Array.from(k));
  for (let i = 1; i < q.length; i++) {
    const d = q[i]!.reduce((s, x, j) => s + x * q[i - 1]![j]!, 0);
    if (d < 0) q[i] = q[i]!.map((x) => -x);
  }
  const out: number[] = [];
  for (let i = 0; i < q.length; i++) {
    const tangent = i === 0 || i === q.length - 1 ? [0, 0, 0, 0] : q[i + 1]!.map((x, j) => (x - q[i - 1]![j]!) / 2);
    out.push(...tangent, ...q[i]!, ...tangent);
  }
  return new Float32Array(out);
})();

type Method = "lerp" | "nlerp" | "slerp" | "cubic";
const METHODS: readonly Method[] = ["lerp", "nlerp", "slerp", "cubic"];
const COLOR: Record<Method, string> = { lerp: "#e08a00", nlerp: "#5cb85c", slerp: "#3867d6", cubic: "#c2185b" };

/** The orientation of `method` at t ∈ [0, 2] (lerp is left unnormalized, as vec4.lerp gives it). */
function orientation(out: Quat, method: Method, t: number): Quat {
  if (method === "slerp") return animation.sampleQuat(out, TIMES, LINEAR_VALUES, t, "LINEAR");
  if (method === "cubic") return animation.sampleQuat(out, TIMES, CUBIC_VALUES, t, "CUBICSPLINE");
  const k = Math.min(1, Math.floor(t));
  const a = KEYS[k]!;
  const b = quat.dot(a, KEYS[k + 1]!) < 0 ? quat.scale(quat.create(), KEYS[k + 1]!, -1) : KEYS[k + 1]!;
  quat.lerp(out, a, b, t - k);
  return method === "nlerp" ? quat.normalize(out, out) : out;
}

/** The rotation angle between two orientations: 4·atan2 of the shorter arc's chord, no acos. */
function angleBetween(a: Quat, b: Quat): number {
  const na = Math.hypot(a[0], a[1], a[2], a[3]);
  const nb = Math.hypot(b[0], b[1], b[2], b[3]);
  let minus = 0;
  let plus = 0;
  for (let i = 0; i < 4; i++) {
    const x = (a[i] as number) / na;
    const y = (b[i] as number) / nb;
    minus += (x - y) ** 2;
    plus += (x + y) ** 2;
  }
  return 4 * Math.atan2(Math.sqrt(Math.min(minus, plus)), Math.sqrt(Math.max(minus, plus)));
}

/** Angular speed (rad per unit t) of each method at `samples` times across [0, 2]. */
export function angularSpeeds(samples = 200): Record<Method, number[]> {
  const h = 1e-3;
  const a = quat.create();
  const b = quat.create();
  const result = {} as Record<Method, number[]>;
  for (const m of METHODS) {
    result[m] = [];
    for (let i = 0; i < samples; i++) {
      const t = (2 * (i + 0.5)) / samples;
      orientation(a, m, t - h / 2);
      orientation(b, m, t + h / 2);
      result[m].push(angleBetween(a, b) / h);
    }
  }
  return result;
}

const SPHERE = 300;

/** The nose (0, 0, 1) rotated by q, projected orthographically after a fixed view tilt. */
function project(q: Quat): [number, number, number] {
  const v = vec3.transformQuat(vec3.create(), [0, 0, 1], quat.normalize(quat.create(), q));
  const tilt = 0.45;
  const y = v[1] * Math.cos(tilt) - v[2] * Math.sin(tilt);
  const z = v[1] * Math.sin(tilt) + v[2] * Math.cos(tilt);
  const r = SPHERE * 0.42;
  return [SPHERE / 2 + r * v[0], SPHERE / 2 - r * y, z];
}

function drawSphere(ctx: CanvasRenderingContext2D, t: number): void {
  ctx.clearRect(0, 0, SPHERE, SPHERE);
  ctx.strokeStyle = "#dde2ea";
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.arc(SPHERE / 2, SPHERE / 2, SPHERE * 0.42, 0, 2 * Math.PI);
  ctx.stroke();
  const q = quat.create();
  for (const m of METHODS) {
    ctx.fillStyle = COLOR[m];
    // dots at even steps of t: their spacing is the method's speed
    for (let i = 0; i <= 40; i++) {
      const [x, y, z] = project(orientation(q, m, (2 * i) / 40));
      ctx.globalAlpha = z < 0 ? 0.3 : 1;
      ctx.beginPath();
      ctx.arc(x, y, m === "lerp" ? 3.5 : 2.2, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.globalAlpha = 1;
    const [x, y] = project(orientation(q, m, t));
    ctx.strokeStyle = COLOR[m];
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(x, y, 7, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.fillStyle = "#1f2633";
  for (const k of KEYS) {
    const [x, y] = project(k);
    ctx.fillRect(x - 4, y - 4, 8, 8);
  }
}

const PLOT_W = 360;
const PLOT_H = 200;

function drawPlot(ctx: CanvasRenderingContext2D, speeds: Record<Method, number[]>, t: number): void {
  ctx.clearRect(0, 0, PLOT_W, PLOT_H);
  const max = Math.max(...METHODS.flatMap((m) => speeds[m])) * 1.1;
  ctx.strokeStyle = "#dde2ea";
  ctx.strokeRect(30.5, 10.5, PLOT_W - 40, PLOT_H - 40);
  for (const m of METHODS) {
    ctx.strokeStyle = COLOR[m];
    ctx.lineWidth = m === "lerp" ? 4 : 2;
    ctx.beginPath();
    speeds[m].forEach((s, i) => {
      const x = 30 + ((PLOT_W - 40) * (i + 0.5)) / speeds[m].length;
      const y = PLOT_H - 30 - ((PLOT_H - 40) * s) / max;
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    });
    ctx.stroke();
  }
  const x = 30 + ((PLOT_W - 40) * t) / 2;
  ctx.strokeStyle = "#1f2633";
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(x, 10);
  ctx.lineTo(x, PLOT_H - 30);
  ctx.stroke();
  ctx.fillStyle = "#5d6675";
  ctx.font = "11px sans-serif";
  ctx.fillText("angular speed (rad per unit t) against t", 32, PLOT_H - 12);
}

// The skinned figure: a chain of BONES bones, a ribbon of 2 × RINGS vertices, 2 influences each.
const BONES = 8;
const RINGS = 40;
const CROWD = 200;

/** The figure's clip: each bone bends about z, phase-shifted along the chain (LINEAR, 9 keys). */
function figureClip(): batch.PackedClip {
  const channels: batch.ClipChannel[] = [];
  const times = new Float32Array(9).map((_, k) => k / 8);
  for (let j = 0; j < BONES; j++) {
    const values = new Float32Array(4 * 9);
    for (let k = 0; k < 9; k++) {
      const angle = 0.35 * Math.sin(2 * Math.PI * (k / 8 - j / BONES));
      values.set([0, 0, Math.sin(angle / 2), Math.cos(angle / 2)], 4 * k);
    }
    channels.push({ target: j, path: "rotation", times, values, interpolation: "LINEAR" });
  }
  return batch.packClip(channels);
}

interface Figure {
  clip: batch.PackedClip;
  parents: Int32Array;
  R: Float32Array;
  T: Float32Array;
  S: Float32Array;
  local: Float32Array;
  world: Float32Array;
  joints: Float32Array;
  inverseBinds: Float32Array;
  times: Float32Array;
  cursors: Int32Array;
  positions: Float32Array;
  jointIndices: Uint8Array;
  weights: Float32Array;
  skinned: Float32Array;
}

function makeFigure(): Figure {
  const clip = figureClip();
  const nodes = BONES * CROWD;
  const parents = new Int32Array(nodes);
  const R = new Float32Array(4 * nodes);
  const T = new Float32Array(3 * nodes);
  const S = new Float32Array(3 * nodes).fill(1);
  for (let i = 0; i < CROWD; i++) {
    for (let j = 0; j < BONES; j++) {
      const n = i * BONES + j;
      parents[n] = j === 0 ? -1 : n - 1;
      R[4 * n + 3] = 1;
      T[3 * n + 1] = j === 0 ? 0 : 1;
    }
  }
  const local = new Float32Array(16 * nodes);
  const world = new Float32Array(16 * nodes);
  batch.worldMatricesFromTRS(world, local, parents, R, T, S);
  const inverseBinds = new Float32Array(16 * nodes);
  batch.invertMatrices(inverseBinds, world);
  // the ribbon along the chain: bone j covers y ∈ [j, j + 1]
  const V = 2 * RINGS;
  const positions = new Float32Array(3 * V);
  const jointIndices = new Uint8Array(2 * V);
  const weights = new Float32Array(2 * V);
  for (let r = 0; r < RINGS; r++) {
    const y = (BONES * r) / (RINGS - 1);
    const j = Math.min(BONES - 1, Math.floor(y));
    const f = y - j;
    const width = 0.5 * (1 - (0.8 * y) / BONES);
    for (let side = 0; side < 2; side++) {
      const v = 2 * r + side;
      positions.set([side ? width : -width, y, 0], 3 * v);
      jointIndices.set([j, Math.min(BONES - 1, j + 1)], 2 * v);
      weights.set([1 - 0.5 * f, 0.5 * f], 2 * v);
    }
  }
  const times = new Float32Array(CROWD).map((_, i) => i / CROWD);
  return {
    clip,
    parents,
    R,
    T,
    S,
    local,
    world,
    joints: new Float32Array(16 * nodes),
    inverseBinds,
    times,
    cursors: batch.createClipCursors(clip, CROWD),
    positions,
    jointIndices,
    weights,
    skinned: new Float32Array(3 * V * CROWD),
  };
}

/** One frame of the whole crowd: sample, world matrices, joint matrices, skin. */
function playFrame(f: Figure, dt: number): void {
  for (let i = 0; i < CROWD; i++) f.times[i] = ((f.times[i] as number) + dt) % 1;
  batch.sampleClipInstances(f.clip, f.times, BONES, f.R, f.T, f.S, f.cursors);
  batch.worldMatricesFromTRS(f.world, f.local, f.parents, f.R, f.T, f.S);
  batch.multiplyMatrices(f.joints, f.world, f.inverseBinds);
  const V = 2 * RINGS;
  for (let i = 0; i < CROWD; i++) {
    batch.skinPoints(
      f.skinned.subarray(3 * V * i, 3 * V * (i + 1)),
      f.positions,
      f.joints.subarray(16 * BONES * i, 16 * BONES * (i + 1)),
      f.jointIndices,
      f.weights,
      2,
    );
  }
}

const FIG_W = 360;
const FIG_H = 300;

function drawFigure(ctx: CanvasRenderingContext2D, f: Figure): void {
  ctx.clearRect(0, 0, FIG_W, FIG_H);
  const V = 2 * RINGS;
  const scale = 24;
  for (const [i, x0] of [
    [0, 70],
    [50, 180],
    [120, 290],
  ] as const) {
    const p = f.skinned.subarray(3 * V * i, 3 * V * (i + 1));
    ctx.fillStyle = i === 0 ? "#3867d6" : "#9db4ea";
    ctx.beginPath();
    for (let r = 0; r < RINGS; r++)
      ctx.lineTo(x0 + scale * (p[6 * r] as number), FIG_H - 30 - scale * (p[6 * r + 1] as number));
    for (let r = RINGS - 1; r >= 0; r--)
      ctx.lineTo(x0 + scale * (p[6 * r + 3] as number), FIG_H - 30 - scale * (p[6 * r + 4] as number));
    ctx.fill();
  }
}

/**
 * Adds a "Keyframe animation" button to the header that opens the step as an overlay (hidden,
 * it takes no space and no clicks, and does not animate); keeps timings and speeds in data
 * attributes of the section.
 */
export function mountAnimationStep(): void {
  const section = document.createElement("section");
  section.id = "animation-step";
  section.className = "panel animation-step";
  section.hidden = true;
  section.setAttribute("role", "dialog");
  section.setAttribute("aria-label", "Keyframe animation");
  Object.assign(section.style, {
    position: "fixed",
    inset: "56px 24px 24px",
    overflow: "auto",
    zIndex: "10",
    boxShadow: "0 8px 40px rgb(0 0 0 / 25%)",
  });
  section.innerHTML = `
    <button type="button" id="animation-close" style="float:right">Close</button>
    <h2>Keyframes: lerp, nlerp, slerp, cubic</h2>
    <p>The lecture's reason for quaternions is animation: generating the orientations between
    keyframes. Three keyframes (squares) and the nose of the rotated body under four rules:
    <b style="color:${COLOR.lerp}">lerp</b> of the quaternions (not unit), its normalized
    <b style="color:${COLOR.nlerp}">nlerp</b> (the same path, the same uneven speed),
    <b style="color:${COLOR.slerp}">slerp</b> (<code>animation.sampleQuat</code>, LINEAR: the
    great arc at constant angular speed) and a <b style="color:${COLOR.cubic}">cubic</b> spline
    (CUBICSPLINE, Catmull–Rom tangents: smooth through the keyframes). Dots are even steps of t.</p>
    <label>t <input type="range" id="anim-t" min="0" max="2" step="0.005" value="0.6"> <output id="anim-t-out">0.6</output></label>
    <div class="animation-canvases" style="display:flex;gap:12px;flex-wrap:wrap">
      <canvas id="anim-sphere" width="${SPHERE}" height="${SPHERE}" aria-label="paths on the unit sphere"></canvas>
      <canvas id="anim-speed" width="${PLOT_W}" height="${PLOT_H}" aria-label="angular speed"></canvas>
      <canvas id="anim-figure" width="${FIG_W}" height="${FIG_H}" aria-label="skinned figures"></canvas>
    </div>
    <p id="anim-timing">A crowd of ${CROWD} skinned figures (${BONES} bones, ${2 * RINGS} vertices each), one
    batch pipeline per frame: <code>sampleClipInstances → worldMatricesFromTRS → multiplyMatrices → skinPoints</code>.
    <strong id="anim-ms"></strong></p>`;
  document.body.append(section);
  const open = document.createElement("button");
  open.type = "button";
  open.id = "animation-open";
  open.textContent = "Keyframe animation";
  (document.querySelector("header nav") ?? document.body).append(open);
  const slider = section.querySelector<HTMLInputElement>("#anim-t")!;
  const output = section.querySelector<HTMLOutputElement>("#anim-t-out")!;
  const sphere = section.querySelector<HTMLCanvasElement>("#anim-sphere")!.getContext("2d")!;
  const plot = section.querySelector<HTMLCanvasElement>("#anim-speed")!.getContext("2d")!;
  const figureCtx = section.querySelector<HTMLCanvasElement>("#anim-figure")!.getContext("2d")!;
  const timing = section.querySelector<HTMLElement>("#anim-timing")!;
  const speeds = angularSpeeds();
  // max / min speed within each segment between keyframes (slerp's is 1: constant speed)
  const spread = (m: Method) => {
    const half = speeds[m].length / 2;
    const parts = [speeds[m].slice(0, half), speeds[m].slice(half)];
    return Math.max(...parts.map((p) => Math.max(...p) / Math.min(...p)));
  };
  for (const m of METHODS) section.dataset[`${m}Spread`] = String(spread(m));
  const drawKeyframes = () => {
    const t = Number(slider.value);
    output.value = t.toFixed(3);
    drawSphere(sphere, t);
    drawPlot(plot, speeds, t);
  };
  slider.addEventListener("input", drawKeyframes);
  drawKeyframes();
  const figure = makeFigure();
  const ms: Record<"js" | "wasm", number[]> = { js: [], wasm: [] };
  const backends: ("js" | "wasm")[] = batch.hasWasmSimd() ? ["js", "wasm"] : ["js"];
  let frames = 0;
  let last = performance.now();
  const tick = (now: number) => {
    const dt = Math.min(0.05, (now - last) / 1000);
    last = now;
    // alternate the backends frame by frame, and time each one's whole pipeline
    const backend = backends[frames % backends.length]!;
    batch.setBackend(backend);
    const t0 = performance.now();
    playFrame(figure, dt * 0.8);
    ms[backend].push(performance.now() - t0);
    if (ms[backend].length > 60) ms[backend].shift();
    batch.setBackend("auto");
    drawFigure(figureCtx, figure);
    frames++;
    if (frames % 10 === 0) {
      const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[xs.length >> 1] ?? Number.NaN;
      const text = backends.map((b) => `${b} ${median(ms[b]).toFixed(2)} ms`).join(", ");
      timing.dataset.timing = text;
      for (const b of backends) section.dataset[`${b}Ms`] = String(median(ms[b]));
      timing.querySelector("#anim-ms")!.textContent = ` Time per frame: ${text}.`;
    }
    section.dataset.frames = String(frames);
    if (!section.hidden) requestAnimationFrame(tick);
  };
  open.addEventListener("click", () => {
    section.hidden = false;
    last = performance.now();
    requestAnimationFrame(tick);
  });
  section.querySelector("#animation-close")!.addEventListener("click", () => {
    section.hidden = true;
  });
}
