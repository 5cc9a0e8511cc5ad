// cdpr view: draws the robot, its cables, obstacles, paths, reconfigurations and workspace
// map from the JSON blob `cdpr view` wrote into this page. Every number shown comes from
// the blob (computed by cdpr); this script only draws and formats. three.js is the global
// THREE (bundled beside this script). Lengths in m, tensions in N, angles in rad.
(function () {
  'use strict';

  const started = performance.now();
  const data = JSON.parse(document.getElementById('cdpr-data').textContent);
  const parsed = performance.now();
  const tl = data.timeline;
  const m = data.cables;
  const n = tl.s.length;

  // ---- Colours (CSS hex; the legend uses the same) ----
  const COLOURS = {
    tooClose: '#d0021b', noTension: '#9aa0a6', raw: '#8c8c8c', shortcut: '#1f6fd1',
    otherRaw: '#b9b9b9', otherShortcut: '#17a2b8',
    points: '#1f6fd1', frame: '#3a3f45', reach: '#8e5cc2', anchor: '#222831',
    obstacle: '#9fb0c2', obstacleEdge: '#51606f', platform: '#e0b25a', platformEdge: '#6b5020',
    start: '#2a9d3f', goal: '#d97706',
    verdict: ['#b9bec4', '#1a9850', '#f28e2b', '#c9c9c9', '#6f6f6f'],
  };
  // Viridis at eleven stops: low tension dark blue, high tension yellow.
  const VIRIDIS = ['#440154', '#482475', '#414487', '#355f8d', '#2a788e', '#21918c',
    '#22a884', '#44bf70', '#7ad151', '#bddf26', '#fde725'];
  // Feasible margins: light to dark green.
  const GREENS = ['#c7e9c0', '#a1d99b', '#74c476', '#41ab5d', '#238b45', '#006d2c'];

  function ramp(stops, f) {
    const x = Math.min(1, Math.max(0, f)) * (stops.length - 1);
    const i = Math.min(stops.length - 2, Math.floor(x));
    return new THREE.Color(stops[i]).lerp(new THREE.Color(stops[i + 1]), x - i);
  }
  function cssGradient(stops) {
    return 'linear-gradient(to right, ' + stops.join(', ') + ')';
  }

  // ---- Formatting (numbers from the blob, units on every label) ----
  function fmt(x, digits) {
    return x === null || x === undefined ? '–' : x.toFixed(digits);
  }
  function sig(x) {
    return x === null || x === undefined ? '–' : String(Number(x.toPrecision(4)));
  }
  function vec(v, digits) {
    return '(' + v.map((x) => fmt(x, digits)).join(', ') + ')';
  }
  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
    }
    for (const c of children || []) e.appendChild(c);
    return e;
  }

  // ---- Scene size, for the camera and the thickness of things ----
  const bounds = new THREE.Box3();
  const grow = (p) => bounds.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
  if (data.workspace) { grow(data.workspace.min); grow(data.workspace.max); }
  for (const set of data.anchor_sets) set.forEach(grow);
  for (const r of data.reach || []) { grow(r.min); grow(r.max); }
  tl.position.forEach(grow);
  const size = bounds.getSize(new THREE.Vector3()).length() || 1;
  const centre = bounds.getCenter(new THREE.Vector3());
  const up = new THREE.Vector3().fromArray(data.up);

  // ---- three.js scene ----
  const container = document.getElementById('view');
  let renderer = null;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    document.getElementById('message').textContent =
      'This browser cannot draw WebGL (' + e.message + '); the numbers are in the panel.';
  }
  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#f4f5f7');
  const camera = new THREE.PerspectiveCamera(40, 1, size / 500, size * 20);
  camera.up.copy(up);
  scene.add(new THREE.AmbientLight('#ffffff', 1.6));
  const sun = new THREE.DirectionalLight('#ffffff', 1.8);
  sun.position.copy(centre).addScaledVector(up, size).add(new THREE.Vector3(size, -size, 0));
  scene.add(sun);

  const v3 = (p) => new THREE.Vector3(p[0], p[1], p[2]);
  function lines(pairs, colour, dashed) {
    const g = new THREE.BufferGeometry().setFromPoints(pairs);
    const mat = dashed
      ? new THREE.LineDashedMaterial({ color: colour, dashSize: size / 80, gapSize: size / 120 })
      : new THREE.LineBasicMaterial({ color: colour });
    const l = new THREE.LineSegments(g, mat);
    if (dashed) l.computeLineDistances();
    return l;
  }
  function polyline(points, colour, dashed) {
    const pairs = [];
    for (let i = 1; i < points.length; i++) pairs.push(v3(points[i - 1]), v3(points[i]));
    return lines(pairs, colour, dashed);
  }
  // The twelve edges of an axis-aligned box (also right for a flat reach box).
  function boxEdges(min, max, colour) {
    const c = [];
    for (let i = 0; i < 8; i++) {
      c.push(new THREE.Vector3(i & 1 ? max[0] : min[0], i & 2 ? max[1] : min[1], i & 4 ? max[2] : min[2]));
    }
    const e = [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]];
    return lines(e.flatMap(([a, b]) => [c[a], c[b]]), colour);
  }
  function label(text, at, colour) {
    const canvas = document.createElement('canvas');
    const ctx = canvas.getContext('2d');
    const px = 48;
    ctx.font = px + 'px sans-serif';
    canvas.width = Math.ceil(ctx.measureText(text).width) + 8;
    canvas.height = px + 12;
    ctx.font = px + 'px sans-serif';
    ctx.fillStyle = colour;
    ctx.textBaseline = 'middle';
    ctx.fillText(text, 4, canvas.height / 2);
    const texture = new THREE.CanvasTexture(canvas);
    texture.colorSpace = THREE.SRGBColorSpace;
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
    const h = size / 45;
    sprite.scale.set(h * canvas.width / canvas.height, h, 1);
    sprite.position.copy(at);
    return sprite;
  }

  // The frame (workspace box) and world axes with their labels.
  if (data.workspace) scene.add(boxEdges(data.workspace.min, data.workspace.max, COLOURS.frame));
  const axisLength = size * 0.12;
  const axes = new THREE.AxesHelper(axisLength);
  scene.add(axes);
  ['x (m)', 'y (m)', 'z (m)'].forEach((name, k) => {
    const at = new THREE.Vector3();
    at.setComponent(k, axisLength * 1.25);
    scene.add(label(name, at, '#3a3f45'));
  });

  // Reach boxes.
  const reach = new THREE.Group();
  for (const r of data.reach || []) reach.add(boxEdges(r.min, r.max, COLOURS.reach));
  scene.add(reach);

  // Obstacles.
  const obstacleMaterial = new THREE.MeshStandardMaterial({
    color: COLOURS.obstacle, transparent: true, opacity: 0.55, roughness: 0.8, depthWrite: false,
  });
  const yAxis = new THREE.Vector3(0, 1, 0);
  for (const o of data.obstacles) {
    let geometry;
    const mesh = new THREE.Mesh(undefined, obstacleMaterial);
    if (o.kind === 'box') {
      const h = o.half_extents;
      geometry = new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
      const r = o.rotation;
      mesh.setRotationFromMatrix(new THREE.Matrix4().set(
        r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0, 1));
      mesh.position.copy(v3(o.center));
    } else if (o.kind === 'cylinder' || o.kind === 'capsule') {
      geometry = o.kind === 'cylinder'
        ? new THREE.CylinderGeometry(o.radius, o.radius, o.length, 48)
        : new THREE.CapsuleGeometry(o.radius, o.length, 12, 32);
      mesh.quaternion.setFromUnitVectors(yAxis, v3(o.axis));
      mesh.position.copy(v3(o.center));
    } else if (o.kind === 'sphere') {
      geometry = new THREE.SphereGeometry(o.radius, 32, 16);
      mesh.position.copy(v3(o.center));
    } else if (o.kind === 'convex') {
      geometry = new THREE.ConvexGeometry(o.points.map(v3));
    } else {
      continue;
    }
    mesh.geometry = geometry;
    mesh.renderOrder = 1;
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 25),
      new THREE.LineBasicMaterial({ color: COLOURS.obstacleEdge, transparent: true, opacity: 0.6 }));
    mesh.add(edges);
    scene.add(mesh);
  }

  // Paths (the slider's own in full colour, a plan's beside a run in lighter ones) and
  // the points the slider steps through.
  const own = (p) => p.from === data.source || data.source !== 'run';
  const pathColour = (p) => p.kind === 'raw'
    ? (own(p) ? COLOURS.raw : COLOURS.otherRaw)
    : (own(p) ? COLOURS.shortcut : COLOURS.otherShortcut);
  const pathLines = data.paths.map((p) => {
    const line = polyline(p.points, pathColour(p), p.kind === 'raw');
    scene.add(line);
    return line;
  });
  if (data.path_points.length > 0) {
    const g = new THREE.BufferGeometry().setFromPoints(data.path_points.map(v3));
    scene.add(new THREE.Points(g, new THREE.PointsMaterial({
      color: COLOURS.points, size: 5, sizeAttenuation: false,
    })));
  }
  if (data.task) {
    const marker = (p, colour) => {
      const s = new THREE.Mesh(new THREE.SphereGeometry(size / 150, 16, 8),
        new THREE.MeshBasicMaterial({ color: colour }));
      s.position.copy(v3(p));
      scene.add(s);
    };
    marker(data.task.start, COLOURS.start);
    marker(data.task.goal, COLOURS.goal);
  }

  // The platform: a box centred at platform_box_center in its frame (the collision
  // layer's box, robot.platform.box_center), or a small ball, with the frame's axes.
  const platform = new THREE.Group();
  if (data.platform_box) {
    const b = data.platform_box;
    const g = new THREE.BoxGeometry(b[0], b[1], b[2]);
    const body = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: COLOURS.platform, roughness: 0.6 }));
    const c = data.platform_box_center || [0, 0, 0];
    body.position.set(c[0], c[1], c[2]);
    body.add(new THREE.LineSegments(new THREE.EdgesGeometry(g),
      new THREE.LineBasicMaterial({ color: COLOURS.platformEdge })));
    platform.add(body);
    platform.add(new THREE.AxesHelper(Math.max(b[0], b[1], b[2]) * 0.9));
  } else {
    platform.add(new THREE.Mesh(new THREE.SphereGeometry(size / 100, 24, 12),
      new THREE.MeshStandardMaterial({ color: COLOURS.platform })));
    platform.add(new THREE.AxesHelper(size / 25));
  }
  scene.add(platform);

  // Anchors and cables: one unit cylinder per cable, stretched between anchor and attachment.
  const anchorGeometry = new THREE.SphereGeometry(size / 160, 16, 8);
  const anchorMaterial = new THREE.MeshStandardMaterial({ color: COLOURS.anchor });
  const cableGeometry = new THREE.CylinderGeometry(1, 1, 1, 10, 1, true);
  const cableRadius = size / 500;
  const anchors = [];
  const cables = [];
  for (let i = 0; i < m; i++) {
    const a = new THREE.Mesh(anchorGeometry, anchorMaterial);
    scene.add(a);
    anchors.push(a);
    const c = new THREE.Mesh(cableGeometry, new THREE.MeshBasicMaterial({ color: COLOURS.noTension }));
    scene.add(c);
    cables.push(c);
  }

  // The workspace map as two point clouds: feasible poses coloured by the chosen
  // condition's margin (or the reconfigurable verdict), the others small and grey.
  const map = data.workspace_map;
  const cloud = new THREE.Group();
  let conditionIndex = 0;
  function buildCloud() {
    cloud.clear();
    if (!map) return;
    const cond = map.conditions[conditionIndex];
    const [lo, hi] = cond.range || [0, 1];
    const groups = [[], []];
    const colours = [[], []];
    const n = map.verdict.length;
    for (let i = 0; i < n; i++) {
      const v = map.verdict[i];
      const good = v === 1 || v === 2;
      let colour;
      if (v === 1 && cond.feasible[i]) colour = ramp(GREENS, hi > lo ? (cond.margin[i] - lo) / (hi - lo) : 1);
      else colour = new THREE.Color(COLOURS.verdict[v]);
      const k = good ? 0 : 1;
      groups[k].push(map.positions[3 * i], map.positions[3 * i + 1], map.positions[3 * i + 2]);
      colours[k].push(colour.r, colour.g, colour.b);
    }
    [[6, 1.0], [3, 0.5]].forEach(([px, opacity], k) => {
      if (groups[k].length === 0) return;
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(groups[k], 3));
      g.setAttribute('color', new THREE.Float32BufferAttribute(colours[k], 3));
      cloud.add(new THREE.Points(g, new THREE.PointsMaterial({
        size: px, sizeAttenuation: false, vertexColors: true, transparent: opacity < 1, opacity,
      })));
    });
  }
  buildCloud();
  scene.add(cloud);

  // ---- Camera and controls ----
  // The view looks at the scene's centre from the front, a little from above; the
  // distance fits the scene's bounding sphere into the space the panel and the legend
  // leave free, and the picture's centre is moved into that space.
  let controls = null;
  const home = { position: new THREE.Vector3(), target: centre.clone() };
  const viewDirection = (() => {
    const e1 = new THREE.Vector3(1, 0, 0);
    if (Math.abs(e1.dot(up)) > 0.9) e1.set(0, 1, 0);
    e1.addScaledVector(up, -e1.dot(up)).normalize();
    const e2 = new THREE.Vector3().crossVectors(up, e1);
    return new THREE.Vector3().addScaledVector(e1, 0.8).addScaledVector(e2, -1.0)
      .addScaledVector(up, 0.45).normalize();
  })();
  function freeSpace(w) {
    if (w < 900) return { left: 0, right: 0 };
    const right = (id) => document.getElementById(id).getBoundingClientRect();
    return { left: right('panel').right + 10, right: w - right('legend').left + 10 };
  }
  function fitHome(w, h) {
    const free = freeSpace(w);
    const width = Math.max(0.3 * w, w - free.left - free.right);
    camera.setViewOffset(w, h, (free.right - free.left) / 2, 0, w, h);
    const tanV = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
    const tanH = tanV * width / h;
    const radius = 0.5 * size;
    home.position.copy(centre).addScaledVector(viewDirection, radius / Math.min(tanV, tanH));
  }
  function resetView() {
    camera.position.copy(home.position);
    if (controls) { controls.target.copy(home.target); controls.update(); }
    camera.lookAt(home.target);
    render();
  }

  // ---- The panel ----
  const panel = document.getElementById('panel');
  const playButton = el('button', { id: 'play', text: 'Play', type: 'button' });
  const slider = el('input', { id: 'time', type: 'range', min: '0', max: '1000', value: '0', 'aria-label': 'position along the path' });
  const resetButton = el('button', { id: 'reset', text: 'Reset view', type: 'button' });
  const status = el('div', { id: 'status', class: 'info' });
  const reconf = el('div', { id: 'reconf', class: 'info' });
  const pose = el('div', { id: 'pose', class: 'info' });
  const platformInfo = el('div', { id: 'platform-clearance', class: 'info' });
  const tbody = el('tbody');
  const table = el('table', { id: 'cables' }, [
    el('thead', {}, [el('tr', {}, [
      el('th', { text: 'cable' }), el('th', { text: 'tension (N)' }),
      el('th', { text: 'clearance (m)' }), el('th', { text: 'nearest' })])]),
    tbody]);
  const rows = [];
  for (let i = 0; i < m; i++) {
    const cells = [el('td', { text: String(i + 1) }), el('td'), el('td'), el('td')];
    const row = el('tr', {}, cells);
    tbody.appendChild(row);
    rows.push(cells);
  }
  const what = {
    run: 'run: ' + data.path_points.length + ' points, ' + data.reconfigurations.length + ' reconfigurations',
    plan: 'plan: ' + data.path_points.length + ' waypoints (' + (data.plan_status || '') + ')',
    pose: 'the scene\'s default pose (no path given)',
  }[data.source];
  const layers = el('div', { id: 'layers' });
  function toggle(text, object, checked) {
    const box = el('input', { type: 'checkbox' });
    box.checked = checked;
    object.visible = checked;
    box.addEventListener('change', () => { object.visible = box.checked; render(); });
    layers.appendChild(el('label', {}, [box, document.createTextNode(' ' + text)]));
  }
  data.paths.forEach((p, k) => toggle(p.label, pathLines[k], own(p)));
  if (data.reach) toggle('reach boxes of the anchors', reach, true);
  if (map) {
    toggle('workspace map (' + map.verdict.length + ' poses)', cloud, true);
    const select = el('select', { id: 'condition' });
    map.conditions.forEach((c, k) => select.appendChild(el('option', { value: String(k), text: 'margin: ' + c.name })));
    select.addEventListener('change', () => { conditionIndex = Number(select.value); buildCloud(); updateLegend(); render(); });
    layers.appendChild(select);
  }
  panel.append(
    el('h1', { text: data.title }),
    el('div', { class: 'sub', text: (data.scene_file || '') + ' · ' + what }),
    el('div', { id: 'controls' }, n > 1 ? [playButton, slider, resetButton] : [resetButton]),
    status, reconf, pose, table, platformInfo,
    el('div', { id: 'band', class: 'info', text: (data.obstacles.length
      ? 'safe band lower limit x_lower = ' + data.x_lower + ' m (platform–obstacle) · D_min = ' +
        data.d_min + ' m (cable–obstacle) · ' : '') + 'tensions: ' + data.tension_policy.replace('_', '-') }),
    layers);

  // ---- The legend ----
  const legend = document.getElementById('legend');
  function item(swatch, text) {
    return el('div', { class: 'item' }, [swatch, el('span', { text })]);
  }
  function line(colour, dashed) {
    return el('span', { class: 'swatch' + (dashed ? ' dashed' : ''), style: 'border-top-color:' + colour });
  }
  function dot(colour) {
    return el('span', { class: 'dot', style: 'background:' + colour });
  }
  function updateLegend() {
    legend.textContent = '';
    const range = data.tension_range;
    const tension = el('div', { id: 'legend-tension' }, [
      el('div', { class: 'title', text: 'cable tension (N)' }),
      el('div', { class: 'bar', style: 'background:' + cssGradient(VIRIDIS) }),
      el('div', { class: 'ticks' }, range
        ? [el('span', { class: 'lo', text: sig(range[0]) }),
          el('span', { class: 'mid', text: sig((range[0] + range[1]) / 2) }),
          el('span', { class: 'hi', text: sig(range[1]) })]
        : [el('span', { text: 'no feasible tensions on the path' })]),
    ]);
    legend.append(tension);
    if (data.obstacles.length) legend.append(item(line(COLOURS.tooClose), 'cable closer than D_min = ' + data.d_min + ' m'));
    if (tl.tensions.some((t) => t === null)) legend.append(item(line(COLOURS.noTension), 'no feasible tensions at this pose'));
    for (const p of data.paths) legend.append(item(line(pathColour(p), p.kind === 'raw'), p.label));
    if (data.path_points.length) legend.append(item(dot(COLOURS.points), (data.source === 'run' ? 'run points' : 'waypoints')));
    if (data.task) legend.append(item(dot(COLOURS.start), 'start'), item(dot(COLOURS.goal), 'goal'));
    legend.append(item(dot(COLOURS.anchor), 'anchors'));
    if (data.reach) legend.append(item(line(COLOURS.reach), 'reach boxes'));
    if (data.obstacles.length) legend.append(item(dot(COLOURS.obstacle), 'obstacles (' + data.obstacles.length + ')'));
    legend.append(item(line(COLOURS.frame), 'frame (workspace box)'), el('div', { class: 'item', text: 'axes at the origin: x red, y green, z blue' }));
    if (map) {
      const cond = map.conditions[conditionIndex];
      const unit = cond.unit ? ' (' + cond.unit + ')' : '';
      const counts = map.verdict_names.map((_, v) => map.verdict.filter((x) => x === v).length);
      legend.append(el('div', { id: 'legend-map' }, [
        el('div', { class: 'title', text: 'workspace map: margin of ' + cond.name + unit }),
        el('div', { class: 'bar', style: 'background:' + cssGradient(GREENS) }),
        el('div', { class: 'ticks' }, cond.range
          ? [el('span', { text: sig(cond.range[0]) }), el('span', { text: sig(cond.range[1]) })] : []),
        ...map.verdict_names.map((name, v) => counts[v] > 0
          ? item(dot(v === 1 ? GREENS[3] : COLOURS.verdict[v]), name.replace(/_/g, ' ') + ': ' + counts[v] + ' poses')
          : null).filter(Boolean),
      ]));
    }
  }
  updateLegend();

  // ---- Time ----
  const unitY = new THREE.Vector3(0, 1, 0);
  let current = 0;
  function sampleAt(s) {
    // The sample whose arc-length parameter is nearest to s.
    let lo = 0;
    let hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (tl.s[mid] <= s) lo = mid; else hi = mid;
    }
    return Math.abs(tl.s[hi] - s) < Math.abs(s - tl.s[lo]) ? hi : lo;
  }
  function reconfigurationAt(point) {
    let k = -1;
    data.reconfigurations.forEach((r, j) => { if (r.point <= point) k = j; });
    return k;
  }
  function show(i) {
    current = i;
    const p = tl.position[i];
    const r = tl.rotation[i];
    platform.position.set(p[0], p[1], p[2]);
    platform.setRotationFromMatrix(new THREE.Matrix4().set(
      r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0, 1));
    const set = data.anchor_sets[tl.anchor_set[i]];
    const tensions = tl.tensions[i];
    const range = data.tension_range;
    for (let c = 0; c < m; c++) {
      // The cable runs from where it leaves the frame to where it meets the platform.
      const e = v3(tl.exits[i][c]);
      const b = v3(tl.attachments[i][c]);
      anchors[c].position.copy(v3(set[c]));
      const d = new THREE.Vector3().subVectors(b, e);
      const len = d.length();
      cables[c].position.copy(e).addScaledVector(d, 0.5);
      cables[c].quaternion.setFromUnitVectors(unitY, len > 0 ? d.divideScalar(len) : unitY);
      cables[c].scale.set(cableRadius, len, cableRadius);
      let colour;
      if (tl.too_close[i][c]) colour = new THREE.Color(COLOURS.tooClose);
      else if (!tensions || !range) colour = new THREE.Color(COLOURS.noTension);
      else colour = ramp(VIRIDIS, range[1] > range[0] ? (tensions[c] - range[0]) / (range[1] - range[0]) : 0.5);
      cables[c].material.color.copy(colour);
      const cells = rows[c];
      cells[1].textContent = tensions ? fmt(tensions[c], 2) : 'infeasible';
      cells[2].textContent = fmt(tl.cable_clearance[i][c], 4);
      const o = tl.cable_obstacle[i][c];
      cells[3].textContent = o === null ? '–' : 'obstacles[' + o + ']';
      cells[0].parentNode.className = tl.too_close[i][c] ? 'too-close' : '';
    }
    const e = tl.euler[i];
    pose.textContent = 'platform at ' + vec(p, 4) + ' m; roll, pitch, yaw ' + vec(e, 4) + ' rad';
    const pc = tl.platform_clearance[i];
    platformInfo.textContent = pc === null ? 'no obstacles'
      : 'platform clearance ' + fmt(pc, 4) + ' m (to obstacles[' + tl.platform_obstacle[i] + '])';
    const points = data.path_points.length;
    status.textContent = points > 0
      ? 'point ' + tl.point[i] + ' of 0–' + (points - 1) + ' · ' + fmt(100 * tl.s[i], 1) + ' % of the path length'
      : 'one pose';
    const k = reconfigurationAt(tl.point[i]);
    const total = data.reconfigurations.length;
    reconf.textContent = data.source !== 'run' ? ''
      : k < 0 ? 'initial anchors (' + total + ' reconfigurations along the run)'
        : 'reconfiguration ' + (k + 1) + ' of ' + total + ' at point ' + data.reconfigurations[k].point;
    view.platform = [p[0], p[1], p[2]];
    view.sample = i;
    view.time = tl.s[i];
    slider.value = String(Math.round(tl.s[i] * 1000));
    render();
  }

  // ---- Rendering and interaction ----
  let frames = 0;
  function render() {
    if (!renderer) return;
    renderer.render(scene, camera);
    frames += 1;
    view.frames = frames;
  }
  function resize() {
    const w = window.innerWidth;
    const h = window.innerHeight;
    camera.aspect = w / h;
    fitHome(w, h);
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(w, h);
    render();
  }
  let playing = null;
  function play() {
    if (playing) { playing = null; playButton.textContent = 'Play'; return; }
    const duration = 8000;
    let start = performance.now() - (current === n - 1 ? 0 : tl.s[current] * duration);
    playButton.textContent = 'Pause';
    const step = (now) => {
      if (playing !== step) return;
      const s = Math.min(1, (now - start) / duration);
      show(sampleAt(s));
      if (s < 1) requestAnimationFrame(step);
      else { playing = null; playButton.textContent = 'Play'; }
    };
    playing = step;
    requestAnimationFrame(step);
  }

  const view = {
    cables: m,
    obstacles: data.obstacles.length,
    pathPoints: data.path_points.length,
    reconfigurations: data.reconfigurations.length,
    workspacePoints: map ? map.verdict.length : 0,
    tensionRange: data.tension_range,
    platform: tl.position[0].slice(),
    time: 0,
    sample: 0,
    frames: 0,
    webgl: renderer !== null,
    revision: THREE.REVISION,
    setTime(s) { show(sampleAt(Math.min(1, Math.max(0, Number(s) || 0)))); return this.platform; },
    play,
    resetView,
    profile,
  };

  // Milliseconds per frame: `show` (the panel and the meshes) and the render alone, each
  // waited for by reading one pixel back, and what one frame draws. `{cloud: false}`
  // hides the map.
  function profile(frames, options) {
    if (!renderer) return null;
    const context = renderer.getContext();
    const pixel = new Uint8Array(4);
    const gl = { finish: () => context.readPixels(0, 0, 1, 1, context.RGBA, context.UNSIGNED_BYTE, pixel) };
    const visible = cloud.visible;
    if (options && options.cloud === false) cloud.visible = false;
    const at = current;
    let t = performance.now();
    for (let f = 0; f < frames; f++) { show((at + f) % n); gl.finish(); }
    const showMs = (performance.now() - t) / frames;
    t = performance.now();
    for (let f = 0; f < frames; f++) { renderer.render(scene, camera); gl.finish(); }
    const renderMs = (performance.now() - t) / frames;
    const info = renderer.info.render;
    const result = { show_and_render_ms: showMs, render_ms: renderMs, calls: info.calls,
      triangles: info.triangles, points: info.points, lines: info.lines };
    cloud.visible = visible;
    show(at);
    return result;
  }
  window.cdprView = view;

  if (renderer) {
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(renderer.domElement);
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.addEventListener('change', render);
  }
  playButton.addEventListener('click', play);
  resetButton.addEventListener('click', resetView);
  slider.addEventListener('input', () => {
    playing = null;
    playButton.textContent = 'Play';
    show(sampleAt(Number(slider.value) / 1000));
  });
  window.addEventListener('resize', resize);
  resize();
  resetView();
  show(0);
  const done = performance.now();
  view.timing = { parse_ms: parsed - started, build_ms: done - parsed, script_ms: done - started,
    since_navigation_ms: done };
  view.ready = true;
})();
