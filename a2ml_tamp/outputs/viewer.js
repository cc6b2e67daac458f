// The a2ml-tamp plan viewer: a small canvas-2D renderer (no WebGL, no libraries, no network).
// Reads the animation payload of a2ml_tamp/outputs/animation.py from <script id="a2ml-data">:
// bodies (shapes in their local frames: boxes, cylinders and capsules along local z,
// spheres), a fixed pose or a track column per body, frame times and packed float32 poses.
// Everything is in the robot's base frame (z up, metres). Meshes are flat-shaded triangles,
// back faces culled, drawn far to near (painter's algorithm); an orbit camera looks at the
// scene. Exposes window.a2mlViewer for scripting (tests, embedding pages).
"use strict";

(function () {
  const payload = JSON.parse(document.getElementById("a2ml-data").textContent);
  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const times = payload.times;
  const frameCount = times.length;
  const tracks = payload.tracks;
  const poses = decodePoses(payload.poses, frameCount * tracks * 7);
  const wrist = payload.wrist;
  const meta = payload.meta;
  const ui = {
    play: document.getElementById("play"),
    slider: document.getElementById("time"),
    clock: document.getElementById("clock"),
    speed: document.getElementById("speed"),
    action: document.getElementById("action"),
    segment: document.getElementById("segment"),
    notation: document.getElementById("notation"),
    title: document.getElementById("title"),
    status: document.getElementById("status"),
  };

  // ------------------------------------------------------------------ data
  function decodePoses(text, expected) {
    const bytes = Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
    const values = new Float32Array(bytes.buffer);
    if (values.length !== expected) {
      throw new Error("pose data holds " + values.length + " numbers, expected " + expected);
    }
    return values;
  }

  // ------------------------------------------------------------------ small vector maths
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const scale = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [
    a[1] * b[2] - a[2] * b[1],
    a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0],
  ];
  const norm = (a) => Math.hypot(a[0], a[1], a[2]);
  const unit = (a) => {
    const n = norm(a) || 1;
    return [a[0] / n, a[1] / n, a[2] / n];
  };

  function quatMatrix(x, y, z, w) {
    // rows of the rotation matrix of unit quaternion (x, y, z, w)
    return [
      [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ];
  }

  function transform(pose, p) {
    const r = pose.R;
    return [
      r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2] + pose.t[0],
      r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2] + pose.t[1],
      r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2] + pose.t[2],
    ];
  }

  // ------------------------------------------------------------------ meshes
  // A mesh is {vertices: [[x, y, z]], faces: [[i, j, k]]}, faces counter-clockwise seen
  // from outside (outward normals by the right-hand rule).
  function boxMesh(size, offset) {
    const [hx, hy, hz] = size.map((v) => v / 2);
    const o = offset || [0, 0, 0];
    const vertices = [];
    for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) {
      vertices.push([o[0] + sx * hx, o[1] + sy * hy, o[2] + sz * hz]);
    }
    // vertex index = 4 * (sx > 0) + 2 * (sy > 0) + (sz > 0)
    const quads = [
      [0, 1, 3, 2], [4, 6, 7, 5], // -x, +x
      [0, 4, 5, 1], [2, 3, 7, 6], // -y, +y
      [0, 2, 6, 4], [1, 5, 7, 3], // -z, +z
    ];
    const faces = [];
    for (const [a, b, c, d] of quads) faces.push([a, b, c], [a, c, d]);
    return { vertices, faces };
  }

  function latheMesh(profile, sides) {
    // surface of revolution about z of profile [[radius, z]] from bottom to top
    const vertices = [];
    const faces = [];
    const ring = [];
    for (const [r, z] of profile) {
      const start = vertices.length;
      if (r < 1e-9) {
        vertices.push([0, 0, z]);
        ring.push({ start, single: true });
        continue;
      }
      for (let k = 0; k < sides; k++) {
        const a = (2 * Math.PI * k) / sides;
        vertices.push([r * Math.cos(a), r * Math.sin(a), z]);
      }
      ring.push({ start, single: false });
    }
    for (let i = 0; i + 1 < ring.length; i++) {
      const lo = ring[i];
      const hi = ring[i + 1];
      for (let k = 0; k < sides; k++) {
        const k1 = (k + 1) % sides;
        const a = lo.single ? lo.start : lo.start + k;
        const b = lo.single ? lo.start : lo.start + k1;
        const c = hi.single ? hi.start : hi.start + k1;
        const d = hi.single ? hi.start : hi.start + k;
        if (!lo.single) faces.push([a, b, c]);
        if (!hi.single) faces.push([a, c, d]);
      }
    }
    return { vertices, faces };
  }

  function cylinderMesh(radius, length) {
    const h = length / 2;
    return latheMesh([[0, -h], [radius, -h], [radius, h], [0, h]], 24);
  }

  function sphereProfile(radius, zCentre, from, to, steps) {
    const out = [];
    for (let i = 0; i <= steps; i++) {
      const a = from + ((to - from) * i) / steps;
      out.push([radius * Math.cos(a), zCentre + radius * Math.sin(a)]);
    }
    return out;
  }

  function sphereMesh(radius) {
    return latheMesh(sphereProfile(radius, 0, -Math.PI / 2, Math.PI / 2, 10), 20);
  }

  function capsuleMesh(radius, length) {
    const h = length / 2;
    const bottom = sphereProfile(radius, -h, -Math.PI / 2, 0, 5);
    const top = sphereProfile(radius, h, 0, Math.PI / 2, 5);
    return latheMesh(bottom.concat(top), 20);
  }

  function meshOf(body) {
    switch (body.shape) {
      case "box": return boxMesh(body.size, body.offset);
      case "cylinder": return cylinderMesh(body.radius, body.length);
      case "sphere": return sphereMesh(body.radius);
      case "capsule": return capsuleMesh(body.radius, body.length);
      default: throw new Error("unknown shape " + body.shape + " of " + body.name);
    }
  }

  function rgb(hex) {
    const v = parseInt(hex.slice(1), 16);
    return [(v >> 16) & 255, (v >> 8) & 255, v & 255];
  }

  const bodies = payload.bodies.map((body) => ({
    name: body.name,
    kind: body.kind,
    mesh: meshOf(body),
    colour: rgb(body.colour),
    track: body.track,
    fixed: body.pose ? poseOf(body.pose, 0) : null,
  }));

  function poseOf(values, offset) {
    const x = values[offset + 3];
    const y = values[offset + 4];
    const z = values[offset + 5];
    const w = values[offset + 6];
    return {
      t: [values[offset], values[offset + 1], values[offset + 2]],
      R: quatMatrix(x, y, z, w),
      hidden: !Number.isFinite(values[offset]),
    };
  }

  // the pose of a track at time t: positions interpolated linearly, rotations by normalised
  // quaternion interpolation between the two frames around t
  function trackPose(track, t) {
    const f = frameAt(t);
    const i = f.index;
    const j = Math.min(i + 1, frameCount - 1);
    const a = (i * tracks + track) * 7;
    const b = (j * tracks + track) * 7;
    const s = f.fraction;
    if (!Number.isFinite(poses[a]) || !Number.isFinite(poses[b])) {
      return poseOf(poses, Number.isFinite(poses[a]) && s < 0.5 ? a : b);
    }
    const sign = poses[a + 3] * poses[b + 3] + poses[a + 4] * poses[b + 4] +
      poses[a + 5] * poses[b + 5] + poses[a + 6] * poses[b + 6] < 0 ? -1 : 1;
    const v = new Array(7);
    for (let k = 0; k < 3; k++) v[k] = poses[a + k] * (1 - s) + poses[b + k] * s;
    for (let k = 3; k < 7; k++) v[k] = poses[a + k] * (1 - s) + sign * poses[b + k] * s;
    const n = Math.hypot(v[3], v[4], v[5], v[6]) || 1;
    for (let k = 3; k < 7; k++) v[k] /= n;
    return poseOf(v, 0);
  }

  function frameAt(t) {
    if (frameCount === 1 || t <= times[0]) return { index: 0, fraction: 0 };
    if (t >= times[frameCount - 1]) return { index: frameCount - 1, fraction: 0 };
    let lo = 0;
    let hi = frameCount - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid;
      else hi = mid;
    }
    return { index: lo, fraction: (t - times[lo]) / (times[hi] - times[lo]) };
  }

  // ------------------------------------------------------------------ scene extent
  function sceneBounds() {
    const low = [Infinity, Infinity, Infinity];
    const high = [-Infinity, -Infinity, -Infinity];
    const grow = (p) => {
      for (let k = 0; k < 3; k++) {
        low[k] = Math.min(low[k], p[k]);
        high[k] = Math.max(high[k], p[k]);
      }
    };
    for (const body of bodies) {
      const pose = body.fixed || trackPose(body.track, times[0]);
      if (pose.hidden) continue;
      for (const v of body.mesh.vertices) grow(transform(pose, v));
    }
    for (let i = 0; i < wrist.length; i += 3) grow([wrist[i], wrist[i + 1], wrist[i + 2]]);
    return { low, high };
  }
  const bounds = sceneBounds();
  const centre = scale(add(bounds.low, bounds.high), 0.5);
  const extent = Math.max(norm(sub(bounds.high, bounds.low)), 0.3);
  const floorZ = bounds.low[2];

  // ------------------------------------------------------------------ camera
  const home = { azimuth: -0.8, elevation: 0.4, distance: 1.5 * extent, target: centre };
  const camera = { ...home, target: centre.slice() };
  const LIGHT = unit([0.4, -0.3, 1.0]);

  function view() {
    const ce = Math.cos(camera.elevation);
    const offset = [
      camera.distance * ce * Math.cos(camera.azimuth),
      camera.distance * ce * Math.sin(camera.azimuth),
      camera.distance * Math.sin(camera.elevation),
    ];
    const eye = add(camera.target, offset);
    const forward = unit(sub(camera.target, eye));
    const right = unit(cross(forward, [0, 0, 1]));
    const up = cross(right, forward);
    const width = canvas.width;
    const height = canvas.height;
    const focal = (0.5 * height) / Math.tan((40 * Math.PI) / 360);
    return {
      eye, forward, right, up, width, height, focal,
      project(p) {
        const d = sub(p, eye);
        const z = dot(d, forward);
        const k = focal / Math.max(z, 1e-3);
        return [width / 2 + k * dot(d, right), height / 2 - k * dot(d, up), z];
      },
    };
  }

  // ------------------------------------------------------------------ drawing
  function shade(colour, normal, v) {
    const toEye = unit(sub(v.eye, normal.at));
    const diffuse = Math.max(0, dot(normal.n, LIGHT));
    const facing = Math.max(0, dot(normal.n, toEye));
    const k = 0.35 + 0.45 * diffuse + 0.25 * facing;
    const c = colour.map((x) => Math.min(255, Math.round(x * k)));
    return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")";
  }

  function line(v, a, b, style, width) {
    const p = v.project(a);
    const q = v.project(b);
    if (p[2] <= 0.01 || q[2] <= 0.01) return;
    ctx.strokeStyle = style;
    ctx.lineWidth = width;
    ctx.beginPath();
    ctx.moveTo(p[0], p[1]);
    ctx.lineTo(q[0], q[1]);
    ctx.stroke();
  }

  function drawGrid(v) {
    const step = extent > 1.5 ? 0.2 : 0.1;
    const half = Math.ceil((0.8 * extent) / step) * step;
    const cx = Math.round(centre[0] / step) * step;
    const cy = Math.round(centre[1] / step) * step;
    for (let s = -half; s <= half + 1e-9; s += step) {
      line(v, [cx + s, cy - half, floorZ], [cx + s, cy + half, floorZ], "rgba(90,100,110,0.25)", 1);
      line(v, [cx - half, cy + s, floorZ], [cx + half, cy + s, floorZ], "rgba(90,100,110,0.25)", 1);
    }
    const o = [0, 0, 0];
    const l = 0.1;
    line(v, o, [l, 0, 0], "#d03030", 2);
    line(v, o, [0, l, 0], "#30a030", 2);
    line(v, o, [0, 0, l], "#3050d0", 2);
  }

  function drawBodies(v, t) {
    const polygons = [];
    for (const body of bodies) {
      const pose = body.fixed || trackPose(body.track, t);
      if (pose.hidden) continue;
      const world = body.mesh.vertices.map((p) => transform(pose, p));
      const screen = world.map((p) => v.project(p));
      for (const [i, j, k] of body.mesh.faces) {
        const a = world[i];
        const b = world[j];
        const c = world[k];
        const n = cross(sub(b, a), sub(c, a));
        if (norm(n) < 1e-12) continue;
        const at = scale(add(add(a, b), c), 1 / 3);
        if (dot(n, sub(v.eye, at)) <= 0) continue; // back face
        const pa = screen[i];
        const pb = screen[j];
        const pc = screen[k];
        if (pa[2] <= 0.01 || pb[2] <= 0.01 || pc[2] <= 0.01) continue;
        polygons.push({
          depth: (pa[2] + pb[2] + pc[2]) / 3,
          points: [pa, pb, pc],
          fill: shade(body.colour, { n: unit(n), at }, v),
        });
      }
    }
    polygons.sort((p, q) => q.depth - p.depth);
    ctx.lineJoin = "round";
    for (const polygon of polygons) {
      const [a, b, c] = polygon.points;
      ctx.fillStyle = polygon.fill;
      ctx.strokeStyle = polygon.fill;
      ctx.lineWidth = 0.8;
      ctx.beginPath();
      ctx.moveTo(a[0], a[1]);
      ctx.lineTo(b[0], b[1]);
      ctx.lineTo(c[0], c[1]);
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
    }
  }

  function drawWristTrail(v, t) {
    const upto = frameAt(t).index;
    ctx.lineWidth = 2;
    for (let pass = 0; pass < 2; pass++) {
      ctx.strokeStyle = pass === 0 ? "rgba(40,60,200,0.18)" : "rgba(40,60,200,0.85)";
      ctx.beginPath();
      const last = pass === 0 ? frameCount - 1 : upto;
      for (let f = 0; f <= last; f++) {
        const p = v.project([wrist[3 * f], wrist[3 * f + 1], wrist[3 * f + 2]]);
        if (f === 0) ctx.moveTo(p[0], p[1]);
        else ctx.lineTo(p[0], p[1]);
      }
      ctx.stroke();
    }
  }

  function render() {
    const v = view();
    ctx.fillStyle = "#f4f6f8";
    ctx.fillRect(0, 0, v.width, v.height);
    drawGrid(v);
    drawBodies(v, state.t);
    drawWristTrail(v, state.t);
  }

  // ------------------------------------------------------------------ plan info
  const actions = payload.actions;

  function current(t) {
    let action = null;
    for (const a of actions) {
      if (a.t_end > a.t_start && t >= a.t_start - 1e-9 && t <= a.t_end + 1e-9) action = a;
    }
    if (!action) return { action: null, segment: null, index: -1 };
    let segment = null;
    let index = -1;
    action.segments.forEach((s, i) => {
      if (t >= s.t_start - 1e-9 && t <= s.t_end + 1e-9) {
        segment = s;
        index = i;
      }
    });
    return { action, segment, index };
  }

  function updateInfo() {
    const start = times[0];
    const end = times[frameCount - 1];
    ui.clock.textContent = (state.t - start).toFixed(2) + " / " + (end - start).toFixed(2) + " s";
    ui.slider.value = String(state.t);
    const now = current(state.t);
    if (!now.action) {
      const geometric = actions.some((a) => a.segments.length > 0);
      ui.action.textContent = geometric ? "between actions" : "no geometric action";
      ui.segment.textContent = "";
      ui.notation.textContent = "";
      return;
    }
    const a = now.action;
    ui.action.textContent = a.label + " " + a.action + (a.type ? "  · type " + a.type : "");
    if (now.segment) {
      const s = now.segment;
      ui.segment.textContent = "segment " + (now.index + 1) + " of " + a.segments.length +
        " · " + s.backend + " · " + s.status + " · " + s.t_start.toFixed(2) + "–" +
        s.t_end.toFixed(2) + " s";
      ui.notation.textContent = s.a2ml;
      ui.notation.title = s.a2ml;
    } else {
      ui.segment.textContent = "";
      ui.notation.textContent = a.a2ml;
    }
  }

  // ------------------------------------------------------------------ playback
  const state = { t: times[0], playing: false, last: null, speed: 1 };

  function setTime(t) {
    state.t = Math.min(Math.max(t, times[0]), times[frameCount - 1]);
    updateInfo();
    render();
  }

  function setPlaying(playing) {
    state.playing = playing && frameCount > 1;
    state.last = null;
    ui.play.textContent = state.playing ? "❚❚ pause" : "▶ play";
    if (state.playing) requestAnimationFrame(tick);
  }

  function tick(now) {
    if (!state.playing) return;
    if (state.last !== null) {
      let t = state.t + ((now - state.last) / 1000) * state.speed;
      if (t > times[frameCount - 1]) t = times[0];
      setTime(t);
    }
    state.last = now;
    requestAnimationFrame(tick);
  }

  ui.play.addEventListener("click", () => setPlaying(!state.playing));
  ui.slider.addEventListener("input", () => setTime(parseFloat(ui.slider.value)));
  ui.speed.addEventListener("change", () => {
    state.speed = parseFloat(ui.speed.value);
  });
  document.addEventListener("keydown", (event) => {
    if (event.target instanceof HTMLSelectElement) return;
    if (event.key === " ") {
      event.preventDefault();
      setPlaying(!state.playing);
    } else if (event.key === "ArrowRight" || event.key === "ArrowLeft") {
      const step = frameCount > 1 ? times[1] - times[0] : 0;
      setTime(state.t + (event.key === "ArrowRight" ? step : -step));
    }
  });

  // orbit: drag; pan: shift-drag or right-drag; zoom: wheel; reset: double-click
  let drag = null;
  canvas.addEventListener("contextmenu", (event) => event.preventDefault());
  canvas.addEventListener("pointerdown", (event) => {
    drag = { x: event.clientX, y: event.clientY, pan: event.shiftKey || event.button === 2 };
    canvas.setPointerCapture(event.pointerId);
  });
  canvas.addEventListener("pointermove", (event) => {
    if (!drag) return;
    const dx = event.clientX - drag.x;
    const dy = event.clientY - drag.y;
    drag.x = event.clientX;
    drag.y = event.clientY;
    if (drag.pan) {
      const v = view();
      const k = camera.distance / v.focal * (window.devicePixelRatio || 1);
      camera.target = add(camera.target, add(scale(v.right, -dx * k), scale(v.up, dy * k)));
    } else {
      camera.azimuth -= dx * 0.008;
      camera.elevation = Math.min(1.5, Math.max(-1.5, camera.elevation + dy * 0.008));
    }
    render();
  });
  canvas.addEventListener("pointerup", () => {
    drag = null;
  });
  canvas.addEventListener("wheel", (event) => {
    event.preventDefault();
    camera.distance *= Math.exp(event.deltaY * 0.001);
    camera.distance = Math.min(20 * extent, Math.max(0.05 * extent, camera.distance));
    render();
  }, { passive: false });
  canvas.addEventListener("dblclick", () => {
    Object.assign(camera, home, { target: centre.slice() });
    render();
  });

  function resize() {
    const ratio = window.devicePixelRatio || 1;
    const box = canvas.getBoundingClientRect();
    canvas.width = Math.max(1, Math.round(box.width * ratio));
    canvas.height = Math.max(1, Math.round(box.height * ratio));
    render();
  }
  window.addEventListener("resize", resize);

  // ------------------------------------------------------------------ start
  ui.title.textContent = meta.robot + (meta.domain ? " — " + meta.domain : "") +
    (meta.problem ? "/" + meta.problem : "");
  ui.status.textContent = meta.status + (meta.verified ? " · verified" : " · NOT verified") +
    (meta.min_clearance !== null && meta.min_clearance !== undefined
      ? " · min clearance " + (1000 * meta.min_clearance).toFixed(1) + " mm" : "") +
    (meta.message ? " · " + meta.message : "");
  ui.slider.min = String(times[0]);
  ui.slider.max = String(times[frameCount - 1]);
  ui.slider.step = "any";
  ui.play.disabled = frameCount < 2;
  resize();
  updateInfo();
  window.a2mlViewer = {
    frames: frameCount,
    bodies: bodies.length,
    duration: times[frameCount - 1] - times[0],
    setTime,
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    state: () => ({ t: state.t, playing: state.playing, ...current(state.t) }),
  };
  console.info("a2ml viewer ready: " + frameCount + " frames, " + bodies.length + " bodies");
})();
