/**
 * The angular speed of slerp and of normalized lerp over t, for one slerp step:
 * the angle turned between neighbouring samples divided by the step in t.
 */
import * as quat from "../../../src/quat.js";
import type { ReadonlyQuat } from "../../../src/types.js";
import { endpoints, interpolate } from "./steps.js";

export const SLERP_COLOR = "#5b8fff";
export const LERP_COLOR = "#f0a03c";

/** Angle between two unit quaternions as 3D rotations, in degrees (float64). */
function angleBetween(a: ReadonlyQuat, b: ReadonlyQuat): number {
  const d = Math.min(1, Math.abs(quat.dot(a, b)));
  return (2 * Math.acos(d) * 180) / Math.PI;
}

/** Angular speed in degrees per unit of t, sampled at N + 1 points, for one method. */
export function speeds(values: readonly number[], mode: number, N = 200): number[] {
  // number[] containers: float64 all the way, so tiny angles keep their digits.
  const ends = endpoints(values, [0, 0, 0, 1], [0, 0, 0, 1]);
  const out: number[] = [];
  const h = 1 / N;
  let prev = interpolate([0, 0, 0, 1], mode, 0, ends);
  for (let i = 1; i <= N; i++) {
    const next = interpolate([0, 0, 0, 1], mode, i * h, ends);
    out.push(angleBetween(prev, next) / h);
    prev = next;
  }
  out.push(out[out.length - 1]);
  return out;
}

export function drawSpeedPlot(canvas: HTMLCanvasElement, values: readonly number[], t: number): void {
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

  const series = [
    { name: "slerp", color: SLERP_COLOR, data: speeds(values, 0) },
    { name: "lerp, normalized", color: LERP_COLOR, data: speeds(values, 1) },
  ];
  const max = Math.max(1, ...series.flatMap((s) => s.data)) * 1.15;
  const left = 46;
  const right = 12;
  const top = 26;
  const bottom = 26;
  const x = (u: number) => left + u * (W - left - right);
  const y = (w: number) => top + (1 - w / max) * (H - top - bottom);

  ctx.font = "11px system-ui, sans-serif";
  ctx.lineWidth = 1;
  ctx.strokeStyle = "#d9dee7";
  ctx.fillStyle = "#5d6675";
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  const stepY = niceStep(max / 4);
  for (let w = 0; w <= max; w += stepY) {
    ctx.beginPath();
    ctx.moveTo(x(0), y(w));
    ctx.lineTo(x(1), y(w));
    ctx.stroke();
    ctx.fillText(`${Math.round(w)}°`, left - 6, y(w));
  }
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  for (let u = 0; u <= 1.0001; u += 0.25) ctx.fillText(u === 0 ? "t = 0" : String(u), x(u), H - bottom + 6);

  for (const s of series) {
    ctx.strokeStyle = s.color;
    ctx.lineWidth = 2.25;
    ctx.beginPath();
    s.data.forEach((w, i) => {
      const px = x(i / (s.data.length - 1));
      if (i) ctx.lineTo(px, y(w));
      else ctx.moveTo(px, y(w));
    });
    ctx.stroke();
  }

  ctx.strokeStyle = "#1f2633";
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  ctx.moveTo(x(t), top - 4);
  ctx.lineTo(x(t), H - bottom);
  ctx.stroke();
  ctx.setLineDash([]);
  for (const s of series) {
    const i = Math.round(t * (s.data.length - 1));
    ctx.fillStyle = s.color;
    ctx.beginPath();
    ctx.arc(x(t), y(s.data[i]), 4, 0, 2 * Math.PI);
    ctx.fill();
  }

  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillStyle = "#1f2633";
  ctx.font = "600 12px system-ui, sans-serif";
  ctx.fillText("angular speed over t (° per unit t)", left, 11);
}

function niceStep(raw: number): number {
  const p = 10 ** Math.floor(Math.log10(raw));
  const r = raw / p;
  return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * p;
}
