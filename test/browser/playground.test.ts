/**
 * The playground in a real browser: the pinned Chromium of test/browser/chromium.ts, headless,
 * driven by playwright-core. Builds docs/playground/dist, serves docs/ on a free port,
 * and checks the page against glmx computed here, from src.
 */
import { existsSync, mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { type BrowserContext, chromium, type Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { buildPlayground } from "../../scripts/build-playground.mjs";
import { serve } from "../../scripts/serve.mjs";
import * as glMatrix from "../../src/common.js";
import * as mat4 from "../../src/mat4.js";
import * as quat from "../../src/quat.js";
import type { EulerSequence, mat4 as Mat4 } from "../../src/types.js";
import { browserLaunchOptions } from "./chromium.js";

const RESULTS = fileURLToPath(new URL("../../test-results", import.meta.url));
const rad = glMatrix.toRadian;

let context: BrowserContext;
let server: Awaited<ReturnType<typeof serve>>;
let profile: string;
let base: string;

beforeAll(async () => {
  await buildPlayground();
  server = await serve({ port: 0 });
  base = `${server.url}playground/`;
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

/** Opens the playground at `hash`, collecting every console error and uncaught exception. */
async function open(hash = ""): Promise<{ page: Page; errors: string[] }> {
  const page = await context.newPage();
  const errors: string[] = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(base + hash);
  await page.waitForFunction(() => Number(document.body.dataset.frame) > 0);
  return { page, errors };
}

/** Runs `action`, then waits until the page has drawn the frame that follows it. */
async function act(page: Page, action: () => Promise<unknown>): Promise<void> {
  const before = await page.evaluate(() => Number(document.body.dataset.frame));
  await action();
  await page.waitForFunction((n) => Number(document.body.dataset.frame) > n, before);
}

/** M as the page shows it: its 16 entries in glmx's column-major order, full precision. */
async function shownMatrix(page: Page): Promise<number[]> {
  const values = JSON.parse((await page.getAttribute("#matrix", "data-values")) ?? "[]") as string[];
  return values.map(Number); // written with their sign of zero, read back exactly
}

/** The entries of M as the page writes them, row by row. */
async function shownRows(page: Page): Promise<string[][]> {
  return page.$$eval("#matrix tr", (rows) =>
    rows.map((r) => Array.from((r as HTMLTableRowElement).cells, (c) => c.textContent ?? "")),
  );
}

/** Sets a numeric parameter of the selected step by typing into its box. */
async function setParam(page: Page, key: string, value: number): Promise<void> {
  await act(page, () => page.fill(`.selected input[type=number][data-key="${key}"]`, String(value)));
}

/** Reads the WebGL drawing buffer: how many pixels differ from the background, and a sample. */
async function pixels(page: Page): Promise<{ width: number; height: number; drawn: number; sample: number[] }> {
  return page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>("#gl")!;
    const gl = (canvas.getContext("webgl2") ?? canvas.getContext("webgl")) as WebGLRenderingContext;
    const { drawingBufferWidth: width, drawingBufferHeight: height } = gl;
    const data = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
    const bg = [data[0], data[1], data[2]];
    let drawn = 0;
    const sample: number[] = [];
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]) > 12) drawn++;
      if ((i / 4) % 7 === 0) sample.push(data[i] + data[i + 1] * 256 + data[i + 2] * 65536);
    }
    return { width, height, drawn, sample };
  });
}

/** Waits for the page to write `hash` into its URL (it does so 150 ms after the last change). */
async function expectHash(page: Page, hash: string): Promise<void> {
  await page.waitForFunction((h) => location.hash === h, hash, { timeout: 5000 }).catch(() => undefined);
  expect(new URL(page.url()).hash).toBe(hash);
}

/** The "Eu" step's choices: its axis orders in list order; form 0 is intrinsic (uppercase). */
const EULER_ORDERS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"];
function eulerSequenceOf(order: number, form: number): EulerSequence {
  const axes = EULER_ORDERS[order] ?? "xyz";
  return (form === 1 ? axes : axes.toUpperCase()) as EulerSequence;
}

