// The motionsynth editor page: open a motion, mark what to synthesise, draw K samples, pick one, download it.

import './style.css';
import * as THREE from 'three';
import { api, maskToArray, rowsToMask, toMotion } from './api.js';
import { Timeline } from './timeline.js';
import { Viewer } from './viewer.js';

const $ = (id) => document.getElementById(id);

// Sample colours; orange and red come last, since orange is the timeline's (and the input's) "to synthesise".
const PALETTE = ['#36c5f0', '#7bd88f', '#c792ea', '#ffcb6b', '#82aaff', '#95e6cb', '#ff9cac', '#b5e550',
  '#59c2ff', '#d4bfff', '#c3e88d', '#89ddff', '#e6b450', '#f07178', '#f78c6c', '#ff7a59'];
const COLOR = {
  given: new THREE.Color('#8d949e'), // given poses in samples: grey, as in the paper's figures
  inputGiven: new THREE.Color('#d9dde3'),
  inputMissing: new THREE.Color('#c2562b'), // dimmed orange: these poses will be replaced
  selected: new THREE.Color('#ffd54a'),
  ghost: new THREE.Color('#6c7480'),
};
const ROW_PARTS = ['head', 'torso', 'left_arm', 'right_arm', 'left_leg', 'right_leg'];
const PART_ORDER = ['upper_body', 'lower_body', ...ROW_PARTS];
const PART_LABEL = {
  head: 'Head', torso: 'Torso', left_arm: 'Left arm', right_arm: 'Right arm', left_leg: 'Left leg',
  right_leg: 'Right leg', upper_body: 'Upper body', lower_body: 'Lower body',
};
const partLabel = (p) => PART_LABEL[p] || p.replace(/_/g, ' ');

const state = {
  info: null,
  source: null, // the motion being edited (see api.toMotion)
  mask: null, // Uint8Array (T * J), 1 = given
  maskSpec: null, // the mask text the mask came from, null once painted by hand
  selection: new Set(),
  samples: [], // [{motion, color}]
  chosen: -1,
  viewMode: 'side',
  showInput: true,
  preset: null,
  playing: false,
  time: 0,
  speed: 1,
  loop: true,
  job: null,
  busy: false,
};

let viewer;
let timeline;

// ------------------------------------------------------------------------------------------------ helpers
function toast(message, kind = 'info') {
  const el = document.createElement('div');
  el.className = `toast ${kind}`;
  el.textContent = message;
  $('toasts').appendChild(el);
  setTimeout(() => el.classList.add('gone'), kind === 'error' ? 7000 : 3500);
  setTimeout(() => el.remove(), kind === 'error' ? 7600 : 4100);
}

function fail(err) {
  console.error(err);
  toast(err.message || String(err), 'error');
}

function allJoints() {
  return [...Array(state.source.J).keys()];
}

function clampInt(value, lo, hi, fallback) {
  const v = Math.round(Number(value));
  return Number.isFinite(v) ? Math.max(lo, Math.min(hi, v)) : fallback;
}

function duration() {
  let d = state.source ? state.source.T / state.source.fps : 0;
  for (const s of state.samples) d = Math.max(d, s.motion.T / s.motion.fps);
  return d;
}

function currentFrame() {
  if (!state.source) return 0;
  return Math.max(0, Math.min(state.source.T - 1, Math.floor(state.time * state.source.fps + 1e-6)));
}

// ------------------------------------------------------------------------------------------------ opening
async function init() {
  viewer = new Viewer($('view3d'), $('viewport'));
  timeline = new Timeline($('timeline'), {
    onScrub: (frame) => seek(frame),
    onPaint: paintRange,
    onLabelClick: (row) => {
      if (row > 0) toggleJoints(timeline.rows[row].joints);
      else state.selection.clear();
      selectionChanged();
    },
    onHover: (h) => {
      if (!h || !state.source) return;
      const row = h.row >= 0 ? timeline.rows[h.row] : null;
      $('hud-hover').textContent = `frame ${h.frame}${row ? ` · ${row.label}` : ''}`;
    },
  });
  bindControls();
  requestAnimationFrame(tick);
  try {
    state.info = await api.info();
    showModel(state.info);
    fillDemos(await api.demos(), state.info);
  } catch (err) {
    fail(err);
  }
}

