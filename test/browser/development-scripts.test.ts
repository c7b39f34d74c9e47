/**
 * The script-tag development files (dist/glmx.development.js, glmx-extensions.development.js,
 * glmx-batch.development.js,
 * docs/debugging.md) in a real page in the pinned headless Chromium, served from localhost
 * beside a page script: they define the same global `glMatrix` as glmx.min.js,
 * glmx-extensions.min.js and glmx-batch.min.js, compute the production bits, pass the `[]` out idiom and forEach's null
 * arguments silently, and report a mistake with the page's file:line and the namespace used.
 */
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { browserLaunchOptions } from "./chromium.js";

const repo = fileURLToPath(new URL("../..", import.meta.url));
if (!existsSync(join(repo, "dist/glmx.development.js"))) {
  execFileSync(process.execPath, ["scripts/build.mjs"], { cwd: repo, stdio: "pipe" });
}

/** The page's own script: each attempt's result or error message, by name. Line numbers matter: see LINES. */
const PAGE_JS = `const results = {};
function attempt(name, f) { try { results[name] = f(); } catch (e) { results[name] = e.constructor.name + ": " + e.message; } }
const { mat3, mat4, vec3, vec4, quat, batch } = glMatrix;
attempt("mistake", () => mat4.multiply(mat4.create(), mat4.create(), mat3.create()));
attempt("idiom", () => Array.from(vec4.transformMat4([], [1, 2, 3, 1], mat4.perspective([], 1, 1.5, 0.1, 100))));
attempt("scale", () => Array.from(mat4.scale([], mat4.fromTranslation([], [1, 2, 3]), [2, 3, 4])));
attempt("forEach", () => vec3.forEach([1, 2, 3, 4, 5, 6], null, null, null, (o, a) => vec3.scale(o, a, 2)));
attempt("namespace", () => vec4.fromValues(1, 2, 3));
attempt("shared", () => quat.fromValues(1, 2, 3));
attempt("batch", () => batch.transformPoints(new Float32Array(3), [1, 2, "z"], mat4.create()));
attempt("nan", () => Array.from(mat4.perspective(mat4.create(), 0, 1, 0.1, 100)));
attempt("extension", () => Array.from(mat4.fromRotationAboutLine([], [0, 0, 0], [1, 0, 0], 1)));
attempt("keys", () => Object.keys(glMatrix).sort().map((ns) => ns + ": " + Object.keys(glMatrix[ns]).sort().join(",")));
document.body.dataset.results = JSON.stringify(results);
`;
/** The lines of PAGE_JS that make the reports. */
const LINES = { mistake: 4, namespace: 8, shared: 9, nan: 11 };

let server: Server;
let origin = "";

beforeAll(async () => {
  server = createServer((request, response) => {
    const url = new URL(request.url ?? "/", "http://localhost");
    const scripts =
      url.searchParams.get("build") === "production"
        ? ["glmx.min.js", "glmx-extensions.min.js", "glmx-batch.min.js"]
        : ["glmx.development.js", "glmx-extensions.development.js", "glmx-batch.development.js"];
    if (url.pathname === "/") {
      response.writeHead(200, { "content-type": "text/html" });
      response.end(
        `<!doctype html><html><body>${scripts.map((s) => `<script src="/dist/${s}"></script>`).join("")}<script src="/page.js"></script></body></html>`,
      );
    } else if (url.pathname === "/page.js") {
      response.writeHead(200, { "content-type": "text/javascript" });
      response.end(PAGE_JS);
    } else if (/^\/dist\/glmx[\w.-]*\.js$/.test(url.pathname)) {
      response.writeHead(200, { "content-type": "text/javascript" });
      response.end(readFileSync(join(repo, url.pathname)));
    } else {
      response.writeHead(404);
      response.end();
    }
  });
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});

afterAll(async () => {
  await new Promise((resolve) => server?.close(resolve));
});

/** The page's results, and its console warnings from glmx (one browser per page: the pinned one runs single-process). */
async function load(
  build: "development" | "production",
): Promise<{ results: Record<string, unknown>; warnings: string[] }> {
  const browser = await chromium.launch({ ...(await browserLaunchOptions()), headless: true });
  const page = await browser.newPage();
  const warnings: string[] = [];
  page.on("console", (m) => {
    if (m.type() === "warning" && m.text().startsWith("glmx:")) warnings.push(m.text());
  });
  try {
    await page.goto(`${origin}/?build=${build}`);
    await page.waitForSelector("body[data-results]", { state: "attached" });
    return { results: JSON.parse((await page.getAttribute("body", "data-results")) as string), warnings };
  } finally {
    await browser.close();
  }
}

describe("the script-tag development files in a page (Chromium)", () => {
  it("define the production files' glMatrix, give the same results, and report mistakes at the page's line", async () => {
    const dev = await load("development");
    const prod = await load("production");
    console.log(
      `script-tag development build in Chromium: ${JSON.stringify(dev.results, null, 1)}\n  warnings: ${dev.warnings.join("\n  ")}`,
    );
    expect(dev.results.keys).toEqual(prod.results.keys);
    // working code: the same results, silently
    for (const name of ["idiom", "scale", "forEach", "extension"])
      expect(dev.results[name], name).toEqual(prod.results[name]);
    expect(dev.results.idiom).toHaveLength(4);
    expect(dev.results.forEach).toEqual([2, 4, 6, 8, 10, 12]);
    // mistakes: named, with the namespace the page used, at the page's line
    expect(dev.results.mistake).toBe(
      `TypeError: glmx: mat4.multiply(out, a, b): b has 9 elements, a mat4 needs 16 (a mat3?), at page.js:${LINES.mistake}`,
    );
    expect(dev.results.namespace).toBe(
      `TypeError: glmx: vec4.fromValues(x, y, z, w): w is missing (3 arguments given, 4 needed), at page.js:${LINES.namespace}`,
    );
    expect(dev.results.shared).toBe(
      `TypeError: glmx: quat.fromValues(x, y, z, w): w is missing (3 arguments given, 4 needed), at page.js:${LINES.shared}`,
    );
    expect(dev.results.batch).toMatch(
      /^TypeError: glmx: batch\.transformPoints\(out, points, m(, count)?\): points\[2\] must be a number, got the string "z", at page\.js:10$/,
    );
    expect(typeof prod.results.mistake).toBe("object"); // production computes on, unchecked
    // a NaN result: the production values, and one warning naming the page's line
    expect(dev.results.nan).toEqual(prod.results.nan);
    expect(dev.warnings).toEqual([
      `glmx: mat4.perspective(out, fovy, aspect, near, far): out[0] is Infinity from finite arguments, at page.js:${LINES.nan}`,
    ]);
    expect(prod.warnings).toEqual([]);
  });
});
