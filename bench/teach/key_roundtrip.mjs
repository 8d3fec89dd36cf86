// Key-press round trip of `ilosa teach` through the page: from the keydown in headless chromium
// to the streamed state that shows the key's deflection applied in the session (the page's
// fetch → server → session before a tick → tick → stream → page). The bar: ≤ 30 ms.
//
//   node bench/teach/key_roundtrip.mjs ILOSA_EXE [PRESSES]     (prints one JSON object)
import { launchBrowser, openPage, pressKey, sleep, startServer, waitFor } from '../../web/test/session_driver.mjs';

const [ilosa, pressesArg] = process.argv.slice(2);
const presses = Number(pressesArg || 40);
const server = await startServer(ilosa, ['--task', 'unplug']);
const api = (route, body) => fetch(server.url.replace(/\/$/, '') + route,
  { method: 'POST', body: JSON.stringify(body), headers: { 'X-Ilosa-Client': 'bench' } }).then((r) => r.json());
// A short scripted demonstration and training, so that the page can run and be corrected.
await api('/api/command', { command: 'demonstrate' });
await api('/api/input', { hand_force: [0, 0, 40] });
await sleep(500);
await api('/api/input', { hand_force: [0, 0, 0] });
await sleep(500);
await api('/api/command', { command: 'stop' });
await api('/api/command', { command: 'train' });
await api('/api/command', { command: 'run' });
await sleep(10500);  // the page's client takes over control once the script has been silent
const { browser, close } = await launchBrowser();
let result;
try {
  const { page } = await openPage(browser, server.url);
  await waitFor(page, (s) => s.phase === 'run', 'run');
  for (let i = 0; i < presses; ++i) {
    await pressKey(page, i % 2 ? 'a' : 'd', 80);
    await sleep(220);
  }
  const ms = (await page.evaluate(() => window.__ilosa.keyLatenciesMs)).sort((a, b) => a - b);
  const q = (p) => ms[Math.min(ms.length - 1, Math.floor(p * ms.length))];
  result = { presses, measured: ms.length, median_ms: q(0.5), p90_ms: q(0.9), max_ms: ms[ms.length - 1],
             min_ms: ms[0], within_30ms: ms.filter((x) => x <= 30).length };
} finally {
  await close();
  server.child.kill('SIGINT');
  await server.exited;
}
console.log(JSON.stringify(result));