function showModel(info) {
  const s = info.synthesizer;
  const el = $('model-status');
  if (s.available) {
    el.innerHTML = '';
    const dot = document.createElement('span');
    dot.className = 'dot ok';
    el.append(dot, `Model ${s.skeleton || ''} · ${s.fps ? `${s.fps} fps · ` : ''}${s.actions.length} actions` +
      (s.styles.length ? ` · ${s.styles.length} styles` : ''));
  } else {
    el.innerHTML = '<span class="dot off"></span>Viewer only: no model loaded';
    $('synthesize').disabled = true;
  }
  const fill = (select, names, none) => {
    select.innerHTML = '';
    const opt = new Option(none, '');
    select.add(opt);
    for (const n of names) select.add(new Option(n.replace(/[-_]/g, ' '), n));
    select.disabled = names.length === 0;
  };
  fill($('action'), s.actions, s.actions.length ? 'none' : 'no labels');
  fill($('style'), s.styles, s.styles.length ? 'none' : 'no labels');
  $('samples').max = String(info.limits.max_samples);
}

function fillDemos(demos, info) {
  const select = $('demo-select');
  const groups = new Map();
  for (const d of demos) {
    const label = d.dataset === 'cmu_mocap' ? 'CMU-Mocap (test split)' :
      d.dataset === 'bandai_namco_2' ? 'Bandai-Namco 2 (test ids 007-008)' : d.dataset;
    if (!groups.has(label)) groups.set(label, []);
    groups.get(label).push(d);
  }
  const skeleton = info.synthesizer.skeleton;
  for (const [label, list] of groups) {
    const group = document.createElement('optgroup');
    group.label = label;
    for (const d of list) group.appendChild(new Option(d.name, `demo:${d.id}`));
    select.appendChild(group);
  }
  if (info.synthesizer.available && info.synthesizer.actions.length) {
    const group = document.createElement('optgroup');
    group.label = `Generate with the model${skeleton ? ` (${skeleton})` : ''}`;
    for (const a of info.synthesizer.actions) group.appendChild(new Option(`Generate: ${a.replace(/[-_]/g, ' ')}`, `gen:${a}`));
    select.appendChild(group);
  }
  if (!demos.length) {
    const opt = new Option('(no data root: set MOTIONSYNTH_DATA or --data-root)', '');
    opt.disabled = true;
    select.appendChild(opt);
  }
}

async function openPicked() {
  const value = $('demo-select').value;
  if (!value) {
    toast('Pick a demo clip first (or upload a file).');
    return;
  }
  if (value.startsWith('gen:')) {
    await runJob({ action: value.slice(4), style: $('style').value || null, samples: 1,
      seed: seedValue() }, { openAsInput: true });
    return;
  }
  await withBusy('Opening…', async () => {
    const info = await api.openDemo(value.slice(5));
    await openMotion(info.id);
  });
}

async function uploadFile(file) {
  if (!file) return;
  const limit = state.info ? state.info.limits.max_upload_bytes : Infinity;
  if (file.size > limit) {
    toast(`${file.name} is ${(file.size / 2 ** 20).toFixed(1)} MB; the server takes at most ${(limit / 2 ** 20).toFixed(0)} MB`, 'error');
    return;
  }
  await withBusy(`Uploading ${file.name}…`, async () => {
    const info = await api.upload(file);
    await openMotion(info.id);
    toast(`Opened ${info.name}: ${info.frames} frames at ${info.fps} fps, ${info.joints} joints`);
  });
}

async function withBusy(text, fn) {
  if (state.busy) return;
  state.busy = true;
  $('clip-title').classList.add('loading');
  const previous = $('clip-title').textContent;
  $('clip-title').textContent = text;
  try {
    await fn();
  } catch (err) {
    $('clip-title').textContent = previous;
    fail(err);
  } finally {
    state.busy = false;
    $('clip-title').classList.remove('loading');
  }
}

async function openMotion(id) {
  setSource(toMotion(await api.motion(id)));
}

