/**
 * The GPU as the oracle for picking: headless Chromium renders a scene of objects with their
 * ids into a WebGL 2 framebuffer; for every pixel, glmx's screen ray through the pixel centre
 * (vec3.screenRayNO through the same matrices) and batch.raycastMesh must name the same object,
 * except within one pixel of an edge (where the rasterizer's fill rule and float rounding
 * decide). Perspective and reverse-Z-free NO depth, as WebGL draws.
 */

import { chromium } from "playwright-core";
import { BoxGeometry, type BufferGeometry, SphereGeometry } from "three";
import { describe, expect, it } from "vitest";
import * as batch from "../../src/batch.js";
import * as geometry from "../../src/geometry.js";
import * as mat4 from "../../src/mat4.js";
import * as vec3 from "../../src/vec3.js";
import { seeded } from "../harness/seeded.js";
import { browserLaunchOptions } from "./chromium.js";

const W = 160;
const H = 120;

interface Obj {
  positions: Float32Array;
  indices: Uint32Array;
  sphere: number[];
}

function place(g: BufferGeometry, t: number[], s: number): Obj {
  const p = new Float32Array(g.getAttribute("position").array);
  for (let i = 0; i < p.length; i += 3) for (let k = 0; k < 3; k++) p[i + k] = p[i + k]! * s + t[k]!;
  const indices = new Uint32Array(g.index!.array);
  const sphere = geometry.boundingSphereFromPoints(new Float32Array(4), p);
  return { positions: p, indices, sphere: Array.from(sphere) };
}

describe("GPU pick oracle (WebGL 2)", () => {
  it("the id under each pixel is glmx's screen-ray pick, except within one pixel of an edge", async () => {
    const rnd = seeded(2121);
    const objects: Obj[] = [];
    for (let i = 0; i < 14; i++) {
      const t = [(rnd() - 0.5) * 8, (rnd() - 0.5) * 6, -rnd() * 8];
      const g = i % 2 ? new SphereGeometry(1, 16, 8) : new BoxGeometry(1.5, 1, 1.2);
      g.rotateX(rnd() * 3);
      g.rotateY(rnd() * 3);
      objects.push(place(g, t, 1.1 + rnd() * 1.2));
    }
    const proj = mat4.perspectiveNO(new Float32Array(16), 0.9, W / H, 0.5, 60);
    const view = mat4.lookAt(new Float32Array(16), [1, 2, 9], [0, 0, -3], [0, 1, 0]);
    const vp = mat4.multiply(new Float32Array(16), proj, view);

    const options = await browserLaunchOptions();
    const browser = await chromium.launch({ ...options, headless: true });
    let pixels: number[];
    try {
      const page = await browser.newPage();
      pixels = await page.evaluate(
        ({ W, H, vp, objs }) => {
          const canvas = document.createElement("canvas");
          canvas.width = W;
          canvas.height = H;
          const gl = canvas.getContext("webgl2", { antialias: false })!;
          const vs = gl.createShader(gl.VERTEX_SHADER)!;
          gl.shaderSource(
            vs,
            "#version 300 es\nin vec3 p; uniform mat4 m; void main() { gl_Position = m * vec4(p, 1.0); }",
          );
          gl.compileShader(vs);
          const fs = gl.createShader(gl.FRAGMENT_SHADER)!;
          gl.shaderSource(
            fs,
            "#version 300 es\nprecision highp float; uniform float id; out vec4 c; void main() { c = vec4(id / 255.0, 0.0, 0.0, 1.0); }",
          );
          gl.compileShader(fs);
          const prog = gl.createProgram()!;
          gl.attachShader(prog, vs);
          gl.attachShader(prog, fs);
          gl.bindAttribLocation(prog, 0, "p");
          gl.linkProgram(prog);
          gl.useProgram(prog);
          gl.viewport(0, 0, W, H);
          gl.enable(gl.DEPTH_TEST);
          gl.clearColor(0, 0, 0, 1);
          gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
          gl.uniformMatrix4fv(gl.getUniformLocation(prog, "m"), false, new Float32Array(vp));
          objs.forEach((o, i) => {
            const vao = gl.createVertexArray();
            gl.bindVertexArray(vao);
            const vb = gl.createBuffer();
            gl.bindBuffer(gl.ARRAY_BUFFER, vb);
            gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(o.p), gl.STATIC_DRAW);
            gl.enableVertexAttribArray(0);
            gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
            const ib = gl.createBuffer();
            gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
            gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(o.i), gl.STATIC_DRAW);
            gl.uniform1f(gl.getUniformLocation(prog, "id"), i + 1);
            gl.drawElements(gl.TRIANGLES, o.i.length, gl.UNSIGNED_INT, 0);
          });
          const out = new Uint8Array(W * H * 4);
          gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, out);
          const ids: number[] = [];
          for (let k = 0; k < W * H; k++) ids.push(out[4 * k]!);
          return ids;
        },
        {
          W,
          H,
          vp: Array.from(vp),
          objs: objects.map((o) => ({ p: Array.from(o.positions), i: Array.from(o.indices) })),
        },
      );
    } finally {
      await browser.close();
    }

    // glmx: the ray through each pixel centre (readPixels rows count from the bottom, as window y)
    const inv = mat4.invert(new Float64Array(16), vp)!;
    const viewport = [0, 0, W, H];
    const o = new Float64Array(3);
    const d = new Float64Array(3);
    const hit = new Float64Array(4);
    const ours = new Array<number>(W * H).fill(0);
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        expect(vec3.screenRayNO(o, d, x + 0.5, y + 0.5, inv, viewport)).toBe(true);
        let best = Number.POSITIVE_INFINITY;
        objects.forEach((obj, i) => {
          if (geometry.raySphere(o, d, obj.sphere) === null) return;
          if (batch.raycastMesh(hit, o, d, obj.positions, obj.indices) >= 0 && hit[0]! < best) {
            best = hit[0]!;
            ours[y * W + x] = i + 1;
          }
        });
      }
    }
    let agree = 0;
    let nearEdge = 0;
    let wrong = 0;
    const id = (x: number, y: number) => pixels[Math.min(H - 1, Math.max(0, y)) * W + Math.min(W - 1, Math.max(0, x))];
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        const k = y * W + x;
        if (pixels[k] === ours[k]) {
          agree++;
          continue;
        }
        let edge = false;
        for (let dy = -1; dy <= 1; dy++)
          for (let dx = -1; dx <= 1; dx++) if (id(x + dx, y + dy) !== pixels[k]) edge = true;
        if (edge) nearEdge++;
        else wrong++;
      }
    }
    const covered = pixels.filter((p) => p !== 0).length;
    console.log(
      `GPU pick oracle: ${W}×${H} pixels, ${covered} covered by ${objects.length} objects: ${agree} agree, ${nearEdge} differ within one pixel of an edge, ${wrong} differ elsewhere`,
    );
    expect(covered).toBeGreaterThan((W * H) / 5);
    expect(new Set(pixels).size).toBeGreaterThan(8);
    expect(wrong).toBe(0);
    expect(nearEdge).toBeLessThan(W * H * 0.01);
  });
});
