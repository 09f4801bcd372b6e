// The mask timeline: a dope sheet with one row per body part (plus one for the selection or all joints).
// Each cell shows how much of that part is given at that frame; dragging paints a frame range given or missing,
// Shift+drag selects a range, a click (or a drag on the ruler) moves the playhead. The wheel (or zoomBy) zooms
// around the pointer, Shift+wheel pans; when zoomed, the strip at the bottom shows the visible part of the clip
// and can be dragged. Key frames (given frames between missing ones) are marked on the ruler; a body part keyed on
// its own (a hand given inside a gap) is marked in its row.

const LABEL_W = 112;
const RULER_H = 24;
const ROW_H = 17;
const ROW_GAP = 3;
const OVERVIEW_H = 8;
const MIN_SPAN = 12; // frames visible at the deepest zoom
const COLORS = {
  bg: '#15171c',
  label: '#9aa3b0',
  labelActive: '#ffd54a',
  ruler: '#1d2027',
  tick: '#4a515e',
  tickText: '#7f8896',
  given: [92, 104, 122],
  missing: [232, 121, 58],
  playhead: '#f4f6fa',
  range: 'rgba(54,197,240,0.18)',
  rangeEdge: '#36c5f0',
  key: '#ffd54a',
  overview: '#2a2f38',
  window: '#5a6372',
};

export class Timeline {
  constructor(canvas, { onScrub, onPaint, onLabelClick, onHover, onRange, onView }) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onScrub = onScrub;
    this.onPaint = onPaint;
    this.onLabelClick = onLabelClick;
    this.onHover = onHover || (() => {});
    this.onRange = onRange || (() => {});
    this.onView = onView || (() => {});
    this.T = 0;
    this.rows = [];
    this.fractions = [];
    this.frame = 0;
    this.drag = null;
    this.brushGiven = false;
    this.activeRows = new Set();
    this.range = null; // {a, b}: frames a..b, both included
    this.markers = []; // key frames (whole poses)
    this.partMarkers = []; // per row: frames where that row's joints are keyed and the whole pose is not
    this.v0 = 0; // the visible frames: [v0, v1)
    this.v1 = 1;
    this.layer = document.createElement('canvas');
    this._bind();
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  get height() {
    return RULER_H + this.rows.length * (ROW_H + ROW_GAP) + 6 + OVERVIEW_H;
  }

  get zoomed() {
    return this.T > 0 && (this.v0 > 0 || this.v1 < this.T);
  }

  resize() {
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    const w = Math.max(200, this.canvas.parentElement.clientWidth);
    const h = Math.max(RULER_H + 20, this.height);
    this.canvas.style.height = `${h}px`;
    for (const c of [this.canvas, this.layer]) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    this.cssW = w;
    this.cssH = h;
    this.dpr = dpr;
    this.redrawLayer();
    this.draw();
  }

  /** rows: [{label, joints}], mask: Uint8Array (T * J), 1 = given. */
  setData(T, J, rows, mask) {
    this.T = T;
    this.J = J;
    this.rows = rows;
    this.range = null;
    this.v0 = 0;
    this.v1 = T;
    this.setMask(mask);
    this.resize();
  }

  setMask(mask) {
    const { T, J } = this;
    this.fractions = this.rows.map((row) => {
      const f = new Float32Array(T);
      const joints = row.joints.length ? row.joints : [...Array(J).keys()];
      for (let t = 0; t < T; t++) {
        let given = 0;
        for (const j of joints) given += mask[t * J + j];
        f[t] = given / joints.length;
      }
      return f;
    });
    this.markers = keyFrames(this.fractions[0] || new Float32Array(0));
    // Row 0 is every joint (or the selection, drawn from every joint): its keys are the whole-pose markers.
    const whole = new Set(this.markers);
    this.partMarkers = this.fractions.map((frac, r) => (r === 0 ? [] : keyFrames(frac).filter((t) => !whole.has(t))));
    this.redrawLayer();
    this.draw();
  }