/** Each kind of step's matrix, computed here with glmx from the values its controls show. */
const EXPECTED: Record<string, (v: Record<string, number>) => Mat4> = {
  T: (v) => mat4.fromTranslation(mat4.create(), [v.tx, v.ty, v.tz]),
  Rx: (v) => mat4.fromXRotation(mat4.create(), rad(v.a)),
  Ry: (v) => mat4.fromYRotation(mat4.create(), rad(v.a)),
  Rz: (v) => mat4.fromZRotation(mat4.create(), rad(v.a)),
  Rp: (v) =>
    [mat4.fromXRotationAboutPoint, mat4.fromYRotationAboutPoint, mat4.fromZRotationAboutPoint][v.axis](
      mat4.create(),
      [v.px, v.py, v.pz],
      rad(v.a),
    ),
  Ra: (v) =>
    mat4.fromRotationAboutLine(mat4.create(), [v.x1, v.y1, v.z1], [v.x2, v.y2, v.z2], rad(v.a)) ?? mat4.create(),
  Sf: (v) => mat4.fromScalingAboutPoint(mat4.create(), [v.xf, v.yf, v.zf], [v.sx, v.sy, v.sz]),
  M: (v) => [mat4.fromReflectionXY, mat4.fromReflectionYZ, mat4.fromReflectionXZ][v.plane](mat4.create()),
  Hz: (v) => mat4.fromShearZ(mat4.create(), v.lx, v.ly, v.zref),
  E: (v) => mat4.fromHeadingPitchRoll(mat4.create(), rad(v.h), rad(v.p), rad(v.r)),
  Eu: (v) => mat4.fromEulerAngles(mat4.create(), rad(v.a1), rad(v.a2), rad(v.a3), eulerSequenceOf(v.order, v.form)),
  Q: (v) => {
    const q0 = quat.fromEuler(quat.create(), v.ax, v.ay, v.az);
    const q1 = quat.fromEuler(quat.create(), v.bx, v.by, v.bz);
    const q = v.mode === 1 ? quat.nlerp(quat.create(), q0, q1, v.t) : quat.slerp(quat.create(), q0, q1, v.t);
    return mat4.fromQuat(mat4.create(), q);
  },
};

function product(...factors: Mat4[]): number[] {
  const M = mat4.create();
  for (const S of factors) mat4.multiply(M, S, M);
  return Array.from(M);
}

