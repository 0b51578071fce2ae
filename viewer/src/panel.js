// The side panel: the title and subtitle, the legend (one row per path with its visibility box,
// then the static items), the joint table the playback fills in, and the display toggles.
import { $, el, fmt } from './dom.js';
import { OBSTACLE, START, GOAL } from './palette.js';
import { HEIGHT_RAMP } from './point_cloud.js';

/** The title, the subtitle (description and scenario file) and a warning when start or goal did not resolve. */
export function showHeader(data) {
  document.title = data.title || 'apfstar';
  $('title').textContent = data.title || 'apfstar';
  $('subtitle').textContent = [data.description !== data.title ? data.description : '', data.scenario].filter(Boolean).join(' — ');
  if (data.warning) {
    $('warning').textContent = `Start or goal not resolved: ${data.warning}`;
    $('warning').hidden = false;
  }
}

/** Adds a note to the subtitle. */
export function appendSubtitle(text) {
  $('subtitle').textContent = [$('subtitle').textContent, text].filter(Boolean).join(' — ');
}

function buildLegend({ data, influence }, { obstacleMesh, shapes, tracks, cloud }, refresh) {
  const legend = $('legend');
  tracks.forEach((t, i) => {
    const row = el('label', { class: 'item', 'data-path': String(i) });
    const box = el('input', { type: 'checkbox' });
    box.checked = true;
    box.addEventListener('change', () => {
      t.visible = box.checked;
      t.robot.group.visible = t.visible;
      t.trace.visible = t.visible && $('show-trace').checked;
      refresh();
    });
    row.append(box, el('span', { class: 'swatch', style: `background:${t.spec.color}` }));
    const s = t.spec;
    const status = s.success ? 'reached' : s.status || 'not reached';
    row.append(el('span', { class: 'name' }, s.label));
    row.append(el('span', { class: 'meta' }, `${status}, ${t.count.toLocaleString('en')} waypoints` +
      (Number.isFinite(s.min_clearance_m) ? `, min clearance ${fmt(1000 * s.min_clearance_m, 1)} mm` : '')));
    if (s.message) row.title = s.message;
    legend.appendChild(row);
  });
  const staticItem = (color, text, cls = 'swatch') => {
    const row = el('div', { class: 'item' });
    row.append(el('span', { class: cls, style: `background:${color}` }), el('span', { class: 'name' }, text));
    legend.appendChild(row);
  };
  const obstacleCount = (obstacleMesh ? obstacleMesh.count : 0) + shapes.group.children.length;
  if (obstacleCount > 0) staticItem(OBSTACLE, `obstacles (${obstacleCount})`, 'swatch round');
  if (data.start) staticItem(START, 'start', 'swatch round');
  if (data.goal || data.goal_position) staticItem(GOAL, 'goal', 'swatch round');
  if (tracks.length > 0) {
    const row = el('div', { class: 'item scale' });
    row.append(el('span', { class: 'ramp' }), el('span', {}, `link clearance 0 → ≥ d_o = ${fmt(1000 * influence, 0)} mm`));
    legend.appendChild(row);
  }
  if (cloud) staticItem(HEIGHT_RAMP, 'flange positions, low z → high z');
}

/**
 * The joint table: a column per path, a row per joint, then the waypoint and the clearance.
 * show(i, ...) writes path i's column.
 */
function buildJointTable(robot, tracks, influence) {
  const table = $('joints');
  const cells = [];
  const n = robot.joints.length;
  if (tracks.length > 0) {
    const head = el('tr');
    head.append(el('th', {}, ''));
    tracks.forEach((t) => {
      const th = el('th', { title: t.spec.label });
      th.append(el('span', { class: 'swatch', style: `background:${t.spec.color}` }), document.createTextNode(' ' + t.spec.label));
      head.append(th);
    });
    table.appendChild(head);
    const rows = robot.joints.map((j, i) => `q${i + 1} (°)`).concat(['waypoint', 'clearance (mm)']);
    rows.forEach((name) => {
      const tr = el('tr');
      tr.append(el('th', {}, name));
      const r = tracks.map(() => {
        const td = el('td');
        tr.appendChild(td);
        return td;
      });
      cells.push(r);
      table.appendChild(tr);
    });
  } else {
    table.hidden = true;
  }
  return {
    /** Path i at configuration q (rad), waypoint `index` of `count`, its least clearance (m). */
    show(i, q, index, count, minClearance) {
      if (!cells.length) return;
      for (let j = 0; j < n; ++j) cells[j][i].textContent = fmt((q[j] * 180) / Math.PI, 1);
      cells[n][i].textContent = `${index + 1} / ${count}`;
      cells[n + 1][i].textContent = fmt(1000 * minClearance, 1);
      cells[n + 1][i].className = minClearance <= 0 ? 'hit' : minClearance < influence ? 'near' : '';
    },
  };
}

function bindToggles({ data }, { obstacleMesh, shapes, ghosts, tracks }, refresh) {
  const toggle = (id, fn) => $(id).addEventListener('change', (e) => {
    fn(e.target.checked);
    refresh();
  });
  toggle('show-frames', (v) => tracks.forEach((t) => t.robot.setFramesVisible(v)));
  toggle('show-trace', (v) => tracks.forEach((t) => (t.trace.visible = v && t.visible)));
  toggle('show-ghosts', (v) => (ghosts.visible = v));
  toggle('show-obstacles', (v) => {
    if (obstacleMesh) obstacleMesh.visible = v;
    shapes.group.visible = v;
  });
  if (data.mode === 'workspace') {
    $('player').hidden = true;
    $('toggles').hidden = true;
  }
}

/** Fills the panel for the scene (buildWorld()); `refresh` asks for a new frame. The joint table. */
export function buildPanel(ctx, world, refresh) {
  buildLegend(ctx, world, refresh);
  const table = buildJointTable(ctx.robot, world.tracks, ctx.influence);
  bindToggles(ctx, world, refresh);
  return table;
}
