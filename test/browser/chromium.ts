/**
 * The browser that the browser tests drive: by default the Chromium that the devDependency
 * `@sparticuz/chromium` ships inside its npm tarball, so `npm ci` is the whole set-up on
 * Linux x64 and every machine tests the same build. `GLMX_CHROMIUM=/path/to/chrome` picks
 * another one (macOS, Windows, Linux on ARM, where that binary cannot run).
 *
 * Pinned at 143.0.0 (Chromium 143) on purpose: it is the newest release whose package.json
 * accepts Node 20, the project's Node, so `npm ci` gives no EBADENGINE warning and works with
 * `engine-strict`. Later releases (153.0.0 and up) ask for Node ≥ 22.17. 143 renders WebGL 2
 * and gives a WebGPU adapter and device on SwiftShader here, which is all the tests need.
 */
import { spawnSync } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, readFileSync, renameSync, rmSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import sparticuz from "@sparticuz/chromium";

/** The environment variable that overrides the pinned browser. */
export const CHROMIUM_ENV = "GLMX_CHROMIUM";

/** Flags that give a headless page WebGPU on SwiftShader (the page must be served from localhost). */
export const WEBGPU_ARGS = ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-webgpu-adapter=swiftshader"];

/**
 * WEBGPU_ARGS plus Vulkan on SwiftShader for the GPU process itself, which lets a WebGPU canvas
 * present: its swap-chain images then have a shared-image backing that both Dawn and the
 * compositor can use. Without it Chromium logs "Could not find SharedImageBackingFactory … usage:
 * …WebgpuSwapChainTexture…" and the page loses its WebGPU instance at the first frame. Launch with
 * `{ gpuProcess: true }`: Chromium refuses Vulkan in an in-process GPU ("Vulkan not supported
 * with in process gpu"), as the pinned package's `--single-process` and `--in-process-gpu` give.
 */
export const WEBGPU_CANVAS_ARGS = [...WEBGPU_ARGS, "--use-vulkan=swiftshader"];

/** The pinned package's flags that put the GPU in the browser process (dropped for `gpuProcess`). */
const IN_PROCESS_GPU_ARGS = ["--single-process", "--in-process-gpu"];

/** Flags for every launch: no sandbox (CI runs as root), and no attempts to reach the network, which is closed. */
const COMMON_ARGS = [
  "--no-sandbox",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-quic",
];

/** WebGL through ANGLE on SwiftShader, the software renderer that ships with the package. */
const SWIFTSHADER_ARGS = ["--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"];

const packageDir = new URL("../../node_modules/@sparticuz/chromium/", import.meta.url);
const version: string = JSON.parse(readFileSync(new URL("package.json", packageDir), "utf8")).version;

/**
 * Unpacks the pinned Chromium once into node_modules/.cache, under its version. The package
 * unpacks into `os.tmpdir()` and reuses whatever `chromium` it finds there, so a shared /tmp
 * could hand over another version: a folder of our own per version keeps the pin. Test files
 * run in parallel, so each unpacks into a folder of its own and renames it into place.
 */
async function pinnedChromium(): Promise<string> {
  if (process.platform !== "linux" || process.arch !== "x64") {
    throw new Error(
      `The browser tests' pinned Chromium (@sparticuz/chromium ${version}) runs on Linux x64 only, ` +
        `not on ${process.platform} ${process.arch}. Set ${CHROMIUM_ENV} to a Chromium or Chrome ` +
        `executable, for example ${CHROMIUM_ENV}="/Applications/Google Chrome.app/Contents/MacOS/Google Chrome" npm test`,
    );
  }
  const cache = fileURLToPath(new URL("../../node_modules/.cache/glmx-chromium/", import.meta.url));
  const folder = join(cache, version);
  const executable = join(folder, "chromium");
  if (existsSync(executable)) return executable;
  mkdirSync(cache, { recursive: true });
  const partial = mkdtempSync(join(cache, `${version}.partial-`));
  const saved = process.env.TMPDIR;
  process.env.TMPDIR = partial;
  try {
    await sparticuz.executablePath();
  } finally {
    if (saved === undefined) delete process.env.TMPDIR;
    else process.env.TMPDIR = saved;
  }
  try {
    renameSync(partial, folder);
  } catch (error) {
    // Another test file unpacked it first: keep theirs.
    rmSync(partial, { recursive: true, force: true });
    if (!existsSync(executable)) throw error;
  }
  return executable;
}

/** The Debian/Ubuntu packages of the shared libraries the pinned Chromium links against. */
const DEBIAN_PACKAGE_OF: Record<string, string> = {
  "libnss3.so": "libnss3",
  "libnssutil3.so": "libnss3",
  "libnspr4.so": "libnspr4",
  "libplc4.so": "libnspr4",
  "libplds4.so": "libnspr4",
  "libexpat.so.1": "libexpat1",
};

/**
 * What to install, from `ldd`'s output for the browser, or undefined if nothing is missing.
 * The pinned build brings its graphics stack and fonts but links against NSS and expat,
 * which desktop and CI images have and slim container images may lack.
 */
export function missingLibrariesMessage(lddOutput: string): string | undefined {
  const missing = [...lddOutput.matchAll(/^\s*(\S+) => not found/gm)].map((m) => m[1]!);
  if (missing.length === 0) return undefined;
  const packages = [...new Set(missing.map((lib) => DEBIAN_PACKAGE_OF[lib] ?? `the package that provides ${lib}`))];
  return (
    `The browser tests' Chromium needs shared libraries this machine lacks: ${missing.join(", ")}. ` +
    `On Debian or Ubuntu: apt-get install -y ${packages.join(" ")}. ` +
    `Or set ${CHROMIUM_ENV} to a browser that runs here.`
  );
}

/** Throws, saying what to install, if the browser links against a library the machine lacks. */
function checkLibraries(executablePath: string): void {
  const ldd = spawnSync("ldd", [executablePath], { encoding: "utf8" });
  if (ldd.error) return; // no ldd: let the launch itself report
  const message = missingLibrariesMessage(ldd.stdout);
  if (message) throw new Error(message);
}

/**
 * The executable and flags to launch with playwright-core's `chromium.launch` or
 * `launchPersistentContext`: the pinned Chromium, or the one `GLMX_CHROMIUM` names.
 * @param extraArgs flags to add, such as {@link WEBGPU_ARGS}
 * @param options `gpuProcess`: run the GPU in a process of its own (as a desktop browser does),
 *   not in the browser process as the pinned package's flags have it; needed for
 *   {@link WEBGPU_CANVAS_ARGS}
 */
export async function browserLaunchOptions(
  extraArgs: string[] = [],
  options: { gpuProcess?: boolean } = {},
): Promise<{ executablePath: string; args: string[] }> {
  const override = process.env[CHROMIUM_ENV];
  if (override) {
    if (!existsSync(override)) throw new Error(`${CHROMIUM_ENV}=${override}: no such file.`);
    return { executablePath: override, args: [...COMMON_ARGS, ...SWIFTSHADER_ARGS, ...extraArgs] };
  }
  const executablePath = await pinnedChromium();
  checkLibraries(executablePath);
  // The package's own flags (headless shell, single process, SwiftShader for WebGL), then ours.
  const packageArgs = options.gpuProcess
    ? sparticuz.args.filter((arg) => !IN_PROCESS_GPU_ARGS.includes(arg))
    : sparticuz.args;
  return { executablePath, args: [...packageArgs, ...COMMON_ARGS, ...extraArgs] };
}
