/**
 * The playground's BVH step (docs/playground/src/bvh-step.ts) in the pinned headless Chromium:
 * the page makes the million-triangle torus knot and builds its tree with bvh.buildMesh (the same
 * tree as here, by its hash), the mouse moved over known points of the mesh picks what
 * bvh.raycast gives here through the same camera and window point (triangle, t and weights bit for
 * bit), a point off the mesh misses, the time per ray is shown, the boxes drawn are the tree's to
 * the chosen depth; saves test-results/playground-bvh.png.
 */
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { type BrowserContext, chromium, type Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  BVH_MESHES,
  BVH_VIEW_H,
  BVH_VIEW_W,
  boxesToDepth,
  bvhCamera,
  bvhPick,
  treeHash,
} from "../../docs/playground/src/bvh-step.js";
import { buildPlayground } from "../../scripts/build-playground.mjs";
import { serve } from "../../scripts/serve.mjs";
import * as bvh from "../../src/bvh.js";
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
    viewport: { width: 1440, height: 1000 },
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

async function dataset(): Promise<Record<string, string>> {
  return page.$eval("#bvh-step", (s) => ({ ...(s as HTMLElement).dataset }) as Record<string, string>);
}

/** Moves the mouse to canvas point (x, y) (CSS pixels, y down) and waits for the pick it makes. */
async function moveTo(x: number, y: number): Promise<Record<string, string>> {
  const before = Number((await dataset()).picks ?? 0);
  const box = (await page.locator("#bvh-overlay").boundingBox())!;
  await page.mouse.move(box.x + x, box.y + y);
  await page.waitForFunction(
    (n) => Number(document.querySelector<HTMLElement>("#bvh-step")!.dataset.picks ?? 0) > n,
    before,
  );
  return dataset();
}

const mesh = BVH_MESHES.knot.make();
const tree = bvh.buildMesh(mesh.positions, mesh.indices);

