/**
 * Vitest global setup: src/cli/main.ts built once with esbuild into one ES module, which the tests
 * that start the CLI run with plain `node` (tests/fixtures/cli/cli-command.ts). Under tsx every
 * start spends ~2.5 s loading tsx and the modules a command imports through its loader (a refused
 * `train` took 3.7 s through tsx, 1.1 s from the bundle, at load 2.3); the tests start it ~50 times.
 * The bundle is the same source: each module's import.meta.url is set to its own file's URL, so
 * the paths it makes from it (the Node worker entry, public/genomes) are the ones tsx would give,
 * and the worker threads it starts still load workers/node-worker.ts through tsx.
 * One test (tests/cli/train-cli.test.ts) still runs the shipped `tsx src/cli/main.ts`.
 */
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build, type Plugin } from 'esbuild';
import { CLI_BUNDLE_ENV } from '../fixtures/cli/cli-command';

const ROOT = new URL('../..', import.meta.url).pathname;

/** Replaces import.meta.url in the project's own modules by that module's file URL. */
const ownFileUrls: Plugin = {
  name: 'own-file-urls',
  setup(b) {
    b.onLoad({ filter: /\/(src|workers)\/.*\.ts$/ }, (args) => ({
      contents: readFileSync(args.path, 'utf8').replaceAll(
        'import.meta.url',
        JSON.stringify(pathToFileURL(args.path).href),
      ),
      loader: 'ts',
    }));
  },
};

export default async function setup(): Promise<() => void> {
  // Inside the project: the bundle's require() of anything it could not inline resolves from node_modules.
  const cache = join(ROOT, 'node_modules/.cache');
  mkdirSync(cache, { recursive: true });
  const dir = mkdtempSync(join(cache, 'spider-cli-'));
  const outfile = join(dir, 'main.mjs');
  await build({
    entryPoints: [join(ROOT, 'src/cli/main.ts')],
    outfile,
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    // The packages too (BullMQ alone takes 0.45 s to load from node_modules); the CommonJS ones
    // among them call require, which an ES module lacks.
    banner: {
      js: "import { createRequire as __createRequire } from 'node:module'; const require = __createRequire(import.meta.url);",
    },
    plugins: [ownFileUrls],
    logLevel: 'warning',
  });
  process.env[CLI_BUNDLE_ENV] = outfile;
  return () => rmSync(dir, { recursive: true, force: true });
}
