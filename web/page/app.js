// hemuro's dashboard: folds the run's events (server-sent, api/events) into
// agents, missions, a map, a timeline and a log; steers a live run through
// the server's api (missions through the owners' intake, the clock's pause).
'use strict';

const token = new URLSearchParams(location.search).get('token');
const api = (path) => (token ? `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}` : path);
const $ = (id) => document.getElementById(id);
// The report's colours (report/palette.hpp), from the scene: one meaning on the page and in the report.
let palette = { completed: '#08519c', given_back: '#d62728', running: '#9ecae1', charging: '#74c476' };
const finalStates = new Set(['completed', 'failed', 'cancelled']);

let scene = null;
let frame = null;        // the map's projection: px = (x - x0) * ppm, py = (y1 - y) * ppm
let state = null;
let allEvents = [];      // every event received, in order (a replay re-folds them up to the slider)
let dropped = 0;
let ended = false;
let paused = false;
let dirty = false;

function freshState() {
  const s = { time: 0, robots: new Map(), missions: new Map(), executions: [], kinds: new Set(), spots: new Map() };
  for (const st of scene.stations) for (const spot of st.spots) s.spots.set(spot.name, { ...spot, state: 'free', robot: '' });
  scene.robots.forEach((r) => s.robots.set(r.name, {
    name: r.name, model: r.model, category: r.category, colour: r.colour || '#1f77b4',
    x: null, y: null, battery: null, status: '', mission: '', own: '', path: [], goal: '',
  }));
  return s;
}

function mission(id) {
  if (!state.missions.has(id)) {
    state.missions.set(id, { id, owner: '', executor: '', task: '', deadline: null, estimate: null, actual: null,
                             status: '', reasons: [], goals: [], waiting: '' });
  }
  return state.missions.get(id);
}

function apply(e) {
  state.time = Math.max(state.time, e.t || 0);
  state.kinds.add(e.kind);
  const robot = e.robot ? state.robots.get(e.robot) : null;
  switch (e.kind) {
    case 'robot_sample':
      if (robot) {
        const p = e.position || [0, 0, 0];
        robot.x = p[0]; robot.y = p[1]; robot.sampledAt = e.t || 0;
        if (e.battery !== undefined) robot.battery = e.battery;
      }
      break;
    case 'robot_status': if (robot) robot.status = e.name || ''; break;
    case 'robot_path':
      if (robot) {
        try { robot.path = e.detail ? JSON.parse(e.detail) : []; } catch (_) { robot.path = []; }
      }
      break;
    case 'execution_step': if (robot && e.detail) robot.goal = e.detail; break;
    case 'execution_began': {
      // A job without an owner is the robot's own (a trip to charge, an emergency landing): no mission.
      const own = e.owner ? '' : (e.name === 'lowBattery' ? 'charging' : (e.name || 'own task'));
      if (robot) { robot.mission = e.mission || ''; robot.own = own; robot.goal = ''; }
      state.executions.push({ robot: e.robot, mission: e.mission, own, start: e.t, end: null, ok: null });
      break;
    }
    case 'execution_ended': {
      if (robot && robot.mission === e.mission) robot.mission = '';
      const x = state.executions.findLast((x) => x.robot === e.robot && x.mission === e.mission && x.end === null);
      if (x) { x.end = e.t; x.ok = !!e.ok; }
      break;
    }
    case 'mission_submitted': {
      const m = mission(e.mission);
      m.owner = e.owner || ''; m.task = e.name || ''; m.deadline = e.value || 0; m.status = 'submitted';
      try { m.goals = e.detail ? JSON.parse(e.detail) : []; } catch (_) { m.goals = []; }
      break;
    }
    case 'spot_reserved': case 'spot_occupied': case 'spot_released': {
      const spot = state.spots.get(e.station);
      if (spot) {
        spot.state = { spot_reserved: 'reserved', spot_occupied: 'occupied', spot_released: 'free' }[e.kind];
        spot.robot = e.kind === 'spot_released' ? '' : (e.robot || '');
      }
      break;
    }
    // A new round: whoever was awarded it before refused or gave it back, and holds it no more.
    case 'mission_offered': { const m = mission(e.mission); m.status = 'offered'; m.executor = ''; break; }
    case 'mission_awarded': {
      const m = mission(e.mission); m.status = 'awarded'; m.executor = e.robot || ''; m.waiting = '';
      break;
    }
    case 'mission_started': {
      const m = mission(e.mission);
      m.status = 'executing'; m.executor = e.robot || ''; m.estimate = e.value || 0; m.waiting = '';
      break;
    }
    case 'mission_reallocated': {
      const m = mission(e.mission);
      m.status = 'reallocated'; m.reasons.push(e.reason || '?'); m.executor = '';
      break;
    }
    case 'mission_unallocated': mission(e.mission).waiting = whyWaiting(e); break;
    case 'mission_completed': {
      const m = mission(e.mission);
      m.status = 'completed'; m.actual = e.value || 0; if (e.robot) m.executor = e.robot; m.waiting = '';
      break;
    }
    case 'mission_failed': {
      const m = mission(e.mission); m.status = 'failed'; m.reasons.push(e.reason || '?'); m.waiting = '';
      break;
    }
    case 'mission_cancelled': { const m = mission(e.mission); m.status = 'cancelled'; m.waiting = ''; break; }
    case 'mission_open': mission(e.mission).status = `open at the end (${e.reason || ''})`; break;
    default: break;
  }
}

