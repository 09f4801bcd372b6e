// The motionsynth editor page: open a motion, mark what to synthesise, draw K samples, pick one, download it.

import './style.css';
import * as THREE from 'three';
import { api, maskToArray, rowsToMask, toMotion } from './api.js';
import { Timeline, isKeyAt } from './timeline.js';
import { Sidebar } from './sidebar.js';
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
  contact: new THREE.Color('#39ff88'),
};
const ROW_PARTS = ['head', 'torso', 'left_arm', 'right_arm', 'left_leg', 'right_leg'];
const PART_ORDER = ['upper_body', 'lower_body', ...ROW_PARTS];
const PART_LABEL = {
  head: 'Head', torso: 'Torso', left_arm: 'Left arm', right_arm: 'Right arm', left_leg: 'Left leg',
  right_leg: 'Right leg', upper_body: 'Upper body', lower_body: 'Lower body',
};
const partLabel = (p) => PART_LABEL[p] || p.replace(/_/g, ' ');
const TASK_LABEL = { predict: 'prediction', inbetween: 'in-betweening', keyframes: 'key frames', joints: 'limb repair',
  random: 'random', empty: 'generation', generate: 'generation' };
// A foot joint is on the ground when it is at most this high above its own lowest point in the clip and slower
// than this (metres, metres per second).
const CONTACT_HEIGHT = 0.05;
const CONTACT_SPEED = 0.4;
const FOOT = /(foot|toe|ankle|heel)/i;
const MAX_UNDO = 200;
// Clips whose edits (mask, runs, undo history) are kept for when they are opened again; the oldest go first.
const MAX_SESSIONS = 8;

const state = {
  info: null,
  models: [], // GET /api/info's models
  modelName: null, // the model the next job uses
  source: null, // the motion being edited (see api.toMotion)
  clipKey: null, // which clip it is, across openings (see clipKeyOf*): its session in ``sessions``
  mask: null, // Uint8Array (T * J), 1 = given
  maskSpec: null, // the mask text the mask came from, null once painted by hand
  selection: new Set(),
  runs: [], // [{id, label, request, model, seed, temperature, samples: [{motion, color, index, seed}]}]
  run: -1, // the run shown
  chosen: -1, // its chosen sample
  chosenByRun: new Map(), // run id -> chosen sample, for switching between runs
  compareRuns: false,
  viewMode: 'side',
  showInput: true,
  contacts: true,
  preset: null,
  presetValues: null, // the preset's field values the mask was last made from
  range: null, // {a, b} selected on the timeline
  playing: false,
  time: 0,
  speed: 1,
  loop: true,
  job: null,
  busy: false,
  undo: [],
  redo: [],
};
let runCounter = 0;
// clip key -> the edits of a clip that is not open: opening it again brings them back (mask, runs, undo, redo).
const sessions = new Map();

let viewer;
let timeline;
let sidebar;

const samplesOf = (run) => (run ? run.samples : []);
const currentRun = () => state.runs[state.run] || null;
const currentSamples = () => samplesOf(currentRun());

// ------------------------------------------------------------------------------------------------ helpers
let toastCount = 0;
function toast(message, kind = 'info') {
  const el = document.createElement('div');
  el.className = `toast ${kind}`;
  el.dataset.n = String(++toastCount);
  el.textContent = message;
  el.title = 'Click to dismiss';
  el.addEventListener('click', () => el.remove());
  const box = $('toasts');
  box.appendChild(el);
  while (box.children.length > 3) box.firstChild.remove();
  fitToasts();
  const life = kind === 'error' ? 8000 : kind === 'warn' ? 6000 : 3500;
  setTimeout(() => el.classList.add('gone'), life);
  setTimeout(() => el.remove(), life + 600);
}

/** Keep the toasts between the view's tools and its bottom edge: older ones go first when space runs out. */
function fitToasts() {
  const box = $('toasts');
  const vp = $('viewport');
  const top = document.querySelector('.hud-top');
  const below = top && top.offsetHeight ? top.offsetTop + top.offsetHeight + 8 : 8;
  const room = Math.max(40, vp.clientHeight - below - parseFloat(getComputedStyle(box).bottom || '0'));
  box.style.maxHeight = `${room}px`;
  const height = () => [...box.children].reduce((h, c) => h + c.offsetHeight + 6, -6);
  while (box.children.length > 1 && height() > room + 1) box.firstChild.remove();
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

const clamp = (v, lo, hi) => Math.max(lo, Math.min(hi, v));

function duration() {
  let d = state.source ? state.source.T / state.source.fps : 0;
  for (const s of visibleSamples()) d = Math.max(d, s.motion.T / s.motion.fps);
  return d;
}

function currentFrame() {
  if (!state.source) return 0;
  return Math.max(0, Math.min(state.source.T - 1, Math.floor(state.time * state.source.fps + 1e-6)));
}

function isTextField(el) {
  if (!el || !el.tagName) return false;
  if (el.isContentEditable || el.tagName === 'TEXTAREA') return true;
  return el.tagName === 'INPUT' && !['checkbox', 'radio', 'button', 'submit', 'reset', 'range', 'color', 'file']
    .includes(el.type);
}

const random32 = () => Math.floor(Math.random() * 2 ** 32);

// ------------------------------------------------------------------------------------------------ models
function modelByName(name) {
  return state.models.find((m) => m.name === name) || null;
}

/** The models the next job may use: those that take the open clip, else (generation) every usable one. */
function fittingModels() {
  if (!state.source) return state.models.filter((m) => m.available);
  return (state.source.models || []).map(modelByName).filter((m) => m && m.available);
}

function fillModelPicker() {
  const select = $('model');
  select.innerHTML = '';
  const list = fittingModels();
  for (const m of list) {
    select.add(new Option(`${m.name} · ${m.skeleton || '?'}${m.fps ? ` · ${m.fps} fps` : ''}`, m.name));
  }
  if (!list.length) {
    select.add(new Option(state.models.length ? 'no model fits this clip' : 'no model loaded', ''));
    select.disabled = true;
    state.modelName = null;
  } else {
    select.disabled = false;
    if (!list.some((m) => m.name === state.modelName)) state.modelName = list[0].name;
    select.value = state.modelName;
  }
  modelChanged();
}

function fillLabels(model) {
  const fill = (select, names, prefer) => {
    const keep = [select.value, ...prefer].find((v) => v && names.includes(v)) || '';
    select.innerHTML = '';
    select.add(new Option(names.length ? 'none' : 'no labels', ''));
    for (const n of names) select.add(new Option(n.replace(/[-_]/g, ' '), n));
    select.disabled = names.length === 0;
    select.value = keep;
  };
  const labels = state.source ? state.source.labels : {};
  fill($('action'), model ? model.actions : [], [labels.action]);
  fill($('style'), model ? model.styles : [], [labels.style]);
}

function modelChanged() {
  const m = modelByName(state.modelName);
  fillLabels(m);
  const note = $('model-note');
  note.classList.remove('bad');
  if (!state.models.length) {
    note.textContent = 'This server has no model: viewing and export only.';
  } else if (state.source && !m) {
    note.textContent = state.source.modelMessage || 'No model on this server takes this clip.';
    note.classList.add('bad');
  } else if (m) {
    const others = fittingModels().length;
    note.textContent = `${state.source ? 'Fits this clip: ' : ''}${m.skeleton} (${m.joints} joints), ` +
      `${m.actions.length} actions${m.styles.length ? `, ${m.styles.length} styles` : ''}` +
      `${m.commercial_use === false ? ' · non-commercial use only' : ''}` +
      `${others > 1 ? ` · ${others} models fit` : ''}`;
  } else {
    note.textContent = '';
  }
  showModelStatus();
  updateSynthButton();
}

function showModelStatus() {
  const el = $('model-status');
  el.innerHTML = '';
  const dot = document.createElement('span');
  const text = document.createElement('span');
  text.className = 'model-text';
  const m = modelByName(state.modelName);
  if (!state.models.length) {
    dot.className = 'dot off';
    text.textContent = 'Viewer only: no model loaded';
  } else if (!m) {
    dot.className = 'dot off';
    text.textContent = state.source ? 'No model fits this clip' : 'No model available';
  } else {
    dot.className = 'dot ok';
    text.textContent = `Model ${m.name} · ${m.skeleton || ''}${m.fps ? ` · ${m.fps} fps` : ''}`;
  }
  el.title = state.models.map((x) => `${x.name}: ${x.skeleton} (${x.joints} joints), ${x.fps} fps` +
    `${x.available ? (x.loaded ? '' : ', loads on first use') : `, unavailable: ${x.error}`}`).join('\n');
  el.append(dot, text);
}

function updateSynthButton() {
  const usable = state.models.some((m) => m.available);
  const fits = !state.source || !!modelByName(state.modelName);
  $('synthesize').disabled = !!state.job || !usable || !fits;
  $('synthesize').title = !usable ? 'This server has no model' : !fits ? 'No model on this server takes this clip' : '';
}

// ------------------------------------------------------------------------------------------------ opening
async function init() {
  viewer = new Viewer($('view3d'), $('viewport'));
  sidebar = new Sidebar($('sidebar'));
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
      const partKey = h.row > 0 && timeline.partMarkers[h.row].includes(h.frame);
      $('hud-hover').textContent = `frame ${h.frame}${row ? ` · ${row.label}` : ''}${partKey ? ' key' : ''}`;
    },
    onRange: rangeChanged,
    onView: () => updateZoomButtons(),
  });
  bindControls();
  requestAnimationFrame(tick);
  try {
    state.info = await api.info();
    state.models = state.info.models || [];
    $('samples').max = String(state.info.limits.max_samples);
    fillModelPicker();
    fillDemos(await api.demos());
  } catch (err) {
    fail(err);
  }
}

