// Steers a live run from the dashboard in headless Chromium, then replays it:
// the tables fill, a robot moves on the map, a mission added from the page
// completes, a cancelled one shows as cancelled, bad input gets a message and
// adds nothing, the clock pauses and resumes, a token is required where one is
// set, no console errors; the replay's slider moves the robots back in time.
//   node check_dashboard.mjs CHROMIUM HEMURO OUT_DIR SCREENSHOT_DIR
import { launchChromium } from './chromium.mjs';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

const [executablePath, hemuro, outDir, shots] = process.argv.slice(2);
const failures = [];
const expect = (ok, what) => { if (!ok) failures.push(what); };
const equal = (actual, expected, what) => expect(actual === expected, `${what}: got ${actual}, expected ${expected}`);
const children = [];

// Starts hemuro and resolves with the dashboard's address once it prints it.
function startHemuro(args) {
  return new Promise((resolve, reject) => {
    const child = spawn(hemuro, args, { stdio: ['ignore', 'pipe', 'inherit'] });
    children.push(child);
    let out = '';
    const timer = setTimeout(() => reject(new Error(`hemuro ${args[0]} printed no address in 60 s:\n${out}`)), 60000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/Dashboard: (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolve({ child, url: m[1], output: () => out }); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`hemuro ${args[0]} exited (${code}):\n${out}`)); });
  });
}

function stop(child) {
  return new Promise((resolve) => {
    if (child.exitCode !== null) return resolve(child.exitCode);
    child.removeAllListeners('exit');
    child.on('exit', (code) => resolve(code));
    child.kill('SIGTERM');
  });
}