// Every robot's latest refusal (history/refusals.hpp: [{robot, kind, reason}, ...]), as the report says it.
function whyWaiting(e) {
  let refusals = null;
  try { refusals = JSON.parse(e.detail || ''); } catch (_) { refusals = null; }
  if (!Array.isArray(refusals)) return e.detail || '';
  const text = refusals.map((r) => `${r.robot}: ${r.kind}${r.reason ? ` (${r.reason})` : ''}`).join('; ');
  return `${text} (${e.value || 0} rounds without a bid)`;
}

// -- drawing --

const svgNs = 'http://www.w3.org/2000/svg';
function svgElement(tag, attributes) {
  const el = document.createElementNS(svgNs, tag);
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  return el;
}
const px = (x) => (x - frame.x0) * frame.ppm;
const py = (y) => (frame.y1 - y) * frame.ppm;

// The robot's planned path from the waypoint it heads for now (the one after the nearest segment).
function pathAhead(r) {
  const path = r.path;
  if (path.length < 2) return path;
  let best = 0, bestDistance = Infinity;
  for (let i = 0; i + 1 < path.length; ++i) {
    const [ax, ay] = path[i], [bx, by] = path[i + 1];
    const dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((r.x - ax) * dx + (r.y - ay) * dy) / l2)) : 0;
    const d = Math.hypot(r.x - (ax + t * dx), r.y - (ay + t * dy));
    if (d < bestDistance) { bestDistance = d; best = i; }
  }
  return path.slice(best + 1);
}

// The mission's goals after the one the robot works towards now: legs not planned yet, drawn straight.
function goalsAfter(m, r) {
  const current = m.goals.findIndex((g) => g.name === r.goal);
  return m.goals.slice(current + 1).map((g) => g.at);
}

function drawMap() {
  const overlay = document.querySelector('#map svg #overlay');
  if (!overlay || !frame) return;
  overlay.replaceChildren();
  for (const spot of state.spots.values()) {
    const mark = svgElement('rect', { class: `spot ${spot.state}`, 'data-spot': spot.name, 'data-state': spot.state,
                                      x: px(spot.at[0]) - 4, y: py(spot.at[1]) - 4, width: 8, height: 8 });
    const title = svgElement('title', {});
    title.textContent = `${spot.name}: ${spot.state}${spot.robot ? ` (${spot.robot})` : ''}`;
    mark.append(title);
    overlay.append(mark);
  }
  for (const r of state.robots.values()) {
    if (r.x === null) continue;
    const m = r.mission ? state.missions.get(r.mission) : null;
    const ahead = pathAhead(r);
    if (ahead.length) {
      const points = [[r.x, r.y], ...ahead].map((p) => `${px(p[0])},${py(p[1])}`).join(' ');
      overlay.append(svgElement('polyline', { class: 'planned', 'data-robot': r.name, points, stroke: r.colour }));
    }
    const later = m ? goalsAfter(m, r) : [];
    if (later.length) {
      const from = ahead.length ? ahead[ahead.length - 1] : [r.x, r.y];
      const points = [from, ...later].map((p) => `${px(p[0])},${py(p[1])}`).join(' ');
      overlay.append(svgElement('polyline', { class: 'goals-ahead', 'data-robot': r.name, points, stroke: r.colour }));
    }
    const g = svgElement('g', { class: 'robot-mark', 'data-robot': r.name, 'data-x': r.x.toFixed(2), 'data-y': r.y.toFixed(2),
                                transform: `translate(${px(r.x).toFixed(1)},${py(r.y).toFixed(1)})` });
    g.append(svgElement('circle', { r: 7, fill: r.colour }));
    const label = svgElement('text', { x: 9, y: -7 });
    label.textContent = r.name;
    g.append(label);
    overlay.append(g);
  }
}

