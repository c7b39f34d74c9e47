/**
 * The playground's picking and visibility step (docs/playground/src/picking.ts) in the pinned
 * headless Chromium: a click over a known box reports that box and the hit glmx computes here
 * through the same matrices, the visible counts are batch.cullBoxes' and cullSpheres' for the
 * scene, the culled boxes are drawn grey; saves test-results/playground-picking.png.
 */
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { type BrowserContext, chromium, type Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  boundingSpheres,
  type Camera,
  firstCamera,
  sceneBoxes,
  secondCamera,
  VIEW_H,
  VIEW_W,
} from "../../docs/playground/src/picking.js";
import { buildPlayground } from "../../scripts/build-playground.mjs";
import { serve } from "../../scripts/serve.mjs";
import * as batch from "../../src/batch.js";
import * as geometry from "../../src/geometry.js";
import * as mat4 from "../../src/mat4.js";
import type { vec3 as Vec3 } from "../../src/types.js";
import * as vec3 from "../../src/vec3.js";
import { browserLaunchOptions } from "./chromium.js";

const RESULTS = fileURLToPath(new URL("../../test-results", import.meta.url));

let context: BrowserContext;
let server: Awaited<ReturnType<typeof serve>>;
let profile: string;
let page: Page;
const errors: string[] = [];

beforeAll(async () => {
  await buildPlayground();
  server = await serve({ port: 0 });
  profile = mkdtempSync(join(tmpdir(), "glmx-chromium-"));
  context = await chromium.launchPersistentContext(profile, {
    ...(await browserLaunchOptions()),
    headless: true,
    viewport: { width: 1440, height: 900 },
  });
  page = await context.newPage();
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`${server.url}playground/`);
  await page.waitForFunction(() => Number(document.body.dataset.frame) > 0);
}, 120_000);

afterAll(async () => {
  await context?.close();
  await server?.close();
  if (profile) rmSync(profile, { recursive: true, force: true });
});

const boxes = sceneBoxes();
const N = boxes.length / 6;

/** The box `i` as `[min, max]` for geometry.rayAABB. */
function aabb(i: number): number[] {
  const b = Array.from(boxes.subarray(6 * i, 6 * i + 6));
  return [b[0]! - b[3]!, b[1]! - b[4]!, b[2]! - b[5]!, b[0]! + b[3]!, b[1]! + b[4]!, b[2]! + b[5]!];
}

/** Culling as an app writes it, here: the planes of P · V and batch's kernels. */
function expectedCull(cam: Camera): { visible: Uint8Array; count: number; sphereCount: number } {
  const planes = mat4.getFrustumPlanesNO(new Float32Array(24), cam.viewProjection);
  const visible = new Uint8Array(N);
  const count = batch.cullBoxes(visible, boxes, planes);
  const sphereCount = batch.cullSpheres(new Uint8Array(N), boundingSpheres(boxes), planes);
  return { visible, count, sphereCount };
}

/** The nearest box the ray through window point (x, y) meets among `candidates`, here. */
function expectedPick(cam: Camera, x: number, y: number, candidates: (i: number) => boolean) {
  const origin = vec3.create();
  const direction = vec3.create();
  expect(vec3.screenRayNO(origin, direction, x, y, cam.inverse, cam.viewport)).toBe(true);
  let index = -1;
  let t = Number.POSITIVE_INFINITY;
  let hits = 0;
  for (let i = 0; i < N; i++) {
    if (!candidates(i)) continue;
    const ti = geometry.rayAABB(origin, direction, aabb(i));
    if (ti !== null) hits++;
    if (ti !== null && ti < t) [index, t] = [i, ti];
  }
  return { index, hits, hit: index < 0 ? null : vec3.scaleAndAdd(vec3.create(), origin, direction, t) };
}

/** Canvas pixel (y down, integer) of box i's centre through `cam`, or of its top face's centre. */
function centrePixel(cam: Camera, i: number, top = false): [number, number] {
  const c = [boxes[6 * i]!, boxes[6 * i + 1]! + (top ? boxes[6 * i + 4]! : 0), boxes[6 * i + 2]!] as Vec3;
  const w = vec3.projectNO(vec3.create(), c, cam.viewProjection, cam.viewport)!;
  return [Math.round(w[0]), Math.round(VIEW_H - w[1])];
}

/** The canvas pixel (y down, unrounded) of a world point through `cam`. */
function centrePixelOf(cam: Camera, p: Vec3): [number, number] {
  const w = vec3.projectNO(vec3.create(), p, cam.viewProjection, cam.viewport)!;
  return [w[0], VIEW_H - w[1]];
}