async function refreshInfo() {
  try {
    state.info = await api.info();
    state.models = state.info.models || [];
    showModelStatus();
  } catch (err) {
    console.warn(err);
  }
}

function fillDemos(demos) {
  const select = $('demo-select');
  const groups = new Map();
  for (const d of demos) {
    const label = d.dataset === 'cmu_mocap' ? 'CMU-Mocap (test split)' :
      d.dataset === 'bandai_namco_2' ? 'Bandai-Namco 2 (test ids 007-008)' : d.dataset;
    if (!groups.has(label)) groups.set(label, []);
    groups.get(label).push(d);
  }
  for (const [label, list] of groups) {
    const group = document.createElement('optgroup');
    group.label = label;
    for (const d of list) group.appendChild(new Option(d.name, `demo:${d.id}`));
    select.appendChild(group);
  }
  for (const m of state.models) {
    if (!m.available || !m.actions.length) continue;
    const group = document.createElement('optgroup');
    group.label = `Generate with ${m.name} (${m.skeleton})`;
    for (const a of m.actions) group.appendChild(new Option(`Generate: ${a.replace(/[-_]/g, ' ')}`, `gen:${m.name}:${a}`));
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
    const [, model, action] = value.match(/^gen:([^:]*):(.*)$/);
    const m = modelByName(model);
    const style = m && m.styles.includes($('style').value) ? $('style').value : null;
    await runJob({ model, action, style, samples: 1, seed: seedValue(), temperature: temperatureValue() },
      { openAsInput: true });
    return;
  }
  await withBusy('Opening…', async () => {
    const info = await api.openDemo(value.slice(5));
    await openMotion(info.id, value); // a demo is the same clip each time it is opened, under a new motion id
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
    await openMotion(info.id, `upload:${file.name}:${file.size}:${file.lastModified}`);
    if (info.models && info.models.length) {
      toast(`Opened ${info.name}: ${info.frames} frames at ${info.fps} fps, ${info.joints} joints`);
    }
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

async function openMotion(id, clipKey) {
  setSource(toMotion(await api.motion(id)), clipKey);
}

/** Keep the open clip's edits (mask, runs, undo and redo) for when it is opened again. */
function saveSession() {
  if (!state.source || !state.clipKey) return;
  sessions.delete(state.clipKey); // (re)inserted last: the newest
  sessions.set(state.clipKey, { T: state.source.T, J: state.source.J, mask: state.mask, maskSpec: state.maskSpec,
    runs: state.runs, run: state.run, chosen: state.chosen, chosenByRun: new Map(state.chosenByRun),
    undo: state.undo, redo: state.redo });
  while (sessions.size > MAX_SESSIONS) sessions.delete(sessions.keys().next().value);
}

/** Bring back the saved edits of clip ``key`` (when it is the same shape as ``motion``); whether there were any. */
function restoreSession(key, motion) {
  const saved = sessions.get(key);
  sessions.delete(key); // it is the open clip's now
  if (!saved || saved.T !== motion.T || saved.J !== motion.J) return false;
  Object.assign(state, { mask: saved.mask, maskSpec: saved.maskSpec, runs: saved.runs, run: saved.run,
    chosen: saved.chosen, undo: saved.undo, redo: saved.redo });
  for (const [id, k] of saved.chosenByRun) state.chosenByRun.set(id, k);
  return true;
}

/** Open ``motion`` for editing; ``clipKey`` names the clip across openings (default: the motion itself). */
function setSource(motion, clipKey = `motion:${motion.id}`) {
  saveSession();
  state.source = motion;
  state.clipKey = clipKey;
  state.mask = new Uint8Array(motion.T * motion.J).fill(1);
  state.maskSpec = 'full';
  state.selection.clear();
  state.runs = [];
  state.run = -1;
  state.chosen = -1;
  state.chosenByRun.clear();
  state.undo = [];
  state.redo = [];
  state.range = null;
  state.preset = null;
  state.presetValues = null;
  state.time = 0;
  const restored = restoreSession(clipKey, motion);
  setPlaying(true);
  const rows = [{ label: 'All joints', joints: [] }];
  const has = (p) => motion.parts[p] && motion.parts[p].length > 0; // a BVH without arms has empty arm parts
  for (const p of ROW_PARTS) if (has(p)) rows.push({ label: partLabel(p), joints: motion.parts[p] });
  for (const p of Object.keys(motion.parts)) {
    if (!PART_ORDER.includes(p) && has(p)) rows.push({ label: partLabel(p), joints: motion.parts[p] });
  }
  timeline.setData(motion.T, motion.J, rows, state.mask);
  rangeChanged(null);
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
  fillModelPicker();
  if (state.models.length && !modelByName(state.modelName)) {
    toast(`Synthesis is off for this clip: ${motion.modelMessage || 'no model on this server takes its skeleton'}`, 'warn');
  }
  buildChips();
  selectionChanged();
  if (restored) syncPresetFromSpec();
  else renderPresetFields();
  renderSamples();
  renderRuns();
  rebuildRigs(true);
  maskChanged();
  updateUndoButtons();
  updateZoomButtons();
  if (restored) {
    toast(`${motion.name} again: its mask, ${state.runs.length} run${state.runs.length === 1 ? '' : 's'} and ` +
      `${state.undo.length} undo step${state.undo.length === 1 ? '' : 's'} are back`);
  }
}

// ------------------------------------------------------------------------------------------------ 3D scene
function floorLayout(count) {
  // Place side-by-side skeletons across the clip's direction of travel, far enough apart not to touch.
  const m = state.source || visibleSamples()[0]?.motion;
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

/** (T * J) 1 where a foot joint touches the ground: low (above its own lowest point in the clip) and slow. */
function contactsOf(m) {
  if (m.contacts) return m.contacts;
  const { T, J, positions, fps } = m;
  const out = new Uint8Array(T * J);
  const feet = m.jointNames.map((n, j) => (FOOT.test(n) ? j : -1)).filter((j) => j >= 0);
  for (const j of feet) {
    const heights = new Float32Array(T);
    for (let t = 0; t < T; t++) heights[t] = positions[(t * J + j) * 3 + 1];
    const sorted = Float32Array.from(heights).sort();
    const floor = sorted[Math.floor(0.02 * (T - 1))]; // robust to a stray low frame
    for (let t = 0; t < T; t++) {
      const a = Math.max(0, t - 1);
      const b = Math.min(T - 1, t + 1);
      let d2 = 0;
      for (let k = 0; k < 3; k++) {
        const dv = positions[(b * J + j) * 3 + k] - positions[(a * J + j) * 3 + k];
        d2 += dv * dv;
      }
      const speed = b > a ? (Math.sqrt(d2) * fps) / (b - a) : 0;
      out[t * J + j] = heights[t] - floor <= CONTACT_HEIGHT && speed <= CONTACT_SPEED ? 1 : 0;
    }
  }
  m.contacts = out;
  m.footJoints = feet;
  return out;
}

/** The samples drawn in the view: the shown run's (or, comparing, each run's chosen sample). */
function visibleSamples() {
  if (state.compareRuns && state.runs.length > 0) {
    return state.runs.map((run, r) => {
      const k = Math.min(run.samples.length - 1, r === state.run ? state.chosen : state.chosenByRun.get(run.id) ?? 0);
      const s = run.samples[Math.max(0, k)];
      return { ...s, key: `run-${r}`, label: `run ${run.id} #${k + 1}`, color: PALETTE[r % PALETTE.length], run: r };
    });
  }
  const chosen = currentSamples()[state.chosen];
  const list = state.viewMode === 'single' ? (chosen ? [chosen] : []) : currentSamples();
  return list.map((s) => ({ ...s, key: `sample-${s.index}`, label: `#${s.index + 1}` }));
}

function rebuildRigs(refit) {
  viewer.clear();
  $('rig-labels').innerHTML = '';
  const src = state.source;
  const items = [];
  const samples = visibleSamples();
  const showInput = src && (state.showInput || samples.length === 0);
  if (showInput) items.push({ kind: 'input' });
  for (const s of samples) items.push({ kind: 'sample', sample: s });
  const overlay = state.viewMode === 'overlay' || (state.viewMode === 'single' && !state.compareRuns);
  const place = floorLayout(overlay ? 1 : items.length);
  items.forEach((item, i) => {
    const offset = overlay ? [0, 0, 0] : place(i);
    if (item.kind === 'input') {
      const ghost = samples.length > 0 && overlay;
      const contact = contactsOf(src);
      viewer.addRig(src, {
        key: 'input',
        offset,
        shadow: !overlay || i === 0,
        opacity: ghost ? 0.35 : 1,
        colorOf: (t, j) => (state.selection.has(j) ? COLOR.selected
          : state.contacts && !ghost && contact[t * src.J + j] ? COLOR.contact
            : ghost ? COLOR.ghost : state.mask[t * src.J + j] ? COLOR.inputGiven : COLOR.inputMissing),
        scaleOf: (j, t) => (state.selection.has(j) ? 1.45
          : state.contacts && !ghost && contact[t * src.J + j] ? 1.35 : 1),
      });
      addLabel('input', samples.length ? 'input' : '');
    } else {
      const s = item.sample;
      const m = s.motion;
      const color = new THREE.Color(s.color);
      const mask = m.mask && m.mask.length === m.T * m.J ? m.mask : null;
      const srcMask = !mask && src && src.J === m.J ? state.mask : null;
      const ratio = src ? src.fps / m.fps : 1;
      const contact = contactsOf(m);
      viewer.addRig(m, {
        key: s.key,
        offset,
        shadow: !overlay || i === 0, // stacked shadows would make one black disc
        ringColor: s.color,
        colorOf: (t, j) => {
          if (state.contacts && contact[t * m.J + j]) return COLOR.contact;
          const given = mask ? mask[t * m.J + j] : srcMask ? maskAt(srcMask, src.T, src.J, t, ratio, j) : 0;
          return given ? COLOR.given : color;
        },
        scaleOf: (j, t) => (state.contacts && contact[t * m.J + j] ? 1.35 : 1),
      });
      // Overlaid labels would sit on top of each other: there only the chosen sample is named.
      const chosenKey = chosenRigKey();
      addLabel(s.key, overlay && s.key !== chosenKey ? '' : s.label, s.color);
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

function chosenRigKey() {
  if (state.compareRuns && state.runs.length > 0) return `run-${state.run}`;
  return `sample-${state.chosen}`;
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
  const key = chosenRigKey();
  const many = viewer.rigs.filter((r) => r.key !== 'input').length > 1;
  for (const rig of viewer.rigs) rig.ring.visible = rig.key === key && many;
  for (const el of $('rig-labels').children) el.classList.toggle('chosen', el.dataset.key === key);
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
  if (state.playing && (state.source || visibleSamples().length)) {
    state.time += dt * state.speed;
    const d = duration();
    if (state.time >= d) {
      if (state.loop) state.time %= Math.max(d, 1e-3);
      else {
        state.time = Math.max(0, d - 1e-4);
        setPlaying(false);
      }
    }
  }
  viewer.update(state.time);
  viewer.render();
  placeLabels();
  if (state.source) {
    const f = currentFrame();
    timeline.setFrame(f, state.playing);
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

function setPlaying(playing) {
  state.playing = playing;
  updatePlayButton();
}

function updatePlayButton() {
  const b = $('play');
  b.innerHTML = state.playing ? ICON_PAUSE : ICON_PLAY;
  b.classList.toggle('on', state.playing);
  b.dataset.state = state.playing ? 'playing' : 'paused';
  b.title = state.playing ? 'Pause (Space)' : 'Play (Space)';
  b.setAttribute('aria-label', state.playing ? 'Pause' : 'Play');
}

// ------------------------------------------------------------------------------------------------ undo / redo
function snapshot(label) {
  return { label, mask: state.mask.slice(), maskSpec: state.maskSpec, runs: state.runs.slice(), run: state.run,
    chosen: state.chosen };
}

/** Remember the state before an edit (mask or runs); ``before`` is a snapshot taken earlier, if any. */
function pushUndo(label, before = null) {
  if (!state.source) return;
  state.undo.push(before ? { ...before, label } : snapshot(label));
  if (state.undo.length > MAX_UNDO) state.undo.shift();
  state.redo = [];
  updateUndoButtons();
}

function restore(s) {
  state.mask = s.mask.slice();
  state.maskSpec = s.maskSpec;
  state.runs = s.runs.slice();
  state.run = Math.min(s.run, state.runs.length - 1);
  state.chosen = state.run >= 0 ? Math.min(s.chosen, state.runs[state.run].samples.length - 1) : -1;
  syncPresetFromSpec();
  maskChanged();
  renderSamples();
  renderRuns();
  rebuildRigs(false);
}

function undo() {
  const prev = state.undo.pop();
  if (!prev) return;
  state.redo.push(snapshot(prev.label));
  restore(prev);
  updateUndoButtons();
}

function redo() {
  const next = state.redo.pop();
  if (!next) return;
  state.undo.push(snapshot(next.label));
  restore(next);
  updateUndoButtons();
}

function updateUndoButtons() {
  const u = state.undo[state.undo.length - 1];
  const r = state.redo[state.redo.length - 1];
  $('undo').disabled = !u;
  $('redo').disabled = !r;
  $('undo').title = u ? `Undo ${u.label} (Ctrl+Z)` : 'Undo (Ctrl+Z)';
  $('redo').title = r ? `Redo ${r.label} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z)';
}

// ------------------------------------------------------------------------------------------------ mask
function targetJoints(row = 0) {
  if (row > 0) return timeline.rows[row].joints;
  return state.selection.size ? [...state.selection] : allJoints();
}

function setFrames(f0, f1, joints, given) {
  const { J } = state.source;
  for (let t = f0; t <= f1; t++) for (const j of joints) state.mask[t * J + j] = given ? 1 : 0;
}

function handEdited() {
  state.maskSpec = null;
  if (state.preset) {
    // The preset's fields no longer describe the mask.
    state.preset = null;
    state.presetValues = null;
    renderPresetFields();
  }
  maskChanged();
}

function paintRange(row, f0, f1, given) {
  if (!state.source) return;
  pushUndo(`paint ${f0}–${f1} ${given ? 'given' : 'missing'}`);
  setFrames(f0, f1, targetJoints(row), given);
  handEdited();
}

function setSelectionMask(given) {
  if (!state.source || !state.selection.size) {
    toast('Select body parts or joints first.');
    return;
  }
  const { T } = state.source;
  const [a, b] = state.range ? [state.range.a, state.range.b] : [0, T - 1];
  pushUndo(`mark ${state.selection.size} joints ${given ? 'given' : 'missing'}`);
  setFrames(a, b, [...state.selection], given);
  handEdited();
}

function markRange(given) {
  if (!state.source || !state.range) return;
  const { a, b } = state.range;
  pushUndo(`mark ${a}–${b} ${given ? 'given' : 'missing'}`);
  setFrames(a, b, targetJoints(0), given);
  handEdited();
}

/** The share of ``joints`` given at frame ``t``. */
function givenShare(joints, t) {
  const { J } = state.source;
  return joints.reduce((n, j) => n + state.mask[t * J + j], 0) / joints.length;
}

/** Whether frame ``f`` is a key frame of ``joints`` (a whole pose, a body part or the selection). */
function isKeyFor(joints, f) {
  const lo = Math.max(0, f - 1);
  const hi = Math.min(state.source.T - 1, f + 1);
  const shares = Float32Array.from({ length: hi - lo + 1 }, (_, i) => givenShare(joints, lo + i));
  return isKeyAt(shares, f - lo);
}

/** K: the playhead's frame becomes a key of the selected joints (else of the whole pose), or stops being one. */
function toggleKeyframe() {
  if (!state.source) return;
  const f = currentFrame();
  const joints = targetJoints(0);
  const isKey = isKeyFor(joints, f);
  pushUndo(isKey ? `remove key ${f}` : `key ${f}`);
  setFrames(f, f, joints, !isKey);
  handEdited();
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
  const keys = timeline.markers.length;
  const partKeys = new Set(timeline.partMarkers.flat()).size;
  $('mask-summary').textContent = missing === 0
    ? 'Nothing to synthesise yet: pick a task or drag on the timeline.'
    : `${pct.toFixed(pct < 10 ? 1 : 0)}% to synthesise · ${framesTouched} of ${T} frames touched` +
      (keys ? ` · ${keys} key frame${keys > 1 ? 's' : ''}` : '') +
      (partKeys ? ` · ${partKeys} part key${partKeys > 1 ? 's' : ''}` : '');
  $('mask-summary').classList.toggle('empty', missing === 0);
  $('mask-spec').value = state.maskSpec && state.maskSpec !== 'full' ? state.maskSpec : '';
  $('mask-spec').placeholder = state.maskSpec === null ? 'painted by hand' : 'mask text, e.g. inbetween:10:30';
}

/** Ask the server for the mask of ``spec``; true when it was applied. */
async function applySpec(spec, { quiet = false, label = null } = {}) {
  if (!state.source) {
    if (!quiet) toast('Open a motion first.');
    return false;
  }
  spec = spec.trim();
  if (!spec) return false;
  const source = state.source;
  const before = snapshot();
  try {
    const res = await api.mask(source.id, spec, seedValue());
    if (state.source !== source) return false;
    pushUndo(label || `mask ${spec}`, before);
    state.mask = rowsToMask(res.mask, source.J);
    state.maskSpec = spec;
    $('mask-spec').classList.remove('bad');
    maskChanged();
    return true;
  } catch (err) {
    $('mask-spec').classList.add('bad');
    if (!quiet) fail(err);
    else $('preset-error').textContent = err.message;
    return false;
  }
}

async function applyTypedSpec() {
  if (await applySpec($('mask-spec').value)) syncPresetFromSpec();
}

function parseWith(text, re, build) {
  const m = text.trim().match(re);
  return m ? build(m) : null;
}

// Each preset: its fields (placed at the playhead, sized for the clip's rate), the limits the server's mask
// generator puts on them (masks/generators.py; the fields refuse anything else), its mask text and how to read
// that text back (so that the fields always say what the mask is, also after undo).
const PRESETS = {
  predict: {
    fields: (T, m, at) => [{ id: 'n', label: 'Given frames', value: at >= 1 ? at : Math.max(1, Math.round(T * 0.35)) }],
    limits: (v, T) => ({ n: [1, T, `the clip has ${T} frames`] }),
    spec: (v) => `predict:${v.n}`,
    parse: (s) => parseWith(s, /^predict:(\d+)$/, (m) => ({ n: Number(m[1]) })),
    help: 'The frames before the playhead are given; the model continues the motion.',
  },
  inbetween: {
    fields: (T, m, at) => {
      const gap = clamp(Math.round(m.fps), 1, Math.max(1, Math.floor((T - 2) / 2)));
      const from = clamp(at - Math.floor(gap / 2), 1, Math.max(1, T - 1 - gap));
      return [
        { id: 'from', label: 'Gap from', value: from },
        { id: 'gap', label: 'Gap', value: gap, unit: true },
      ];
    },
    limits: (v, T) => ({
      from: [1, T - 2, 'a given frame must come before the gap and one after it'],
      gap: [1, T - (Number.isInteger(v.from) ? v.from : 1) - 1,
        `the clip has ${T} frames, the gap starts at frame ${v.from} and a given frame must follow it`],
    }),
    spec: (v) => `inbetween:${v.from}:${v.gap}`,
    parse: (s) => parseWith(s, /^inbetween:(\d+):(\d+)$/, (m) => ({ from: Number(m[1]), gap: Number(m[2]) })),
    help: 'A gap around the playhead (a second long) is synthesised between the given frames on both sides.',
    minFrames: 3,
  },
  keyframes: {
    fields: (T, m) => [{ id: 'every', label: 'Every', value: clamp(Math.round(m.fps / 2), 1, Math.max(1, T - 1)), unit: true }],
    limits: (v, T) => ({ every: [1, Math.max(T - 1, 1), 'the first and last frames are always key frames'] }),
    spec: (v) => `keyframes:${v.every}`,
    parse: (s) => parseWith(s, /^keyframes:(\d+)$/, (m) => ({ every: Number(m[1]) })),
    help: 'Only key frames are given (every half second, and the last frame); the model fills the rest.',
  },
  limb: {
    fields: (T, m, at) => {
      const half = Math.max(1, Math.round(m.fps / 2));
      return [
        { id: 'part', label: 'Part', select: Object.keys(m.parts).filter((p) => m.parts[p].length),
          value: m.parts.left_arm && m.parts.left_arm.length ? 'left_arm' : Object.keys(m.parts).find((p) => m.parts[p].length) },
        { id: 'first', label: 'From', value: clamp(at - half, 0, T - 1) },
        { id: 'last', label: 'To', value: clamp(at + half, 0, T - 1) },
      ];
    },
    limits: (v, T) => ({ first: [0, T - 1, `the clip has ${T} frames`], last: [0, T - 1, `the clip has ${T} frames`] }),
    spec: (v) => `joints:${v.part}@${Math.min(v.first, v.last)}-${Math.max(v.first, v.last)}`,
    parse: (s) => parseWith(s, /^joints:([A-Za-z0-9_]+)@(\d+)-(\d+)$/,
      (m) => ({ part: m[1], first: Number(m[2]), last: Number(m[3]) })),
    help: 'A body part is missing around the playhead (a dropped marker set); the rest is given.',
  },
  random: {
    fields: () => [{ id: 'ratio', label: 'Missing', value: 0.5, step: 0.05, real: true }],
    limits: () => ({ ratio: [0, 1, 'a share of the entries'] }),
    spec: (v) => `random:${v.ratio}`,
    parse: (s) => parseWith(s, /^random:([0-9.]+)$/, (m) => ({ ratio: Number(m[1]) })),
    help: 'A random share of joints and frames is missing (spatio-temporal recovery).',
  },
  generate: {
    fields: () => [],
    limits: () => ({}),
    spec: () => 'empty',
    parse: (s) => parseWith(s, /^(empty|generate)$/, () => ({})),
    help: 'Nothing is given: the model draws the whole clip from the action (and style) label.',
  },
};

function selectPreset(name) {
  state.preset = name;
  state.presetValues = null;
  const box = renderPresetFields();
  if (box && state.source) applyPreset();
}

/** Draw the preset's fields (values: ``values``, else placed at the playhead); null when there are none. */
function renderPresetFields(values = null) {
  const name = state.preset;
  for (const b of $('presets').children) b.classList.toggle('on', b.dataset.preset === name);
  const box = $('preset-params');
  box.innerHTML = '';
  $('preset-error').textContent = '';
  if (!name) return null;
  const preset = PRESETS[name];
  if (!state.source) {
    box.textContent = preset.help;
    return null;
  }
  const m = state.source;
  if (preset.minFrames && m.T < preset.minFrames) {
    box.textContent = `This clip is too short for ${name} (${m.T} frames; it needs ${preset.minFrames}).`;
    return null;
  }
  const fields = preset.fields(m.T, m, currentFrame());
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
      input.step = f.step || 1;
    }
    input.value = values && values[f.id] !== undefined ? values[f.id] : f.value;
    input.dataset.field = f.id;
    input.dataset.label = f.label;
    input.setAttribute('aria-label', f.label);
    input.addEventListener('input', () => checkPresetFields(false));
    input.addEventListener('change', () => applyPreset());
    if (f.unit) {
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.dataset.unitFor = f.id;
      label.append(input, unit);
    } else {
      label.appendChild(input);
    }
    inputs.appendChild(label);
  }
  const help = document.createElement('div');
  help.className = 'muted small help';
  help.textContent = preset.help;
  box.append(inputs, help);
  checkPresetFields(false);
  return box;
}

function presetValues() {
  const values = {};
  for (const el of $('preset-params').querySelectorAll('[data-field]')) {
    values[el.dataset.field] = el.tagName === 'SELECT' ? el.value : el.value.trim() === '' ? NaN : Number(el.value);
  }
  return values;
}

/** Mark the fields the server would refuse (same limits as its mask generators); the first problem, or null. */
function checkPresetFields(showMessage) {
  if (!state.preset || !state.source) return null;
  const preset = PRESETS[state.preset];
  const values = presetValues();
  const limits = preset.limits(values, state.source.T);
  let problem = null;
  for (const el of $('preset-params').querySelectorAll('input[data-field]')) {
    const id = el.dataset.field;
    const lim = limits[id];
    if (!lim) continue;
    const [lo, hi, why] = lim;
    el.min = String(lo);
    el.max = String(hi);
    const v = values[id];
    const real = el.step && el.step !== '1';
    const ok = Number.isFinite(v) && (real || Number.isInteger(v)) && v >= lo && v <= hi;
    el.classList.toggle('bad', !ok);
    if (!ok && !problem) {
      problem = `${el.dataset.label}: ${real ? 'a number' : 'a whole number of frames'} from ${lo} to ${hi} here` +
        `${why ? ` (${why})` : ''}; got ${el.value === '' ? 'nothing' : el.value}.`;
    }
  }
  for (const el of $('preset-params').querySelectorAll('[data-unit-for]')) {
    const v = values[el.dataset.unitFor];
    el.textContent = Number.isFinite(v) ? `${(v / state.source.fps).toFixed(2)} s` : '';
  }
  if (showMessage) $('preset-error').textContent = problem || '';
  return problem;
}

async function applyPreset() {
  if (!state.preset || !state.source) return;
  const problem = checkPresetFields(true);
  if (problem) {
    revertPresetFields();
    $('preset-error').textContent = `${problem} The mask is unchanged.`;
    return;
  }
  const values = presetValues();
  const ok = await applySpec(PRESETS[state.preset].spec(values), { quiet: true,
    label: `${state.preset} preset` });
  if (ok) {
    state.presetValues = values;
    $('preset-error').textContent = '';
  } else {
    revertPresetFields();
  }
}

function revertPresetFields() {
  // Back to the values the mask was made from, so that the fields agree with the mask.
  if (!state.presetValues) return;
  for (const el of $('preset-params').querySelectorAll('[data-field]')) {
    const v = state.presetValues[el.dataset.field];
    if (v !== undefined) el.value = v;
  }
  checkPresetFields(false);
}

/** After undo/redo or typed mask text: show the preset (and its values) that the mask text is, if any. */
function syncPresetFromSpec() {
  const spec = state.maskSpec;
  const match = spec ? Object.entries(PRESETS).find(([, p]) => p.parse(spec)) : null;
  if (match) {
    state.preset = match[0];
    state.presetValues = match[1].parse(spec);
    renderPresetFields(state.presetValues);
  } else {
    state.preset = null;
    state.presetValues = null;
    renderPresetFields();
  }
}

// ------------------------------------------------------------------------------------------------ range, zoom
function rangeChanged(range) {
  state.range = range;
  const bar = $('range-bar');
  if (!range || !state.source) {
    bar.hidden = true;
    return;
  }
  const n = range.b - range.a + 1;
  $('range-text').textContent = `Range ${range.a}–${range.b} · ${n} frames · ${(n / state.source.fps).toFixed(2)} s`;
  bar.hidden = false;
}

function updateZoomButtons() {
  const zoomed = timeline && timeline.zoomed;
  $('zoom-fit').disabled = !zoomed;
  $('zoom-out').disabled = !zoomed;
  $('zoom-in').disabled = !state.source;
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

function temperatureValue() {
  const v = Number($('temperature').value);
  const t = Number.isFinite(v) ? clamp(v, 0, 3) : 1;
  $('temperature').value = String(t);
  return t;
}

function specLabel(spec) {
  if (!spec) return 'painted mask';
  const kinds = [...new Set(spec.split('+').map((t) => t.split(':')[0].trim()))];
  return kinds.map((k) => TASK_LABEL[k] || k).join(' + ');
}

async function synthesize() {
  if (!state.models.some((m) => m.available)) {
    toast('No model is loaded on this server.', 'error');
    return;
  }
  const samples = clampInt($('samples').value, 1, state.info.limits.max_samples, 1);
  $('samples').value = samples;
  const action = $('action').value || null;
  const style = $('style').value || null;
  const model = state.modelName;
  const base = { model, action, style, samples, seed: seedValue(), temperature: temperatureValue() };
  if (!state.source) {
    if (!action) {
      toast('Open a motion, or choose an action to generate from.');
      return;
    }
    await runJob(base, { openAsInput: true });
    return;
  }
  if (!model) {
    toast(state.source.modelMessage || 'No model on this server takes this clip.', 'error');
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
  await runJob({ ...base, motion_id: state.source.id, mask }, { label: specLabel(exact ? state.maskSpec : null) });
}

/** Run one job to the end; returns its motions (null when it failed or was cancelled). */
async function waitForJob(request) {
  let job = await api.createJob(request);
  state.job = job;
  updateSynthButton();
  $('progress').hidden = false;
  showProgress(job);
  const deadline = performance.now() + 60 * 60 * 1000;
  try {
    while (!['done', 'failed', 'cancelled'].includes(job.state)) {
      if (performance.now() > deadline) throw new Error('the job took more than an hour; it was left running');
      await new Promise((r) => setTimeout(r, job.state === 'queued' ? 300 : 150));
      job = await api.job(job.id);
      showProgress(job);
    }
    if (job.state === 'failed') throw new Error(`Synthesis failed: ${job.error}`);
    if (job.state === 'cancelled') {
      toast(job.message || 'Cancelled.');
      return null;
    }
    const motions = await Promise.all(job.samples.map((s) => api.motion(s.id).then(toMotion)));
    return { job, motions };
  } finally {
    state.job = null;
    $('progress').hidden = true;
    updateSynthButton();
    refreshInfo(); // a model was loaded on first use
  }
}

async function runJob(request, { openAsInput = false, label = null } = {}) {
  if (state.job) {
    toast('A job is already running; cancel it first.');
    return;
  }
  const started = performance.now();
  let result;
  try {
    result = await waitForJob(request);
  } catch (err) {
    fail(err);
    return;
  }
  if (!result) return;
  const { job, motions } = result;
  if (openAsInput) {
    setSource(motions[0]);
    toast(`Generated ${motions[0].T} frames of ${request.action} with ${job.model}`);
    return;
  }
  if (!state.source || request.motion_id !== state.source.id) return; // another clip was opened meanwhile
  const seconds = ((performance.now() - started) / 1000).toFixed(1);
  const run = {
    id: ++runCounter,
    label: label || 'run',
    request,
    model: job.model,
    seed: job.seed,
    temperature: job.temperature,
    action: job.action,
    style: job.style,
    samples: motions.map((motion, i) => ({ motion, color: PALETTE[i % PALETTE.length], index: i, seed: job.seed })),
  };
  pushUndo(`run ${run.id}`);
  state.runs = [...state.runs, run];
  state.run = state.runs.length - 1;
  state.chosen = 0;
  renderSamples();
  renderRuns();
  state.time = 0;
  rebuildRigs(true);
  setPlaying(true);
  sidebar.show('samples');
  toast(`${motions.length} sample${motions.length > 1 ? 's' : ''} ready in ${seconds} s (${job.model})`);
}

/** Draw sample ``k`` of the shown run again, with a new seed; the run keeps its other samples. */
async function reroll(k) {
  const run = currentRun();
  if (!run || state.job) {
    if (state.job) toast('A job is already running; cancel it first.');
    return;
  }
  const seed = random32();
  let result;
  try {
    // The clip's motion id of today: a clip opened again (its runs restored) has a new one.
    result = await waitForJob({ ...run.request, motion_id: state.source.id, samples: 1, seed });
  } catch (err) {
    fail(err);
    return;
  }
  if (!result || state.runs[state.run] !== run) return;
  const old = run.samples[k];
  const fresh = { motion: result.motions[0], color: old.color, index: k, seed, rerolled: true };
  const next = { ...run, samples: run.samples.map((s, i) => (i === k ? fresh : s)) };
  pushUndo(`re-roll of sample ${k + 1}`);
  state.runs = state.runs.map((r) => (r === run ? next : r));
  state.chosen = k;
  renderSamples();
  renderRuns();
  rebuildRigs(false);
  toast(`Sample ${k + 1} drawn again (seed ${seed})`);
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

// ------------------------------------------------------------------------------------------------ samples, runs
function renderSamples() {
  const list = $('sample-list');
  list.innerHTML = '';
  const samples = currentSamples();
  if (!samples.length) {
    list.innerHTML = '<div class="muted">No samples yet. Mark a gap, then Synthesize.</div>';
  }
  samples.forEach((s, i) => {
    const card = document.createElement('div');
    card.className = 'sample-card';
    card.dataset.index = String(i);
    card.tabIndex = 0;
    card.setAttribute('role', 'button');
    card.innerHTML = '<i class="swatch"></i><span class="name"></span><span class="meta"></span>' +
      '<button class="reroll" title="Draw this sample again with a new seed" aria-label="Re-roll">↻</button>';
    card.querySelector('.swatch').style.background = s.color;
    card.querySelector('.name').textContent = `Sample ${i + 1}${s.rerolled ? ' ↻' : ''}`;
    const meta = card.querySelector('.meta');
    meta.append(`${s.motion.T}`);
    const long = document.createElement('span');
    long.className = 'long';
    long.textContent = ' frames';
    meta.append(long, ` · ${s.motion.fps} fps`);
    meta.title = `${s.motion.T} frames at ${s.motion.fps} fps`;
    card.addEventListener('click', () => choose(i));
    card.addEventListener('keydown', (e) => { if (e.key === 'Enter') choose(i); });
    card.querySelector('.reroll').addEventListener('click', (e) => {
      e.stopPropagation();
      reroll(i);
    });
    list.appendChild(card);
  });
  $('samples-hint').textContent = samples.length ? 'click one (or 1–9) to choose' : '';
  updateChosen();
}

function renderRuns() {
  const list = $('run-list');
  list.innerHTML = '';
  if (!state.runs.length) {
    list.innerHTML = '<div class="muted small">Each Synthesize adds a run here.</div>';
  }
  state.runs.forEach((run, r) => {
    const row = document.createElement('div');
    row.className = 'run-row';
    row.classList.toggle('on', r === state.run);
    row.dataset.index = String(r);
    row.tabIndex = 0;
    row.setAttribute('role', 'button');
    const t = run.temperature === null || run.temperature === undefined ? '' : ` · T ${run.temperature}`;
    row.innerHTML = '<span class="run-name"></span><span class="run-meta"></span>' +
      '<button class="run-remove" title="Remove this run (undo brings it back)" aria-label="Remove run">×</button>';
    row.querySelector('.run-name').textContent = `Run ${run.id} · ${run.label}`;
    row.querySelector('.run-meta').textContent =
      `${run.model} · ${run.samples.length} × · seed ${run.seed ?? 'random'}${t}`;
    row.addEventListener('click', () => showRun(r));
    row.addEventListener('keydown', (e) => { if (e.key === 'Enter') showRun(r); });
    row.querySelector('.run-remove').addEventListener('click', (e) => {
      e.stopPropagation();
      removeRun(r);
    });
    list.appendChild(row);
  });
  $('runs-hint').textContent = state.runs.length > 1 ? '[ and ] switch' : '';
}

function showRun(r) {
  if (r < 0 || r >= state.runs.length) return;
  const run = currentRun();
  if (run) state.chosenByRun.set(run.id, state.chosen);
  state.run = r;
  const next = state.runs[r];
  state.chosen = Math.min(next.samples.length - 1, state.chosenByRun.get(next.id) ?? 0);
  renderSamples();
  renderRuns();
  rebuildRigs(false);
}

function removeRun(r) {
  pushUndo(`removing run ${state.runs[r].id}`);
  state.runs = state.runs.filter((_, i) => i !== r);
  if (state.run >= state.runs.length) state.run = state.runs.length - 1;
  else if (state.run > r) state.run -= 1;
  state.chosen = state.run >= 0 ? Math.min(state.chosen, state.runs[state.run].samples.length - 1) : -1;
  renderSamples();
  renderRuns();
  rebuildRigs(false);
}

function choose(i) {
  if (i < 0 || i >= currentSamples().length) return;
  state.chosen = i;
  if (state.viewMode !== 'side' || state.compareRuns) rebuildRigs(false);
  updateChosen();
}

function updateChosen() {
  for (const card of $('sample-list').querySelectorAll('.sample-card')) {
    card.classList.toggle('on', Number(card.dataset.index) === state.chosen);
  }
  const s = currentSamples()[state.chosen];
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
  showBvhFit(s ? s.motion : null);
  highlightChosen();
}

/** Beside the download button: how far the BVH file lands from the sample (a BVH skeleton is rigid, a sample's
 * bones may stretch), so that nobody learns it only after importing the file. */
async function showBvhFit(motion) {
  const el = $('bvh-fit');
  el.dataset.motion = motion ? motion.id : '';
  if (!motion) {
    el.hidden = true;
    return;
  }
  if (!motion.bvhFit) {
    el.hidden = false;
    el.className = 'bvh-fit';
    el.textContent = 'fit …';
    el.title = 'Measuring how closely the BVH file reproduces this sample';
    try {
      motion.bvhFit = await api.bvhFit(motion.id);
    } catch (err) {
      if (el.dataset.motion === motion.id) el.hidden = true;
      console.warn(err);
      return;
    }
  }
  if (el.dataset.motion !== motion.id) return; // another sample was chosen meanwhile
  const fit = motion.bvhFit;
  el.hidden = false;
  el.className = `bvh-fit ${fit.ok ? 'ok' : 'bad'}`;
  el.textContent = `fit ${formatMm(fit.residual_max_mm)}`;
  el.title = `${fit.summary}${fit.warning ? `\n${fit.warning}` : ''}`;
}

function formatMm(mm) {
  return mm < 0.01 ? '< 0.01 mm' : `${mm.toFixed(mm < 10 ? 2 : 0)} mm`;
}

// ------------------------------------------------------------------------------------------------ shortcuts sheet
function toggleSheet(show = $('shortcuts').hidden) {
  $('shortcuts').hidden = !show;
  if (show) $('shortcuts-close').focus();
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
  $('apply-spec').addEventListener('click', applyTypedSpec);
  $('mask-spec').addEventListener('keydown', (e) => { if (e.key === 'Enter') applyTypedSpec(); });
  $('sel-missing').addEventListener('click', () => setSelectionMask(false));
  $('sel-given').addEventListener('click', () => setSelectionMask(true));
  $('sel-clear').addEventListener('click', () => { state.selection.clear(); selectionChanged(); });
  $('undo').addEventListener('click', undo);
  $('redo').addEventListener('click', redo);

  $('model').addEventListener('change', (e) => {
    state.modelName = e.target.value || null;
    modelChanged();
  });
  $('synthesize').addEventListener('click', synthesize);
  $('cancel').addEventListener('click', cancelJob);
  $('use-as-input').addEventListener('click', () => {
    const s = currentSamples()[state.chosen];
    if (s) setSource(s.motion);
  });
  $('compare-runs').addEventListener('change', (e) => {
    state.compareRuns = e.target.checked;
    rebuildRigs(true);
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
  $('contacts').addEventListener('change', (e) => { state.contacts = e.target.checked; viewer.update(state.time); });
  $('reframe').addEventListener('click', () => viewer.frame(viewer.rigs, true, state.time));

  $('play').addEventListener('click', () => setPlaying(!state.playing));
  $('to-start').addEventListener('click', () => seek(0));
  $('to-end').addEventListener('click', () => state.source && seek(state.source.T - 1));
  $('step-back').addEventListener('click', () => step(-1));
  $('step-fwd').addEventListener('click', () => step(1));
  $('speed').addEventListener('change', (e) => { state.speed = Number(e.target.value); });
  $('loop').addEventListener('change', (e) => { state.loop = e.target.checked; });
  $('zoom-in').addEventListener('click', () => timeline.zoomBy(2));
  $('zoom-out').addEventListener('click', () => timeline.zoomBy(0.5));
  $('zoom-fit').addEventListener('click', () => timeline.fit());
  $('range-missing').addEventListener('click', () => markRange(false));
  $('range-given').addEventListener('click', () => markRange(true));
  $('range-zoom').addEventListener('click', () => state.range && timeline.zoomTo(state.range.a, state.range.b));
  $('range-clear').addEventListener('click', () => timeline.setRange(null));
  for (const b of $('brush').children) {
    b.addEventListener('click', () => setBrush(b.dataset.given === '1'));
  }
  $('help').addEventListener('click', () => toggleSheet());
  $('shortcuts-close').addEventListener('click', () => toggleSheet(false));
  $('shortcuts').addEventListener('click', (e) => { if (e.target === $('shortcuts')) toggleSheet(false); });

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
    if (hit.rig.key.startsWith('run-')) {
      const r = Number(hit.rig.key.slice(4));
      if (r !== state.run) {
        showRun(r);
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
      const who = hit.rig.key === 'input' ? 'input' : hit.rig.key.startsWith('run-') ? `run ${Number(hit.rig.key.slice(4)) + 1}`
        : `sample ${Number(hit.rig.key.slice(7)) + 1}`;
      const touching = m.contacts && m.contacts[hit.rig.frame * m.J + hit.joint] ? ' · on the ground' : '';
      $('hud-hover').textContent = `${m.jointNames[hit.joint]}${part ? ` · ${partLabel(part)}` : ''} · ${who}${touching}`;
    });
  });

  window.addEventListener('keydown', onKey);
  // A focused button, checkbox or select acts on Space when the key comes up: Space plays instead.
  window.addEventListener('keyup', (e) => {
    if (e.code === 'Space' && !isTextField(e.target)) e.preventDefault();
  });
  updatePlayButton();
  updateUndoButtons();
  updateZoomButtons();
}

function onKey(e) {
  const sheetOpen = !$('shortcuts').hidden;
  if (e.key === 'Escape' && sheetOpen) {
    toggleSheet(false);
    return;
  }
  if (isTextField(e.target)) {
    if (e.key === 'Escape') e.target.blur();
    return; // typing (and the field's own undo) is the field's
  }
  const mod = e.ctrlKey || e.metaKey;
  if (mod && (e.key === 'z' || e.key === 'Z')) {
    e.preventDefault();
    if (e.shiftKey) redo();
    else undo();
    return;
  }
  if (mod && (e.key === 'y' || e.key === 'Y')) {
    e.preventDefault();
    redo();
    return;
  }
  if (mod || e.altKey) return;
  if (e.key === '?') {
    e.preventDefault();
    toggleSheet();
    return;
  }
  if (e.code === 'Space' || e.key === ' ') {
    e.preventDefault(); // not the focused checkbox, button or select
    setPlaying(!state.playing);
    return;
  }
  if (e.target.tagName === 'SELECT' && /^(Arrow|Home|End|Page|Enter)/.test(e.key)) return; // the select's own keys
  if (sheetOpen) return;
  if (e.key === 'ArrowLeft') step(e.shiftKey ? -10 : -1);
  else if (e.key === 'ArrowRight') step(e.shiftKey ? 10 : 1);
  else if (e.key === 'Home') seek(0);
  else if (e.key === 'End' && state.source) seek(state.source.T - 1);
  else if (e.key === 'b' || e.key === 'B') setBrush(!timeline.brushGiven);
  else if (e.key === 'f' || e.key === 'F') viewer.frame(viewer.rigs, true, state.time);
  else if (e.key === 'k' || e.key === 'K') toggleKeyframe();
  else if (e.key === '+' || e.key === '=') timeline.zoomBy(2);
  else if (e.key === '-' || e.key === '_') timeline.zoomBy(0.5);
  else if (e.key === '0') timeline.fit();
  else if (e.key === '[') showRun(state.run - 1);
  else if (e.key === ']') showRun(state.run + 1);
  else if (/^[1-9]$/.test(e.key)) choose(Number(e.key) - 1);
  else if (e.key === 'Escape') {
    if (state.range) timeline.setRange(null);
    else {
      state.selection.clear();
      selectionChanged();
    }
  }
}

function setBrush(given) {
  timeline.brushGiven = given;
  for (const b of $('brush').children) b.classList.toggle('on', (b.dataset.given === '1') === given);
}

function step(n) {
  if (!state.source) return;
  setPlaying(false);
  seek(currentFrame() + n);
}

// A small read-only window for scripts and the end-to-end tests: what is loaded and where each skeleton is drawn.
window.motionsynthEditor = {
  summary: () => ({
    source: state.source ? { id: state.source.id, frames: state.source.T, joints: state.source.J,
      fps: state.source.fps, skeleton: state.source.skeleton, name: state.source.name,
      models: state.source.models || [] } : null,
    samples: currentSamples().map((s) => s.motion.id),
    sampleInfo: currentSamples().map((s) => ({ id: s.motion.id, frames: s.motion.T, fps: s.motion.fps,
      maskFrames: s.motion.mask ? s.motion.mask.length / s.motion.J : null })),
    chosen: state.chosen,
    rigs: viewer ? viewer.rigs.map((r) => r.key) : [],
    playing: state.playing,
    frame: currentFrame(),
    missing: state.mask ? state.mask.reduce((n, v) => n + (v ? 0 : 1), 0) : 0,
    maskSpec: state.maskSpec,
    preset: state.preset,
    job: state.job ? state.job.id : null,
    model: state.modelName,
    models: state.models.map((m) => ({ name: m.name, loaded: m.loaded, skeleton: m.skeleton })),
    actions: [...$('action').options].map((o) => o.value).filter(Boolean),
    styles: [...$('style').options].map((o) => o.value).filter(Boolean),
    runs: state.runs.map((r) => ({ id: r.id, model: r.model, seed: r.seed, temperature: r.temperature,
      samples: r.samples.map((s) => s.motion.id) })),
    run: state.run,
    undo: state.undo.length,
    redo: state.redo.length,
    clip: state.clipKey,
    savedClips: [...sessions.keys()],
    view: timeline ? timeline.view() : null,
    range: state.range,
    markers: timeline ? timeline.markers.slice() : [],
    sections: sidebar ? sidebar.state() : {},
    // Per timeline row (a body part, by its label): its own key frames, where the whole pose is not keyed.
    partMarkers: timeline ? Object.fromEntries(timeline.rows.slice(1)
      .map((row, i) => [row.label, timeline.partMarkers[i + 1]])) : {},
  }),
  /** The mask's missing frames (any joint missing) as [first, last] runs. */
  gaps: () => {
    if (!state.source) return [];
    const { T, J } = state.source;
    const out = [];
    let start = -1;
    for (let t = 0; t <= T; t++) {
      let miss = false;
      if (t < T) for (let j = 0; j < J; j++) if (!state.mask[t * J + j]) { miss = true; break; }
      if (miss && start < 0) start = t;
      if (!miss && start >= 0) { out.push([start, t - 1]); start = -1; }
    }
    return out;
  },
  /** Per drawn skeleton: its foot joints, those on the ground at its current frame, and the share of frames
   * where any is. */
  contacts: () => (viewer ? viewer.rigs.map((rig) => {
    const m = rig.motion;
    const c = contactsOf(m);
    let framesWithContact = 0;
    for (let t = 0; t < m.T; t++) {
      if (m.footJoints.some((j) => c[t * m.J + j])) framesWithContact++;
    }
    return { key: rig.key, feet: m.footJoints.map((j) => m.jointNames[j]), frame: rig.frame,
      down: m.footJoints.filter((j) => c[rig.frame * m.J + j]).map((j) => m.jointNames[j]),
      share: framesWithContact / m.T,
      perFrame: Array.from({ length: m.T }, (_, t) => m.footJoints.filter((j) => c[t * m.J + j]).length) };
  }) : []),
  screenBoxes: () => (viewer ? viewer.screenBoxes() : []),
};

init();
