/** Types of scripts/build-playground.mjs, for the browser tests. */
export declare const PLAYGROUND_DIR: string;
export declare function buildPlayground(options?: { minify?: boolean }): Promise<{ outdir: string; bytes: number }>;
