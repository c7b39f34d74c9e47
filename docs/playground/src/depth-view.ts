/**
 * The depth-precision view: for the playground's lens (near 0.1, far 200) and the current
 * camera, the smallest step in distance that a depth32float buffer can tell apart, at each
 * distance, with the standard ZO mapping (`mat4.perspectiveZO`) and with reverse-Z
 * (`mat4.perspectiveReverseZ`). Both from the float32 matrices glmx makes: the depth at
 * distance d is `(−m[10]·d + m[14]) / d`, its slope `−m[14] / d²`, and the step is the
 * float32 spacing at that depth divided by the slope (docs/webgpu.md says why they differ).
 */
import * as mat4 from "../../../src/mat4.js";
import { LENS } from "./scene.js";

const STANDARD_COLOR = "#f0a03c";
const REVERSE_COLOR = "#5b8fff";

/** The spacing of float32 values at x > 0 (2⁻¹⁴⁹ below the normal range). */
function float32Spacing(x: number): number {
  const e = Math.max(Math.floor(Math.log2(x)), -126);
  // log2 can round up at a power of two's neighbour: step down if 2^e is above x
  return 2 ** ((2 ** e > x ? e - 1 : e) - 23);
}

/** Depth at distance d and the smallest resolvable distance step there, for a projection m. */
export function depthStep(m: ArrayLike<number>, d: number): { depth: number; step: number } {
  const depth = Math.fround((-m[10]! * d + m[14]!) / d);
  const slope = Math.abs(m[14]!) / (d * d);
  return { depth, step: float32Spacing(depth) / slope };
}

/** The two projections of the view, float32 as a GPU gets them (aspect does not change depth). */
export function projections(): { standard: Float32Array; reverse: Float32Array } {
  return {
    standard: mat4.perspectiveZO(new Float32Array(16), LENS.fovy, 1, LENS.near, LENS.far) as Float32Array,
    reverse: mat4.perspectiveReverseZ(new Float32Array(16), LENS.fovy, 1, LENS.near, LENS.far),
  };
}

const short = (x: number) => (x >= 0.01 && x < 1000 ? x.toPrecision(3) : x.toExponential(1));

/**
 * Draws the plot for a camera at `distance` from what it looks at, and writes the caption.
 * @param canvas the plot
 * @param caption where the figures at `distance` go
 * @param distance the camera's distance to its target, world units
 */
export function drawDepthView(canvas: HTMLCanvasElement, caption: HTMLElement, distance: number): void {
  const { standard, reverse } = projections();
  const at = { standard: depthStep(standard, distance), reverse: depthStep(reverse, distance) };
  caption.textContent =
    `At the camera's distance ${short(distance)}: standard depth ${at.standard.depth.toPrecision(8)}, ` +
    `step ${short(at.standard.step)}; reverse-Z depth ${at.reverse.depth.toPrecision(8)}, step ` +
    `${short(at.reverse.step)} (${Math.round(at.standard.step / at.reverse.step)}× finer).`;
  caption.dataset.standardStep = String(at.standard.step);
  caption.dataset.reverseStep = String(at.reverse.step);

  const ctx = canvas.getContext("2d");
  if (!ctx) return;
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  const W = canvas.clientWidth;
  const H = canvas.clientHeight;
  if (canvas.width !== Math.round(W * dpr) || canvas.height !== Math.round(H * dpr)) {
    canvas.width = Math.round(W * dpr);
    canvas.height = Math.round(H * dpr);
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, W, H);
  const left = 52;
  const right = 12;
  const top = 24;
  const bottom = 24;
  const N = 240;
  // Just inside the planes: on them one mapping's depth is 0, where the spacing is subnormal.
  const d0 = Math.log10(LENS.near * 1.05);
  const d1 = Math.log10(LENS.far / 1.05);
  const series = [
    { name: "standard ZO", color: STANDARD_COLOR, m: standard },
    { name: "reverse-Z", color: REVERSE_COLOR, m: reverse },
  ].map((s) => ({
    ...s,
    steps: Array.from({ length: N + 1 }, (_, i) => depthStep(s.m, 10 ** (d0 + ((d1 - d0) * i) / N)).step),
  }));
  const all = series.flatMap((s) => s.steps);
  const s0 = Math.floor(Math.log10(Math.min(...all)));
  const s1 = Math.ceil(Math.log10(Math.max(...all)));
  const x = (d: number) => left + ((Math.log10(d) - d0) / (d1 - d0)) * (W - left - right);
  const y = (step: number) => top + (1 - (Math.log10(step) - s0) / (s1 - s0)) * (H - top - bottom);

  ctx.font = "11px system-ui, sans-serif";
  ctx.lineWidth = 1;
  ctx.strokeStyle = "#d9dee7";
  ctx.fillStyle = "#5d6675";
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  for (let e = s0; e <= s1; e += Math.max(1, Math.round((s1 - s0) / 4))) {
    ctx.beginPath();
    ctx.moveTo(left, y(10 ** e));
    ctx.lineTo(W - right, y(10 ** e));
    ctx.stroke();
    ctx.fillText(`1e${e}`, left - 6, y(10 ** e));
  }
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  for (const d of [1, 10, 100]) ctx.fillText(`d = ${d}`, x(d), H - bottom + 6);
  for (const s of series) {
    ctx.strokeStyle = s.color;
    ctx.lineWidth = 2;
    ctx.beginPath();
    s.steps.forEach((step, i) => {
      const px = left + (i / N) * (W - left - right);
      if (i) ctx.lineTo(px, y(step));
      else ctx.moveTo(px, y(step));
    });
    ctx.stroke();
  }
  ctx.strokeStyle = "#1f2633";
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  ctx.moveTo(x(distance), top - 4);
  ctx.lineTo(x(distance), H - bottom);
  ctx.stroke();
  ctx.setLineDash([]);
  for (const [s, v] of [
    [series[0]!, at.standard.step],
    [series[1]!, at.reverse.step],
  ] as const) {
    ctx.fillStyle = s.color;
    ctx.beginPath();
    ctx.arc(x(distance), y(v), 4, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillStyle = "#1f2633";
  ctx.font = "600 12px system-ui, sans-serif";
  ctx.fillText("distance step depth32float resolves (log–log)", left, 11);
}
