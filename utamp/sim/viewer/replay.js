// utamp's replay page: the data in window.UTAMP_REPLAY (utamp/sim/replay.py), drawn with
// three.js. Metres, z up. window.utampReplay lets a test drive it.
(function () {
  "use strict";
  const D = window.UTAMP_REPLAY;
  const T = window.THREE;
  const view = document.getElementById("view");
  const renderer = new T.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.insertBefore(renderer.domElement, view.firstChild);
  const scene = new T.Scene();
  scene.background = new T.Color("#f7f7f5");
  scene.add(new T.HemisphereLight(0xffffff, 0x888888, 0.85));
  const sun = new T.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  function matrixOf(m) {       // 12 numbers: position, rotation row by row
    const M = new T.Matrix4();
    M.set(m[3], m[4], m[5], m[0], m[6], m[7], m[8], m[1], m[9], m[10], m[11], m[2],
          0, 0, 0, 1);
    return M;
  }
  function place(obj, m) {
    obj.matrixAutoUpdate = false;
    obj.matrix.copy(matrixOf(m));
    obj.matrixWorldNeedsUpdate = true;
  }
  function box(size, colour, opacity) {
    const g = new T.BoxGeometry(size[0], size[1], size[2]);
    const mat = new T.MeshLambertMaterial({ color: colour, transparent: opacity < 1,
                                            opacity: opacity });
    const mesh = new T.Mesh(g, mat);
    const edges = new T.LineSegments(new T.EdgesGeometry(g),
                                     new T.LineBasicMaterial({ color: 0x333333 }));
    mesh.add(edges);
    return mesh;
  }

  // the fixed things
  const bounds = new T.Box3();
  for (const s of D.statics) {
    let o;
    if (s.kind === "space") {
      const g = new T.EdgesGeometry(new T.BoxGeometry(s.size[0], s.size[1], s.size[2]));
      o = new T.LineSegments(g, new T.LineDashedMaterial({ color: 0x666666, dashSize: 0.01,
                                                           gapSize: 0.008 }));
      o.computeLineDistances();
    } else {
      o = box(s.size, s.kind === "table" ? "#e9e5dc" : s.colour, s.kind === "wall" ? 0.5 : 1);
    }
    place(o, s.m);
    o.userData.name = s.name;
    scene.add(o);
    o.updateMatrixWorld(true);
    bounds.expandByObject(o);
  }
  // the robot's base (and rail)
  const rb = D.robot_base;
  const base = box([0.12, 0.12, 0.04], "#333333", 1);
  base.position.set(rb[0], rb[1], rb[2] - 0.02);
  scene.add(base);
  if (D.rail) {
    const len = D.rail[1] - D.rail[0];
    const rail = box([0.04, len, 0.01], "#999999", 0.6);
    rail.position.set(rb[0], (D.rail[0] + D.rail[1]) / 2, rb[2] - 0.045);
    scene.add(rail);
  }
  // the objects
  const objects = {};
  for (const [name, o] of Object.entries(D.objects)) {
    const mesh = box(o.size, o.colour, 1);
    mesh.userData.name = name;
    objects[name] = mesh;
    scene.add(mesh);
  }
  // the hand: three boxes, reshaped by its grasp
  const hand = new T.Group();
  hand.matrixAutoUpdate = false;
  scene.add(hand);
  const handParts = [0, 1, 2].map(() => {
    const m = new T.Mesh(new T.BoxGeometry(1, 1, 1),
                         new T.MeshLambertMaterial({ color: D.colours.hand }));
    m.matrixAutoUpdate = false;
    hand.add(m);
    return m;
  });
  // the arm: a tube per link between joint origins
  const armMat = new T.MeshLambertMaterial({ color: D.colours.arm });
  const armLinks = [];
  const armJoints = [];
  const up = new T.Vector3(0, 1, 0);
  function drawArm(points) {
    const n = points ? points.length : 0;
    while (armLinks.length < n - 1) {
      const c = new T.Mesh(new T.CylinderGeometry(0.02, 0.02, 1, 10), armMat);
      armLinks.push(c); scene.add(c);
      const j = new T.Mesh(new T.SphereGeometry(0.028, 12, 8), armMat);
      armJoints.push(j); scene.add(j);
    }
    for (let i = 0; i < armLinks.length; i++) {
      const on = i < n - 1;
      armLinks[i].visible = armJoints[i].visible = on;
      if (!on) continue;
      const a = new T.Vector3(...points[i]), b = new T.Vector3(...points[i + 1]);
      const d = b.clone().sub(a);
      const len = d.length();
      armLinks[i].scale.set(1, Math.max(len, 1e-4), 1);
      armLinks[i].position.copy(a.clone().add(b).multiplyScalar(0.5));
      armLinks[i].quaternion.setFromUnitVectors(up, len > 1e-9 ? d.normalize() : up);
      armJoints[i].position.copy(a);
    }
  }
  // where a failure happened
  let marker = null;
  if (D.failure && D.failure.where) {
    marker = new T.Mesh(new T.SphereGeometry(0.03, 16, 12),
                        new T.MeshBasicMaterial({ color: 0xc62828, transparent: true,
                                                  opacity: 0.55 }));
    marker.position.set(...D.failure.where);
    marker.visible = false;
    scene.add(marker);
  }

  // the state at every frame: objects carried forward from the changes each frame holds
  const F = D.frames.length;
  const poseAt = [];
  {
    let now = {};
    for (const f of D.frames) {
      now = Object.assign({}, now, f.o);
      poseAt.push(now);
    }
  }

  // the camera: from behind the robot's side of the table, looking at the middle of the
  // table, the objects, the base and (with an arm) the height it works at
  for (const f of [D.frames[0], D.frames[D.frames.length - 1]]) {
    if (!f) continue;
    for (const m of Object.values(f.o)) bounds.expandByPoint(new T.Vector3(m[0], m[1], m[2]));
  }
  bounds.expandByPoint(new T.Vector3(rb[0], rb[1], rb[2]));
  if (D.frames.some((f) => f.arm)) bounds.expandByPoint(new T.Vector3(rb[0], rb[1], rb[2] + 0.7));
  if (bounds.isEmpty()) bounds.setFromCenterAndSize(new T.Vector3(0, 0, 0),
                                                    new T.Vector3(1, 1, 0.2));
  const centre = bounds.getCenter(new T.Vector3());
  const extent = bounds.getSize(new T.Vector3());
  centre.z = bounds.min.z + Math.min(extent.z, 0.3) / 2;     // the table top, not the arm
  const span = Math.max(extent.x, extent.y, 0.4);
  const camera = new T.PerspectiveCamera(40, 1, 0.01, 50);
  camera.up.set(0, 0, 1);
  const toRobot = new T.Vector3(rb[0] - centre.x, rb[1] - centre.y, 0);
  if (toRobot.length() < 1e-6) toRobot.set(1, 0, 0);
  toRobot.normalize();
  let radius = 0, azimuth = Math.atan2(toRobot.y, toRobot.x) + 0.3, elevation = 0.85;
  function fit() {            // the whole table in view, across the narrower field
    const v = (camera.fov * Math.PI) / 360;
    const h = Math.atan(Math.tan(v) * camera.aspect);
    radius = (1.15 * span) / (2 * Math.tan(Math.min(v, h)));
  }
  fit();
  function aim() {
    camera.position.set(centre.x + radius * Math.cos(elevation) * Math.cos(azimuth),
                        centre.y + radius * Math.cos(elevation) * Math.sin(azimuth),
                        centre.z + radius * Math.sin(elevation));
    camera.lookAt(centre);
  }
  aim();
  // orbit by dragging, zoom by the wheel
  let drag = null, zoomed = false;
  renderer.domElement.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener("pointerup", () => { drag = null; });
  window.addEventListener("pointermove", (e) => {
    if (!drag) return;
    azimuth -= (e.clientX - drag[0]) * 0.008;
    elevation = Math.min(1.5, Math.max(0.05, elevation + (e.clientY - drag[1]) * 0.008));
    drag = [e.clientX, e.clientY];
    aim(); render();
  });
  renderer.domElement.addEventListener("wheel", (e) => {
    e.preventDefault();
    radius = Math.min(20, Math.max(0.2, radius * Math.exp(e.deltaY * 0.001)));
    zoomed = true;
    aim(); render();
  }, { passive: false });

  // the side panel
  document.getElementById("name").textContent = D.scene;
  document.getElementById("desc").textContent = D.description || "";
  const verdict = document.getElementById("verdict");
  verdict.textContent = D.ok ? "executed as planned" : "failed";
  verdict.className = D.ok ? "ok" : "failed";
  const list = document.getElementById("steps");
  const items = [];
  const firstFrame = D.steps.map(() => -1);
  D.frames.forEach((f, k) => { if (f.s !== null && firstFrame[f.s] < 0) firstFrame[f.s] = k; });
  D.steps.forEach((s, k) => {
    if (k === 0 || D.steps[k - 1].plan !== s.plan) {
      const h = document.createElement("li");
      h.className = "planhead";
      h.textContent = s.plan === 0 ? "plan" : "plan " + s.plan + " (replanned)";
      list.appendChild(h);
    }
    const li = document.createElement("li");
    li.className = "step";
    li.value = k - D.steps.findIndex((t) => t.plan === s.plan) + 1;
    li.textContent = s.text;
    li.addEventListener("click", () => { if (firstFrame[k] >= 0) show(firstFrame[k]); });
    list.appendChild(li);
    items.push(li);
  });
  document.getElementById("legend").innerHTML =
    "<i style='background:" + D.colours.hand + "'></i>hand" +
    (D.frames.some((f) => f.arm) ? "<i style='background:" + D.colours.arm + "'></i>arm (" +
      D.arm_model + ")" : "") +
    "<i style='background:#e66100'></i>push<i style='background:#5e35b1'></i>replan" +
    (D.failure ? "<i style='background:#c62828'></i>failure" : "");
  // marks on the timeline
  const marks = document.getElementById("marks");
  for (const e of D.events) {
    const m = document.createElement("span");
    m.className = e.kind;
    m.title = e.text;
    m.style.left = (F > 1 ? (100 * e.frame) / (F - 1) : 0) + "%";
    marks.appendChild(m);
  }
  const banner = document.getElementById("banner");
  const eventBox = document.getElementById("event");
  const timeline = document.getElementById("timeline");
  timeline.max = String(Math.max(F - 1, 0));
  const frameNo = document.getElementById("frameno");
  const labels = document.getElementById("labels");
  const showNames = document.getElementById("names");
  const labelDivs = {};
  for (const name of Object.keys(objects)) {
    const d = document.createElement("div");
    d.textContent = name;
    labels.appendChild(d);
    labelDivs[name] = d;
  }

  let current = 0;
  function show(k) {
    k = Math.max(0, Math.min(F - 1, k | 0));
    current = k;
    const f = D.frames[k];
    const poses = poseAt[k];
    for (const [name, mesh] of Object.entries(objects)) {
      if (poses[name]) { place(mesh, poses[name]); mesh.visible = true; }
    }
    place(hand, f.h);
    D.hands[f.g].forEach((p, i) => {
      const M = matrixOf(p[1]);
      M.multiply(new T.Matrix4().makeScale(p[0][0], p[0][1], p[0][2]));
      handParts[i].matrix.copy(M);
      handParts[i].matrixWorldNeedsUpdate = true;
    });
    drawArm(f.arm);
    if (f.arm) base.position.set(f.arm[0][0], f.arm[0][1], f.arm[0][2] - 0.02);  // on the rail
    items.forEach((li, i) => li.classList.toggle("now", i === f.s));
    if (f.s !== null && items[f.s]) {
      const li = items[f.s];
      const pane = list.parentElement;
      if (li.offsetTop < pane.scrollTop ||
          li.offsetTop > pane.scrollTop + pane.clientHeight - 40)
        pane.scrollTop = li.offsetTop - pane.clientHeight / 2;
    }
    const atEnd = k === F - 1;
    if (D.failure) {
      const failed = atEnd;
      banner.style.display = failed ? "block" : "none";
      banner.textContent = failed ? "FAILED: " + D.failure.text : "";
      if (marker) marker.visible = failed;
      if (failed && f.s !== null && items[f.s]) items[f.s].classList.add("failed");
    }
    const ev = D.events.filter((e) => e.kind !== "failure" && e.frame <= k && k < e.frame + 60);
    eventBox.style.display = ev.length ? "block" : "none";
    eventBox.textContent = ev.length ? ev[ev.length - 1].text : "";
    timeline.value = String(k);
    frameNo.textContent = (k + 1) + " / " + F;
    render();
  }
  function render() {
    renderer.render(scene, camera);
    const w = renderer.domElement.clientWidth, h = renderer.domElement.clientHeight;
    const v = new T.Vector3();
    for (const [name, d] of Object.entries(labelDivs)) {
      const mesh = objects[name];
      if (!showNames.checked || !mesh.visible) { d.style.display = "none"; continue; }
      v.setFromMatrixPosition(mesh.matrix).project(camera);
      d.style.display = v.z < 1 ? "block" : "none";
      d.style.left = ((v.x + 1) / 2) * w + 6 + "px";
      d.style.top = ((1 - v.y) / 2) * h - 8 + "px";
    }
  }
  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    if (!zoomed) { fit(); aim(); }
    render();
  }
  window.addEventListener("resize", resize);
  showNames.addEventListener("change", render);
  timeline.addEventListener("input", () => { stop(); show(+timeline.value); });

  // playing
  let playing = false, last = 0, acc = 0;
  const playButton = document.getElementById("play");
  const speed = document.getElementById("speed");
  function stop() { playing = false; playButton.textContent = "play"; }
  function tick(t) {
    if (!playing) return;
    acc += ((t - last) / 1000) * +speed.value;
    last = t;
    const n = Math.floor(acc);
    if (n > 0) {
      acc -= n;
      show(current + n);
      if (current >= F - 1) { stop(); return; }
    }
    requestAnimationFrame(tick);
  }
  playButton.addEventListener("click", () => {
    if (playing) { stop(); return; }
    if (current >= F - 1) show(0);
    playing = true; playButton.textContent = "pause"; last = performance.now(); acc = 0;
    requestAnimationFrame(tick);
  });
  document.addEventListener("keydown", (e) => {
    if (e.key === " ") { e.preventDefault(); playButton.click(); }
    if (e.key === "ArrowRight") { stop(); show(current + 1); }
    if (e.key === "ArrowLeft") { stop(); show(current - 1); }
  });

  resize();
  show(0);
  // for tests and scripts: where things are at the frame shown
  window.utampReplay = {
    frames: F,
    steps: D.steps.length,
    show: show,
    state: function () {
      const out = {};
      for (const [name, m] of Object.entries(poseAt[current])) out[name] = m.slice(0, 3);
      return { frame: current, step: D.frames[current].s, objects: out,
               banner: banner.style.display === "block" ? banner.textContent : "" };
    },
    ready: true,
  };
})();