function cell(row, text, className) {
  const td = row.insertCell();
  td.textContent = text;
  if (className) td.className = className;
  return td;
}
const fixed = (v, digits = 1) => (v === null || v === undefined ? '' : Number(v).toFixed(digits));

function drawAgents() {
  const body = $('agents').tBodies[0];
  body.replaceChildren();
  for (const r of state.robots.values()) {
    const row = body.insertRow();
    row.dataset.robot = r.name;
    cell(row, `${r.category === 'uav' ? '\u2708' : '\u25a3'} ${r.name}`, 'name').title = r.category;
    cell(row, r.model);
    cell(row, r.x === null ? '' : `${fixed(r.x)}, ${fixed(r.y)}`, 'position');
    const battery = cell(row, '', 'battery');
    if (r.battery !== null) {
      const bar = document.createElement('span');
      bar.className = r.battery < 30 ? 'bar low' : 'bar';
      const fill = document.createElement('span');
      fill.style.width = `${Math.max(0, Math.min(100, r.battery))}%`;
      bar.append(fill);
      battery.append(bar, ` ${fixed(r.battery, 0)} %`);
    }
    cell(row, r.status, 'status');
    cell(row, r.own ? (r.mission ? r.own : '') : r.mission, 'mission');
  }
}

function drawMissions() {
  const body = $('missions').tBodies[0];
  body.replaceChildren();
  const live = scene.mode === 'live' && !ended;
  for (const m of [...state.missions.values()].sort((a, b) => a.id.localeCompare(b.id))) {
    const row = body.insertRow();
    row.dataset.mission = m.id;
    row.className = m.status;
    cell(row, m.id);
    cell(row, m.owner);
    cell(row, m.executor, 'executor');
    cell(row, m.task);
    cell(row, fixed(m.deadline, 0));
    cell(row, fixed(m.estimate));
    cell(row, fixed(m.actual));
    cell(row, m.status, 'status');
    cell(row, m.reasons.length ? `${m.reasons.length}: ${m.reasons.join(', ')}` : '0', 'reallocations');
    cell(row, m.waiting, 'waiting').title = m.waiting;
    const action = row.insertCell();
    if (live && !finalStates.has(m.status) && m.owner) {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'cancel';
      button.textContent = 'Cancel';
      button.addEventListener('click', () => cancelMission(m));
      action.append(button);
    }
  }
}

function drawTimeline() {
  const svg = $('timeline');
  const width = svg.clientWidth || 800;
  const names = [...state.robots.keys()];
  const rowHeight = 18;
  const left = 90;
  svg.setAttribute('height', String(names.length * rowHeight + 20));
  svg.replaceChildren();
  const span = Math.max(scene.mode === 'replay' && allEvents.length ? allEvents[allEvents.length - 1].t : state.time, 1);
  const x = (t) => left + (t / span) * (width - left - 10);
  names.forEach((name, i) => {
    const label = svgElement('text', { x: 4, y: i * rowHeight + 13, 'font-size': 11 });
    label.textContent = name;
    svg.append(label);
  });
  for (const e of state.executions) {
    const i = names.indexOf(e.robot);
    if (i < 0) continue;
    const end = e.end === null ? state.time : e.end;
    const fill = e.own ? palette.charging : (e.end === null ? palette.running : (e.ok ? palette.completed : palette.given_back));
    const rect = svgElement('rect', { class: e.own ? 'execution own' : 'execution', 'data-robot': e.robot,
                                      'data-mission': e.mission, x: x(e.start), y: i * rowHeight + 3,
                                      width: Math.max(1, x(end) - x(e.start)), height: rowHeight - 6, fill });
    const title = svgElement('title', {});
    const what = e.own ? `${e.robot}'s ${e.own === 'charging' ? 'trip to charge' : e.own}` : `${e.mission} on ${e.robot}`;
    title.textContent = `${what}: ${fixed(e.start)}-${e.end === null ? 'now' : fixed(e.end)} s`;
    rect.append(title);
    svg.append(rect);
  }
  const axis = svgElement('text', { x: width - 80, y: names.length * rowHeight + 14, 'font-size': 11 });
  axis.textContent = `${fixed(span)} s`;
  svg.append(axis);
}

