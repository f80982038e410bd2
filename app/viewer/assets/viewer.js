'use strict';
// The mamp viewer's page: draws the scene in the paper's style, lets the user set goals with the
// mouse, asks `mamp view` to plan, and plays the plan's frames (docs/viewer.md). In a page
// exported with `mamp view --export` the state is inlined (#mamp-data) and there is no server:
// the page then only draws and plays.

const canvas = document.getElementById('scene');
const ctx = canvas.getContext('2d');
const ui = {
  play: document.getElementById('play'),
  time: document.getElementById('time'),
  clock: document.getElementById('clock'),
  speed: document.getElementById('speed'),
  title: document.getElementById('title'),
  objectPlanner: document.getElementById('object-planner'),
  armPlanner: document.getElementById('arm-planner'),
  parallelize: document.getElementById('parallelize'),
  planButton: document.getElementById('plan-button'),
  saveScene: document.getElementById('save-scene'),
  savePlan: document.getElementById('save-plan'),
  status: document.getElementById('status'),
  checks: document.getElementById('checks'),
  summary: document.getElementById('summary'),
  events: document.getElementById('events'),
};

const ARM_COLOURS = ['#1f5fa8', '#c0392b', '#27864a', '#8e44ad', '#d35400', '#16808a'];

let state = null;     // the server's answer to GET /api/state
let exported = false; // an exported page: no server behind it
let time = 0;         // seconds into the plan
let playing = false;
let lastTick = null;  // animation clock, ms
let drag = null;      // the goal being edited: {object, pose, mode, ...}
let view = {scale: 1, ox: 0, oy: 0};

// ---------------------------------------------------------------------------------------------
// Geometry (the binding kinematics of docs/scene-format.md)

function wrap(angle) {
  return Math.atan2(Math.sin(angle), Math.cos(angle));
}

function transform(polygon, pose) {
  const c = Math.cos(pose[2]), s = Math.sin(pose[2]);
  return polygon.map(([x, y]) => [pose[0] + c * x - s * y, pose[1] + s * x + c * y]);
}

function armJoints(arm, q) {
  const [l1, l2] = arm.links;
  const elbow = [arm.base[0] + l1 * Math.cos(q[0]), arm.base[1] + l1 * Math.sin(q[0])];
  const wrist = [elbow[0] + l2 * Math.cos(q[0] + q[1]), elbow[1] + l2 * Math.sin(q[0] + q[1])];
  return {base: arm.base, elbow, wrist, phi: q[0] + q[1] + q[2]};
}

function insidePolygon(point, vertices) {
  let inside = false;
  for (let i = 0, j = vertices.length - 1; i < vertices.length; j = i++) {
    const [xi, yi] = vertices[i], [xj, yj] = vertices[j];
    if ((yi > point[1]) !== (yj > point[1]) &&
        point[0] < (xj - xi) * (point[1] - yi) / (yj - yi) + xi)
      inside = !inside;
  }
  return inside;
}

// ---------------------------------------------------------------------------------------------
// The state shown at a time: the plan's frames interpolated, or the initial placement.

function plan() {
  return state && state.plan;
}

function makespan() {
  return plan() ? plan().makespan : 0;
}

function mix(a, b, f, angular) {
  return a.map((v, i) => v + f * (angular[i] ? wrap(b[i] - v) : b[i] - v));
}

function shownState(t) {
  const scene = state.scene;
  if (!plan()) {
    const arms = {}, objects = {}, holding = {};
    for (const arm of scene.arms) { arms[arm.name] = arm.rest; holding[arm.name] = null; }
    for (const object of scene.objects) objects[object.name] = object.initial;
    return {arms, objects, holding};
  }
  const frames = plan().frames;
  let lo = 0, hi = frames.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (frames[mid].t <= t) lo = mid; else hi = mid;
  }
  const a = frames[lo], b = frames[hi];
  const f = b.t > a.t ? Math.min(1, Math.max(0, (t - a.t) / (b.t - a.t))) : 0;
  const arms = {}, objects = {};
  for (const name in a.arms) arms[name] = mix(a.arms[name], b.arms[name], f, [1, 1, 1]);
  for (const name in a.objects) objects[name] = mix(a.objects[name], b.objects[name], f, [0, 0, 1]);
  return {arms, objects, holding: (f < 1 ? a : b).holding};
}

// ---------------------------------------------------------------------------------------------
// Drawing