  setRowLabel(index, label, joints) {
    if (!this.rows[index]) return;
    this.rows[index].label = label;
    this.rows[index].joints = joints;
  }

  /** Move the playhead; ``follow`` pages the view so that it stays visible (while playing). */
  setFrame(frame, follow = false) {
    if (follow && !this.drag && this.zoomed && (frame < this.v0 || frame >= this.v1)) {
      const span = this.v1 - this.v0;
      this.setView(frame - span * 0.1, frame + span * 0.9);
    }
    if (frame !== this.frame) {
      this.frame = frame;
      this.draw();
    }
  }

  setRange(range) {
    this.range = range ? { a: Math.min(range.a, range.b), b: Math.max(range.a, range.b) } : null;
    this.draw();
    this.onRange(this.range);
  }

  // ---------------------------------------------------------------- zoom
  setView(v0, v1) {
    const T = this.T;
    if (!T) return;
    let span = Math.max(Math.min(MIN_SPAN, T), Math.min(T, v1 - v0));
    let a = v0;
    if (a < 0) a = 0;
    if (a + span > T) a = T - span;
    span = Math.min(span, T - a);
    const changed = a !== this.v0 || a + span !== this.v1;
    this.v0 = a;
    this.v1 = a + span;
    if (changed) {
      this.redrawLayer();
      this.draw();
      this.onView(this.view());
    }
  }

  view() {
    return { first: Math.floor(this.v0), last: Math.ceil(this.v1) - 1, span: this.v1 - this.v0, frames: this.T,
      v0: this.v0, v1: this.v1 };
  }

  /** Zoom by ``factor`` (>1 in) keeping ``anchor`` (a frame; default the playhead) where it is on screen. */
  zoomBy(factor, anchor = this.frame + 0.5) {
    if (!this.T) return;
    const span = this.v1 - this.v0;
    const next = Math.max(Math.min(MIN_SPAN, this.T), Math.min(this.T, span / factor));
    const at = Math.max(this.v0, Math.min(this.v1, anchor));
    const u = (at - this.v0) / span;
    this.setView(at - u * next, at - u * next + next);
  }

  fit() {
    this.setView(0, this.T);
  }

  zoomTo(a, b) {
    const pad = Math.max(1, (b - a + 1) * 0.08);
    this.setView(a - pad, b + 1 + pad);
  }

  // ---------------------------------------------------------------- geometry
  trackW() {
    return Math.max(1, this.cssW - LABEL_W - 8);
  }

  xOf(frame) {
    return LABEL_W + ((frame - this.v0) / Math.max(1e-6, this.v1 - this.v0)) * this.trackW();
  }

  frameAt(x) {
    const f = Math.floor(this.v0 + ((x - LABEL_W) / this.trackW()) * (this.v1 - this.v0));
    return Math.max(0, Math.min(this.T - 1, f));
  }

  rowAt(y) {
    if (y < RULER_H) return -1;
    if (y >= this.cssH - OVERVIEW_H - 1) return -3; // the overview strip
    const r = Math.floor((y - RULER_H) / (ROW_H + ROW_GAP));
    return r >= 0 && r < this.rows.length ? r : -2;
  }

