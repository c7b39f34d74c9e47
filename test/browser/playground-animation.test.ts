/**
 * The playground's animation step (docs/playground/src/animation.ts) in the pinned headless
 * Chromium: opened from the header's "Keyframe animation" button, it draws its keyframe paths and the skinned crowd,
 * times the batch pipeline on both backends, and slerp's angular speed is constant where
 * nlerp's is not. Saves test-results/playground-animation.png.
 */
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { type BrowserContext, chromium } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { buildPlayground } from "../../scripts/build-playground.mjs";
import { serve } from "../../scripts/serve.mjs";
import { browserLaunchOptions } from "./chromium.js";

const RESULTS = fileURLToPath(new URL("../../test-results", import.meta.url));

let context: BrowserContext;
let server: Awaited<ReturnType<typeof serve>>;
let profile: string;

beforeAll(async () => {
  await buildPlayground();
  server = await serve({ port: 0 });
  profile = mkdtempSync(join(tmpdir(), "glmx-chromium-"));
  context = await chromium.launchPersistentContext(profile, {
    ...(await browserLaunchOptions()),
    headless: true,
    viewport: { width: 1440, height: 900 },
  });
});

afterAll(async () => {
  await context?.close();
  await server?.close();
  if (profile) rmSync(profile, { recursive: true, force: true });
});

describe("playground: the animation step", () => {
  it("plays the skinned crowd on both backends, shows slerp's constant speed, and saves a screenshot", async () => {
    const page = await context.newPage();
    const errors: string[] = [];
    page.on("console", (m) => {
      if (m.type() === "error") errors.push(m.text());
    });
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(`${server.url}playground/`);
    const section = page.locator("#animation-step");
    expect(await section.isHidden()).toBe(true); // closed, it covers nothing of the playground
    await page.click("#animation-open");
    await page.waitForFunction(
      () => Number(document.getElementById("animation-step")?.dataset.frames) > 40,
      undefined,
      {
        timeout: 60_000,
      },
    );
    const data = await section.evaluate((s) => ({ ...(s as HTMLElement).dataset }));
    // within each segment between keyframes: slerp's angular speed is constant, nlerp's and the cubic's are not
    expect(Number(data.slerpSpread)).toBeLessThan(1.001);
    expect(Number(data.nlerpSpread)).toBeGreaterThan(1.05);
    expect(Number(data.cubicSpread)).toBeGreaterThan(1.05);
    expect(Number(data.jsMs)).toBeGreaterThan(0);
    expect(Number(data.wasmMs)).toBeGreaterThan(0);
    await page.fill("#anim-t", "1.5");
    await page.dispatchEvent("#anim-t", "input");
    expect(await page.textContent("#anim-t-out")).toBe("1.500");
    expect(await page.textContent("#anim-timing")).toMatch(/Time per frame: js [\d.]+ ms, wasm [\d.]+ ms/);
    // the canvases drew something: not all pixels blank
    const inked = await page.evaluate(() =>
      ["anim-sphere", "anim-speed", "anim-figure"].map((id) => {
        const c = document.getElementById(id) as HTMLCanvasElement;
        const px = c.getContext("2d")!.getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 3; i < px.length; i += 4) if (px[i]! > 0) n++;
        return n;
      }),
    );
    for (const n of inked) expect(n).toBeGreaterThan(500);
    mkdirSync(RESULTS, { recursive: true });
    await section.screenshot({ path: join(RESULTS, "playground-animation.png") });
    expect(errors).toEqual([]);
    await page.close();
  }, 120_000);
});
