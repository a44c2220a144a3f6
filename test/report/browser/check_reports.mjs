// Opens a run's and a batch's report.html in headless Chromium and checks that
// they load offline without console errors and that their charts hold the
// runs' data; and that the reports of a time-limited run and of a run steered
// through its dashboard (which this script steers) say what happened instead of
// comparing with the published result. Keeps a full-page screenshot of each.
//   node check_reports.mjs CHROMIUM RUN_DIR BATCH_DIR SCREENSHOT_DIR HEMURO WORK_DIR
import { launchChromium } from './chromium.mjs';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [executablePath, runDir, batchDir, shots, hemuro, work] = process.argv.slice(2);
const failures = [];
const expect = (ok, what) => { if (!ok) failures.push(what); };
const equal = (actual, expected, what) => expect(actual === expected, `${what}: got ${actual}, expected ${expected}`);

function csvRows(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  return lines.slice(1).map((line) => {
    const fields = line.split(',');  // hemuro's CSV fields here hold no commas
    return Object.fromEntries(header.map((h, i) => [h, fields[i] ?? '']));
  });
}

async function open(browser, file, name) {
  const page = await browser.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:')) return route.continue();
    problems.push(`network request: ${url}`);
    return route.abort();
  });
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
  await page.screenshot({ path: path.join(shots, `${name}.png`), fullPage: true });
  for (const p of problems) failures.push(`${name}: ${p}`);
  return page;
}

function readHistory(dir) {
  const file = path.join(dir, 'history.jsonl');
  return fs.existsSync(file) ? fs.readFileSync(file, 'utf8').trim().split('\n').map((l) => JSON.parse(l)) : null;
}

// The charts' end as the report defines it: the last thing a robot or a mission did.
function lastEvent(history) {
  const ends = new Set(['mission_completed', 'mission_failed', 'mission_cancelled']);
  return Math.max(...history.filter((e) => (e.robot && e.kind !== 'mission_offered' && e.kind !== 'robot_final') || ends.has(e.kind)).map((e) => e.t || 0));
}

// Every run report: the charts hold the run's data. Returns the open page.
async function checkRun(browser, runDir, name) {
  const page = await open(browser, path.join(runDir, 'report.html'), name);
  const summary = JSON.parse(fs.readFileSync(path.join(runDir, 'summary.json'), 'utf8'));
  const missions = csvRows(path.join(runDir, 'missions.csv'));
  const robots = Object.keys(summary.robots);
  const history = readHistory(runDir);
  const count = (selector) => page.locator(selector).count();

  const executed = history ? history.filter((e) => e.kind === 'execution_began').length
                           : missions.filter((m) => m.executor && m.started_s).length;
  equal(await count('svg.timeline g.execution'), executed, 'timeline bars (missions executed)');
  equal(await count('svg.timeline g.execution.completed'), summary.missions_completed, 'completed bars');
  equal(await count('table.missions tr.mission'), missions.length, 'missions table rows');
  for (const robot of robots) {
    const bar = page.locator(`g.panel[data-panel="completions"] rect.bar[data-category="${robot}"]`);
    equal(await bar.getAttribute('data-value'), String(summary.robots[robot].missions_completed), `completions of ${robot}`);
  }
  const reasons = Object.entries(summary.reallocations).filter(([k]) => k !== 'total');
  for (const [reason, n] of reasons) {
    const bar = page.locator(`g.panel[data-panel="reasons"] rect.bar[data-category="${reason}"]`);
    equal(await bar.getAttribute('data-value'), String(n), `redirections for ${reason}`);
  }
  expect(await count('svg.map path.geometry') === 1, 'the map draws the world geometry');
  expect(await count('svg.map g.position') >= 10, 'the map names the positions');
  if (history) {
    equal(await count('svg.battery polyline.battery-series'), robots.length, 'battery series (one per robot)');
    equal(await count('svg.map polyline.path'), robots.length, 'driven paths (one per robot)');
    const steps = history.filter((e) => e.kind === 'execution_step').length;
    equal(await count('svg.timeline rect.step'), steps, 'timeline steps');
  } else {
    expect(await page.getByText('This run has no history').count() === 1, 'the page says the history is missing');
  }
  equal(await count('svg.battery line.threshold'), 1, 'the battery threshold line');
  equal(await count('tr.verdict'), 1, 'the invariant verdict');
  equal(await page.locator('tr.verdict').getAttribute('data-ok'), String(summary.verdict.ok), 'the verdict as summary.json has it');
  if (history) {
    const trips = history.filter((e) => e.kind === 'execution_began' && !e.owner && e.name === 'lowBattery').length;
    equal(await count('svg.timeline g.execution.own.charging'), trips, 'trips to charge drawn as charging');
    const labels = await page.locator('svg.timeline g.execution.own.charging text').allTextContents();
    expect(labels.every((l) => l === 'charging'), `trips to charge labelled charging: ${labels.join(', ')}`);
  }
  equal(await count('table.missions tr.mission[data-source="added"]'),
        missions.filter((m) => !/^M\d+$/.test(m.mission)).length, 'missions added during the run');
  return page;
}

async function checkPlain(browser) {
  const page = await checkRun(browser, runDir, 'run_report');
  equal(await page.locator('tr.reference').getAttribute('data-compared'), 'true', 'a plain run is compared');
  await page.close();
}

