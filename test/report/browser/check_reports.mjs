// Opens a run's and a batch's report.html in headless Chromium and checks that
// they load offline without console errors and that their charts hold the
// runs' data. Keeps a full-page screenshot of each.
//   node check_reports.mjs CHROMIUM RUN_DIR BATCH_DIR SCREENSHOT_DIR
import { launchChromium } from './chromium.mjs';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [executablePath, runDir, batchDir, shots] = process.argv.slice(2);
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

async function checkRun(browser) {
  const page = await open(browser, path.join(runDir, 'report.html'), 'run_report');
  const summary = JSON.parse(fs.readFileSync(path.join(runDir, 'summary.json'), 'utf8'));
  const missions = csvRows(path.join(runDir, 'missions.csv'));
  const robots = Object.keys(summary.robots);
  const historyFile = path.join(runDir, 'history.jsonl');
  const history = fs.existsSync(historyFile)
    ? fs.readFileSync(historyFile, 'utf8').trim().split('\n').map((l) => JSON.parse(l)) : null;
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
  await checkRun(browser);
  await checkBatch(browser);
} finally {
  await close();
}
if (failures.length) {
  for (const f of failures) console.log(`FAIL ${f}`);
  console.log(`${failures.length} check(s) failed; screenshots in ${shots}`);
  process.exit(1);
}
console.log(`report pages checked; screenshots in ${shots}`);
