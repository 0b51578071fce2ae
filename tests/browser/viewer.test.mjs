// The viewer page in a real browser (Debian's chromium via playwright-core): it loads from
// file:// with no console errors and no network, holds the expected scene, computes the same
// kinematics as C++, plays, shows its colors; the paper's Experiment II page stays under 2 MB;
// and a 10,000-waypoint page plays, its frame rate measured and printed (never asserted: the
// machine's load decides it).
// Run: ctest --preset release -L browser   (or: node tests/browser/viewer.test.mjs with the
// environment of tests/CMakeLists.txt).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { cpus, loadavg } from 'node:os';
import {
  env, requireBrowserOrSkip, run, launchBrowser, openPage, outDir, decodePng, countHues, hueOf, differingPixels,
} from './support.mjs';

requireBrowserOrSkip();

const scenario = join(env.source, 'scenarios/paper-experiment-2.yaml');
const out = outDir('viewer');
let browser;
let counts;
const pages = {};

before(async () => {
  counts = JSON.parse(run(env.fixtures, ['reports', scenario, out]));
  const view = (name, args) => {
    pages[name] = join(out, `${name}.html`);
    run(env.binary, ['view', ...args, '--out', pages[name]]);
  };
  view('exp2', [join(out, 'apf.json'), join(out, 'apf-astar.json'), '--label', 'classical APF (Fig. 8)', '--label', 'modified APF + A* (Fig. 9)']);
  view('scene', [scenario]);
  view('dense', [join(out, 'dense-10k.json')]);
  pages.workspace = join(out, 'workspace.html');
  run(env.binary, ['workspace', '--samples', '20000', '--seed', '1', '--out', join(out, 'ws'), '--view', pages.workspace]);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
});