async function checkTimeLimited(browser) {
  const dir = path.join(work, 'time_limited');
  const page = await checkRun(browser, dir, 'time_limited_report');
  const summary = JSON.parse(fs.readFileSync(path.join(dir, 'summary.json'), 'utf8'));
  equal(summary.end_reason, 'max_time', 'the fixture stops at its time limit');
  equal(await page.locator('tr.reference').getAttribute('data-compared'), 'false', 'a time-limited run is not compared');
  const said = await page.locator('tr.reference td').textContent();
  expect(said.includes('not compared: it stopped at its time limit, 900 s, with 1 mission open'), `the reference row: ${said}`);
  expect(!/this run: [-+]?\d/.test(said), 'no percentage against the published result');
  equal(await page.locator('p.note.stop').count(), 1, 'the page says the run stopped at its limit');
  const end = lastEvent(readHistory(dir));
  equal(Number(await page.locator('svg.timeline').getAttribute('data-end')), Math.round(end * 100) / 100, 'the timeline ends at the last event');
  equal(Number(await page.locator('svg.battery').getAttribute('data-end')), Math.round(end * 100) / 100, 'the battery chart too');
  expect(end < 900, `the robots' last event (${end} s) before the time limit`);
  await page.close();
}

// Starts hemuro and resolves with the dashboard's address once it prints it.
function startHemuro(args) {
  return new Promise((resolve, reject) => {
    const child = spawn(hemuro, args, { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error(`hemuro printed no address in 60 s:\n${out}`)), 60000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/Dashboard: (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolve({ child, url: m[1] }); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`hemuro exited (${code}):\n${out}`)); });
  });
}

// A hospital run steered through its dashboard: one mission added, one of the scenario's cancelled.
async function checkSteered(browser) {
  const dir = path.join(work, 'steered');
  const run = await startHemuro(['run', 'scenarios/hospital.yaml', '--quiet', '--out', dir, '--web', '127.0.0.1:0',
                                 '--paused', '--web-linger', '0']);
  const ended = new Promise((resolve) => { run.child.removeAllListeners('exit'); run.child.on('exit', resolve); });
  const post = (p, body) => fetch(run.url + p, { method: 'POST', headers: { 'Content-Type': 'application/json' },
                                                 body: JSON.stringify(body) }).then((r) => r.json());
  const added = await post('api/missions', { task: 'inspectPlace', goals: ['Room01'], deadline: 160, owner: 'CStation1' });
  equal(added.mission, 'W1', 'the added mission');
  const cancelled = await post('api/missions/cancel', { owner: 'CStation1', mission: 'M08' });
  equal(cancelled.accepted, true, 'M08 cancelled');
  await post('api/clock', { paused: false });
  equal(await ended, 0, 'the steered run ends with every mission ended');
  const page = await checkRun(browser, dir, 'steered_report');
  equal(await page.locator('tr.reference').getAttribute('data-compared'), 'false', 'a steered run is not compared');
  const said = await page.locator('tr.reference td').textContent();
  expect(said.includes('not compared: it was steered from outside (1 mission added, 1 mission cancelled)'), `the reference row: ${said}`);
  const facts = await page.locator('table.facts').textContent();
  expect(facts.includes('9 missions booked: 8 declared, 1 added during the run'), `the missions row: ${facts}`);
  expect(facts.includes('added during the runW1'), 'the added mission named');
  expect(facts.includes('cancelledM08'), 'the cancelled mission named');
  await page.close();
}

async function checkBatch(browser) {
  const page = await open(browser, path.join(batchDir, 'report.html'), 'batch_report');
  const table = csvRows(path.join(batchDir, 'table.csv'));
  const count = (selector) => page.locator(selector).count();
  // The runs are on a page of their own (runs.html, 1,000 to a page), linked from the report.
  equal(await count('a.runs[href="runs.html"]'), 1, 'a link to the runs');
  const runsPage = await open(browser, path.join(batchDir, 'runs.html'), 'batch_runs');
  equal(await runsPage.locator('table.runs tr.run').count(), table.length, 'per-run rows');
  const configurations = (await count('table.configurations tr')) - 1;
  equal(await count('svg.makespan g.configuration'), configurations, 'one whisker per configuration');
  const published = new Set(table.filter((r) => r.reference_makespan_s).map((r) => `${r.scenario} ${r.reference}`));
  equal(await count('svg.makespan g.reference'), published.size, 'published results drawn');
  const links = await runsPage.locator('table.runs a').evaluateAll((as) => as.map((a) => a.getAttribute('href')));
  equal(links.length, table.length, 'a report link per run');
  for (const link of links) expect(fs.existsSync(path.join(batchDir, link)), `the linked ${link} exists`);
  await runsPage.close();
  for (const row of table) {
    const medians = await page.locator(`svg.makespan g.configuration[data-scenario="${row.scenario}"]`).count();
    expect(medians > 0, `${row.scenario} is in the makespan chart`);
  }
  await page.close();
}

const { browser, close } = await launchChromium(executablePath, { width: 1100, height: 900 });
try {
  await checkPlain(browser);
  await checkTimeLimited(browser);
  await checkSteered(browser);
  await checkBatch(browser);
} catch (err) {
  failures.push(`${err.stack || err}`);
} finally {
  await close();
}
if (failures.length) {
  for (const f of failures) console.log(`FAIL ${f}`);
  console.log(`${failures.length} check(s) failed; screenshots in ${shots}`);
  process.exit(1);
}
console.log(`report pages checked; screenshots in ${shots}`);
