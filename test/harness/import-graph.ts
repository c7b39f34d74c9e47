/**
 * The import graph of src/ (test/import-graph.test.ts): every relative module specifier of
 * every .ts file, read with the TypeScript parser, so that `import … from`, `export … from`
 * (`export *` and named re-exports), `import type`, `import x = require(…)` and `import(…)`
 * all count as edges. Type-only imports are kept: they vanish from the JavaScript, but a cycle
 * through them is still a cycle between the modules as a reader sees them.
 */
import { existsSync, readdirSync, readFileSync } from "node:fs";
import { dirname, join, relative, resolve } from "node:path";
import ts from "typescript";

/** Module → the modules it imports, by path relative to the root folder, sorted. */
export type ImportGraph = Map<string, string[]>;

/** The module specifiers of one file's source text, in order of appearance. */
export function specifiers(fileName: string, text: string): string[] {
  const file = ts.createSourceFile(fileName, text, ts.ScriptTarget.Latest, true);
  const found: string[] = [];
  const visit = (node: ts.Node): void => {
    if ((ts.isImportDeclaration(node) || ts.isExportDeclaration(node)) && node.moduleSpecifier) {
      if (ts.isStringLiteral(node.moduleSpecifier)) found.push(node.moduleSpecifier.text);
    } else if (ts.isImportEqualsDeclaration(node) && ts.isExternalModuleReference(node.moduleReference)) {
      const e = node.moduleReference.expression;
      if (ts.isStringLiteral(e)) found.push(e.text);
    } else if (ts.isCallExpression(node) && node.expression.kind === ts.SyntaxKind.ImportKeyword) {
      const [arg] = node.arguments;
      if (arg && ts.isStringLiteralLike(arg)) found.push(arg.text);
    } else if (ts.isImportTypeNode(node)) {
      const arg = node.argument;
      if (ts.isLiteralTypeNode(arg) && ts.isStringLiteral(arg.literal)) found.push(arg.literal.text);
    }
    ts.forEachChild(node, visit);
  };
  visit(file);
  return found;
}

/** Every .ts file under `dir` (not .d.ts), recursively. */
function tsFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return tsFiles(p);
    return e.name.endsWith(".ts") && !e.name.endsWith(".d.ts") ? [p] : [];
  });
}

/**
 * The graph of the .ts modules under `dir`, keyed by path relative to `root`. A relative
 * specifier `./x.js` resolves to `./x.ts` (TypeScript's ESM convention); one that names no
 * file throws, so that no edge is dropped silently. Bare specifiers (packages) are not edges.
 */
export function importGraph(root: string, dir: string): ImportGraph {
  const graph: ImportGraph = new Map();
  for (const file of tsFiles(dir)) {
    const targets = new Set<string>();
    for (const s of specifiers(file, readFileSync(file, "utf8"))) {
      if (!s.startsWith(".")) continue;
      const target = resolve(dirname(file), s.replace(/\.js$/, ".ts"));
      if (!existsSync(target)) throw new Error(`${relative(root, file)} imports "${s}": no file ${target}`);
      targets.add(relative(root, target).replace(/\\/g, "/"));
    }
    graph.set(relative(root, file).replace(/\\/g, "/"), [...targets].sort());
  }
  return graph;
}

/**
 * One cycle of `graph` as the path of its modules (the first repeated at the end, `[a, b, a]`),
 * or undefined if it has none. Depth-first search, iterative (no recursion limit); a node is
 * grey while on the current path, so an edge to a grey node closes a cycle.
 */
export function findCycle(graph: ReadonlyMap<string, readonly string[]>): string[] | undefined {
  const state = new Map<string, "grey" | "black">();
  for (const start of graph.keys()) {
    if (state.has(start)) continue;
    const path: string[] = [start];
    const next: number[] = [0];
    state.set(start, "grey");
    while (path.length > 0) {
      const node = path[path.length - 1] as string;
      const edges = graph.get(node) ?? [];
      const i = next[next.length - 1] as number;
      if (i === edges.length) {
        state.set(node, "black");
        path.pop();
        next.pop();
        continue;
      }
      next[next.length - 1] = i + 1;
      const to = edges[i] as string;
      const seen = state.get(to);
      if (seen === "grey") return [...path.slice(path.indexOf(to)), to];
      if (seen === undefined) {
        state.set(to, "grey");
        path.push(to);
        next.push(0);
      }
    }
  }
  return undefined;
}