function agentOf(e) { return e.robot || e.owner || (e.kind === 'actor_down' || e.kind === 'actor_restarted' ? e.name : ''); }

function drawLog() {
  const agent = $('log-agent').value;
  const kind = $('log-kind').value;
  const known = new Set([...$('log-kind').options].map((o) => o.value));
  for (const k of [...state.kinds].sort()) {
    if (!known.has(k)) $('log-kind').append(new Option(k, k));
  }
  const lines = [];
  const upTo = state.time;
  for (let i = allEvents.length - 1; i >= 0 && lines.length < 300; --i) {
    const e = allEvents[i];
    if (e.t > upTo) continue;
    if (kind && e.kind !== kind) continue;
    if (agent && agentOf(e) !== agent && e.robot !== agent && e.owner !== agent) continue;
    lines.push(e);
  }
  const log = $('log');
  log.replaceChildren(...lines.reverse().map((e) => {
    const li = document.createElement('li');
    li.dataset.kind = e.kind;
    li.textContent = [`${fixed(e.t, 2)} s`, e.kind, agentOf(e), e.mission || '', e.name || '', e.reason || ''].filter(Boolean).join('  ');
    return li;
  }));
  log.scrollTop = log.scrollHeight;
}

function draw() {
  dirty = false;
  $('sim-time').textContent = fixed(state.time);
  $('drops').textContent = `dropped ${dropped}`;
  drawMap();
  drawAgents();
  drawMissions();
  drawTimeline();
  drawLog();
}
function redraw() {
  if (!dirty) { dirty = true; requestAnimationFrame(draw); }
}

// -- steering a live run --

function say(text, ok) {
  const box = $('form-message');
  box.textContent = text;
  box.className = ok ? 'ok' : 'error';
}

