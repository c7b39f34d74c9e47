/** The browser the browser tests drive: the pinned npm Chromium by default, GLMX_CHROMIUM to override. */
import { readFileSync } from "node:fs";
import { chromium } from "playwright-core";
import { afterEach, describe, expect, it } from "vitest";
import {
  browserLaunchOptions,
  CHROMIUM_ENV,
  missingLibrariesMessage,
  WEBGPU_ARGS,
  WEBGPU_CANVAS_ARGS,
} from "./chromium.js";

const pinned = JSON.parse(readFileSync(new URL("../../package.json", import.meta.url), "utf8")).devDependencies[
  "@sparticuz/chromium"
] as string;

describe("the browser for the browser tests", () => {
  const saved = process.env[CHROMIUM_ENV];
  afterEach(() => {
    if (saved === undefined) delete process.env[CHROMIUM_ENV];
    else process.env[CHROMIUM_ENV] = saved;
  });

  it("is pinned exactly in package.json", () => {
    expect(pinned).toMatch(/^\d+\.\d+\.\d+$/);
  });

  it(`by default is the pinned package's Chromium (its major version), unpacked under node_modules/.cache`, async () => {
    delete process.env[CHROMIUM_ENV];
    const options = await browserLaunchOptions();
    expect(options.executablePath.replace(/\\/g, "/")).toContain(`node_modules/.cache/glmx-chromium/${pinned}/`);
    const browser = await chromium.launch({ ...options, headless: true });
    try {
      expect(browser.version().split(".")[0]).toBe(pinned.split(".")[0]);
    } finally {
      await browser.close();
    }
  });

  it("gpuProcess leaves out the package's --single-process and --in-process-gpu, and nothing else", async () => {
    delete process.env[CHROMIUM_ENV];
    const inProcess = await browserLaunchOptions(WEBGPU_CANVAS_ARGS);
    const separate = await browserLaunchOptions(WEBGPU_CANVAS_ARGS, { gpuProcess: true });
    expect(inProcess.args).toContain("--single-process");
    expect(inProcess.args).toContain("--in-process-gpu");
    expect(inProcess.args.filter((a) => a !== "--single-process" && a !== "--in-process-gpu")).toEqual(separate.args);
    expect(separate.args.slice(-WEBGPU_CANVAS_ARGS.length)).toEqual([...WEBGPU_ARGS, "--use-vulkan=swiftshader"]);
  });

  it(`${CHROMIUM_ENV} overrides it, and a wrong path says which variable is wrong`, async () => {
    process.env[CHROMIUM_ENV] = "/nonexistent/chrome";
    await expect(browserLaunchOptions()).rejects.toThrow(`${CHROMIUM_ENV}=/nonexistent/chrome: no such file`);
  });

  it("names the packages to install when a shared library is missing, and is quiet when none is", () => {
    const ldd = [
      "\tlinux-vdso.so.1 (0x00007ffd)",
      "\tlibnss3.so => not found",
      "\tlibnspr4.so => not found",
      "\tlibm.so.6 => /lib/x86_64-linux-gnu/libm.so.6 (0x00007f)",
    ].join("\n");
    const message = missingLibrariesMessage(ldd);
    expect(message).toContain("libnss3.so, libnspr4.so");
    expect(message).toContain("apt-get install -y libnss3 libnspr4");
    expect(message).toContain(CHROMIUM_ENV);
    expect(missingLibrariesMessage("\tlibm.so.6 => /lib/x86_64-linux-gnu/libm.so.6 (0x00007f)")).toBeUndefined();
  });
});