function fitView() {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth, height = canvas.clientHeight;
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  if (!state) return;
  // The workspace and wherever the arms go (at rest and in the plan): arms may swing outside
  // the workspace's frame.
  const ws = state.scene.workspace;
  const min = ws.min.slice(), max = ws.max.slice();
  const include = (p, pad) => {
    for (let i = 0; i < 2; ++i) {
      min[i] = Math.min(min[i], p[i] - pad);
      max[i] = Math.max(max[i], p[i] + pad);
    }
  };
  const frames = plan() ? plan().frames : [];
  const stride = Math.max(1, Math.floor(frames.length / 400));
  for (const arm of state.scene.arms) {
    const configurations = [arm.rest];
    for (let k = 0; k < frames.length; k += stride) configurations.push(frames[k].arms[arm.name]);
    for (const q of configurations) {
      const joints = armJoints(arm, q);
      for (const p of [joints.base, joints.elbow, joints.wrist]) include(p, arm.link_width);
    }
  }
  const w = max[0] - min[0], h = max[1] - min[1];
  const margin = 16;
  const scale = Math.min((width - 2 * margin) / w, (height - 2 * margin) / h);
  view = {
    scale,
    ox: (width - scale * w) / 2 - scale * min[0],
    oy: (height + scale * h) / 2 + scale * min[1],
  };
}

function toCanvas([x, y]) {
  return [view.ox + view.scale * x, view.oy - view.scale * y];
}

function toWorld(px, py) {
  return [(px - view.ox) / view.scale, (view.oy - py) / view.scale];
}

function pathOf(points) {
  ctx.beginPath();
  points.forEach((p, i) => {
    const [x, y] = toCanvas(p);
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  });
  ctx.closePath();
}

function drawCross(point, size) {
  const [x, y] = toCanvas(point);
  ctx.beginPath();
  ctx.moveTo(x - size, y); ctx.lineTo(x + size, y);
  ctx.moveTo(x, y - size); ctx.lineTo(x, y + size);
  ctx.stroke();
}

function label(text, point, colour) {
  const [x, y] = toCanvas(point);
  ctx.fillStyle = colour;
  ctx.font = '12px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, x, y);
}

function centroid(points) {
  const sum = points.reduce((acc, p) => [acc[0] + p[0], acc[1] + p[1]], [0, 0]);
  return [sum[0] / points.length, sum[1] / points.length];
}

function failedGoals() {
  const failed = new Set();
  for (const c of state.checks)
    if (!c.passed && c.check.startsWith('goal')) failed.add(c.subject);
  return failed;
}

function drawWorkspace(scene) {
  const ws = scene.workspace;
  ctx.lineWidth = 3;
  ctx.strokeStyle = '#000';
  pathOf([ws.min, [ws.max[0], ws.min[1]], ws.max, [ws.min[0], ws.max[1]]]);
  ctx.stroke();
  ctx.fillStyle = '#000';
  for (const obstacle of scene.obstacles) {
    pathOf(obstacle.polygon);
    ctx.fill();
  }
}

function drawGoals(scene) {
  const failed = failedGoals();
  ctx.setLineDash([6, 4]);
  ctx.lineWidth = 1.5;
  for (const object of scene.objects) {
    const editing = drag && drag.object === object.name;
    const goal = editing ? drag.pose : object.goal;
    if (!goal) continue;
    const outline = transform(object.polygon, goal);
    // Red when a preliminary check of the goal fails, green when they all pass.
    ctx.strokeStyle = editing ? '#1f5fa8' : failed.has(object.name) ? '#b00020' : '#2a6e2a';
    pathOf(outline);
    ctx.stroke();
    label(object.name + ' goal', centroid(outline), ctx.strokeStyle);
  }
  ctx.setLineDash([]);
}

function drawObjects(scene, shown) {
  for (const object of scene.objects) {
    const pose = shown.objects[object.name];
    const outline = transform(object.polygon, pose);
    pathOf(outline);
    ctx.fillStyle = '#bdbdbd';
    ctx.fill();
    ctx.strokeStyle = '#444';
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.strokeStyle = '#000';
    ctx.lineWidth = 1.5;
    for (const grasp of transform(object.grasps, pose)) drawCross(grasp, 5);
    label(object.name, centroid(outline), '#222');
  }
}