  // ---------------------------------------------------------------- drawing
  redrawLayer() {
    const ctx = this.layer.getContext('2d');
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.fillStyle = COLORS.bg;
    ctx.fillRect(0, 0, this.cssW, this.cssH);
    ctx.fillStyle = COLORS.ruler;
    ctx.fillRect(0, 0, this.cssW, RULER_H);
    if (!this.T) {
      ctx.fillStyle = COLORS.tickText;
      ctx.font = '12px system-ui, sans-serif';
      ctx.fillText('Open a motion to see its timeline', LABEL_W, RULER_H + 16);
      return;
    }
    this._drawRuler(ctx);
    const W = this.trackW();
    const cols = Math.max(1, Math.round(W * this.dpr));
    const span = this.v1 - this.v0;
    this.rows.forEach((row, r) => {
      const y = RULER_H + r * (ROW_H + ROW_GAP) + ROW_GAP;
      ctx.fillStyle = this.activeRows.has(r) ? COLORS.labelActive : COLORS.label;
      ctx.font = `${r === 0 ? '600 ' : ''}11px system-ui, sans-serif`;
      ctx.textBaseline = 'middle';
      ctx.fillText(row.label, 10, y + ROW_H / 2);
      const frac = this.fractions[r];
      // One device-pixel column at a time: the least-given frame in the column, so short gaps stay visible.
      for (let c = 0; c < cols; c++) {
        const f0 = Math.max(0, Math.floor(this.v0 + (c / cols) * span));
        const f1 = Math.min(this.T, Math.max(f0 + 1, Math.floor(this.v0 + ((c + 1) / cols) * span)));
        let g = 1;
        for (let f = f0; f < f1; f++) g = Math.min(g, frac[f]);
        const mix = COLORS.missing.map((m, i) => Math.round(m + (COLORS.given[i] - m) * g));
        ctx.fillStyle = `rgb(${mix[0]},${mix[1]},${mix[2]})`;
        ctx.fillRect(LABEL_W + c / this.dpr, y, 1 / this.dpr + 0.02, ROW_H);
      }
      if (span <= W / 6) { // frame separators when frames are wide
        ctx.fillStyle = 'rgba(0,0,0,0.25)';
        for (let f = Math.ceil(this.v0); f < this.v1; f++) ctx.fillRect(this.xOf(f), y, 1, ROW_H);
      }
    });
    this._drawMarkers(ctx);
    this._drawPartMarkers(ctx);
    this._drawOverview(ctx);
  }

  _drawRuler(ctx) {
    const W = this.trackW();
    const span = this.v1 - this.v0;
    const steps = [1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000, 10000];
    const major = steps.find((s) => (s / span) * W >= 60) || 20000;
    const minor = steps.slice().reverse().find((s) => s < major && major % s === 0 && (s / span) * W >= 8);
    const stepBy = minor || major;
    ctx.font = '10px ui-monospace, SFMono-Regular, Menlo, monospace';
    ctx.textBaseline = 'top';
    for (let f = Math.ceil(this.v0 / stepBy) * stepBy; f <= this.v1; f += stepBy) {
      const x = this.xOf(f);
      const isMajor = f % major === 0;
      ctx.fillStyle = COLORS.tick;
      ctx.fillRect(x, isMajor ? 12 : 17, 1, isMajor ? 12 : 7);
      if (isMajor && x < this.cssW - 20) {
        ctx.fillStyle = COLORS.tickText;
        ctx.fillText(String(f), x + 3, 3);
      }
    }
    ctx.fillStyle = COLORS.tickText;
    ctx.font = '10px system-ui, sans-serif';
    ctx.fillText(this.zoomed ? `frame · ${Math.round((100 * span) / this.T)}%` : 'frame', 10, 7);
  }

  _drawMarkers(ctx) {
    ctx.fillStyle = COLORS.key;
    for (const f of this.markers) {
      if (f + 1 < this.v0 || f > this.v1) continue;
      const x = this.xOf(f + 0.5);
      ctx.beginPath();
      ctx.moveTo(x, RULER_H - 9);
      ctx.lineTo(x + 4, RULER_H - 5);
      ctx.lineTo(x, RULER_H - 1);
      ctx.lineTo(x - 4, RULER_H - 5);
      ctx.closePath();
      ctx.fill();
    }
  }

  _drawPartMarkers(ctx) {
    ctx.fillStyle = COLORS.key;
    ctx.strokeStyle = COLORS.bg; // an outline keeps the diamond apart from a grey (given) cell
    ctx.lineWidth = 1;
    this.partMarkers.forEach((frames, r) => {
      const cy = RULER_H + r * (ROW_H + ROW_GAP) + ROW_GAP + ROW_H / 2;
      for (const f of frames) {
        if (f + 1 < this.v0 || f > this.v1) continue;
        const x = this.xOf(f + 0.5);
        ctx.beginPath();
        ctx.moveTo(x, cy - 5);
        ctx.lineTo(x + 5, cy);
        ctx.lineTo(x, cy + 5);
        ctx.lineTo(x - 5, cy);
        ctx.closePath();
        ctx.fill();
        ctx.stroke();
      }
    });
  }