function setSource(motion) {
  state.source = motion;
  state.mask = new Uint8Array(motion.T * motion.J).fill(1);
  state.maskSpec = 'full';
  state.selection.clear();
  state.samples = [];
  state.chosen = -1;
  state.time = 0;
  state.playing = true;
  const rows = [{ label: 'All joints', joints: [] }];
  const has = (p) => motion.parts[p] && motion.parts[p].length > 0; // a BVH without arms has empty arm parts
  for (const p of ROW_PARTS) if (has(p)) rows.push({ label: partLabel(p), joints: motion.parts[p] });
  for (const p of Object.keys(motion.parts)) {
    if (!PART_ORDER.includes(p) && has(p)) rows.push({ label: partLabel(p), joints: motion.parts[p] });
  }
  timeline.setData(motion.T, motion.J, rows, state.mask);
  $('drop-hint').hidden = true;
  $('clip-title').textContent = motion.name;
  $('clip-title').title = `${motion.T} frames · ${motion.fps} fps · ${motion.J} joints · ${motion.skeleton}`;
  const labels = Object.entries(motion.labels).map(([k, v]) => `${k}: ${v}`).join(' · ');
  $('hud-info').innerHTML = '';
  const line = (text, cls) => {
    const d = document.createElement('div');
    if (cls) d.className = cls;
    d.textContent = text;
    $('hud-info').appendChild(d);
  };
  line(motion.name, 'strong');
  line(`${motion.T} frames · ${motion.fps} fps · ${(motion.T / motion.fps).toFixed(2)} s · ${motion.J} joints (${motion.skeleton})`);
  if (labels) line(labels, 'muted');
  if (motion.labels.action && [...$('action').options].some((o) => o.value === motion.labels.action)) {
    $('action').value = motion.labels.action;
  }
  if (motion.labels.style && [...$('style').options].some((o) => o.value === motion.labels.style)) {
    $('style').value = motion.labels.style;
  }
  const model = state.info && state.info.synthesizer;
  if (model && model.available && model.skeleton && model.skeleton !== motion.skeleton) {
    toast(`This clip's skeleton (${motion.skeleton}) differs from the model's (${model.skeleton}); synthesis may refuse it.`, 'warn');
  }
  buildChips();
  selectionChanged();
  renderSamples();
  rebuildRigs(true);
  maskChanged();
  if (state.preset) selectPreset(state.preset);
}

// ------------------------------------------------------------------------------------------------ 3D scene
function floorLayout(count) {
  // Place side-by-side skeletons across the clip's direction of travel, far enough apart not to touch.
  const m = state.source || state.samples[0]?.motion;
  if (!m || count <= 1) return () => [0, 0, 0];
  const { T, J, positions } = m;
  const root = m.parents.indexOf(-1);
  const dx = positions[((T - 1) * J + root) * 3] - positions[root * 3];
  const dz = positions[((T - 1) * J + root) * 3 + 2] - positions[root * 3 + 2];
  const alongX = Math.abs(dz) >= Math.abs(dx); // travel mostly along z: spread along x
  const axis = alongX ? 0 : 2;
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = axis; i < positions.length; i += 3 * Math.max(1, Math.floor(T / 40))) {
    lo = Math.min(lo, positions[i]);
    hi = Math.max(hi, positions[i]);
  }
  const spacing = Math.max(1.1, Math.min(6, hi - lo + 0.7));
  return (i) => {
    const o = (i - (count - 1) / 2) * spacing;
    return alongX ? [o, 0, 0] : [0, 0, o];
  };
}

function maskAt(mask, maskT, J, frame, fpsRatio, j) {
  const t = Math.max(0, Math.min(maskT - 1, Math.round(frame * fpsRatio)));
  return mask[t * J + j];
}

function rebuildRigs(refit) {
  viewer.clear();
  $('rig-labels').innerHTML = '';
  const src = state.source;
  const items = [];
  const chosen = state.samples[state.chosen];
  const samples = state.viewMode === 'single' ? (chosen ? [chosen] : []) : state.samples;
  const showInput = src && (state.showInput || samples.length === 0);
  if (showInput) items.push({ kind: 'input' });
  for (const s of samples) items.push({ kind: 'sample', sample: s });
  const overlay = state.viewMode !== 'side';
  const place = floorLayout(overlay ? 1 : items.length);
  items.forEach((item, i) => {
    const offset = overlay ? [0, 0, 0] : place(i);
    if (item.kind === 'input') {
      const ghost = samples.length > 0 && overlay;
      viewer.addRig(src, {
        key: 'input',
        offset,
        shadow: !overlay || i === 0,
        opacity: ghost ? 0.35 : 1,
        colorOf: (t, j) => (state.selection.has(j) ? COLOR.selected
          : ghost ? COLOR.ghost : state.mask[t * src.J + j] ? COLOR.inputGiven : COLOR.inputMissing),
        scaleOf: (j) => (state.selection.has(j) ? 1.45 : 1),
      });
      addLabel('input', samples.length ? 'input' : '');
    } else {
      const s = item.sample;
      const m = s.motion;
      const color = new THREE.Color(s.color);
      const mask = m.mask && m.mask.length === m.T * m.J ? m.mask : null;
      const srcMask = !mask && src && src.J === m.J ? state.mask : null;
      const ratio = src ? src.fps / m.fps : 1;
      viewer.addRig(m, {
        key: `sample-${s.index}`,
        offset,
        shadow: !overlay || i === 0, // stacked shadows would make one black disc
        ringColor: s.color,
        colorOf: (t, j) => {
          const given = mask ? mask[t * m.J + j] : srcMask ? maskAt(srcMask, src.T, src.J, t, ratio, j) : 0;
          return given ? COLOR.given : color;
        },
      });
      // Overlaid labels would sit on top of each other: there only the chosen sample is named.
      addLabel(`sample-${s.index}`, overlay && s.index !== state.chosen ? '' : `#${s.index + 1}`, s.color);
    }
  });
  highlightChosen();
  if (viewer.rigs.length) {
    if (refit) {
      // A clip that walks away is watched with the camera following it.
      viewer.follow = viewer.travel() > 1.5;
      $('follow').checked = viewer.follow;
    }
    viewer.frame(viewer.rigs, refit, state.time);
  }
  viewer.update(state.time);
}