/** The segments the overview draws for `cam`: its frustum's 12 edges and the 4 from its eye. */
function frustumLines(cam: Camera): [Vec3, Vec3][] {
  const corners: Vec3[] = [];
  for (let c = 0; c < 8; c++) {
    const win = [c & 1 ? VIEW_W : 0, c & 2 ? VIEW_H : 0, c & 4 ? 1 : 0] as Vec3;
    corners.push(vec3.unprojectNO(vec3.create(), win, cam.inverse, cam.viewport)!);
  }
  const lines: [Vec3, Vec3][] = [];
  for (let c = 0; c < 8; c++) for (const bit of [1, 2, 4]) if (!(c & bit)) lines.push([corners[c]!, corners[c | bit]!]);
  for (let c = 0; c < 4; c++) lines.push([cam.eye, corners[c]!]);
  return lines;
}

function distanceToSegment(p: [number, number], a: [number, number], b: [number, number]): number {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy || 1)));
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

async function dataset(): Promise<Record<string, string>> {
  return page.$eval("#picking-step", (s) => ({ ...(s as HTMLElement).dataset }) as Record<string, string>);
}

/** The RGB of pixel (x, y) of a canvas of the step; with `r`, each channel's median over the square of side 2r + 1. */
async function pixel(canvas: string, x: number, y: number, r = 0): Promise<number[]> {
  const data = await page.$eval(
    canvas,
    (c, [px, py, pr]) => {
      const canvas = c as HTMLCanvasElement;
      const ratio = canvas.width / canvas.clientWidth; // device pixels per CSS pixel
      const [sx, sy] = [Math.round(px! * ratio) - pr!, Math.round(py! * ratio) - pr!];
      return Array.from(canvas.getContext("2d")!.getImageData(sx, sy, 2 * pr! + 1, 2 * pr! + 1).data);
    },
    [x, y, r],
  );
  return [0, 1, 2].map((k) => {
    const channel = data.filter((_, j) => j % 4 === k).sort((a, b) => a - b);
    return channel[channel.length >> 1]!;
  });
}

/** The candidates that glmx's pick through `cam` finds at their own centre's pixel (or top face's). */
function boxesOwningTheirCentre(cam: Camera, candidates: (i: number) => boolean, top = false): number[] {
  const own: number[] = [];
  for (let i = 0; i < N; i++) {
    if (!candidates(i)) continue;
    const [px, py] = centrePixel(cam, i, top);
    if (px < 5 || py < 5 || px > VIEW_W - 5 || py > VIEW_H - 5) continue;
    if (expectedPick(cam, px, VIEW_H - py, candidates).index === i) own.push(i);
  }
  return own;
}

async function setYaw(value: number): Promise<void> {
  await page.$eval(
    "#picking-yaw",
    (el, v) => {
      (el as HTMLInputElement).value = String(v);
      el.dispatchEvent(new Event("input"));
    },
    value,
  );
}