function drawArms(scene, shown) {
  scene.arms.forEach((arm, index) => {
    const colour = ARM_COLOURS[index % ARM_COLOURS.length];
    const joints = armJoints(arm, shown.arms[arm.name]);
    const width = Math.max(2, arm.link_width * view.scale);
    ctx.strokeStyle = colour;
    ctx.globalAlpha = 0.8;
    ctx.lineWidth = width;
    ctx.lineCap = 'round';
    ctx.beginPath();
    ctx.moveTo(...toCanvas(joints.base));
    ctx.lineTo(...toCanvas(joints.elbow));
    ctx.lineTo(...toCanvas(joints.wrist));
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.lineCap = 'butt';
    // The wrist's direction phi, then the paper's marks: a square at the base, disks at joints.
    const tip = [joints.wrist[0] + arm.link_width * Math.cos(joints.phi),
                 joints.wrist[1] + arm.link_width * Math.sin(joints.phi)];
    ctx.strokeStyle = '#000';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(...toCanvas(joints.wrist));
    ctx.lineTo(...toCanvas(tip));
    ctx.stroke();
    const [bx, by] = toCanvas(joints.base);
    const half = Math.max(5, 0.6 * width);
    ctx.fillStyle = '#000';
    ctx.fillRect(bx - half, by - half, 2 * half, 2 * half);
    for (const joint of [joints.elbow, joints.wrist]) {
      const [x, y] = toCanvas(joint);
      ctx.beginPath();
      ctx.arc(x, y, Math.max(3, 0.3 * width), 0, 2 * Math.PI);
      ctx.fill();
    }
    if (shown.holding[arm.name]) {
      const [x, y] = toCanvas(joints.wrist);
      ctx.strokeStyle = colour;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(x, y, Math.max(7, 0.7 * width), 0, 2 * Math.PI);
      ctx.stroke();
    }
    // The name just outside the base, away from the workspace's centre.
    const ws = scene.workspace;
    const away = [arm.base[0] - (ws.min[0] + ws.max[0]) / 2, arm.base[1] - (ws.min[1] + ws.max[1]) / 2];
    const norm = Math.hypot(away[0], away[1]) || 1;
    const offset = 1.5 * arm.link_width + 14 / view.scale;
    label(arm.name, [arm.base[0] + offset * away[0] / norm, arm.base[1] + offset * away[1] / norm],
          colour);
  });
}

function draw() {
  const width = canvas.clientWidth, height = canvas.clientHeight;
  ctx.clearRect(0, 0, width, height);
  if (!state) return;
  const shown = shownState(time);
  drawWorkspace(state.scene);
  drawGoals(state.scene);
  drawObjects(state.scene, shown);
  drawArms(state.scene, shown);
}

// ---------------------------------------------------------------------------------------------
// The side panel

function setStatus(text, kind) {
  ui.status.textContent = text;
  ui.status.className = kind || '';
}

function fillPlanners(select, names, chosen) {
  select.innerHTML = '';
  for (const name of names) select.add(new Option(name, name, false, name === chosen));
}

function showChecks(checks) {
  ui.checks.innerHTML = '';
  const failures = checks.filter((c) => !c.passed);
  for (const c of failures) {
    const item = document.createElement('li');
    item.className = 'failed';
    item.textContent = `${c.subject}: ${c.check} — ${c.detail}`;
    ui.checks.appendChild(item);
  }
  const item = document.createElement('li');
  item.className = failures.length ? '' : 'passed';
  item.textContent = `${checks.length - failures.length} of ${checks.length} checks pass`;
  ui.checks.appendChild(item);
}

function showSummary(summary) {
  ui.summary.innerHTML = '';
  const rows = [];
  if (plan()) rows.push(['sequence', plan().sequence.join(', ')]);
  if (summary) {
    if (summary.makespan !== undefined) {
      rows.push(['makespan', `${summary.makespan.toFixed(2)} s`]);
      rows.push(['sequential', `${summary.sequential_makespan.toFixed(2)} s (ratio ${
          (summary.makespan / summary.sequential_makespan).toFixed(3)})`]);
    }
    rows.push(['queries', `${summary.object_queries} object, ${summary.memo_hits} memo hits, ${
        summary.arm_stage_attempts} arm-stage`]);
    const s = summary.seconds;
    rows.push(['seconds', `${s.total.toFixed(2)} (sequencing ${s.sequencing.toFixed(2)}, arms ${
        s.arm_planning.toFixed(2)}, parallel ${s.parallelization.toFixed(2)})`]);
  } else if (plan()) {
    rows.push(['makespan', `${plan().makespan.toFixed(2)} s`]);
  }
  for (const [key, value] of rows) {
    const dt = document.createElement('dt'), dd = document.createElement('dd');
    dt.textContent = key;
    dd.textContent = value;
    ui.summary.append(dt, dd);
  }
}

function showEvents() {
  ui.events.innerHTML = '';
  if (!plan()) return;
  for (const e of plan().events) {
    const item = document.createElement('li');
    const arms = [e.from && e.from.length ? e.from.join('+') : null,
                  e.to && e.to.length ? e.to.join('+') : null].filter(Boolean).join(' → ');
    item.textContent = `${e.t.toFixed(2)} s  ${e.type} ${e.object}  ${arms}`;
    item.dataset.t = e.t;
    item.addEventListener('click', () => { pause(); setTime(e.t); });
    ui.events.appendChild(item);
  }
}