function addLabel(key, text, color) {
  const el = document.createElement('div');
  el.className = 'rig-label';
  el.dataset.key = key;
  el.textContent = text;
  if (color) el.style.borderColor = color;
  if (!text) el.hidden = true;
  $('rig-labels').appendChild(el);
}

function highlightChosen() {
  for (const rig of viewer.rigs) rig.ring.visible = rig.key === `sample-${state.chosen}` && state.samples.length > 1;
  for (const el of $('rig-labels').children) el.classList.toggle('chosen', el.dataset.key === `sample-${state.chosen}`);
}

function placeLabels() {
  const labels = $('rig-labels').children;
  viewer.rigs.forEach((rig, i) => {
    const el = labels[i];
    if (!el || el.hidden) return;
    // Above the highest joint of the current pose.
    let top = 0;
    let best = -Infinity;
    const { J, positions } = rig.motion;
    for (let j = 0; j < J; j++) {
      const y = positions[(rig.frame * J + j) * 3 + 1];
      if (y > best) { best = y; top = j; }
    }
    const p = viewer.project(rig, top);
    el.style.transform = `translate(${p.x.toFixed(1)}px, ${(p.y - 30).toFixed(1)}px) translateX(-50%)`;
    el.style.display = p.z > 1 ? 'none' : '';
  });
}

// ------------------------------------------------------------------------------------------------ playback
let last = performance.now();
function tick(now) {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  if (state.playing && (state.source || state.samples.length)) {
    state.time += dt * state.speed;
    const d = duration();
    if (state.time >= d) {
      if (state.loop) state.time %= Math.max(d, 1e-3);
      else {
        state.time = Math.max(0, d - 1e-4);
        state.playing = false;
        updatePlayButton();
      }
    }
  }
  viewer.update(state.time);
  viewer.render();
  placeLabels();
  if (state.source) {
    const f = currentFrame();
    timeline.setFrame(f);
    const text = `${String(f).padStart(String(state.source.T).length, '0')} / ${state.source.T - 1}  ·  ${state.time.toFixed(2)} s`;
    if ($('counter').textContent !== text) $('counter').textContent = text;
  }
  requestAnimationFrame(tick);
}

function seek(frame) {
  if (!state.source) return;
  state.time = (Math.max(0, Math.min(state.source.T - 1, frame)) + 0.5) / state.source.fps;
}

const ICON_PLAY = '<svg viewBox="0 0 16 16"><path d="M4 2.5v11l9-5.5z"/></svg>';
const ICON_PAUSE = '<svg viewBox="0 0 16 16"><path d="M3.5 2.5h3v11h-3zM9.5 2.5h3v11h-3z"/></svg>';

function updatePlayButton() {
  $('play').innerHTML = state.playing ? ICON_PAUSE : ICON_PLAY;
  $('play').classList.toggle('on', state.playing);
}

// ------------------------------------------------------------------------------------------------ mask
function paintRange(row, f0, f1, given) {
  if (!state.source) return;
  const { J } = state.source;
  let joints = timeline.rows[row].joints;
  if (row === 0) joints = state.selection.size ? [...state.selection] : allJoints();
  for (let t = f0; t <= f1; t++) for (const j of joints) state.mask[t * J + j] = given ? 1 : 0;
  state.maskSpec = null;
  maskChanged();
}

function setSelectionMask(given) {
  if (!state.source || !state.selection.size) {
    toast('Select body parts or joints first.');
    return;
  }
  const { T, J } = state.source;
  for (let t = 0; t < T; t++) for (const j of state.selection) state.mask[t * J + j] = given ? 1 : 0;
  state.maskSpec = null;
  maskChanged();
}

function maskChanged() {
  if (!state.source) return;
  timeline.setMask(state.mask);
  const { T, J } = state.source;
  let missing = 0;
  let framesTouched = 0;
  for (let t = 0; t < T; t++) {
    let any = false;
    for (let j = 0; j < J; j++) if (!state.mask[t * J + j]) { missing++; any = true; }
    if (any) framesTouched++;
  }
  const pct = (100 * missing) / (T * J);
  $('mask-summary').textContent = missing === 0
    ? 'Nothing to synthesise yet: pick a task or drag on the timeline.'
    : `${pct.toFixed(pct < 10 ? 1 : 0)}% to synthesise · ${framesTouched} of ${T} frames touched`;
  $('mask-summary').classList.toggle('empty', missing === 0);
  $('mask-spec').value = state.maskSpec && state.maskSpec !== 'full' ? state.maskSpec : '';
  $('mask-spec').placeholder = state.maskSpec === null ? 'painted by hand' : 'mask text, e.g. inbetween:10:30';
}

