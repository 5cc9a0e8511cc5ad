// The browser test of `cdpr view`: writes pages for the fixtures with the real binary,
// opens each from file:// in headless Chromium (no network) and checks what a user would
// see. Run by .ci/browser-test, which installs Chromium and playwright-core first.
//
//   node browser-test.mjs [--cdpr PATH] [--out DIR] [--screenshots DIR] [--measure]
//
// --screenshots DIR  also writes the README's pictures (view_*.png) into DIR
// --measure          also times S4 with its plan and a workspace map of 10^4 poses:
//                    page size, load time, frame rate (prints a JSON line)
import { chromium } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..', '..', '..');
const argv = process.argv.slice(2);
const option = (name, fallback) => {
  const i = argv.indexOf(name);
  return i >= 0 ? argv[i + 1] : fallback;
};
const cdpr = resolve(option('--cdpr', join(root, 'target', 'release', 'cdpr')));
const out = resolve(option('--out', join(root, 'target', 'browser-test')));
const screenshots = option('--screenshots', null);
const measure = argv.includes('--measure');
mkdirSync(out, { recursive: true });

const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const VIEWPORT = { width: 1280, height: 800 };
// A blank canvas has no variance and no pixel off the background; the least drawn page
// seen here (the IPAnema 1 stand-in: thin cables, no obstacle) has a luminance standard
// deviation of 13.7 and 1.3 % of its pixels off the background.
const MIN_STD = 6;
const MIN_DRAWN = 0.005;
// Moving the platform from start to goal changes at least this share of the pixels.
const MIN_CHANGED = 0.001;

const failures = [];
function check(ok, what) {
  console.log((ok ? 'ok    ' : 'FAIL  ') + what);
  if (!ok) failures.push(what);
}
const fixture = (name) => join(root, 'fixtures', name);
const readJson = (file) => JSON.parse(readFileSync(file, 'utf8'));

/** Runs cdpr; returns stdout. `ok` lists the accepted exit codes. */
function run(args, ok = [0]) {
  try {
    return execFileSync(cdpr, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  } catch (e) {
    if (ok.includes(e.status)) return e.stdout;
    throw new Error(`cdpr ${args.join(' ')} exited ${e.status}: ${e.stderr}`);
  }
}

/** Writes `cdpr COMMAND SCENE --json` to OUT/NAME and returns it parsed. */
function output(command, scene, name) {
  const text = run([command, scene, '--json']);
  writeFileSync(join(out, name), text);
  return JSON.parse(text);
}

function view(scene, name, extra) {
  const page = join(out, name + '.html');
  run(['view', scene, ...extra, '-o', page]);
  return page;
}

const profile = mkdtempSync(join(tmpdir(), 'cdpr-view-chromium-'));
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: FLAGS,
  headless: true,
  viewport: VIEWPORT,
});

/** Luminance statistics of a PNG, and the share of pixels that differ from another. */
async function analyse(png, other) {
  const page = await browser.newPage();
  try {
    return await page.evaluate(async ([a, b]) => {
      const load = async (b64) => {
        const img = new Image();
        img.src = 'data:image/png;base64,' + b64;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.width;
        c.height = img.height;
        const ctx = c.getContext('2d');
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height).data;
      };
      const p = await load(a);
      const n = p.length / 4;
      const lum = (d, i) => 0.2126 * d[4 * i] + 0.7152 * d[4 * i + 1] + 0.0722 * d[4 * i + 2];
      let sum = 0;
      let sq = 0;
      const bg = lum(p, 0);
      let drawn = 0;
      for (let i = 0; i < n; i++) {
        const l = lum(p, i);
        sum += l;
        sq += l * l;
        if (Math.abs(l - bg) > 16) drawn++;
      }
      const mean = sum / n;
      const result = { std: Math.sqrt(Math.max(0, sq / n - mean * mean)), drawn: drawn / n };
      if (b) {
        const q = await load(b);
        let changed = 0;
        for (let i = 0; i < n; i++) if (Math.abs(lum(p, i) - lum(q, i)) > 32) changed++;
        result.changed = changed / n;
      }
      return result;
    }, [png.toString('base64'), other ? other.toString('base64') : null]);
  } finally {
    await page.close();
  }
}

