// End-to-end: `ilosa teach` driven through its page in headless chromium, as a person would
// teach: the robot is drawn where its pose says, a kinesthetic demonstration by dragging the
// handle with the mouse, train, run, corrections with held keys, the goal label, save; then a
// second tab is refused control, Ctrl-C stops the server cleanly, and `ilosa teach --replay`
// of the recording gives the saved model byte for byte.
//
//   node web/test/teach_e2e.mjs ILOSA_EXE OUT_DIR [SCREENSHOT.png]
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { dragHandle, launchBrowser, openPage, pixel, pressKey, project, sleep, startServer, state, waitFor, withQuery } from './session_driver.mjs';

const [ilosa, outDir, screenshotPath] = process.argv.slice(2);
if (!ilosa || !outDir) { console.error('usage: teach_e2e.mjs ILOSA_EXE OUT_DIR [SCREENSHOT.png]'); process.exit(2); }
fs.rmSync(outDir, { recursive: true, force: true });
fs.mkdirSync(outDir, { recursive: true });
const record = path.join(outDir, 'recording');
const modelPath = path.join(outDir, 'taught-model.json');
const check = (ok, what) => { if (!ok) throw new Error('check failed: ' + what); console.log('ok   ' + what); };
const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const colourDistance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

const server = await startServer(ilosa, ['--task', 'unplug', '--record', record]);
const { browser, close } = await launchBrowser();
let failed = null;
try {
  const { page, errors } = await openPage(browser, withQuery(server.url, 'draw=full'));
  let s = await state(page);
  check(s.phase === 'idle' && s.links.length === 8, 'page connected, state streamed (phase idle, 8 link poses)');

  // The robot is drawn where its pose says: the elbow (link 4's origin) and the middle of the
  // forearm are the arm's colours, a corner of the view is the background.
  await sleep(300);
  const background = [0x1e, 0x22, 0x29];
  const elbow = await pixel(page, await project(page, s.links[3]));
  const mid = s.links[4].slice(0, 3).map((v, i) => (v + s.links[5][i]) / 2);
  const forearm = await pixel(page, await project(page, mid));
  const corner = await pixel(page, [8, 790]);
  check(colourDistance(corner, background) < 20, `background where nothing is drawn (${corner})`);
  check(colourDistance(elbow, background) > 80, `robot drawn at the elbow's projected pose (${elbow})`);
  check(colourDistance(forearm, background) > 80, `robot drawn at the forearm's projected pose (${forearm})`);
  if (screenshotPath) await page.screenshot({ path: screenshotPath.replace(/\.png$/, '-idle.png') });

  // Kinesthetic demonstration: K, then drag the handle up (pulls the plug) and sideways.
  await pressKey(page, 'k');
  s = await waitFor(page, (x) => x.phase === 'demonstrate' && x.mode === 'kinesthetic', 'demonstrate');
  const start = s.tcp;
  const pathPx = [];
  // Up far enough that the spring pulls harder than the socket's 30 N detent holds, then aside.
  for (let i = 1; i <= 25; ++i) pathPx.push([0, -4 * i]);
  for (let i = 1; i <= 20; ++i) pathPx.push([-3 * i, -100]);
  for (let i = 0; i < 15; ++i) pathPx.push([-60, -100]);
  await dragHandle(page, pathPx, 50);
  await sleep(400);
  s = await state(page);
  check(s.demonstration_samples >= 20, `demonstration recorded at 10 Hz (${s.demonstration_samples} samples)`);
  if (distance(s.tcp, start) <= 0.05) console.log('page errors: ' + JSON.stringify(await page.evaluate(() => window.__ilosa.errors)) + errors.join('; '));
  check(distance(s.tcp, start) > 0.05, `the drag moved the TCP ${distance(s.tcp, start).toFixed(3)} m`);
  check(Math.max(...s.hand_force.map(Math.abs)) === 0, 'releasing the mouse lets go of the arm (zero hand force)');
  await pressKey(page, 'x');
  s = await waitFor(page, (x) => x.phase === 'idle' && x.demonstrations === 1, 'demonstration kept');

  // Train, then run, and correct with a held key.
  await pressKey(page, 't');
  s = await waitFor(page, (x) => x.phase === 'trained' && x.has_learner, 'trained', 120000);
  check(s.n_data >= 20, `trained on ${s.n_data} points`);
  await pressKey(page, 'r');
  s = await waitFor(page, (x) => x.phase === 'run', 'run');
  await sleep(800);
  const before = (await state(page)).model_version;
  await pressKey(page, 'a', 400);   // +y, held: the deflection ramps up
  await sleep(100);
  await pressKey(page, 'e', 250);   // +z
  await sleep(300);
  s = await state(page);
  check(s.model_version > before, `key corrections changed the model (version ${before} -> ${s.model_version})`);
  check(s.teleop.every((u) => u === 0), 'released keys send zero deflection');
  const latencies = await page.evaluate(() => window.__ilosa.keyLatenciesMs);
  check(latencies.length >= 1, `key press reached the robot and came back in ${latencies.map((l) => l.toFixed(1)).join(', ')} ms`);
  await pressKey(page, 'g');
  s = await waitFor(page, (x) => x.last_input === 'goal', 'goal labelled');
  await sleep(1500);   // let the field slice refresh
  check(await page.evaluate(() => window.__ilosa.fieldUpdates) > 0, 'field slice drawn');
  if (screenshotPath) await page.screenshot({ path: screenshotPath });

  // Stop and save through the page.
  await pressKey(page, 'x');
  s = await waitFor(page, (x) => x.phase === 'trained', 'stopped');
  await page.$eval('#save-path', (e, p) => { e.value = p; }, modelPath);
  await pressKey(page, 'p');
  s = await waitFor(page, (x) => (x.notice || '').startsWith('model saved'), 'saved');
  check(fs.existsSync(modelPath), 'model file written');
  const model = JSON.parse(fs.readFileSync(modelPath, 'utf8'));
  check(model.format === 'ilosa-learner-model' && model.database.positions.length === s.n_data, `model file valid (${s.n_data} points)`);

  // A second tab watches: it is refused control, with a message.
  const second = await openPage(browser, server.url);
  await pressKey(second.page, 'r');
  await second.page.waitForFunction(() => window.__ilosa.errors.some((e) => e.includes('read-only')), { timeout: 10000 });
  check((await state(page)).phase === 'trained', 'the second tab could not start a run');
  const readOnly = await second.page.$eval('#readonly', (e) => !e.hidden && e.textContent);
  check(readOnly && readOnly.includes('read-only'), 'the second tab shows that it watches read-only');
  // Without ?draw=, headless chromium's software WebGL is detected and drawn light.
  const drawing = await second.page.evaluate(() => window.__ilosa.drawing);
  check(/swiftshader/i.test(drawing.renderer) === drawing.light && drawing.light,
        `software renderer (${drawing.renderer}) drawn light; the first tab drew full (?draw=full)`);
  check(errors.length === 0, 'no errors in the page: ' + errors.join('; '));
} catch (e) {
  failed = e;
} finally {
  await close();
  server.child.kill('SIGINT');
  const exit = await server.exited;
  if (!failed && exit.code !== 0) failed = new Error('ilosa teach did not stop cleanly on Ctrl-C: ' + JSON.stringify(exit) + server.output());
}
if (failed) { console.error('FAILED: ' + (failed.stack || failed)); process.exit(1); }
console.log('ok   Ctrl-C stopped the server cleanly');

// The recording replays, headless, to the saved model, byte for byte.
const replayed = path.join(outDir, 'replayed-model.json');
const r = spawnSync(ilosa, ['teach', '--replay', record, '--out', replayed], { encoding: 'utf8' });
if (r.status !== 0) { console.error('FAILED: replay: ' + r.stdout + r.stderr); process.exit(1); }
process.stdout.write(r.stdout);
const same = fs.readFileSync(replayed, 'utf8') === fs.readFileSync(modelPath, 'utf8') &&
             fs.readFileSync(path.join(record, 'model.json'), 'utf8') === fs.readFileSync(modelPath, 'utf8');
if (!same) { console.error('FAILED: the replayed model differs from the one saved in the page'); process.exit(1); }
console.log('ok   --replay of the recording gives the saved model byte for byte');
