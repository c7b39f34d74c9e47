/** Types of scripts/gen-class-kernels.mjs, for the tests. */
export declare const KERNEL_NAMESPACES: string[];
export declare function generateClassKernels(options?: { check?: boolean }): Promise<void>;
