/**
 * Packing helpers for the tests of what ships (test/package.test.ts,
 * test/package-overrides.test.ts): run a command, `npm pack` the repository.
 */
import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";

/** The repository's root folder. */
export const repo = fileURLToPath(new URL("..", import.meta.url));

/** Runs a command to completion and returns its stdout; throws with its stderr if it fails. */
export function run(cmd: string, args: string[], cwd: string): string {
  return execFileSync(cmd, args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
}

/** What `npm pack --json` reports about one tarball. */
export interface Packed {
  /** Absolute path of the tarball. */
  tarball: string;
  name: string;
  version: string;
  /** Subresource integrity (sha512) of the tarball, as a registry publishes it. */
  integrity: string;
  files: { path: string }[];
}

/** `npm pack`s the folder `from` (default: the repository, built first if dist/ is missing) into `dir`. */
export function pack(dir: string, from = repo): Packed {
  if (from === repo && !existsSync(join(repo, "dist/esm/index.js"))) {
    run(process.execPath, ["scripts/build.mjs"], repo);
  }
  const [info] = JSON.parse(run("npm", ["pack", from, "--json", "--pack-destination", dir, "--loglevel=error"], dir));
  return { ...info, tarball: join(dir, info.filename) };
}
