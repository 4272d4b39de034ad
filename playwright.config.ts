import { defineConfig } from '@playwright/test';

// Browser downloads do not work on our machines: use the system Chromium (Debian's package)
// or whatever CHROMIUM_PATH names.
const executablePath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 120_000,
  fullyParallel: false,
  workers: 1,
  reporter: [['list']],
  use: {
    baseURL: 'http://127.0.0.1:4173',
    launchOptions: {
      executablePath,
      args: [
        '--headless',
        '--no-sandbox',
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
        // 2D canvases (the substrate and CPPN views, plots, HUD trail, image strip) drawn by Skia on
        // the CPU, as on a machine without a GPU, instead of through SwiftShader's emulated GPU: the
        // same pictures, faster here (tests/e2e/views.spec.ts 207 -> 48 s; docs/testing.md, Suite time).
        // WebGL (the 3D view) still goes through SwiftShader.
        '--disable-accelerated-2d-canvas',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
      ],
    },
  },
  webServer: {
    command: 'npx vite preview --host 127.0.0.1 --port 4173 --strictPort',
    url: 'http://127.0.0.1:4173',
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
