import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  base: './',
  build: { target: 'es2022', outDir: 'dist', sourcemap: true },
  worker: { format: 'es' },
  server: { port: 5173, strictPort: false },
  preview: { port: 4173, strictPort: true },
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
    testTimeout: 120_000,
    hookTimeout: 120_000,
    // The CLI built once for the tests that start it (tests/setup/cli-bundle.ts).
    globalSetup: ['tests/setup/cli-bundle.ts'],
    // One test file per core (Vitest's default leaves one core to itself, i.e. runs the files one
    // at a time on 2 cores, though its main process is idle while they run). Files share a worker's
    // module cache (isolate: false): a fresh module graph per file cost ~1.2 s of CPU each (40 core
    // files: 87 → 38 s CPU), and no test file or src module keeps state at module level or mocks one.
    maxWorkers: availableParallelism(),
    isolate: false,
  },
});