describe("playground: picking and visibility step", () => {
  it("opens from the header; its first camera is firstCamera(yaw), its counts batch.cullBoxes' and cullSpheres'", async () => {
    await page.click("#picking-open");
    await page.waitForSelector("#picking-step", { state: "visible" });
    for (const yaw of [0.35, -1.2, 2.5]) {
      await setYaw(yaw);
      const d = await dataset();
      const cam = firstCamera(Number(d.yaw));
      expect(Number(d.yaw)).toBeCloseTo(yaw, 12);
      expect(JSON.parse(d.viewProjection!)).toEqual(Array.from(cam.viewProjection));
      const want = expectedCull(cam);
      expect(Number(d.visible)).toBe(want.count);
      expect(Number(d.visibleSpheres)).toBe(want.sphereCount);
      // the scene is made so that the camera culls some and keeps some; spheres bound boxes
      expect(want.count).toBeGreaterThan(5);
      expect(want.count).toBeLessThan(N - 5);
      expect(want.sphereCount).toBeGreaterThanOrEqual(want.count);
      expect(await page.textContent("#picking-count")).toContain(`Visible: ${want.count} of ${N} boxes`);
    }
  });

  it("a click over a known box picks it: the same box and hit as vec3.screenRayNO + geometry.rayAABB here", async () => {
    await setYaw(0.35);
    const cam = firstCamera(0.35);
    const { visible } = expectedCull(cam);
    const own = boxesOwningTheirCentre(cam, (i) => visible[i] === 1);
    expect(own.length).toBeGreaterThan(3);
    const rect = (await page.$eval("#picking-first", (c) => {
      const r = c.getBoundingClientRect();
      // the content box: inside the canvas's border
      return { left: r.left + c.clientLeft, top: r.top + c.clientTop, width: c.clientWidth, height: c.clientHeight };
    }))!;
    expect([rect.width, rect.height]).toEqual([VIEW_W, VIEW_H]);
    // boxes in front of others: the ray through their centre meets two boxes or more, so the
    // nearest one must win
    const occluding = own.filter((i) => {
      const [px, py] = centrePixel(cam, i);
      return expectedPick(cam, px, VIEW_H - py, (j) => visible[j] === 1).hits >= 2;
    });
    expect(occluding.length).toBeGreaterThanOrEqual(2);
    // the last, left picked for the screenshot, the farthest of them: a long ray in the overview
    const far = (i: number) => vec3.distance(cam.eye, [boxes[6 * i]!, boxes[6 * i + 1]!, boxes[6 * i + 2]!]);
    occluding.sort((a, b) => far(a) - far(b));
    for (const target of [own[0]!, occluding[0]!, occluding[occluding.length - 1]!]) {
      const [px, py] = centrePixel(cam, target);
      await page.mouse.click(rect.left + px, rect.top + py);
      const d = await dataset();
      const [x, y] = JSON.parse(d.window!) as [number, number];
      expect(x).toBeCloseTo(px, 9);
      expect(y).toBeCloseTo(VIEW_H - py, 9);
      const want = expectedPick(cam, x, y, (i) => visible[i] === 1);
      expect(want.index).toBe(target);
      expect(Number(d.picked)).toBe(target);
      const hit = JSON.parse(d.hit!) as number[];
      for (let k = 0; k < 3; k++) expect(Math.abs(hit[k]! - want.hit![k]!)).toBeLessThan(1e-9);
      // the hit is on the box's surface and projects back to the clicked point
      const box = aabb(target);
      const onFace = [0, 1, 2].some(
        (k) => Math.abs(hit[k]! - box[k]!) < 1e-5 || Math.abs(hit[k]! - box[k + 3]!) < 1e-5,
      );
      expect(onFace).toBe(true);
      const back = vec3.projectNO(vec3.create(), hit as Vec3, cam.viewProjection, cam.viewport)!;
      expect(Math.abs(back[0] - x)).toBeLessThan(1e-3);
      expect(Math.abs(back[1] - y)).toBeLessThan(1e-3);
      // drawn: the hit point is red in the first view
      const [r, g, b] = await pixel("#picking-first", px, py);
      expect(r! - Math.max(g!, b!)).toBeGreaterThan(100);
      expect(await page.textContent("#picking-result")).toContain(`Picked box ${target}`);
    }
  });

  it("the second camera draws the culled boxes grey and the kept ones in colour; screenshot saved", async () => {
    const overview = secondCamera();
    const { visible } = expectedCull(firstCamera(0.35));
    expect((await dataset()).yaw).toBe("0.35");
    // boxes whose top face's centre pixel in the overview shows that box (glmx's pick through the
    // second camera); the median over 5 × 5 pixels steps over the frustum's and the ray's lines
    const first = firstCamera(0.35);
    const d = await dataset();
    const [wx, wy] = JSON.parse(d.window!) as [number, number];
    const ray = vec3.create();
    vec3.screenRayNO(ray, vec3.create(), wx, wy, first.inverse, first.viewport);
    const lines = [...frustumLines(first), [ray, JSON.parse(d.hit!) as Vec3] as [Vec3, Vec3]].map(
      ([a, b]) => [centrePixelOf(overview, a), centrePixelOf(overview, b)] as const,
    );
    // skip a sample within 4 px of a drawn line (where lines meet, a median does not step over them)
    const clear = (p: [number, number]) => lines.every(([a, b]) => distanceToSegment(p, a, b) > 4);
    const own = boxesOwningTheirCentre(overview, () => true, true).filter((i) => clear(centrePixel(overview, i, true)));
    mkdirSync(RESULTS, { recursive: true });
    await page.screenshot({ path: join(RESULTS, "playground-picking.png") });
    console.log(`playground picking screenshot: ${join(RESULTS, "playground-picking.png")}`);
    let grey = 0;
    let coloured = 0;
    for (const i of own) {
      const [px, py] = centrePixel(overview, i, true);
      const [r, g, b] = await pixel("#picking-second", px, py, 2);
      const spread = Math.max(r!, g!, b!) - Math.min(r!, g!, b!);
      if (visible[i] === 1) {
        expect(spread, `box ${i} is kept: coloured`).toBeGreaterThan(25);
        coloured++;
      } else {
        expect(spread, `box ${i} is culled: grey`).toBeLessThan(4);
        grey++;
      }
    }
    console.log(`overview colours checked: ${grey} culled boxes grey, ${coloured} kept boxes coloured`);
    expect(grey).toBeGreaterThan(5);
    expect(coloured).toBeGreaterThan(5);
    expect(errors).toEqual([]);
  });
});
