/** Types of scripts/serve.mjs, for the browser tests. */
export declare const DOCS_DIR: string;
export declare function serve(options?: {
  root?: string;
  port?: number;
  tries?: number;
}): Promise<{ url: string; port: number; close: () => Promise<void> }>;