/** Opens a page offline; returns the page, its console errors and its requests. */
async function open(file) {
  const page = await browser.newPage();
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('request', (r) => requests.push(r.url()));
  const t0 = Date.now();
  await page.goto('file://' + file);
  await page.waitForFunction(() => window.cdprView && window.cdprView.ready, null, { timeout: 60000 });
  const loadMs = Date.now() - t0;
  return { page, errors, requests, loadMs };
}

/** The canvas alone: a screenshot with the panel and the legend hidden. */
async function canvasShot(page) {
  await page.addStyleTag({ content: '#panel, #legend { visibility: hidden !important; }' });
  const png = await page.screenshot();
  await page.addStyleTag({ content: '#panel, #legend { visibility: visible !important; }' });
  return png;
}

const close = (a, b, tol) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= tol);

/**
 * The checks every page passes: it opens offline without console errors, draws something,
 * counts what the scene and the plan or run hold, and setTime(1) takes the platform to
 * the path's end and changes the picture.
 */
async function testPage(name, file, scene, expected) {
  console.log(`\n# ${name}`);
  const { page, errors, requests, loadMs } = await open(file);
  const v = await page.evaluate(() => ({ ...window.cdprView }));
  check(v.webgl, `${name}: WebGL is available (software rendering)`);
  check(v.cables === scene.robot.cables.length, `${name}: cables ${v.cables} = the scene's ${scene.robot.cables.length}`);
  const obstacles = (scene.obstacles || []).length;
  check(v.obstacles === obstacles, `${name}: obstacles ${v.obstacles} = the scene's ${obstacles}`);
  check(v.pathPoints === expected.pathPoints, `${name}: path points ${v.pathPoints} = ${expected.pathPoints}`);
  check(v.reconfigurations === expected.reconfigurations,
    `${name}: reconfigurations ${v.reconfigurations} = ${expected.reconfigurations}`);
  if (expected.workspacePoints !== undefined) {
    check(v.workspacePoints === expected.workspacePoints,
      `${name}: workspace points ${v.workspacePoints} = ${expected.workspacePoints}`);
  }
  const start = await page.evaluate(() => window.cdprView.setTime(0).slice());
  const first = await canvasShot(page);
  const stats = await analyse(first);
  check(stats.std > MIN_STD && stats.drawn > MIN_DRAWN,
    `${name}: the canvas is drawn (luminance std ${stats.std.toFixed(1)} > ${MIN_STD}, ` +
    `${(100 * stats.drawn).toFixed(1)} % of pixels off the background > ${100 * MIN_DRAWN} %)`);
  if (expected.start) check(close(start, expected.start, 1e-9), `${name}: setTime(0) puts the platform at the start ${JSON.stringify(start)}`);
  if (expected.end) {
    const end = await page.evaluate(() => { window.cdprView.setTime(1); return window.cdprView.platform.slice(); });
    check(close(end, expected.end, 1e-9), `${name}: setTime(1) puts the platform at the path's end ${JSON.stringify(end)}`);
    if (expected.goal) {
      const d = Math.hypot(...end.map((x, i) => x - expected.goal[i]));
      check(d <= expected.goalRadius, `${name}: … which is the task's goal (${d.toExponential(2)} m ≤ goal radius)`);
    }
    const last = await canvasShot(page);
    const diff = await analyse(first, last);
    check(diff.changed > MIN_CHANGED, `${name}: the picture changes from start to end (${(100 * diff.changed).toFixed(2)} % of pixels)`);
  }
  check(errors.length === 0, `${name}: no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  const online = requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:'));
  check(online.length === 0, `${name}: no network requests${online.length ? ': ' + online.join(' ') : ''}`);
  return { page, loadMs };
}

// The three.js the page runs is the one the lock file pins.
const lock = readJson(join(here, 'package-lock.json'));
const threeVersion = lock.packages['node_modules/three'].version;

// --- S1 story with its run: the test ---
const story = fixture('s1_story.json');
const storyScene = readJson(story);
const storyRun = output('run', story, 's1_story_run.json');
const storyPage = view(story, 's1_story_run', ['--run', join(out, 's1_story_run.json')]);
{
  const { page } = await testPage('s1_story --run', storyPage, storyScene, {
    pathPoints: storyRun.points.length,
    reconfigurations: storyRun.reconfigurations,
    start: storyRun.points[0].slice(0, 3),
    end: storyRun.points[storyRun.points.length - 1].slice(0, 3),
    goal: storyScene.task.goal,
    goalRadius: storyScene.planner.goal_radius,
  });
  const revision = await page.evaluate(() => window.cdprView.revision);
  check(`0.${revision}.0` === threeVersion, `three.js r${revision} is the lock file's ${threeVersion}`);
  // The legend shows the tension range, and it covers every tension the run reports.
  const legend = await page.evaluate(() => ({
    title: document.querySelector('#legend-tension .title').textContent,
    lo: Number(document.querySelector('#legend-tension .lo').textContent),
    hi: Number(document.querySelector('#legend-tension .hi').textContent),
  }));
  const tensions = storyRun.segments.flatMap((s) => s.tensions);
  const tMin = Math.min(...storyScene.robot.cables.map((c) => c.t_min));
  const tMax = Math.max(...storyScene.robot.cables.map((c) => c.t_max));
  const lo = Math.min(...tensions);
  const hi = Math.max(...tensions);
  check(legend.title.includes('(N)'), `legend: "${legend.title}" names its unit`);
  check(legend.lo <= lo * (1 + 5e-4) && legend.hi >= hi * (1 - 5e-4),
    `legend: tension range ${legend.lo}…${legend.hi} N covers the run's ${lo.toFixed(3)}…${hi.toFixed(3)} N`);
  check(legend.lo >= tMin * (1 - 5e-4) && legend.hi <= tMax * (1 + 5e-4),
    `legend: tension range lies within the bounds ${tMin}…${tMax} N`);
  // At the end the label names the last reconfiguration and the point it happened at.
  const moved = storyRun.segments.filter((s) => s.reconfigured);
  const label = await page.evaluate(() => document.getElementById('reconf').textContent);
  const want = `reconfiguration ${moved.length} of ${moved.length} at point ${moved[moved.length - 1].index}`;
  check(label === want, `label at the end: "${label}" = "${want}"`);
  // The tensions in the table are the run's at a point after which it did not reconfigure.
  const k = storyRun.segments.findIndex((s, i) => i > 0 && !s.reconfigured && !storyRun.segments[i + 1]?.reconfigured);
  const shown = await page.evaluate((s) => {
    const tl = JSON.parse(document.getElementById('cdpr-data').textContent).timeline;
    const i = tl.point.findIndex((p, j) => p === s && tl.s[j] >= 0);
    window.cdprView.setTime(tl.s[i]);
    return [...document.querySelectorAll('#cables tbody tr')].map((r) => Number(r.children[1].textContent));
  }, k + 1);
  check(close(shown, storyRun.segments[k].tensions, 0.005),
    `table at point ${k + 1}: tensions ${JSON.stringify(shown)} N are the run's (to the 0.01 N shown)`);
  if (screenshots) {
    await page.evaluate(() => window.cdprView.setTime(0.62));
    await page.screenshot({ path: join(screenshots, 'view_s1_story.png') });
  }
  await page.close();
}

// --- Every fixture with the plan `cdpr view --plan` makes (or none without a task) ---
for (const name of ['s1_paper', 's1_reconfigurable', 's1_story', 's2_ipanema1', 's3_blocked', 's4_clutter', 's5_rails', 's6_column']) {
  const file = fixture(name + '.json');
  const scene = readJson(file);
  const hasTask = Boolean(scene.task);
  const plan = hasTask ? output('plan', file, name + '_plan.json') : null;
  const page = view(file, name + '_plan', hasTask ? ['--plan', join(out, name + '_plan.json')] : []);
  const path = plan && plan.path;
  const { page: p } = await testPage(name + (hasTask ? ' --plan' : ''), page, scene, {
    pathPoints: path ? path.length : 0,
    reconfigurations: 0,
    start: path ? path[0] : undefined,
    end: path ? path[path.length - 1] : undefined,
    goal: hasTask ? scene.task.goal : undefined,
    goalRadius: ((scene.planner || {}).goal_radius ?? 0.02),
  });
  if (screenshots && (name === 's3_blocked' || name === 's2_ipanema1')) {
    if (hasTask) await p.evaluate(() => window.cdprView.setTime(0.5));
    await p.screenshot({ path: join(screenshots, `view_${name}.png`) });
  }
  await p.close();
}

// --- S4 with its plan and a workspace map of 10^4 poses: sizes, load time, frame rate ---
/** A map of the shape `cdpr workspace --json` prints, over the scene's workspace box. */
function workspaceMap(scene, nx, ny, nz) {
  const { min, max } = scene.workspace;
  const poses = [];
  const feasible = [];
  const margin = [];
  const centre = min.map((a, k) => (a + max[k]) / 2);
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
    const p = [i / (nx - 1), j / (ny - 1), k / (nz - 1)].map((t, a) => min[a] + t * (max[a] - min[a]));
    poses.push([...p, 0, 0, 0]);
    // A stand-in verdict (this map tests drawing, not the workspace layer): inside an
    // ellipsoid, with the margin its scaled distance from the boundary.
    const r = Math.hypot(...p.map((x, a) => (x - centre[a]) / (0.5 * (max[a] - min[a]))));
    feasible.push(r < 0.9);
    margin.push(Number((100 * (0.9 - r)).toFixed(4)));
  }
  return { poses, conditions: { static: { feasible, margin } }, feasible_fraction: feasible.filter(Boolean).length / poses.length };
}
{
  const file = fixture('s4_clutter.json');
  const scene = readJson(file);
  const map = workspaceMap(scene, 25, 20, 20);
  const mapFile = join(out, 's4_workspace.json');
  writeFileSync(mapFile, JSON.stringify(map));
  const plan = readJson(join(out, 's4_clutter_plan.json'));
  const pageFile = view(file, 's4_clutter_map', ['--plan', join(out, 's4_clutter_plan.json'), '--workspace', mapFile]);
  const { page, loadMs } = await testPage('s4_clutter --plan --workspace (10^4 poses)', pageFile, scene, {
    pathPoints: plan.path.length, reconfigurations: 0, workspacePoints: map.poses.length,
    start: plan.path[0], end: plan.path[plan.path.length - 1], goal: scene.task.goal, goalRadius: 0.02,
  });
  if (measure) {
    const timing = await page.evaluate(() => window.cdprView.timing);
    const fps = await page.evaluate(() => new Promise((done) => {
      const t0 = performance.now();
      let frames = 0;
      const step = (now) => {
        window.cdprView.setTime(((now - t0) / 4000) % 1);
        frames++;
        if (now - t0 < 4000) requestAnimationFrame(step); else done(frames / ((now - t0) / 1000));
      };
      requestAnimationFrame(step);
    }));
    const render = await page.evaluate(() => window.cdprView.profile(40));
    const without = await page.evaluate(() => window.cdprView.profile(40, { cloud: false }));
    const result = {
      page_bytes: statSync(pageFile).size, workspace_json_bytes: statSync(mapFile).size,
      load_ms: loadMs, timing, animated_fps: Number(fps.toFixed(1)), render, render_without_cloud: without,
      viewport: VIEWPORT,
    };
    console.log('measure ' + JSON.stringify(result));
    writeFileSync(join(out, 'measure.json'), JSON.stringify(result, null, 2));
  }
  await page.close();
}

await browser.close();
rmSync(profile, { recursive: true, force: true });
console.log(failures.length ? `\n${failures.length} check(s) failed` : '\nall browser checks passed');
process.exit(failures.length ? 1 : 0);
