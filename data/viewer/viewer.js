// viewer.js: the icrender viewer's page logic. It long-polls GET /state?after=ID for each new
// image and shows /image.png; navigation posts cameras to POST /camera (one in flight, the
// latest pending one wins). window.viewer exposes what the browser test reads.
'use strict';
(() => {
  const $ = (id) => document.getElementById(id);
  const img = $('view'), dots = $('dots'), stage = $('stage'), note = $('note');
  const v = { shownImageId: 0, state: null, camera: null, imagesShown: 0 };
  window.viewer = v;

  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const mul = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => mul(a, 1 / Math.hypot(a[0], a[1], a[2]));
  // Rotates v about the unit axis by angle (Rodrigues).
  const rotate = (p, axis, angle) => {
    const c = Math.cos(angle), s = Math.sin(angle);
    return add(add(mul(p, c), mul(cross(axis, p), s)), mul(axis, dot(axis, p) * (1 - c)));
  };
  const basis = (cam) => {
    const f = norm(sub(cam.look_at, cam.eye));
    const r = norm(cross(f, cam.up));
    return { f, r, u: cross(r, f) };
  };

  // Camera requests: one in flight; a newer one replaces the pending one.
  let pending = null, inFlight = false;
  function sendCamera(cam) {
    v.camera = cam;
    pending = { eye: cam.eye, look_at: cam.look_at, up: cam.up, fov: cam.fov };
    if (!inFlight) flush();
  }
  async function flush() {
    if (!pending) return;
    const body = JSON.stringify(pending);
    pending = null;
    inFlight = true;
    try {
      const r = await fetch('/camera', { method: 'POST', body, headers: { 'Content-Type': 'application/json' } });
      if (!r.ok) note.textContent = await r.text();
    } catch (e) { note.textContent = 'camera: ' + e; }
    inFlight = false;
    flush();
  }

  function orbit(dx, dy) {
    const cam = v.camera;
    const up = norm(cam.up);
    let off = sub(cam.eye, cam.look_at);
    off = rotate(off, up, -dx * 0.01);
    const pitched = rotate(off, norm(cross(off, up)), dy * 0.01);
    if (Math.abs(dot(norm(pitched), up)) < 0.98) off = pitched;  // never over the pole
    sendCamera({ ...cam, eye: add(cam.look_at, off) });
  }
  function dolly(steps) {
    const cam = v.camera, off = sub(cam.eye, cam.look_at);
    sendCamera({ ...cam, eye: add(cam.look_at, mul(off, Math.pow(1.1, steps))) });
  }
  function fly(key) {
    const cam = v.camera, { f, r, u } = basis(cam);
    const step = Math.hypot(...sub(cam.eye, cam.look_at)) * 0.05;
    const dirs = { w: f, s: mul(f, -1), d: r, a: mul(r, -1), e: u, q: mul(u, -1) };
    const d = dirs[key];
    if (!d) return false;
    const m = mul(d, step);
    sendCamera({ ...cam, eye: add(cam.eye, m), look_at: add(cam.look_at, m) });
    return true;
  }

  let drag = null;
  stage.addEventListener('mousedown', (e) => { drag = { x: e.clientX, y: e.clientY }; stage.style.cursor = 'grabbing'; e.preventDefault(); });
  window.addEventListener('mouseup', () => { drag = null; stage.style.cursor = 'grab'; });
  window.addEventListener('mousemove', (e) => {
    if (!drag || !v.camera) return;
    orbit(e.clientX - drag.x, e.clientY - drag.y);
    drag = { x: e.clientX, y: e.clientY };
  });
  stage.addEventListener('wheel', (e) => { if (v.camera) { dolly(Math.sign(e.deltaY)); e.preventDefault(); } }, { passive: false });
  stage.addEventListener('keydown', (e) => { if (v.camera && fly(e.key.toLowerCase())) e.preventDefault(); });

  // Overlays.
  let records = null, recordsFor = -1;
  async function drawDots() {
    const ctx = dots.getContext('2d');
    ctx.clearRect(0, 0, dots.width, dots.height);
    if (!$('o-records').checked || !v.state) return;
    if (recordsFor !== v.shownImageId) {
      recordsFor = v.shownImageId;
      records = await (await fetch('/records.json')).json();
    }
    const cam = v.state.image_camera || v.state.camera, { f, r, u } = basis(cam);
    const W = dots.width, H = dots.height, t = Math.tan(cam.fov * Math.PI / 360), aspect = W / H;
    ctx.fillStyle = 'rgba(255, 40, 40, 0.8)';
    for (const [x, y, z] of records.records) {
      const d = sub([x, y, z], cam.eye), depth = dot(d, f);
      if (depth <= 0) continue;
      const px = (dot(d, r) / depth / (t * aspect) * 0.5 + 0.5) * W;
      const py = (0.5 - dot(d, u) / depth / t * 0.5) * H;
      ctx.fillRect(px - 1, py - 1, 2, 2);
    }
  }
  $('o-records').addEventListener('change', drawDots);
  for (const id of ['o-image', 'o-spp', 'o-indirect']) $(id).addEventListener('change', () => showImage(v.shownImageId));

  // The image, or the layer the page asked for: samples per pixel, or the indirect part alone
  // (rendered after the last pass; until then the image shows).
  function showImage(id) {
    let layer = '/image.png';
    if ($('o-spp').checked) layer = '/overlay/spp.png';
    if ($('o-indirect').checked) {
      if (v.state && v.state.indirect) layer = '/overlay/indirect.png';
      else fetch('/overlay/indirect.png');  // asks for it: the server renders it after the last pass
    }
    const src = layer + '?i=' + id;
    const next = new Image();
    next.onload = () => {
      img.src = next.src;
      v.shownImageId = id;
      v.imagesShown++;
      img.dataset.imageId = String(id);
      drawDots();
    };
    next.src = src;
  }

  function showState(s) {
    v.state = s;
    for (const k of ['records', 'records_reused', 'records_new', 'lookups'])
      $('c-' + k).textContent = s[k].toLocaleString('en');
    $('c-pass').textContent = s.pass + ' / ' + s.passes + (s.rendering ? ' (rendering ' + s.pass_in_flight + ')' : '');
    $('c-spp').textContent = s.spp;
    $('c-render_s').textContent = s.render_s.toFixed(3);
    $('c-view_s').textContent = s.view_s.toFixed(3);
    $('save').hidden = !s.can_save;
    if (s.cache_note) note.textContent = s.cache_note;
    if (s.error) note.textContent = 'the render stopped: ' + s.error;
  }

  function showSettings(st) {
    $('s-gi').value = st.gi;
    $('s-bounces').value = st.bounces;
    $('s-accuracy').value = +st.accuracy.toFixed(4);
    $('s-noise_threshold').value = +st.noise_threshold.toFixed(4);
  }

  $('apply').addEventListener('click', async () => {
    const body = JSON.stringify({
      gi: $('s-gi').value, bounces: +$('s-bounces').value,
      accuracy: +$('s-accuracy').value, noise_threshold: +$('s-noise_threshold').value,
    });
    const r = await fetch('/settings', { method: 'POST', body });
    note.textContent = r.ok ? (await r.json()).message : await r.text();
  });
  $('save').addEventListener('click', async () => {
    const r = await fetch('/save', { method: 'POST' });
    note.textContent = r.ok ? 'saved ' + (await r.json()).files.join(', ') : await r.text();
  });

  async function poll() {
    let after = 0, indirectShown = false;
    for (;;) {
      try {
        const s = await (await fetch('/state?after=' + after)).json();
        if (!v.camera) { v.camera = s.camera; showSettings(s.settings); img.width = dots.width = s.camera.width; img.height = dots.height = s.camera.height; }
        showState(s);
        if (s.image > after || (s.indirect && !indirectShown && $('o-indirect').checked)) {
          after = s.image;
          indirectShown = s.indirect;
          showImage(s.image);
        }
      } catch (e) {
        note.textContent = 'the server does not answer';
        await new Promise((ok) => setTimeout(ok, 1000));
      }
    }
  }
  poll();
})();