function markPastEvents() {
  for (const item of ui.events.children) item.classList.toggle('past', Number(item.dataset.t) < time);
}

function showState(summary) {
  fitView();
  ui.title.textContent = state.scene.name;
  document.title = `mamp — ${state.scene.name}`;
  ui.time.max = makespan();
  ui.savePlan.disabled = !plan();
  showChecks(state.checks);
  showSummary(summary);
  showEvents();
  setTime(Math.min(time, makespan()));
}

// ---------------------------------------------------------------------------------------------
// Playback

function setTime(t) {
  time = t;
  ui.time.value = t;
  ui.clock.textContent = `${t.toFixed(2)} / ${makespan().toFixed(2)} s`;
  markPastEvents();
  draw();
}

function pause() {
  playing = false;
  ui.play.innerHTML = '&#9654;';
}

function play() {
  if (!plan()) return;
  if (time >= makespan()) setTime(0);
  playing = true;
  lastTick = null;
  ui.play.innerHTML = '&#10074;&#10074;';
  requestAnimationFrame(tick);
}

function tick(now) {
  if (!playing) return;
  if (lastTick !== null) {
    const t = time + ((now - lastTick) / 1000) * Number(ui.speed.value);
    setTime(Math.min(t, makespan()));
    if (time >= makespan()) { pause(); return; }
  }
  lastTick = now;
  requestAnimationFrame(tick);
}

// ---------------------------------------------------------------------------------------------
// Talking to mamp view