async function applySpec(spec, { quiet = false } = {}) {
  if (!state.source) {
    if (!quiet) toast('Open a motion first.');
    return;
  }
  spec = spec.trim();
  if (!spec) return;
  try {
    const res = await api.mask(state.source.id, spec, seedValue());
    state.mask = rowsToMask(res.mask, state.source.J);
    state.maskSpec = spec;
    $('mask-spec').classList.remove('bad');
    maskChanged();
  } catch (err) {
    $('mask-spec').classList.add('bad');
    if (!quiet) fail(err);
    else $('mask-summary').textContent = err.message;
  }
}

const PRESETS = {
  predict: {
    fields: (T) => [{ id: 'n', label: 'Given frames', value: Math.max(1, Math.round(T * 0.35)), min: 1, max: T - 1 }],
    spec: (v) => `predict:${v.n}`,
    help: 'The first frames are given; the model continues the motion.',
  },
  inbetween: {
    fields: (T) => [
      { id: 'context', label: 'Context', value: Math.max(1, Math.round(T * 0.3)), min: 1, max: T - 2 },
      { id: 'gap', label: 'Gap', value: Math.max(1, Math.round(T * 0.35)), min: 1, max: T - 2 },
      { id: 'start', label: 'Start', value: 0, min: 0, max: T - 3 },
    ],
    spec: (v) => `inbetween:${v.context}:${v.gap}${v.start ? `@${v.start}` : ''}`,
    help: 'Frames on both sides are given; the gap between them is synthesised.',
  },
  keyframes: {
    fields: (T) => [{ id: 'every', label: 'Every', value: Math.max(2, Math.round(T / 8)), min: 1, max: T - 1 }],
    spec: (v) => `keyframes:${v.every}`,
    help: 'Only key frames are given (and the last frame); the model fills the rest.',
  },
  limb: {
    fields: (T, m) => [
      { id: 'part', label: 'Part', select: Object.keys(m.parts).filter((p) => m.parts[p].length),
        value: m.parts.left_arm && m.parts.left_arm.length ? 'left_arm' : Object.keys(m.parts).find((p) => m.parts[p].length) },
      { id: 'first', label: 'From', value: Math.round(T * 0.25), min: 0, max: T - 1 },
      { id: 'last', label: 'To', value: Math.round(T * 0.75), min: 0, max: T - 1 },
    ],
    spec: (v) => `joints:${v.part}@${Math.min(v.first, v.last)}-${Math.max(v.first, v.last)}`,
    help: 'A body part is missing over a range of frames (a dropped marker set); the rest is given.',
  },
  random: {
    fields: () => [{ id: 'ratio', label: 'Missing', value: 0.5, min: 0, max: 1, step: 0.05 }],
    spec: (v) => `random:${v.ratio}`,
    help: 'A random share of joints and frames is missing (spatio-temporal recovery).',
  },
  generate: {
    fields: () => [],
    spec: () => 'empty',
    help: 'Nothing is given: the model draws the whole clip from the action (and style) label.',
  },
};

function selectPreset(name) {
  state.preset = name;
  for (const b of $('presets').children) b.classList.toggle('on', b.dataset.preset === name);
  const box = $('preset-params');
  box.innerHTML = '';
  if (!state.source) {
    box.textContent = PRESETS[name].help;
    return;
  }
  const preset = PRESETS[name];
  const fields = preset.fields(state.source.T, state.source);
  const help = document.createElement('div');
  help.className = 'muted small help';
  help.textContent = preset.help;
  const inputs = document.createElement('div');
  inputs.className = 'param-inputs';
  for (const f of fields) {
    const label = document.createElement('label');
    label.textContent = f.label;
    let input;
    if (f.select) {
      input = document.createElement('select');
      for (const p of f.select) input.add(new Option(partLabel(p), p));
    } else {
      input = document.createElement('input');
      input.type = 'number';
      input.min = f.min;
      input.max = f.max;
      input.step = f.step || 1;
    }
    input.value = f.value;
    input.dataset.field = f.id;
    input.addEventListener('change', () => applyPreset());
    label.appendChild(input);
    inputs.appendChild(label);
  }
  box.append(inputs, help);
  applyPreset();
}

function presetValues() {
  const values = {};
  for (const el of $('preset-params').querySelectorAll('[data-field]')) {
    values[el.dataset.field] = el.tagName === 'SELECT' ? el.value : Number(el.value);
  }
  return values;
}

