/**
 * A small static file server for docs/ (the API reference in docs/api/, the
 * playground in docs/playground/), on localhost only.
 *
 *   node scripts/serve.mjs [--port 8080] [--root docs]
 *
 * `/` redirects to the playground. If the port is taken, the next free one is used.
 */
import { createReadStream } from "node:fs";
import { stat } from "node:fs/promises";
import { createServer } from "node:http";
import { dirname, extname, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
export const DOCS_DIR = resolve(here, "../docs");

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".map": "application/json; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".ico": "image/x-icon",
  ".woff2": "font/woff2",
  ".md": "text/markdown; charset=utf-8",
  ".txt": "text/plain; charset=utf-8",
};

/**
 * Serves `root` on 127.0.0.1.
 * @param {{ root?: string, port?: number, tries?: number }} [options] port 0 picks a free port
 * @returns {Promise<{ url: string, port: number, close: () => Promise<void> }>}
 */
export async function serve({ root = DOCS_DIR, port = 8080, tries = 20 } = {}) {
  const base = resolve(root);
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url ?? "/", "http://localhost").pathname);
      if (path === "/") {
        res.writeHead(302, { location: "/playground/" });
        res.end();
        return;
      }
      let file = normalize(join(base, path));
      if (file !== base && !file.startsWith(base + sep)) {
        res.writeHead(403).end("forbidden");
        return;
      }
      let info = await stat(file).catch(() => null);
      if (info?.isDirectory()) {
        if (!path.endsWith("/")) {
          res.writeHead(301, { location: `${path}/` });
          res.end();
          return;
        }
        file = join(file, "index.html");
        info = await stat(file).catch(() => null);
      }
      if (!info?.isFile() && path === "/favicon.ico") {
        res.writeHead(204).end(); // TypeDoc's pages ask for one; there is none
        return;
      }
      if (!info?.isFile()) {
        res.writeHead(404, { "content-type": "text/plain; charset=utf-8" });
        res.end(`not found: ${path}`);
        return;
      }
      res.writeHead(200, {
        "content-type": TYPES[extname(file).toLowerCase()] ?? "application/octet-stream",
        "content-length": info.size,
        "cache-control": "no-cache",
      });
      if (req.method === "HEAD") res.end();
      else createReadStream(file).pipe(res);
    } catch (error) {
      res.writeHead(500).end(String(error));
    }
  });
  for (let attempt = 0; ; attempt++) {
    const p = port === 0 ? 0 : port + attempt;
    try {
      await new Promise((ok, fail) => {
        server.once("error", fail);
        server.listen(p, "127.0.0.1", () => {
          server.off("error", fail);
          ok(undefined);
        });
      });
      break;
    } catch (error) {
      if (/** @type {NodeJS.ErrnoException} */ (error).code !== "EADDRINUSE" || attempt + 1 >= tries) throw error;
    }
  }
  const address = server.address();
  const actual = typeof address === "object" && address ? address.port : port;
  return {
    url: `http://localhost:${actual}/`,
    port: actual,
    close: () => new Promise((ok) => server.close(() => ok())),
  };
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const arg = (name) => {
    const i = process.argv.indexOf(name);
    return i > 0 ? process.argv[i + 1] : undefined;
  };
  const { url } = await serve({
    root: arg("--root") ?? DOCS_DIR,
    port: Number(arg("--port") ?? process.env.PORT ?? 8080),
  });
  console.log(`glmx docs and playground: ${url}`);
  console.log(`  playground:    ${url}playground/`);
  console.log(`  API reference: ${url}api/`);
  console.log("Press Ctrl+C to stop.");
}