async function request(method, path, body) {
  const response = await fetch(path, {
    method,
    headers: {'Content-Type': 'application/json'},
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const answer = await response.json();
  if (!response.ok) throw new Error(answer.error || response.statusText);
  return answer;
}

async function sendGoal(name, pose) {
  try {
    state = await request('PUT', '/api/goals', {goals: {[name]: pose}});
    pause();
    time = 0;
    setStatus(pose ? `goal of ${name} set` : `goal of ${name} cleared`);
  } catch (error) {
    setStatus(error.message, 'error');
    state = await request('GET', '/api/state');  // undo the local edit
  }
  showState(null);
}

async function runPlanner() {
  pause();
  ui.planButton.disabled = true;
  setStatus('planning…', 'busy');
  try {
    const answer = await request('POST', '/api/plan', {
      object_planner: ui.objectPlanner.value,
      arm_planner: ui.armPlanner.value,
      parallelize: ui.parallelize.checked,
    });
    state.plan = answer.plan;
    state.checks = answer.checks;
    time = 0;
    if (answer.outcome === 'planned') {
      const v = answer.validation;
      setStatus(v.valid ? 'planned; the plan validates' : `planned, but INVALID: ${v.summary}`,
                v.valid ? '' : 'error');
      showState(answer.summary);
      play();
    } else if (answer.outcome === 'no_plan' || answer.outcome === 'no_plan_found') {
      const heading = answer.outcome === 'no_plan'
          ? 'no plan exists: every manipulation sequence fails at a step proved infeasible'
          : answer.search_stopped
          ? 'no plan found: the search stopped at its time limit (a plan may exist)'
          : 'no plan found: every sequence fails, but not every failure is proved';
      // Numbered, because a replay names the rejections that proved it by number.
      const listed = 200;
      const lines = answer.rejections.slice(0, listed).map(
          (r, i) => `${i + 1}. ${r.proved ? '[proved] ' : '[not found] '}${r.sequences}×${
              r.replay ? '' : ` at ${r.stage}`}: ${r.step}: ${r.reason}`);
      if (answer.rejections.length > listed)
        lines.push(`... and ${answer.rejections.length - listed} more`);
      setStatus(heading + '\n' + lines.join('\n'), 'error');
      showState(answer.summary);
    } else {
      setStatus('the preliminary checks reject the goals', 'error');
      showState(null);
    }
  } catch (error) {
    setStatus(error.message, 'error');
  }
  ui.planButton.disabled = false;
}

function savePlan() {
  const blob = new Blob([JSON.stringify(plan(), null, 1)], {type: 'application/json'});
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = `${state.scene.name}.plan.json`;
  link.click();
  URL.revokeObjectURL(link.href);
}

// ---------------------------------------------------------------------------------------------
// Setting goals with the mouse

function objectUnder(point) {
  const shown = shownState(time);
  // Goal outlines first: they are what one edits.
  for (const object of state.scene.objects)
    if (object.goal && insidePolygon(point, transform(object.polygon, object.goal)))
      return {object, pose: object.goal};
  for (const object of state.scene.objects) {
    const pose = shown.objects[object.name];
    if (insidePolygon(point, transform(object.polygon, pose))) return {object, pose};
  }
  return null;
}

function eventPoint(event) {
  const box = canvas.getBoundingClientRect();
  return toWorld(event.clientX - box.left, event.clientY - box.top);
}

canvas.addEventListener('mousedown', (event) => {
  if (!state || exported || event.button !== 0) return;
  const point = eventPoint(event);
  const hit = objectUnder(point);
  if (!hit) return;
  pause();
  drag = {
    object: hit.object.name,
    start: point,
    startPose: hit.pose.slice(),
    pose: hit.pose.slice(),
    rotate: event.shiftKey,
    moved: false,
  };
  canvas.className = 'grabbing';
});

canvas.addEventListener('mousemove', (event) => {
  if (!state || exported) return;
  const point = eventPoint(event);
  if (!drag) {
    canvas.className = objectUnder(point) ? 'grab' : '';
    return;
  }
  const [x0, y0, theta0] = drag.startPose;
  if (drag.rotate) {
    const a0 = Math.atan2(drag.start[1] - y0, drag.start[0] - x0);
    const a1 = Math.atan2(point[1] - y0, point[0] - x0);
    drag.pose = [x0, y0, wrap(theta0 + a1 - a0)];
  } else {
    drag.pose = [x0 + point[0] - drag.start[0], y0 + point[1] - drag.start[1], theta0];
  }
  drag.moved = true;
  draw();
});

window.addEventListener('mouseup', () => {
  if (!drag) return;
  const finished = drag;
  drag = null;
  canvas.className = '';
  if (finished.moved) sendGoal(finished.object, finished.pose); else draw();
});

canvas.addEventListener('dblclick', (event) => {
  if (!state || exported) return;
  const point = eventPoint(event);
  for (const object of state.scene.objects)
    if (object.goal && insidePolygon(point, transform(object.polygon, object.goal)))
      return sendGoal(object.name, null);
});

let wheelTimer = null;
canvas.addEventListener('wheel', (event) => {
  if (!state || exported) return;
  const point = eventPoint(event);
  const object = state.scene.objects.find(
      (o) => o.goal && insidePolygon(point, transform(o.polygon, o.goal)));
  if (!object) return;
  event.preventDefault();
  const step = (event.deltaY < 0 ? 5 : -5) * Math.PI / 180;
  object.goal = [object.goal[0], object.goal[1], wrap(object.goal[2] + step)];
  draw();
  // Send once the wheel rests, not on every notch.
  clearTimeout(wheelTimer);
  wheelTimer = setTimeout(() => sendGoal(object.name, object.goal), 300);
}, {passive: false});

// ---------------------------------------------------------------------------------------------

ui.play.addEventListener('click', () => (playing ? pause() : play()));
ui.time.addEventListener('input', () => { pause(); setTime(Number(ui.time.value)); });
ui.planButton.addEventListener('click', runPlanner);
ui.savePlan.addEventListener('click', savePlan);
window.addEventListener('keydown', (event) => {
  if (event.target.tagName === 'SELECT' || event.target.tagName === 'INPUT') return;
  if (event.code === 'Space') { event.preventDefault(); playing ? pause() : play(); }
});
new ResizeObserver(() => { fitView(); draw(); }).observe(canvas);

// An exported page shows what it holds; planning and editing need `mamp view`.
function showExported() {
  exported = true;
  document.body.classList.add('exported');
  const source = state.scene.source ? ` from ${state.scene.source}` : '';
  setStatus(`exported${source} by mamp view --export: playback only`);
}

(async function start() {
  const inlined = document.getElementById('mamp-data');
  try {
    state = inlined ? JSON.parse(inlined.textContent) : await request('GET', '/api/state');
  } catch (error) {
    setStatus(`cannot reach mamp view: ${error.message}`, 'error');
    return;
  }
  if (inlined) showExported(); else ui.saveScene.href = '/api/scene.yaml';
  const p = state.planning;
  fillPlanners(ui.objectPlanner, p.planners, p.object_planner);
  fillPlanners(ui.armPlanner, p.planners, p.arm_planner);
  ui.parallelize.checked = p.parallelize;
  fitView();
  showState(null);
  // ?t=SECONDS shows that moment of a loaded plan (handy for screenshots).
  const t = Number(new URLSearchParams(location.search).get('t'));
  if (plan() && t > 0) setTime(Math.min(t, makespan()));
})();