function applyPreset() {
  if (!state.preset || !state.source) return;
  applySpec(PRESETS[state.preset].spec(presetValues()), { quiet: false });
}

// ------------------------------------------------------------------------------------------------ body selection
function buildChips() {
  const box = $('part-chips');
  box.innerHTML = '';
  const parts = state.source.parts;
  const names = [...PART_ORDER.filter((p) => parts[p]), ...Object.keys(parts).filter((p) => !PART_ORDER.includes(p))]
    .filter((p) => parts[p].length > 0);
  for (const p of names) {
    const b = document.createElement('button');
    b.className = 'chip';
    b.textContent = partLabel(p);
    b.dataset.part = p;
    b.addEventListener('click', () => {
      toggleJoints(parts[p]);
      selectionChanged();
    });
    box.appendChild(b);
  }
}

function toggleJoints(joints) {
  const all = joints.every((j) => state.selection.has(j));
  for (const j of joints) {
    if (all) state.selection.delete(j);
    else state.selection.add(j);
  }
}

function selectionChanged() {
  if (!state.source) return;
  const sel = state.selection;
  const parts = state.source.parts;
  for (const b of $('part-chips').children) {
    const joints = parts[b.dataset.part];
    b.classList.toggle('on', joints.length > 0 && joints.every((j) => sel.has(j)));
  }
  const exact = Object.keys(parts).filter((p) => parts[p].length === sel.size && parts[p].every((j) => sel.has(j)));
  const names = [...sel].slice(0, 4).map((j) => state.source.jointNames[j]);
  $('selection-text').textContent = sel.size === 0 ? 'No joints selected: the “All joints” row paints every joint'
    : exact.length ? `${partLabel(exact[0])} (${sel.size} joints)`
      : `${sel.size} joint${sel.size > 1 ? 's' : ''}: ${names.join(', ')}${sel.size > 4 ? ', …' : ''}`;
  timeline.activeRows = new Set(timeline.rows.map((r, i) => (i > 0 && r.joints.length && r.joints.every((j) => sel.has(j)) ? i : -1)).filter((i) => i > 0));
  timeline.setRowLabel(0, sel.size ? `Selection (${sel.size})` : 'All joints', []);
  timeline.redrawLayer();
  timeline.draw();
}

// ------------------------------------------------------------------------------------------------ jobs
function seedValue() {
  const v = $('seed').value.trim();
  return v === '' ? null : clampInt(v, 0, 2 ** 32 - 1, null);
}

async function synthesize() {
  if (!state.info || !state.info.synthesizer.available) {
    toast('No model is loaded on this server.', 'error');
    return;
  }
  const samples = clampInt($('samples').value, 1, state.info.limits.max_samples, 1);
  $('samples').value = samples;
  const action = $('action').value || null;
  const style = $('style').value || null;
  if (!state.source) {
    if (!action) {
      toast('Open a motion, or choose an action to generate from.');
      return;
    }
    await runJob({ action, style, samples, seed: seedValue() });
    return;
  }
  const { T, J } = state.source;
  if (state.mask.every((v) => v === 1)) {
    toast('Everything is given: mark what to synthesise first (a task, or drag on the timeline).', 'warn');
    return;
  }
  // A mask text travels as text, except a random one: without a seed the server would draw another mask.
  const exact = state.maskSpec && !state.maskSpec.includes('random');
  const mask = exact ? state.maskSpec : maskToArray(state.mask, T, J);
  await runJob({ motion_id: state.source.id, mask, action, style, samples, seed: seedValue() });
}

async function runJob(request, { openAsInput = false } = {}) {
  if (state.job) {
    toast('A job is already running; cancel it first.');
    return;
  }
  let job;
  try {
    job = await api.createJob(request);
  } catch (err) {
    fail(err);
    return;
  }
  state.job = job;
  $('synthesize').disabled = true;
  $('progress').hidden = false;
  showProgress(job);
  const started = performance.now();
  const deadline = started + 60 * 60 * 1000;
  try {
    while (!['done', 'failed', 'cancelled'].includes(job.state)) {
      if (performance.now() > deadline) throw new Error('the job took more than an hour; it was left running');
      await new Promise((r) => setTimeout(r, job.state === 'queued' ? 400 : 200));
      job = await api.job(job.id);
      showProgress(job);
    }
    if (job.state === 'failed') throw new Error(`Synthesis failed: ${job.error}`);
    if (job.state === 'cancelled') {
      toast(job.message || 'Cancelled.');
      return;
    }
    const motions = await Promise.all(job.samples.map((s) => api.motion(s.id).then(toMotion)));
    if (openAsInput) {
      setSource(motions[0]);
      toast(`Generated ${motions[0].T} frames of ${request.action}`);
      return;
    }
    state.samples = motions.map((motion, i) => ({ motion, color: PALETTE[i % PALETTE.length], index: i }));
    state.chosen = 0;
    if (!state.source) setSource(motions[0]);
    renderSamples();
    state.time = 0;
    rebuildRigs(true);
    state.playing = true;
    updatePlayButton();
    toast(`${motions.length} sample${motions.length > 1 ? 's' : ''} ready in ${((performance.now() - started) / 1000).toFixed(1)} s`);
  } catch (err) {
    fail(err);
  } finally {
    state.job = null;
    $('synthesize').disabled = !(state.info && state.info.synthesizer.available);
    $('progress').hidden = true;
  }
}

