// Debian's Chromium, headless, driven by playwright-core; and `scx view` as a child process.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

// Starts `scx view RUN...` on a free port; resolves to { url, stop }.
export function startView(scx, runs) {
  return new Promise((resolve, reject) => {
    const child = spawn(scx, ['view', ...runs, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    child.on('exit', (code) => reject(new Error(`scx view exited (${code}) before serving: ${out}`)));
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) resolve({ url: m[0], stop: () => { child.removeAllListeners('exit'); child.kill('SIGTERM'); } });
    });
  });
}

// A fresh headless Chromium with a new empty profile (no network beyond loopback, software WebGL);
// resolves to { context, close }.
export async function launchChromium() {
  const profile = mkdtempSync(join(tmpdir(), 'scx-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.SCX_CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1400, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  return { context, close: async () => { await context.close(); rmSync(profile, { recursive: true, force: true }); } };
}

// Opens the viewer at `url`, collecting console errors and page errors; waits until it has loaded its runs.
export async function openViewer(context, url) {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.scxViewer?.ready || document.querySelector('pre'), null, { timeout: 60000 });
  return { page, errors };
}

// Sets an input (range or select) as a user would and lets the page update.
export async function setControl(page, selector, value) {
  await page.$eval(selector, (el, v) => {
    el.value = v;
    el.dispatchEvent(new Event('input'));
  }, String(value));
}

// The standard deviation of the luminance of a PNG, computed in the page (0 for a blank image).
export async function pngLuminanceStd(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = Object.assign(document.createElement('canvas'), { width: img.width, height: img.height });
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let sum = 0, sq = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) {
      const y = 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2];
      sum += y;
      sq += y * y;
    }
    return Math.sqrt(Math.max(0, sq / n - (sum / n) ** 2));
  }, png.toString('base64'));
}