function watch(page, name, allowed = []) {
  const problems = [];
  page.on('console', (m) => {
    if (m.type() !== 'error' && m.type() !== 'warning') return;
    if (allowed.some((a) => m.text().includes(a))) return;
    problems.push(`${name}: console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`${name}: page error: ${e.message}`));
  page.on('request', (r) => { if (!r.url().startsWith('http://127.0.0.1')) problems.push(`${name}: request off the machine: ${r.url()}`); });
  return problems;
}

const within = { timeout: 60000 };
const missionRow = (page, id) => page.locator(`#missions tr[data-mission="${id}"]`);

async function checkLive(browser) {
  const run = await startHemuro(['run', 'scenarios/empty.yaml', '--quiet', '--out', outDir, '--web', '127.0.0.1:0',
                                 '--pace', '10', '--paused']);
  const page = await browser.newPage();
  // The page's own deliberate bad input answers 400, which Chromium reports as a failed resource.
  const problems = watch(page, 'live', ['the server responded with a status of 400']);
  await page.goto(run.url, { waitUntil: 'load' });

  // The tables fill (the clock held at 0: the scenario's missions are booked, the robots placed).
  await page.locator('#agents tbody tr').nth(1).waitFor(within);
  await page.waitForFunction(() => document.querySelectorAll('#missions tbody tr').length >= 4, null, within);
  await page.waitForFunction(() => document.querySelectorAll('#map g.robot-mark').length === 2, null, within);
  equal(await page.locator('#run-state').textContent(), 'paused', 'the run starts paused');
  equal(await page.locator('#map rect.spot').count(), 6, 'the stations\' spots (three each)');
  const declared = await page.locator('#missions tbody tr').count();
  equal(declared, 4, 'the scenario\'s missions');
  await page.screenshot({ path: path.join(shots, 'live_paused.png'), fullPage: true });

  // The robots' own tasks are not offered (charging, the emergency landing).
  const offered = await page.locator('#task option').evaluateAll((os) => os.map((o) => o.value));
  expect(offered.includes('inspectPlace') && !offered.includes('lowBattery'), `the tasks offered: ${offered.join(', ')}`);

  // Bad input: a clear message, nothing added.
  await page.selectOption('#task', 'inspectPlace');
  await page.fill('#deadline', '-5');
  await page.click('#add');
  await page.waitForFunction(() => document.querySelector('#form-message').className === 'error', null, within);
  expect((await page.locator('#form-message').textContent()).includes("'deadline'"), 'the message names the deadline');
  equal(await page.locator('#missions tbody tr').count(), declared, 'a refused mission adds no row');

  // Add two missions from the page; cancel the second.
  await page.fill('#deadline', '300');
  await page.selectOption('#goals select.goal', 'BigRoom02');
  await page.click('#add');
  await page.waitForFunction(() => /W1 booked/.test(document.querySelector('#form-message').textContent), null, within);
  await page.selectOption('#goals select.goal', 'Stairs02');
  await page.click('#add');
  await page.waitForFunction(() => /W2 booked/.test(document.querySelector('#form-message').textContent), null, within);
  await missionRow(page, 'W2').waitFor(within);
  await missionRow(page, 'W2').locator('button.cancel').click();
  await page.waitForFunction(() => document.querySelector('#missions tr[data-mission="W2"] td.status')?.textContent === 'cancelled',
                             null, within);

  // Resume: a robot moves on the map, the added mission completes.
  const before = await page.locator('#map g.robot-mark').evaluateAll((gs) => gs.map((g) => g.getAttribute('transform')));
  await page.click('#pause');
  await page.waitForFunction(() => document.querySelector('#run-state').textContent === 'running', null, within);
  await page.waitForFunction((b) => [...document.querySelectorAll('#map g.robot-mark')]
    .some((g, i) => g.getAttribute('transform') !== b[i]), before, within);
  // A moving robot's planned path (the run's robot_path events) is on the map.
  await page.waitForFunction(() => document.querySelectorAll('#map polyline.planned').length >= 1, null, within);
  await page.screenshot({ path: path.join(shots, 'live_running.png'), fullPage: true });
  await page.waitForFunction(() => document.querySelector('#missions tr[data-mission="W1"] td.status')?.textContent === 'completed',
                             null, within);
  await page.waitForFunction(() => document.querySelector('#run-state').textContent === 'ended', null, within);
  expect((await page.locator('#log li').count()) > 20, 'the log fills');
  expect((await page.locator('#timeline rect.execution').count()) >= 5, 'the timeline shows the executions');
  await page.selectOption('#log-kind', 'mission_cancelled');
  await page.waitForFunction(() => document.querySelectorAll('#log li').length === 1, null, within);
  equal(await page.locator('#log li').first().getAttribute('data-kind'), 'mission_cancelled', 'the log filters by kind');
  equal(await page.locator('#missions tbody tr.completed').count(), declared + 1, 'every mission but the cancelled one completed');
  await page.screenshot({ path: path.join(shots, 'live_ended.png'), fullPage: true });
  failures.push(...problems);
  await page.close();
  const code = await stop(run.child);
  expect(code === 0, `hemuro run ended with ${code}:\n${run.output()}`);
  const missions = fs.readFileSync(path.join(outDir, 'missions.csv'), 'utf8');
  expect(/^W1,inspectPlace,CStation1,.*Complete/m.test(missions), 'missions.csv has W1 complete');
  expect(/^W2,inspectPlace,CStation1,.*Cancelled/m.test(missions), 'missions.csv has W2 cancelled');
}

async function checkReplay(browser) {
  const serve = await startHemuro(['serve', outDir, '--web', '127.0.0.1:0', '--web-token', 'replay-token-1234']);
  // Without its token, nothing is served.
  const bare = serve.url.replace(/\?token=.*/, '');
  for (const p of ['', 'app.js', 'api/scene', 'api/events']) equal((await fetch(bare + p)).status, 401, `GET /${p} without the token`);
  equal((await fetch(`${bare}api/clock`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: '{"paused":true}' })).status,
        401, 'POST without the token');

  const page = await browser.newPage();
  const problems = watch(page, 'replay');
  await page.goto(serve.url, { waitUntil: 'load' });
  await page.locator('#replay').waitFor({ state: 'visible', ...within });
  equal(await page.locator('#mode').textContent(), 'replay', 'the mode');
  expect(await page.locator('#add-mission').isHidden(), 'a replay offers no steering');
  await page.waitForFunction(() => document.querySelectorAll('#missions tbody tr.completed').length === 5, null, within);
  const end = await page.locator('#map g.robot-mark').evaluateAll((gs) => gs.map((g) => g.getAttribute('transform')));
  await page.locator('#slider').evaluate((s) => { s.value = '5'; s.dispatchEvent(new Event('input')); });
  await page.waitForFunction(() => document.querySelector('#slider-time').textContent === '5.0 s', null, within);
  // The page draws on the next animation frame: wait for it (or the bound) before judging.
  const moved = await page.waitForFunction(
    (endJson) => JSON.stringify([...document.querySelectorAll('#map g.robot-mark')].map((g) => g.getAttribute('transform'))) !== endJson,
    JSON.stringify(end), within).then(() => true, () => false);
  expect(moved, 'the slider moves the robots back in time');
  const fewer = await page.waitForFunction(() => document.querySelectorAll('#missions tbody tr.completed').length < 5, null, within)
    .then(() => true, () => false);
  expect(fewer, 'at 5 s, not every mission has completed');
  await page.screenshot({ path: path.join(shots, 'replay.png'), fullPage: true });
  failures.push(...problems);
  await page.close();
  await stop(serve.child);
}

// A history written by hand, with the events other parts of hemuro record: a mission nobody bids for
// (mission_unallocated, every robot's refusal) shows why it waits; a mission offered again after an
// award no longer shows the robot that refused it as its executor.
async function checkHandMade(browser) {
  const dir = `${outDir}-handmade`;
  fs.mkdirSync(dir, { recursive: true });
  fs.copyFileSync(path.join(outDir, 'scene.json'), path.join(dir, 'scene.json'));
  const refusals = JSON.stringify([{ robot: 'Robo0', kind: 'unreachable', reason: 'no path to BigRoom01' },
                                   { robot: 'Robo1', kind: 'busy', reason: '' }]);
  const events = [
    { kind: 'run_started', name: 'empty', t: 0 },
    { kind: 'mission_submitted', mission: 'H1', owner: 'CStation1', name: 'inspectPlace', value: 50, t: 0 },
    { kind: 'mission_offered', mission: 'H1', owner: 'CStation1', auction: 1, value: 2, t: 0 },
    { kind: 'mission_unallocated', mission: 'H1', owner: 'CStation1', auction: 3, value: 3, detail: refusals, t: 15 },
    { kind: 'mission_submitted', mission: 'H2', owner: 'CStation1', name: 'inspectPlace', value: 50, t: 0 },
    { kind: 'mission_awarded', mission: 'H2', owner: 'CStation1', auction: 1, robot: 'Robo0', value: 1, t: 5 },
    { kind: 'mission_offered', mission: 'H2', owner: 'CStation1', auction: 2, value: 2, t: 10 },
    { kind: 'run_ended', reason: 'max_time', t: 20 },
  ];
  fs.writeFileSync(path.join(dir, 'history.jsonl'), events.map((e) => JSON.stringify(e)).join('\n') + '\n');
  const serve = await startHemuro(['serve', dir, '--web', '127.0.0.1:0']);
  const page = await browser.newPage();
  const problems = watch(page, 'hand-made');
  await page.goto(serve.url, { waitUntil: 'load' });
  await page.locator('#replay').waitFor({ state: 'visible', ...within });
  await missionRow(page, 'H1').waitFor(within);
  equal(await missionRow(page, 'H1').locator('td.waiting').textContent(),
        'Robo0: unreachable (no path to BigRoom01); Robo1: busy (3 rounds without a bid)', 'why H1 waits');
  equal(await missionRow(page, 'H2').locator('td.executor').textContent(), '', 'H2 offered again: no executor');
  equal(await missionRow(page, 'H2').locator('td.waiting').textContent(), '', 'H2 was not left without bids');
  await page.screenshot({ path: path.join(shots, 'hand_made.png'), fullPage: true });
  failures.push(...problems);
  await page.close();
  await stop(serve.child);
}

const { browser, close } = await launchChromium(executablePath, { width: 1400, height: 1000 });
try {
  await checkLive(browser);
  await checkReplay(browser);
  await checkHandMade(browser);
} catch (err) {
  failures.push(`${err.stack || err}`);
} finally {
  await close();
  for (const c of children) if (c.exitCode === null) c.kill('SIGTERM');
}
if (failures.length) {
  for (const f of failures) console.log(`FAIL ${f}`);
  console.log(`${failures.length} check(s) failed; screenshots in ${shots}`);
  process.exit(1);
}
console.log(`dashboard checked; screenshots in ${shots}`);