function showProgress(job) {
  $('progress-fill').style.width = `${Math.round(job.progress * 100)}%`;
  $('progress-text').textContent = `${job.state === 'queued' ? 'queued' : job.message} · ${job.done}/${job.total}`;
  $('cancel').disabled = ['done', 'failed', 'cancelled'].includes(job.state);
}

async function cancelJob() {
  if (!state.job) return;
  try {
    const job = await api.cancelJob(state.job.id);
    showProgress(job);
  } catch (err) {
    fail(err);
  }
}

// ------------------------------------------------------------------------------------------------ samples
function renderSamples() {
  const list = $('sample-list');
  list.innerHTML = '';
  if (!state.samples.length) {
    list.innerHTML = '<div class="muted">No samples yet. Mark a gap, then Synthesize.</div>';
  }
  state.samples.forEach((s, i) => {
    const card = document.createElement('button');
    card.className = 'sample-card';
    card.dataset.index = String(i);
    card.innerHTML = '<i class="swatch"></i><span class="name"></span><span class="meta"></span>';
    card.querySelector('.swatch').style.background = s.color;
    card.querySelector('.name').textContent = `Sample ${i + 1}`;
    card.querySelector('.meta').textContent = `${s.motion.T} frames · ${s.motion.fps} fps`;
    card.addEventListener('click', () => choose(i));
    list.appendChild(card);
  });
  $('samples-hint').textContent = state.samples.length ? 'click one (or 1–9) to choose' : '';
  updateChosen();
}

function choose(i) {
  if (i < 0 || i >= state.samples.length) return;
  state.chosen = i;
  if (state.viewMode !== 'side') rebuildRigs(false);
  updateChosen();
}

function updateChosen() {
  for (const card of $('sample-list').querySelectorAll('.sample-card')) {
    card.classList.toggle('on', Number(card.dataset.index) === state.chosen);
  }
  const s = state.samples[state.chosen];
  for (const [id, fmt] of [['dl-bvh', 'bvh'], ['dl-npz', 'npz']]) {
    const a = $(id);
    if (s) {
      a.href = api.downloadUrl(s.motion.id, fmt);
      a.setAttribute('download', '');
      a.removeAttribute('aria-disabled');
    } else {
      a.removeAttribute('href');
      a.setAttribute('aria-disabled', 'true');
    }
  }
  $('use-as-input').disabled = !s;
  highlightChosen();
}

