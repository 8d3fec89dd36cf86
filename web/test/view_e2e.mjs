// End-to-end: `ilosa view` plays a recorded run in headless chromium: the page is in view mode
// (slider, no session buttons), the robot is drawn where row 0's joints put it, moving the
// slider moves the robot (the drawn arm follows to the new row's pose), play advances the rows,
// the saved model's field is drawn, and a folder that is not a run exits with code 2 naming
// the file.
//
//   node web/test/view_e2e.mjs ILOSA_EXE RUN_DIR [SCREENSHOT.png]
import { spawnSync } from 'node:child_process';
import { launchBrowser, openPage, pixel, project, sleep, startServer, state, waitFor, withQuery } from './session_driver.mjs';

const [ilosa, runDir, screenshotPath] = process.argv.slice(2);
if (!ilosa || !runDir) { console.error('usage: view_e2e.mjs ILOSA_EXE RUN_DIR [SCREENSHOT.png]'); process.exit(2); }
const check = (ok, what) => { if (!ok) throw new Error('check failed: ' + what); console.log('ok   ' + what); };
const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const colourDistance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const background = [0x1e, 0x22, 0x29];

const bad = spawnSync(ilosa, ['view', '--run', process.cwd()], { encoding: 'utf8' });
if (bad.status !== 2 || !bad.stderr.includes('metrics.json')) {
  console.error('FAILED: a folder without a run: exit ' + bad.status + ', ' + bad.stderr);
  process.exit(1);
}
console.log('ok   a folder that is not a run exits 2 naming metrics.json');

const server = await startServer(ilosa, ['--run', runDir], 'view');
const { browser, close } = await launchBrowser();
let failed = null;
try {
  const { page, errors } = await openPage(browser, withQuery(server.url, 'draw=full'), 1);
  const view = await page.evaluate(() => window.__ilosa.view);
  check(view && view.rows > 100, `view mode with the run's ${view && view.rows} rows`);
  check(await page.$eval('#buttons', (e) => e.hidden) && !(await page.$eval('#playback', (e) => e.hidden)),
        'the session buttons are hidden, the slider is shown');
  let s = await state(page);
  check(s.row === 0 && s.links.length === 8, 'row 0 drawn');
  await sleep(300);
  const elbow0 = await project(page, s.links[3]);
  check(colourDistance(await pixel(page, elbow0), background) > 80, 'robot drawn at row 0\'s elbow');

  // The slider (as a person drags it: its value, then an input event) moves the robot.
  const target = view.rows - 1;
  await page.$eval('#slider', (e, v) => { e.value = String(v); e.dispatchEvent(new Event('input')); }, target);
  const s0 = s;
  s = await waitFor(page, (x) => x.row === target, 'the last row', 20000);
  check(distance(s.tcp, s0.tcp) > 0.05, `the slider moved the TCP ${distance(s.tcp, s0.tcp).toFixed(3)} m`);
  await sleep(400);
  const hand0 = await project(page, s0.links[7]), hand = await project(page, s.links[7]);
  check(Math.hypot(hand[0] - hand0[0], hand[1] - hand0[1]) > 20, 'the hand moved on the screen');
  check(colourDistance(await pixel(page, hand), background) > 60, `robot drawn at the new row's hand (${hand.map(Math.round)})`);
  if (screenshotPath) await page.screenshot({ path: screenshotPath });

  // Play from the start: rows advance by themselves.
  await page.$eval('#slider', (e) => { e.value = '0'; e.dispatchEvent(new Event('input')); });
  await waitFor(page, (x) => x.row === 0, 'row 0 again', 20000);
  await page.$eval('#play-speed', (e) => { e.value = '4'; });
  await page.click('#play');
  s = await waitFor(page, (x) => x.row > 20, 'playing', 20000);
  check(s.row > 20, `play advanced to row ${s.row}`);
  await page.click('#play');
  const field = await page.evaluate(async () => (await fetch('/api/field?row=0')).json());
  check(field && field.samples > 0 && field.variance.length === field.samples * field.samples, 'the saved model\'s field slice');
  check(errors.length === 0, 'no errors in the page: ' + errors.join('; '));
} catch (e) {
  failed = e;
} finally {
  await close();
  server.child.kill('SIGINT');
  const exit = await server.exited;
  if (!failed && exit.code !== 0) failed = new Error('ilosa view did not stop cleanly: ' + JSON.stringify(exit) + server.output());
}
if (failed) { console.error('FAILED: ' + (failed.stack || failed)); process.exit(1); }
console.log('ok   Ctrl-C stopped the viewer cleanly');
