/**
 * Picks the playground's renderer: WebGPU where the browser has it, else WebGL. The URL's
 * `?webgpu=off` skips WebGPU; `?webgpu=readback` shows WebGPU's frames through a 2D canvas
 * (for browsers that draw with WebGPU but cannot show a WebGPU canvas, such as headless
 * Chromium on SwiftShader).
 */
import { type Renderer, Scene } from "./scene.js";
import { GpuScene } from "./scene-webgpu.js";

/**
 * The renderer for `canvas`: WebGPU where `navigator.gpu` gives an adapter and a device,
 * else WebGL 2, else WebGL 1; null when the browser has none of them.
 */
export async function createRenderer(canvas: HTMLCanvasElement): Promise<Renderer | null> {
  const option = new URLSearchParams(location.search).get("webgpu");
  const gpu = option === "off" ? null : await GpuScene.create(canvas, option === "readback" ? "readback" : "canvas");
  return gpu ?? Scene.create(canvas);
}