describe("playground: the BVH step", () => {
  it("opens from the header and builds the tree of a million-triangle torus knot, the same as bvh.buildMesh's here", async () => {
    await page.click("#bvh-open");
    await page.waitForSelector("#bvh-step", { state: "visible" });
    await page.waitForFunction(() => document.querySelector<HTMLElement>("#bvh-step")!.dataset.built === "1", null, {
      timeout: 120_000,
    });
    const d = await dataset();
    expect(d.mesh).toBe("knot");
    expect(Number(d.triangles)).toBe(1_000_000);
    expect(Number(d.nodes)).toBe(tree.nodes.length / 28);
    expect(Number(d.treeHash)).toBe(treeHash(tree));
    for (const key of ["generateMs", "buildMs", "bruteMs", "gridMicros"]) expect(Number(d[key])).toBeGreaterThan(0);
    const text = (await page.textContent("#bvh-info"))!;
    expect(text).toContain("1,000,000 triangles");
    expect(text).toContain("bvh.buildMesh:");
    console.log(`playground BVH step: ${text}`);
    // this browser has no WebGPU adapter: the step says so (test/browser/bvh-webgpu.test.ts has one)
    await page.waitForFunction(() => document.querySelector<HTMLElement>("#bvh-step")!.dataset.gpu);
    expect((await dataset()).gpu).toBe("none");
    expect(await page.textContent("#bvh-gpu")).toContain("On the GPU (bvh.WGSL_RAYCAST): not here");
    expect(errors).toEqual([]);
  });

  it("every mouse move over the mesh picks what bvh.raycast gives here for the same window point, bit for bit; off the mesh it misses", async () => {
    const cam = bvhCamera(Number((await dataset()).yaw));
    // known points: vertices of the knot spread along it, where the camera sees them
    const targets: [number, number][] = [];
    for (let k = 0; k < 40 && targets.length < 8; k++) {
      const v = Math.floor(((k + 0.5) / 40) * (mesh.positions.length / 3));
      const p = vec3.projectNO(
        vec3.create(),
        mesh.positions.subarray(3 * v, 3 * v + 3) as Vec3,
        cam.viewProjection,
        cam.viewport,
      );
      if (!p || p[0] < 20 || p[0] > BVH_VIEW_W - 20 || p[1] < 20 || p[1] > BVH_VIEW_H - 20) continue;
      const hit = bvhPick(cam, tree, mesh, p[0], p[1]);
      if (hit && hit.triangle >= 0) targets.push([p[0], BVH_VIEW_H - p[1]]);
    }
    expect(targets.length).toBe(8);
    let micros = 0;
    for (const [x, y] of [...targets, [3, 3] as [number, number]]) {
      const d = await moveTo(x, y);
      const [wx, wy] = JSON.parse(d.window!) as [number, number];
      // the page's window point is the mouse's, within the rounding of the event's coordinates
      expect(Math.abs(wx - x)).toBeLessThanOrEqual(1);
      expect(Math.abs(BVH_VIEW_H - wy - y)).toBeLessThanOrEqual(1);
      const want = bvhPick(cam, tree, mesh, wx, wy)!;
      expect(Number(d.triangle)).toBe(want.triangle);
      if (want.triangle < 0) {
        expect([x, y]).toEqual([3, 3]);
        expect(await page.textContent("#bvh-result")).toContain("Missed");
        continue;
      }
      expect(JSON.parse(d.hit!)).toEqual(Array.from(want.hit));
      expect(JSON.parse(d.point!)).toEqual(Array.from(want.point!));
      expect(await page.textContent("#bvh-result")).toContain(`Triangle ${want.triangle}, point`);
      micros = Math.max(micros, Number(d.rayMicros));
    }
    expect(micros).toBeGreaterThan(0);
    expect(await page.textContent("#bvh-result")).toMatch(/[\d.]+ µs per ray \(\d+ casts of this ray\)/);
    console.log(`playground BVH step: up to ${micros.toFixed(2)} µs per ray over ${targets.length} picks`);
    expect(errors).toEqual([]);
  });

  it("draws the tree's boxes to the chosen depth; saves a screenshot", async () => {
    for (const depth of [0, 1, 3, 2]) {
      await page.$eval(
        "#bvh-depth",
        (el, v) => {
          (el as HTMLInputElement).value = String(v);
          el.dispatchEvent(new Event("input"));
        },
        depth,
      );
      const d = await dataset();
      expect(Number(d.depth)).toBe(depth);
      expect(Number(d.boxes)).toBe(boxesToDepth(tree, depth).levels.length);
    }
    expect(boxesToDepth(tree, 1).levels.length).toBe(4);
    // a pick to show, then the picture
    const cam = bvhCamera(Number((await dataset()).yaw));
    const p = vec3.projectNO(vec3.create(), [0, 0, 0] as Vec3, cam.viewProjection, cam.viewport)!;
    await moveTo(p[0] + 120, BVH_VIEW_H - p[1] - 60);
    mkdirSync(RESULTS, { recursive: true });
    const path = join(RESULTS, "playground-bvh.png");
    await page.locator("#bvh-step").screenshot({ path });
    console.log(`playground BVH step screenshot: ${path}`);
    expect(errors).toEqual([]);
  });

  it("builds the scanned-looking blob of a million triangles when chosen, the same tree as here", async () => {
    const blob = BVH_MESHES.blob.make();
    const blobTree = bvh.buildMesh(blob.positions, blob.indices);
    await page.selectOption("#bvh-mesh", "blob");
    await page.waitForFunction(() => document.querySelector<HTMLElement>("#bvh-step")!.dataset.mesh === "blob", null, {
      timeout: 120_000,
    });
    await page.waitForFunction(() => document.querySelector<HTMLElement>("#bvh-step")!.dataset.built === "1");
    const d = await dataset();
    expect(Number(d.triangles)).toBe(1_000_000);
    expect(Number(d.treeHash)).toBe(treeHash(blobTree));
    const cam = bvhCamera(Number(d.yaw));
    const picked = await moveTo(BVH_VIEW_W / 2 + 10, BVH_VIEW_H / 2 - 10);
    const [wx, wy] = JSON.parse(picked.window!) as [number, number];
    const want = bvhPick(cam, blobTree, blob, wx, wy)!;
    expect(want.triangle).toBeGreaterThanOrEqual(0);
    expect(Number(picked.triangle)).toBe(want.triangle);
    expect(JSON.parse(picked.hit!)).toEqual(Array.from(want.hit));
    console.log(`playground BVH step, blob: ${await page.textContent("#bvh-info")}`);
    expect(errors).toEqual([]);
  });
});
