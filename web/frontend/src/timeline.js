// The mask timeline: a dope sheet with one row per body part (plus one for the selection or all joints).
// Each cell shows how much of that part is given at that frame; dragging paints a frame range given or missing,
// a click (or a drag on the ruler) moves the playhead.

const LABEL_W = 112;
const RULER_H = 24;
const ROW_H = 17;
const ROW_GAP = 3;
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
};

export class Timeline {
  constructor(canvas, { onScrub, onPaint, onLabelClick, onHover }) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.onScrub = onScrub;
    this.onPaint = onPaint;
    this.onLabelClick = onLabelClick;
    this.onHover = onHover || (() => {});
    this.T = 0;
    this.rows = [];
    this.fractions = [];
    this.frame = 0;
    this.drag = null;
    this.brushGiven = false;
    this.activeRows = new Set();
    this.layer = document.createElement('canvas');
    this._bind();
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  get height() {
    return RULER_H + this.rows.length * (ROW_H + ROW_GAP) + 6;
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
    this.redrawLayer();
    this.draw();
  }

  setRowLabel(index, label, joints) {
    if (!this.rows[index]) return;
    this.rows[index].label = label;
    this.rows[index].joints = joints;
  }

  setFrame(frame) {
    if (frame !== this.frame) {
      this.frame = frame;
      this.draw();
    }
  }

  // ---------------------------------------------------------------- geometry
  trackW() {
    return Math.max(1, this.cssW - LABEL_W - 8);
  }

  xOf(frame) {
    return LABEL_W + (frame / Math.max(1, this.T)) * this.trackW();
  }

  frameAt(x) {
    const f = Math.floor(((x - LABEL_W) / this.trackW()) * this.T);
    return Math.max(0, Math.min(this.T - 1, f));
  }

  rowAt(y) {
    if (y < RULER_H) return -1;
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
    this.rows.forEach((row, r) => {
      const y = RULER_H + r * (ROW_H + ROW_GAP) + ROW_GAP;
      ctx.fillStyle = this.activeRows.has(r) ? COLORS.labelActive : COLORS.label;
      ctx.font = `${r === 0 ? '600 ' : ''}11px system-ui, sans-serif`;
      ctx.textBaseline = 'middle';
      ctx.fillText(row.label, 10, y + ROW_H / 2);
      const frac = this.fractions[r];
      // One device-pixel column at a time: the least-given frame in the column, so short gaps stay visible.
      for (let c = 0; c < cols; c++) {
        const f0 = Math.floor((c / cols) * this.T);
        const f1 = Math.max(f0 + 1, Math.floor(((c + 1) / cols) * this.T));
        let g = 1;
        for (let f = f0; f < f1; f++) g = Math.min(g, frac[f]);
        const mix = COLORS.missing.map((m, i) => Math.round(m + (COLORS.given[i] - m) * g));
        ctx.fillStyle = `rgb(${mix[0]},${mix[1]},${mix[2]})`;
        ctx.fillRect(LABEL_W + c / this.dpr, y, 1 / this.dpr + 0.02, ROW_H);
      }
      if (this.T <= W / 6) { // frame separators when frames are wide
        ctx.fillStyle = 'rgba(0,0,0,0.25)';
        for (let f = 1; f < this.T; f++) ctx.fillRect(this.xOf(f), y, 1, ROW_H);
      }
    });
  }

  _drawRuler(ctx) {
    const W = this.trackW();
    const steps = [1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 5000];
    const major = steps.find((s) => (s / this.T) * W >= 60) || 10000;
    const minor = steps.slice().reverse().find((s) => s < major && major % s === 0 && (s / this.T) * W >= 8);
    ctx.font = '10px ui-monospace, SFMono-Regular, Menlo, monospace';
    ctx.textBaseline = 'top';
    for (let f = 0; f <= this.T; f += minor || major) {
      const x = this.xOf(f);
      const isMajor = f % major === 0;
      ctx.fillStyle = COLORS.tick;
      ctx.fillRect(x, isMajor ? 12 : 17, 1, isMajor ? 12 : 7);
      if (isMajor) {
        ctx.fillStyle = COLORS.tickText;
        ctx.fillText(String(f), x + 3, 3);
      }
    }
    ctx.fillStyle = COLORS.tickText;
    ctx.font = '10px system-ui, sans-serif';
    ctx.fillText('frame', 10, 7);
  }

  draw() {
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    if (!this.T) return;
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
      ctx.fillText(text, Math.min(this.xOf(a) + 4, this.cssW - 90), y + ROW_H / 2);
    }
    const x = this.xOf(this.frame + 0.5);
    ctx.fillStyle = COLORS.playhead;
    ctx.fillRect(x - 0.5, RULER_H - 2, 1.5, this.cssH - RULER_H);
    ctx.beginPath();
    ctx.moveTo(x - 6, RULER_H - 10);
    ctx.lineTo(x + 6, RULER_H - 10);
    ctx.lineTo(x, RULER_H - 2);
    ctx.closePath();
    ctx.fill();
  }

  // ---------------------------------------------------------------- interaction
  _bind() {
    const c = this.canvas;
    const pos = (e) => {
      const r = c.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top };
    };
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    c.addEventListener('pointerdown', (e) => {
      if (!this.T) return;
      const { x, y } = pos(e);
      const row = this.rowAt(y);
      if (x < LABEL_W) {
        if (row >= 0) this.onLabelClick(row);
        return;
      }
      c.setPointerCapture(e.pointerId);
      const frame = this.frameAt(x);
      const invert = e.button === 2 || e.shiftKey || e.altKey;
      this.drag = { row, x0: x, f0: frame, f1: frame, painting: false, given: invert ? !this.brushGiven : this.brushGiven };
      if (row === -1) this.onScrub(frame);
    });
    c.addEventListener('pointermove', (e) => {
      const { x, y } = pos(e);
      if (!this.drag) {
        const row = this.rowAt(y);
        this.onHover(x >= LABEL_W && row !== -2 && this.T ? { frame: this.frameAt(x), row } : null);
        c.style.cursor = x < LABEL_W ? 'pointer' : row === -1 ? 'ew-resize' : row >= 0 ? 'crosshair' : 'default';
        return;
      }
      const frame = this.frameAt(x);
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
      if (d.row >= 0) {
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