  _drawOverview(ctx) {
    const y = this.cssH - OVERVIEW_H;
    const W = this.trackW();
    ctx.fillStyle = COLORS.overview;
    ctx.fillRect(LABEL_W, y + 2, W, OVERVIEW_H - 3);
    if (!this.zoomed) return;
    const x0 = LABEL_W + (this.v0 / this.T) * W;
    const x1 = LABEL_W + (this.v1 / this.T) * W;
    ctx.fillStyle = COLORS.window;
    ctx.fillRect(x0, y + 2, Math.max(4, x1 - x0), OVERVIEW_H - 3);
  }

  draw() {
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    if (!this.T) return;
    const rowsBottom = RULER_H + this.rows.length * (ROW_H + ROW_GAP) + ROW_GAP;
    ctx.save();
    ctx.beginPath();
    ctx.rect(LABEL_W, 0, this.trackW(), this.cssH);
    ctx.clip();
    const range = this.drag && this.drag.selecting ? { a: Math.min(this.drag.f0, this.drag.f1), b: Math.max(this.drag.f0, this.drag.f1) }
      : this.range;
    if (range) {
      const xa = this.xOf(range.a);
      const xb = this.xOf(range.b + 1);
      ctx.fillStyle = COLORS.range;
      ctx.fillRect(xa, 0, xb - xa, rowsBottom);
      ctx.fillStyle = COLORS.rangeEdge;
      ctx.fillRect(xa, 0, 1, rowsBottom);
      ctx.fillRect(xb - 1, 0, 1, rowsBottom);
    }
    if (this.drag && this.drag.painting) {
      const { row, f0, f1, given } = this.drag;
      const a = Math.min(f0, f1);
      const b = Math.max(f0, f1);
      const y = RULER_H + row * (ROW_H + ROW_GAP) + ROW_GAP;
      ctx.fillStyle = given ? 'rgba(160,176,200,0.55)' : 'rgba(255,140,70,0.6)';
      ctx.fillRect(this.xOf(a), y - 1, this.xOf(b + 1) - this.xOf(a), ROW_H + 2);
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 1;
      ctx.strokeRect(this.xOf(a) + 0.5, y - 0.5, this.xOf(b + 1) - this.xOf(a) - 1, ROW_H + 1);
      ctx.fillStyle = '#fff';
      ctx.font = '600 11px system-ui, sans-serif';
      ctx.textBaseline = 'middle';
      const text = `${a}–${b} ${given ? 'given' : 'missing'}`;
      ctx.fillText(text, Math.max(LABEL_W + 2, Math.min(this.xOf(a) + 4, this.cssW - 90)), y + ROW_H / 2);
    }
    if (this.frame + 1 >= this.v0 && this.frame <= this.v1) {
      const x = this.xOf(this.frame + 0.5);
      ctx.fillStyle = COLORS.playhead;
      ctx.fillRect(x - 0.5, RULER_H - 2, 1.5, rowsBottom - RULER_H + 2);
      ctx.beginPath();
      ctx.moveTo(x - 6, RULER_H - 10);
      ctx.lineTo(x + 6, RULER_H - 10);
      ctx.lineTo(x, RULER_H - 2);
      ctx.closePath();
      ctx.fill();
    }
    ctx.restore();
  }

