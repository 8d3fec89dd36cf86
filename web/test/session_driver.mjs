// Drives `ilosa teach` and a headless Debian chromium (puppeteer-core) for the end-to-end test
// and the key round-trip benchmark.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Starts `ilosa teach` (or `ilosa view`: command 'view') on a free port; resolves with
// { url, child, exited } once it prints its URL.
export function startServer(ilosa, args, command = 'teach') {
  const child = spawn(ilosa, [command, '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('no URL from ilosa teach: ' + output)), 30000);
    const onData = (d) => {
      output += d;
      const m = output.match(/open (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolve({ url: m[1], child, exited, output: () => output }); }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', (d) => { output += d; });
    exited.then((e) => reject(new Error('ilosa teach exited early ' + JSON.stringify(e) + ': ' + output)));
  });
}

export async function launchBrowser() {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'ilosa-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    userDataDir,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           `--user-data-dir=${userDataDir}`, '--use-gl=swiftshader', '--enable-unsafe-swiftshader',
           '--window-size=1280,800'],
    defaultViewport: { width: 1280, height: 800 },
  });
  const close = async () => { await browser.close().catch(() => {}); fs.rmSync(userDataDir, { recursive: true, force: true }); };
  return { browser, close };
}

// `url` with one more query parameter (`draw=full`: the page at full resolution on a software
// renderer too, for the screenshots of the README).
export const withQuery = (url, parameter) => url + (url.includes('?') ? '&' : '?') + parameter;

// Opens the page and waits for `minFrames` drawn states (a playback draws one until it moves).
export async function openPage(browser, url, minFrames = 6) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction((n) => window.__ilosa && window.__ilosa.frames >= n, { timeout: 30000 }, minFrames);
  return { page, errors };
}

export const state = (page) => page.evaluate(() => window.__ilosa.state);

export async function waitFor(page, predicate, what, timeoutMs = 60000) {
  const start = Date.now();
  for (;;) {
    const s = await state(page);
    if (predicate(s)) return s;
    if (Date.now() - start > timeoutMs) throw new Error('timed out waiting for ' + what + '; state: ' + JSON.stringify(s));
    await sleep(50);
  }
}

export async function pressKey(page, key, holdMs = 0) {
  await page.keyboard.down(key);
  if (holdMs) await sleep(holdMs);
  await page.keyboard.up(key);
}

// The screen position of a world point in the page.
export const project = (page, p) => page.evaluate((q) => window.__ilosa.project(q), p);
export const pixel = (page, xy) => page.evaluate(([x, y]) => window.__ilosa.pixel(x, y), xy);

// A kinesthetic demonstration: grab the handle at the TCP and drag it along `screenPath`
// (offsets in pixels from the grab point), `stepMs` per step.
export async function dragHandle(page, screenPath, stepMs = 40) {
  const s = await state(page);
  const [x0, y0] = await project(page, s.tcp);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (const [dx, dy] of screenPath) {
    await page.mouse.move(x0 + dx, y0 + dy, { steps: 2 });
    await sleep(stepMs);
  }
  await page.mouse.up();
}