describe("playground in Chromium", () => {
  it("loads with no console error, draws with WebGL and shows the default M = Ry(45°) · T(1.5, 0, 0)", async () => {
    const { page, errors } = await open();
    expect(await page.evaluate(() => document.body.dataset.webgl)).toMatch(/^[12]$/);
    expect(await page.isHidden("#no-webgl")).toBe(true);
    const expected = product(
      mat4.fromTranslation(mat4.create(), [1.5, 0, 0]),
      mat4.fromYRotation(mat4.create(), rad(45)),
    );
    expect(await shownMatrix(page)).toEqual(expected);
    // Written as the lecture writes it: row i, column j is m[4j + i]; the translation is the last column.
    const rows = await shownRows(page);
    expect(rows.map((r) => r[3])).toEqual(["1.061", "0", "-1.061", "1"]);
    expect(rows[3]).toEqual(["0", "0", "0", "1"]);
    expect(await page.textContent("#formula")).toBe("M = Ry(45°) · T(1.5, 0, 0)");
    await expectHash(page, "#T:1.5,0,0/Ry:45");
    expect(errors).toEqual([]);
    await page.close();
  });

  it("changing a control changes the matrix to what glmx computes, and the canvas's pixels", async () => {
    const { page, errors } = await open("#Rz:30");
    expect(await shownMatrix(page)).toEqual(product(mat4.fromZRotation(mat4.create(), rad(30))));
    const before = await pixels(page);
    // Not blank: the grid, the axes and the object cover a good part of the view.
    expect(before.drawn).toBeGreaterThan(before.width * before.height * 0.03);

    await setParam(page, "a", 75);
    expect(await shownMatrix(page)).toEqual(product(mat4.fromZRotation(mat4.create(), rad(75))));
    await expectHash(page, "#Rz:75");
    const after = await pixels(page);
    const changed = after.sample.filter((p, i) => p !== before.sample[i]).length;
    expect(changed).toBeGreaterThan(after.sample.length * 0.005);

    // A second step, added from the list, multiplies from the left: M = T · Rz.
    await page.selectOption("#add-kind", "T");
    await act(page, () => page.click("#add"));
    await setParam(page, "ty", 2);
    const Rz = mat4.fromZRotation(mat4.create(), rad(75));
    const T = mat4.fromTranslation(mat4.create(), [1.5, 2, 0]);
    expect(await shownMatrix(page)).toEqual(product(Rz, T));
    expect(await page.textContent("#formula")).toBe("M = T(1.5, 2, 0) · Rz(75°)");

    // Order matters: moving the translation first gives Rz · T, another matrix.
    await act(page, () => page.click('li[data-index="1"] button[title^="Move up"]'));
    expect(await shownMatrix(page)).toEqual(product(T, Rz));
    expect(await shownMatrix(page)).not.toEqual(product(Rz, T));
    await expectHash(page, "#T:1.5,2,0/Rz:75");
    expect(errors).toEqual([]);
    await page.close();
  });

  it("every kind of step: added from the list and then changed, it shows the matrix glmx computes", async () => {
    const { page, errors } = await open("#");
    await act(page, () => page.click("#clear"));
    const kinds = await page.$$eval("#add-kind option", (o) => o.map((e) => (e as HTMLOptionElement).value));
    expect(kinds).toEqual(Object.keys(EXPECTED));
    for (const kind of kinds) {
      await act(page, () => page.click("#clear"));
      await page.selectOption("#add-kind", kind);
      await act(page, () => page.click("#add"));
      const check = async () => {
        const v = await page.$$eval(".selected [data-key]", (els) =>
          Object.fromEntries(els.map((e) => [(e as HTMLElement).dataset.key, Number((e as HTMLInputElement).value)])),
        );
        expect(await shownMatrix(page), `${kind} ${JSON.stringify(v)}`).toEqual(product(EXPECTED[kind](v)));
      };
      await check();
      // Change the first number of the step and check again.
      const numbers = page.locator(".selected input[type=number][data-key]");
      const key = (await numbers.count()) ? await numbers.first().getAttribute("data-key") : null;
      if (key) await setParam(page, key, 0.75);
      else await act(page, () => page.selectOption(".selected select[data-key]", "2"));
      await check();
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it("a URL hash restores a state: steps, controls, matrix, quaternion and the gimbal-lock warning", async () => {
    const { page, errors } = await open("#E:40,90,20/T:0,1,0");
    expect(await page.$$eval("#steps li.step .label", (l) => l.map((e) => e.textContent))).toEqual([
      "E(h 40°, p 90°, r 20°)",
      "T(0, 1, 0)",
    ]);
    expect(await page.inputValue('.selected input[data-key="p"]')).toBe("90");
    const E = mat4.fromHeadingPitchRoll(mat4.create(), rad(40), rad(90), rad(20));
    expect(await shownMatrix(page)).toEqual(product(E, mat4.fromTranslation(mat4.create(), [0, 1, 0])));
    const banner = await page.textContent("#banner");
    expect(banner).toMatch(/gimbal lock/i);
    expect(await page.textContent(".selected .warning")).toContain("r + h = 60°");
    // Read back by eq. 31 at the lock: h = 0, and r carries r + h.
    expect(await page.textContent(".selected .extracted")).toBe("read back (eq. 31): h 0°, p 90°, r 60°");
    // The quaternion of the selected step is the same rotation as its matrix.
    const q = (JSON.parse((await page.getAttribute("#quat", "data-values")) ?? "[]") as string[]).map(Number);
    const fromQ = mat4.fromQuat(mat4.create(), q);
    for (let i = 0; i < 16; i++) expect(fromQ[i]).toBeCloseTo(E[i], 5);
    expect(quat.length(q)).toBeCloseTo(1, 6);

    // Following a link to another state in the same tab restores that one too.
    await act(page, () =>
      page.evaluate(() => {
        location.hash = "#Rx:-30/T:0,0,2";
      }),
    );
    expect(await shownMatrix(page)).toEqual(
      product(mat4.fromXRotation(mat4.create(), rad(-30)), mat4.fromTranslation(mat4.create(), [0, 0, 2])),
    );
    expect(await page.textContent("#formula")).toBe("M = T(0, 0, 2) · Rx(-30°)");
    expect(errors).toEqual([]);
    await page.close();
  });

  it("Euler angles in each of the 12 sequences, intrinsic and extrinsic: matrix, lock warning and read-back", async () => {
    const { page, errors } = await open("#Eu:5,0,30,20,10");
    expect(await page.$$eval("#steps li.step .label", (l) => l.map((e) => e.textContent))).toEqual([
      "Euler ZYX(30°, 20°, 10°)",
    ]);
    expect(await page.textContent(".selected .extracted")).toBe("read back (ZYX): a1 30°, a2 20°, a3 10°");
    expect(await page.isHidden(".selected .warning")).toBe(true);
    await setParam(page, "a1", 40);
    await setParam(page, "a3", 30);
    // Through the controls, as a user would (each change redraws; setting a value it already has would not).
    const choose = async (key: string, value: number) => {
      const selector = `.selected [data-key="${key}"]`;
      if (Number(await page.inputValue(selector)) === value) return;
      if (key === "a2") await setParam(page, key, value);
      else await act(page, () => page.selectOption(selector, String(value)));
    };
    for (let order = 0; order < 12; order++) {
      for (const form of [0, 1]) {
        const s = eulerSequenceOf(order, form);
        const lock = s[0]?.toLowerCase() === s[2]?.toLowerCase() ? 180 : -90;
        await choose("order", order);
        await choose("form", form);
        await choose("a2", lock);
        const M = mat4.fromEulerAngles(mat4.create(), rad(40), rad(lock), rad(30), s);
        expect(await shownMatrix(page), s).toEqual(product(M));
        expect(await page.textContent("#banner"), s).toMatch(/gimbal lock/i);
        expect(await page.textContent(".selected .warning"), s).toContain(`first axis (${s[0]})`);
        // at the lock the third angle reads back as 0 and the first carries the whole turn
        const back = mat4.getEulerAngles(new Float64Array(3), M, s);
        expect(back[2]).toBe(0);
        const d = (x: number) => `${Number(((x * 180) / Math.PI).toFixed(1))}°`;
        expect(await page.textContent(".selected .extracted"), s).toBe(
          `read back (${s}): a1 ${d(back[0])}, a2 ${d(back[1])}, a3 0°`,
        );
      }
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  it("the code snippet, run with glmx, reproduces the shown matrix bit for bit", async () => {
    const hash =
      "#Ra:-1,0,1,1,2,1,60/Sf:1.5,0.5,1,1,0,1/M:1/Hz:0.5,0.3,0.2/Q:1,0.3,0,0,0,20,160,40/Rx:-30/Rp:2,0.5,0,0,30/E:10,-90,5/Eu:10,1,20,35,-70";
    const { page, errors } = await open(hash);
    const code = (await page.textContent("#code")) ?? "";
    expect(code).toMatch(/^import \{ glMatrix, mat4, quat \} from "glmx";/);
    const body = `${code.replace(/^import .*$/m, "")}\nreturn M;`;
    const run = new Function("glMatrix", "mat4", "quat", body) as (...ns: unknown[]) => Mat4;
    expect(await shownMatrix(page)).toEqual(Array.from(run(glMatrix, mat4, quat)));
    expect(await page.isVisible("#plot-box")).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });

  it("slerp against lerp: the plot shows, and Play animates t", async () => {
    const { page, errors } = await open("#Q:0,0.3,0,-50,0,30,120,40");
    expect(await page.isVisible("#plot")).toBe(true);
    await page.click("#play");
    await page.waitForFunction(() => document.querySelector<HTMLInputElement>('[data-key="t"]')?.value !== "0.3");
    await page.click("#play");
    const t = Number(await page.inputValue('.selected input[data-key="t"]'));
    expect(t).not.toBe(0.3);
    await expectHash(page, `#Q:0,${t},0,-50,0,30,120,40`);
    expect(errors).toEqual([]);
    await page.close();
  });

  it("says clearly when WebGL is missing, and the matrix still works", async () => {
    const page = await context.newPage();
    const errors: string[] = [];
    page.on("console", (m) => {
      if (m.type() === "error") errors.push(m.text());
    });
    await page.addInitScript(() => {
      const original = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        const get = original as (this: HTMLCanvasElement, type: string, ...rest: unknown[]) => RenderingContext | null;
        return /webgl/.test(type) ? null : get.call(this, type, ...rest);
      } as typeof original;
    });
    await page.goto(`${base}#Ry:90`);
    await page.waitForFunction(() => Number(document.body.dataset.frame) > 0);
    expect(await page.isVisible("#no-webgl")).toBe(true);
    expect(await page.textContent("#no-webgl strong")).toContain("WebGL is not available");
    expect(await shownMatrix(page)).toEqual(product(mat4.fromYRotation(mat4.create(), rad(90))));
    expect(errors).toEqual([]);
    await page.close();
  });

  it("saves screenshots to test-results/playground.png, playground-slerp.png and playground-euler.png", async () => {
    mkdirSync(RESULTS, { recursive: true });
    // The axis through p1, p2 and a heading–pitch–roll step at the gimbal lock, selected.
    const first = await open("#Ra:-1,0,1,1,2,1,60/E:30,90,10");
    await act(first.page, () => first.page.click('li[data-index="1"] .step-head'));
    await first.page.screenshot({ path: join(RESULTS, "playground.png") });
    // Slerp against lerp, with the angular-speed plot.
    const second = await open("#T:0,0.5,0/Q:1,0.35,0,-50,0,30,120,40");
    await act(second.page, () => second.page.click('li[data-index="1"] .step-head'));
    await second.page.screenshot({ path: join(RESULTS, "playground-slerp.png") });
    // Euler angles in a proper sequence at its lock (ZXZ, a2 = 0): outer and inner ring in one plane.
    const third = await open("#Eu:10,0,40,0,30");
    await third.page.screenshot({ path: join(RESULTS, "playground-euler.png") });
    expect(existsSync(join(RESULTS, "playground.png"))).toBe(true);
    expect([...first.errors, ...second.errors, ...third.errors]).toEqual([]);
    await first.page.close();
    await second.page.close();
    await third.page.close();
  });
});
