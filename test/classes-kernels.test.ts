/**
 * src/classes/kernels: the classes' own copies of glmx's functions (scripts/gen-class-kernels.mjs),
 * so that class instances and plain arrays reach different functions (docs/classes.md, "Speed").
 * Their bits are the classes' bits, compared with beta.2 and 3.4.4 in test/classes.test.ts.
 */
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { generateClassKernels, KERNEL_NAMESPACES } from "../scripts/gen-class-kernels.mjs";

const root = join(import.meta.dirname, "..");
type Namespace = Record<string, unknown>;
const load = (path: string) => import(join(root, path)) as Promise<Namespace>;

describe("classes: the kernels", () => {
  it("src/classes/kernels is what node scripts/gen-class-kernels.mjs generates from the functions", async () => {
    await expect(generateClassKernels({ check: true })).resolves.toBeUndefined();
  });
  for (const ns of KERNEL_NAMESPACES) {
    it(`kernels/${ns} exports what src/${ns}.ts does: its own functions as copies, the extensions as the same objects`, async () => {
      const functions = await load(`src/${ns}.ts`);
      const kernels = await load(`src/classes/kernels/${ns}.ts`);
      expect(Object.keys(kernels).sort()).toEqual(Object.keys(functions).sort());
      const source = readFileSync(join(root, "src", `${ns}.ts`), "utf8");
      for (const [name, value] of Object.entries(functions)) {
        if (typeof value !== "function") continue;
        const declaredHere = new RegExp(`^export (?:function ${name}\\b|const ${name} = )`, "m").test(source);
        // re-exported from another copied module (mat3's normalFromMat4 from normal-matrix): a copy too
        const fromCopied = new RegExp(
          `^export \\{[^}]*\\b${name}\\b[^}]*\\} from "\\./(?:${KERNEL_NAMESPACES.join("|")})\\.js"`,
          "m",
        ).test(source);
        if (declaredHere || fromCopied) expect(kernels[name], `${ns}.${name}`).not.toBe(value);
        else expect(kernels[name], `${ns}.${name} (an extension)`).toBe(value);
        expect(String(kernels[name]), `${ns}.${name}`).toBe(String(value));
      }
    });
  }
  it("the classes (float32 and float64) call the kernels, never the namespace modules (types aside)", () => {
    for (const dir of ["src/classes", "src/f64/classes"]) {
      for (const file of readdirSync(join(root, dir)).filter((f) => f.endsWith(".ts"))) {
        const text = readFileSync(join(root, dir, file), "utf8");
        // Value imports only: `import type` of a namespace module (for the statics' declared types) is erased.
        const imported = [...text.matchAll(/^import (?!type )[^;]*? from "([^"]+)"/gm)].map((m) => m[1] as string);
        // ../mat4.js (src/mat4.ts), ../../mat4.js, ../mat4.js from f64 (src/f64/mat4.ts): a namespace module.
        const namespaces = imported.filter((p) =>
          KERNEL_NAMESPACES.some((ns) => new RegExp(`^(\\.\\./)+${ns}\\.js$`).test(p)),
        );
        expect(namespaces, `${dir}/${file}`).toEqual([]);
      }
    }
  });
});