async function post(path, body) {
  try {
    const res = await fetch(api(path), { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
    const answer = await res.json().catch(() => ({ error: `the server answered ${res.status}` }));
    return { ok: res.ok, answer };
  } catch (err) {
    return { ok: false, answer: { error: `the server cannot be reached (${err.message})` } };
  }
}

function goalCount(task) {
  const counts = scene.tasks[task] || [1];
  return counts[0];
}

function drawGoalInputs() {
  const box = $('goals');
  box.replaceChildren();
  const names = Object.keys(scene.positions).sort();
  for (let i = 0; i < goalCount($('task').value); ++i) {
    const label = document.createElement('label');
    label.append(`Goal ${i + 1} `);
    const select = document.createElement('select');
    select.className = 'goal';
    names.forEach((n) => select.append(new Option(n, n)));
    label.append(select);
    box.append(label);
  }
}

async function addMission(event) {
  event.preventDefault();
  const goals = [...document.querySelectorAll('#goals select.goal')].map((s) => s.value);
  const deadline = Number($('deadline').value);
  const { ok, answer } = await post('api/missions', { task: $('task').value, goals, deadline, owner: $('owner').value });
  if (ok) say(`${answer.mission} booked by ${$('owner').value}`, true);
  else say(answer.error || answer.reason || 'refused', false);
}

async function cancelMission(m) {
  const { ok, answer } = await post('api/missions/cancel', { owner: m.owner, mission: m.id });
  if (ok) say(`${m.id} withdrawn`, true);
  else say(answer.error || answer.reason || 'refused', false);
}

async function togglePause() {
  const { ok, answer } = await post('api/clock', { paused: !paused });
  if (!ok) say(answer.error || 'refused', false);
  else showStatus(answer);
}

function showStatus(s) {
  paused = s.paused;
  ended = s.ended;
  const badge = $('run-state');
  badge.textContent = ended ? 'ended' : (paused ? 'paused' : 'running');
  badge.className = `badge ${badge.textContent}`;
  $('pause').hidden = scene.mode !== 'live' || !s.can_pause || ended;
  $('pause').textContent = paused ? 'Resume' : 'Pause';
  $('add-mission').hidden = scene.mode !== 'live' || ended;
}

async function pollStatus() {
  try {
    const res = await fetch(api('api/status'));
    if (res.ok) showStatus(await res.json());
  } catch (_) { /* the server has gone: the badge keeps its last state */ }
  if (!ended) setTimeout(pollStatus, 1000);
  else redraw();
}

// -- replay --

function replayTo(t) {
  state = freshState();
  let next = 0;
  for (; next < allEvents.length && allEvents[next].t <= t; ++next) apply(allEvents[next]);
  // history.jsonl keeps a robot's samples where its way bends (history/thinning.hpp): between two kept
  // samples of one run it moved straight and evenly, so the replay places it in between. Another event
  // of the robot first (it stopped, or started anew) ends the run: it stays where it was.
  const pending = new Set([...state.robots.values()].filter((r) => r.x !== null).map((r) => r.name));
  for (let k = next; k < allEvents.length && pending.size; ++k) {
    const e = allEvents[k];
    if (!pending.has(e.robot) || e.kind === 'robot_path') continue;
    pending.delete(e.robot);
    if (e.kind !== 'robot_sample' || !e.position) continue;
    const r = state.robots.get(e.robot);
    const f = (t - r.sampledAt) / ((e.t || 0) - r.sampledAt);
    if (f > 0 && f < 1) { r.x += f * (e.position[0] - r.x); r.y += f * (e.position[1] - r.y); }
  }
  state.time = t;
  $('slider-time').textContent = `${fixed(t)} s`;
  redraw();
}

function startReplay() {
  $('replay').hidden = false;
  const slider = $('slider');
  const last = allEvents.length ? allEvents[allEvents.length - 1].t : 0;
  slider.max = String(last);
  slider.value = String(last);
  slider.addEventListener('input', () => replayTo(Number(slider.value)));
  let timer = null;
  $('play').addEventListener('click', () => {
    if (timer) { clearInterval(timer); timer = null; $('play').textContent = 'Play'; return; }
    if (Number(slider.value) >= last) slider.value = '0';
    $('play').textContent = 'Stop';
    timer = setInterval(() => {
      const next = Math.min(last, Number(slider.value) + last / 200);
      slider.value = String(next);
      replayTo(next);
      if (next >= last) { clearInterval(timer); timer = null; $('play').textContent = 'Play'; }
    }, 50);
  });
  replayTo(last);
}

// -- start --

function listen() {
  const source = new EventSource(api('api/events'));
  source.addEventListener('events', (msg) => {
    const batch = JSON.parse(msg.data);
    for (const e of batch.events) {
      allEvents.push(e);
      if (scene.mode === 'live') apply(e);
    }
    if (scene.mode === 'live') redraw();
  });
  source.addEventListener('dropped', (msg) => { dropped += JSON.parse(msg.data).count; redraw(); });
  source.addEventListener('finished', () => {
    source.close();
    ended = true;
    if (scene.mode === 'replay') startReplay();
    redraw();
  });
}

async function start() {
  const res = await fetch(api('api/scene'));
  scene = await res.json();
  palette = { ...palette, ...(scene.palette || {}) };
  for (const [name, colour] of Object.entries(palette)) document.documentElement.style.setProperty(`--${name.replace('_', '-')}`, colour);
  state = freshState();
  $('scenario').textContent = scene.scenario;
  $('mode').textContent = scene.mode;
  $('map').innerHTML = scene.map_svg;
  const f = document.querySelector('#map svg g.frame');
  if (f) frame = { x0: Number(f.dataset.x0), y1: Number(f.dataset.y1), ppm: Number(f.dataset.ppm) };
  const svg = document.querySelector('#map svg');
  if (svg) svg.append(svgElement('g', { id: 'overlay' }));
  for (const t of Object.keys(scene.tasks).sort()) $('task').append(new Option(t, t));
  scene.owners.forEach((o) => $('owner').append(new Option(o, o)));
  [...scene.robots.map((r) => r.name), ...scene.owners].forEach((a) => $('log-agent').append(new Option(a, a)));
  $('task').addEventListener('change', drawGoalInputs);
  drawGoalInputs();
  $('add-mission').addEventListener('submit', addMission);
  $('pause').addEventListener('click', togglePause);
  $('log-agent').addEventListener('change', redraw);
  $('log-kind').addEventListener('change', redraw);
  listen();
  pollStatus();
  redraw();
}

start().catch((err) => say(`the dashboard could not start: ${err.message}`, false));