test("Experiment II's view.html is one self-contained file under 2 MB", () => {
  const size = statSync(pages.exp2).size;
  console.log(`Experiment II view.html: ${(size / 1024).toFixed(0)} KiB (two paths, ${counts.apf} + ${counts['apf-astar']} waypoints)`);
  assert.ok(size < 2 * 1024 * 1024, `${size} bytes`);
  const html = readFileSync(pages.exp2, 'utf8');
  assert.doesNotMatch(html, /<script[^>]+src=/i, 'no external scripts');
  assert.doesNotMatch(html, /<link[^>]+href=/i, 'no external style sheets');
  assert.doesNotMatch(html, /\bimport\s*\(\s*["']https?:/, 'no remote imports');
});

test('loads from file:// with no console errors and no network, and holds the scene', async () => {
  const { page, errors } = await openPage(browser, pages.exp2);
  const s = await page.evaluate(() => ({ ...window.apfstarScene, paths: window.apfstarScene.paths.map((p) => ({ ...p })) }));
  assert.deepEqual(errors, []);
  assert.deepEqual(browser.external, [], 'requests beyond file://');
  assert.equal(s.webgl, true);
  assert.equal(s.mode, 'paths');
  assert.equal(s.obstacles, 2);
  assert.equal(s.paths.length, 2);
  assert.deepEqual(s.paths.map((p) => p.waypoints), [counts.apf, counts['apf-astar']]);
  assert.deepEqual(s.paths.map((p) => p.label), ['classical APF (Fig. 8)', 'modified APF + A* (Fig. 9)']);
  assert.deepEqual(s.paths.map((p) => p.success), [false, true]);
  assert.equal(s.start, true);
  assert.equal(s.goal, true);
  const legend = await page.locator('#legend .item').allTextContents();
  assert.ok(legend.some((t) => t.includes('classical APF (Fig. 8)') && t.includes('local_minimum')), legend.join(' | '));
  assert.ok(legend.some((t) => t.includes('obstacles (2)')), legend.join(' | '));
  await page.close();
});

test("the page's JavaScript kinematics equals the C++ kinematics within 1e-9 m", async () => {
  // A scenario with a tool, so that every kind of capsule is compared.
  const toolScenario = join(out, 'tool.yaml');
  writeFileSync(toolScenario, 'robot: irb120\nstart: {joints_deg: [0, 0, 0, 0, 0, 0]}\ngoal: {joints_deg: [10, 0, 0, 0, 0, 0]}\n' +
    'tool: {length: 0.1, radius: 0.02, offset: 0.01}\nobstacles:\n  - {center: [0.5, 0.3, 0.6], radius: 0.05}\n');
  const page = join(out, 'tool.html');
  run(env.binary, ['view', toolScenario, '--out', page]);
  const reference = JSON.parse(run(env.fixtures, ['fk', toolScenario, '20240611', '500'])).cases;
  const { page: p, errors } = await openPage(browser, page);
  const js = await p.evaluate((qs) => qs.map((q) => window.apfstarScene.kinematics(q)), reference.map((c) => c.q));
  assert.deepEqual(errors, []);
  let worst = 0;
  reference.forEach((c, i) => {
    assert.equal(js[i].capsules.length, c.capsules.length);
    c.frames.forEach((f, k) => {
      for (const key of ['o', 'x', 'y', 'z']) f[key].forEach((v, a) => (worst = Math.max(worst, Math.abs(v - js[i].frames[k][key][a]))));
    });
    c.capsules.forEach((cap, k) => {
      for (const key of ['a', 'b']) cap[key].forEach((v, a) => (worst = Math.max(worst, Math.abs(v - js[i].capsules[k][key][a]))));
    });
  });
  console.log(`JS vs C++ kinematics, ${reference.length} seeded configurations: largest difference ${worst.toExponential(2)}`);
  assert.ok(worst <= 1e-9, `largest difference ${worst}`);
  await p.close();
});

test('pressing play moves the robot', async () => {
  const { page, errors } = await openPage(browser, pages.exp2);
  const a = decodePng(await page.screenshot());
  const q0 = (await page.evaluate(() => window.apfstarScene.state())).shown.map((s) => s.q);
  await page.click('#play');
  await page.waitForFunction(() => window.apfstarScene.state().fraction > 0.05, null, { timeout: 20000 });
  const state = await page.evaluate(() => window.apfstarScene.state());
  const b = decodePng(await page.screenshot());
  assert.equal(state.playing, true);
  assert.notDeepEqual(state.shown.map((s) => s.q), q0);
  const changed = differingPixels(a, b);
  assert.ok(changed > 500, `only ${changed} pixels changed`);
  await page.click('#play'); // pause
  assert.equal((await page.evaluate(() => window.apfstarScene.state())).playing, false);
  assert.deepEqual(errors, []);
  await page.close();
});

test("a screenshot shows the robots' and the obstacles' colors, and links redden near obstacles", async () => {
  const { page, errors } = await openPage(browser, pages.exp2);
  await page.locator('#scrubber').fill('100000'); // the end: the trapped APF robot faces obstacle 1
  const s = await page.evaluate(() => ({ colors: window.apfstarScene.colors, paths: window.apfstarScene.paths.map((p) => ({ ...p })), state: window.apfstarScene.state() }));
  const shot = await page.screenshot();
  writeFileSync(join(out, 'exp2-end.png'), shot);
  const hues = { obstacle: hueOf(s.colors.obstacle), apf: hueOf(s.paths[0].color), hybrid: hueOf(s.paths[1].color) };
  const n = countHues(decodePng(shot), hues);
  console.log(`pixels by hue at the path's end: ${JSON.stringify(n)} (screenshot ${join(out, 'exp2-end.png')})`);
  assert.ok(n.obstacle > 2000, `obstacle pixels: ${n.obstacle}`);
  assert.ok(n.apf > 300, `classical APF robot pixels: ${n.apf}`);
  assert.ok(n.hybrid > 300, `hybrid robot pixels: ${n.hybrid}`);
  // Clearance coloring: the trapped robot ends 0.02 m from an obstacle, below d_o = 0.15 m.
  const apf = s.state.shown[0];
  assert.ok(apf.clearance_m < 0.05, `clearance ${apf.clearance_m}`);
  assert.ok(apf.link_colors.some((c) => c !== s.paths[0].color), `link colors ${apf.link_colors}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a scenario alone shows the scene with its start and goal', async () => {
  const { page, errors } = await openPage(browser, pages.scene);
  const s = await page.evaluate(() => ({ ...window.apfstarScene }));
  assert.deepEqual(errors, []);
  assert.equal(s.obstacles, 2);
  assert.equal(s.paths.length, 0);
  assert.equal(s.start, true);
  assert.equal(s.goal, true);
  assert.equal(await page.locator('#play').isDisabled(), true);
  await page.close();
});

test('a scenario whose goal is in collision is still shown, with the reason', async () => {
  const bad = join(out, 'bad.yaml');
  writeFileSync(bad, 'start: {joints_deg: [90, 0, 0, 0, 0, 0]}\ngoal: {joints_deg: [0, 0, 0, 0, 0, 0]}\n' +
    'obstacles:\n  - {center: [0.374, 0, 0.63], radius: 0.05}\n');
  const file = join(out, 'bad.html');
  run(env.binary, ['view', bad, '--out', file]);
  const { page, errors } = await openPage(browser, file);
  assert.deepEqual(errors, []);
  const warning = page.locator('#warning');
  assert.equal(await warning.isVisible(), true);
  assert.match(await warning.textContent(), /collision/);
  assert.equal(await page.evaluate(() => window.apfstarScene.obstacles), 1);
  await page.close();
});

test('a cell of exact shapes is drawn shape by shape, each with its name for the hover label', async () => {
  const cell = join(env.source, 'scenarios/cell-example.yaml');
  const outCell = join(out, 'cell');
  run(env.binary, ['plan', cell, '--out', outCell]);
  const { page, errors } = await openPage(browser, join(outCell, 'view.html'));
  const s = await page.evaluate(() => ({ ...window.apfstarScene, shapes: { ...window.apfstarScene.shapes },
    shapeLabels: [...window.apfstarScene.shapeLabels] }));
  assert.deepEqual(errors, []);
  // scenarios/cell-example.yaml: three cuboids, two cylinders, a capsule, a plane, a mesh and the floor.
  assert.deepEqual(s.shapes, { sphere: 0, cuboid: 3, cylinder: 2, capsule: 1, plane: 2, mesh: 1 });
  assert.equal(s.obstacles, 9);
  assert.ok(s.shapeLabels.includes('clamp block (mesh)'), s.shapeLabels.join(' | '));
  assert.ok(s.shapeLabels.includes('table top (cuboid)'), s.shapeLabels.join(' | '));
  assert.ok(s.shapeLabels.includes('floor (plane)'), s.shapeLabels.join(' | '));
  assert.equal(s.paths.length, 1);
  assert.equal(s.paths[0].success, true);
  await page.close();
});

test('a robot placed in the cell (robot_base) is drawn where it stands, the cell where the file puts it', async () => {
  const placed = join(out, 'placed.yaml');
  // The base 0.3 m along x, 0.4 m up, turned 90 degrees about z; a cuboid written in the cell's frame.
  writeFileSync(placed, 'robot_base: {position: [0.3, 0, 0.4], orientation: [0.7071067811865476, 0, 0, 0.7071067811865476]}\n' +
    'start: {joints_deg: [0, 0, 0, 0, 0, 0]}\ngoal: {joints_deg: [10, 0, 0, 0, 0, 0]}\n' +
    'obstacles:\n  - {name: box, cuboid: {center: [0.3, 0.6, 0.5], size: [0.1, 0.1, 0.1]}}\n');
  const html = join(out, 'placed.html');
  run(env.binary, ['view', placed, '--out', html]);
  const { page, errors } = await openPage(browser, html);
  const s = await page.evaluate(() => ({ origins: window.apfstarScene.shapeOrigins.map((o) => [...o]) }));
  assert.deepEqual(errors, []);
  const [x, y, z] = s.origins[0];
  // Read into the base frame by apfstar, drawn back in the cell's frame by the page.
  assert.ok(Math.abs(x - 0.3) < 1e-6 && Math.abs(y - 0.6) < 1e-6 && Math.abs(z - 0.5) < 1e-6, s.origins[0].join(', '));
  await page.close();
});

test("the workspace page shows the sampled point cloud (Fig. 6)", async () => {
  const { page, errors } = await openPage(browser, pages.workspace);
  const s = await page.evaluate(() => ({ ...window.apfstarScene }));
  assert.deepEqual(errors, []);
  assert.equal(s.mode, 'workspace');
  assert.equal(s.points, 20000);
  await page.close();
});

test('a 10,000-waypoint report plays (frames counted; the frame rate printed, not asserted)', async () => {
  const size = statSync(pages.dense).size;
  const { page, errors } = await openPage(browser, pages.dense);
  const s = await page.evaluate(() => window.apfstarScene.paths[0]);
  assert.equal(s.waypoints, 10000);
  // Waits count frames, not seconds: a playback draws at least 32 frames (each advances at most
  // 0.25 s of its 8 s), however slow the machine, so 30 frames always come while playing. The
  // first 10 let the resolution adapt (software GL); the rate is taken over the next 20.
  const frames = () => page.evaluate(() => window.apfstarScene.stats());
  const atLeast = (n) => page.waitForFunction((k) => window.apfstarScene.stats().frames >= k, n, { timeout: 120000 });
  const start = await frames();
  await page.click('#play');
  await atLeast(start.frames + 10);
  const a = await frames();
  await atLeast(a.frames + 20);
  const b = await frames();
  assert.ok(b.frames >= a.frames + 20);
  assert.ok(await page.evaluate(() => window.apfstarScene.state().fraction > 0), 'the playhead did not move');
  const fps = ((b.frames - a.frames) * 1000) / (b.time_ms - a.time_ms);
  const line = `viewer frame rate, 10,000 waypoints, headless chromium, 1280x800 window: ${fps.toFixed(1)} frames/s ` +
    `(renderer ${b.renderer}; antialias ${b.antialias}; pixel ratio while playing ${b.pixel_ratio.toFixed(2)} of ${b.full_pixel_ratio}); ` +
    `page ${(size / 1024).toFixed(0)} KiB; machine load average ${loadavg()[0].toFixed(1)} on ${cpus().length} cores`;
  console.log(line);
  writeFileSync(join(env.out, 'fps.txt'), line + '\n');
  assert.deepEqual(errors, []);
  await page.close();
});