  // ---------------------------------------------------------------- interaction
  _bind() {
    const c = this.canvas;
    const pos = (e) => {
      const r = c.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top };
    };
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    c.addEventListener('wheel', (e) => {
      if (!this.T) return;
      e.preventDefault();
      const { x } = pos(e);
      const span = this.v1 - this.v0;
      const horizontal = Math.abs(e.deltaX) > Math.abs(e.deltaY);
      if (e.shiftKey || horizontal) {
        const d = horizontal ? e.deltaX : e.deltaY;
        this.setView(this.v0 + (d / this.trackW()) * span, this.v1 + (d / this.trackW()) * span);
      } else {
        const anchor = x >= LABEL_W ? this.v0 + ((x - LABEL_W) / this.trackW()) * span : this.frame + 0.5;
        this.zoomBy(Math.exp(-e.deltaY * 0.0015), anchor);
      }
    }, { passive: false });
    c.addEventListener('pointerdown', (e) => {
      if (!this.T) return;
      const { x, y } = pos(e);
      const row = this.rowAt(y);
      if (x < LABEL_W) {
        if (row >= 0) this.onLabelClick(row);
        return;
      }
      c.setPointerCapture(e.pointerId);
      if (row === -3) { // drag the visible window along the overview strip
        const W = this.trackW();
        const at = ((x - LABEL_W) / W) * this.T;
        if (at < this.v0 || at > this.v1) {
          const span = this.v1 - this.v0;
          this.setView(at - span / 2, at + span / 2);
        }
        this.drag = { overview: true, x0: x, v0: this.v0 };
        return;
      }
      const frame = this.frameAt(x);
      const invert = e.button === 2 || e.altKey;
      this.drag = { row, x0: x, f0: frame, f1: frame, painting: false, selecting: e.shiftKey,
        given: invert ? !this.brushGiven : this.brushGiven };
      if (row === -1 && !e.shiftKey) this.onScrub(frame);
      this.draw();
    });
    c.addEventListener('pointermove', (e) => {
      const { x, y } = pos(e);
      if (!this.drag) {
        const row = this.rowAt(y);
        this.onHover(x >= LABEL_W && row >= -1 && this.T ? { frame: this.frameAt(x), row } : null);
        c.style.cursor = x < LABEL_W ? 'pointer' : row === -1 ? 'ew-resize' : row >= 0 ? (e.shiftKey ? 'text' : 'crosshair')
          : row === -3 ? 'grab' : 'default';
        return;
      }
      if (this.drag.overview) {
        const span = this.v1 - this.v0;
        const v0 = this.drag.v0 + ((x - this.drag.x0) / this.trackW()) * this.T;
        this.setView(v0, v0 + span);
        return;
      }
      const frame = this.frameAt(x);
      if (this.drag.selecting) {
        this.drag.f1 = frame;
        this.draw();
        return;
      }
      if (this.drag.row < 0) {
        this.onScrub(frame);
        return;
      }
      if (!this.drag.painting && Math.abs(x - this.drag.x0) > 3) this.drag.painting = true;
      this.drag.f1 = frame;
      this.draw();
    });
    const finish = (e) => {
      if (!this.drag) return;
      const d = this.drag;
      this.drag = null;
      if (d.selecting) {
        if (d.f0 === d.f1 && Math.abs((e ? pos(e).x : d.x0) - d.x0) <= 3) this.setRange(null);
        else this.setRange({ a: d.f0, b: d.f1 });
      } else if (!d.overview && d.row >= 0) {
        if (d.painting) this.onPaint(d.row, Math.min(d.f0, d.f1), Math.max(d.f0, d.f1), d.given);
        else this.onScrub(d.f0);
      }
      this.draw();
      if (e && c.hasPointerCapture(e.pointerId)) c.releasePointerCapture(e.pointerId);
    };
    c.addEventListener('pointerup', finish);
    c.addEventListener('pointercancel', finish);
    c.addEventListener('pointerleave', () => this.onHover(null));
  }
}

/** Whether frame ``t`` is a key frame of ``frac`` (given share per frame): fully given, its neighbours mostly
 * missing. */
export function isKeyAt(frac, t) {
  if (frac[t] < 0.999) return false;
  const before = t > 0 ? frac[t - 1] : null;
  const after = t < frac.length - 1 ? frac[t + 1] : null;
  return (before !== null || after !== null) && (before === null || before < 0.5) && (after === null || after < 0.5);
}

/** The key frames of ``frac`` (see isKeyAt). */
export function keyFrames(frac) {
  const out = [];
  for (let t = 0; t < frac.length; t++) if (isKeyAt(frac, t)) out.push(t);
  return out;
}