// ------------------------------------------------------------------------------------------------ controls
function bindControls() {
  $('file-input').addEventListener('change', (e) => {
    uploadFile(e.target.files[0]);
    e.target.value = '';
  });
  $('open-demo').addEventListener('click', openPicked);
  $('demo-select').addEventListener('keydown', (e) => { if (e.key === 'Enter') openPicked(); });
  const vp = $('viewport');
  vp.addEventListener('dragover', (e) => { e.preventDefault(); vp.classList.add('dropping'); });
  vp.addEventListener('dragleave', () => vp.classList.remove('dropping'));
  vp.addEventListener('drop', (e) => {
    e.preventDefault();
    vp.classList.remove('dropping');
    uploadFile(e.dataTransfer.files[0]);
  });

  for (const b of $('presets').children) b.addEventListener('click', () => selectPreset(b.dataset.preset));
  $('apply-spec').addEventListener('click', () => applySpec($('mask-spec').value));
  $('mask-spec').addEventListener('keydown', (e) => { if (e.key === 'Enter') applySpec($('mask-spec').value); });
  $('sel-missing').addEventListener('click', () => setSelectionMask(false));
  $('sel-given').addEventListener('click', () => setSelectionMask(true));
  $('sel-clear').addEventListener('click', () => { state.selection.clear(); selectionChanged(); });

  $('synthesize').addEventListener('click', synthesize);
  $('cancel').addEventListener('click', cancelJob);
  $('use-as-input').addEventListener('click', () => {
    const s = state.samples[state.chosen];
    if (s) setSource(s.motion);
  });

  for (const b of $('view-mode').children) {
    b.addEventListener('click', () => {
      state.viewMode = b.dataset.mode;
      for (const x of $('view-mode').children) x.classList.toggle('on', x === b);
      rebuildRigs(true);
    });
  }
  $('show-input').addEventListener('change', (e) => { state.showInput = e.target.checked; rebuildRigs(true); });
  $('follow').addEventListener('change', (e) => { viewer.follow = e.target.checked; });
  $('reframe').addEventListener('click', () => viewer.frame(viewer.rigs, true, state.time));

  $('play').addEventListener('click', () => { state.playing = !state.playing; updatePlayButton(); });
  $('to-start').addEventListener('click', () => seek(0));
  $('to-end').addEventListener('click', () => state.source && seek(state.source.T - 1));
  $('step-back').addEventListener('click', () => step(-1));
  $('step-fwd').addEventListener('click', () => step(1));
  $('speed').addEventListener('change', (e) => { state.speed = Number(e.target.value); });
  $('loop').addEventListener('change', (e) => { state.loop = e.target.checked; });
  for (const b of $('brush').children) {
    b.addEventListener('click', () => setBrush(b.dataset.given === '1'));
  }

  // Click (not drag) in the view: choose a sample, or select a joint of the input / the chosen sample.
  let down = null;
  $('view3d').addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY }; });
  $('view3d').addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
    down = null;
    const hit = viewer.pick(e.clientX, e.clientY);
    if (!hit || !state.source) return;
    if (hit.rig.key.startsWith('sample-')) {
      const i = Number(hit.rig.key.slice(7));
      if (i !== state.chosen) {
        choose(i);
        return;
      }
    }
    if (hit.rig.motion.J !== state.source.J) return;
    toggleJoints([hit.joint]);
    selectionChanged();
  });
  let hoverPending = false;
  $('view3d').addEventListener('pointermove', (e) => {
    if (hoverPending || e.buttons) return;
    hoverPending = true;
    requestAnimationFrame(() => {
      hoverPending = false;
      const hit = viewer.pick(e.clientX, e.clientY);
      $('view3d').style.cursor = hit ? 'pointer' : 'grab';
      if (!hit) {
        $('hud-hover').textContent = '';
        return;
      }
      const m = hit.rig.motion;
      const part = ROW_PARTS.find((p) => m.parts[p] && m.parts[p].includes(hit.joint));
      const who = hit.rig.key === 'input' ? 'input' : `sample ${Number(hit.rig.key.slice(7)) + 1}`;
      $('hud-hover').textContent = `${m.jointNames[hit.joint]}${part ? ` · ${partLabel(part)}` : ''} · ${who}`;
    });
  });

  window.addEventListener('keydown', (e) => {
    if (e.target.closest('input, select, textarea')) return;
    if (e.code === 'Space') { e.preventDefault(); state.playing = !state.playing; updatePlayButton(); }
    else if (e.key === 'ArrowLeft') step(e.shiftKey ? -10 : -1);
    else if (e.key === 'ArrowRight') step(e.shiftKey ? 10 : 1);
    else if (e.key === 'Home') seek(0);
    else if (e.key === 'End' && state.source) seek(state.source.T - 1);
    else if (e.key === 'b' || e.key === 'B') setBrush(!timeline.brushGiven);
    else if (e.key === 'f' || e.key === 'F') viewer.frame(viewer.rigs, true, state.time);
    else if (/^[1-9]$/.test(e.key)) choose(Number(e.key) - 1);
    else if (e.key === 'Escape') { state.selection.clear(); selectionChanged(); }
  });
  updatePlayButton();
}

function setBrush(given) {
  timeline.brushGiven = given;
  for (const b of $('brush').children) b.classList.toggle('on', (b.dataset.given === '1') === given);
}

function step(n) {
  if (!state.source) return;
  state.playing = false;
  updatePlayButton();
  seek(currentFrame() + n);
}

// A small read-only window for scripts and the end-to-end test: what is loaded and where each skeleton is drawn.
window.motionsynthEditor = {
  summary: () => ({
    source: state.source ? { id: state.source.id, frames: state.source.T, joints: state.source.J } : null,
    samples: state.samples.map((s) => s.motion.id),
    chosen: state.chosen,
    rigs: viewer ? viewer.rigs.map((r) => r.key) : [],
    playing: state.playing,
    frame: currentFrame(),
    missing: state.mask ? state.mask.reduce((n, v) => n + (v ? 0 : 1), 0) : 0,
    job: state.job ? state.job.id : null,
  }),
  screenBoxes: () => (viewer ? viewer.screenBoxes() : []),
};

init();
