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
  const probe = await page.evaluate(() => ({ key: window.__ilosa.keyLatenciesMs,
    render: window.__ilosa.renderMs, frame: window.__ilosa.frameMs }));
  const sorted = (list) => [...list].sort((a, b) => a - b);
  const quantile = (list, p) => list[Math.min(list.length - 1, Math.floor(p * list.length))];
  const ms = sorted(probe.key), render = sorted(probe.render), frame = sorted(probe.frame);
  const q = (p) => quantile(ms, p);
  // What holds the page's thread, which the keydown and the stream event wait behind.
  result = { presses, measured: ms.length, median_ms: q(0.5), p90_ms: q(0.9), max_ms: ms[ms.length - 1],
             min_ms: ms[0], within_30ms: ms.filter((x) => x <= 30).length,
             render_median_ms: quantile(render, 0.5), render_p90_ms: quantile(render, 0.9),
             stream_frame_median_ms: quantile(frame, 0.5), stream_frame_p90_ms: quantile(frame, 0.9) };
} finally {
  await close();
  server.child.kill('SIGINT');
  await server.exited;
}
console.log(JSON.stringify(result));
