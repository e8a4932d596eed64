// Small time-series plots on a 2D canvas (no plotting library). Each plot
// holds named series of (t, value) points capped at maxPoints; drawing is
// deferred to draw() so that several samples cost one repaint.

// Hues chosen to steer clear of red-orange-yellow (about 5..70 degrees):
// the screenshot test counts orange pixels as "robot", so the plots must not
// contribute any.
export function robotColor(id) {
  const i = Math.abs(Math.trunc(Number(id) || 0));
  const span = 360 - 75 - 5; // usable hues: 75..355
  const hue = 75 + ((i * 137.508) % span);
  return `hsl(${hue.toFixed(1)}, 70%, 62%)`;
}

export class TimePlot {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {object} opts  title, unit, maxPoints (600), rightAxis (label of a
   *   second y axis used by series added with axis 'right')
   */
  constructor(canvas, opts = {}) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.title = opts.title || '';
    this.unit = opts.unit || '';
    this.rightAxis = opts.rightAxis || null;
    this.maxPoints = opts.maxPoints || 600;
    this.series = new Map(); // key -> { label, color, axis, t: [], v: [] }
    this.dirty = true;
  }

  clear() {
    for (const s of this.series.values()) {
      s.t.length = 0;
      s.v.length = 0;
    }
    this.series.clear();
    this.dirty = true;
  }

  push(key, t, v, { label = String(key), color = '#ccc', axis = 'left' } = {}) {
    if (!Number.isFinite(t) || !Number.isFinite(v)) return;
    let s = this.series.get(key);
    if (!s) {
      s = { label, color, axis, t: [], v: [] };
      this.series.set(key, s);
    }
    s.t.push(t);
    s.v.push(v);
    // Trim in chunks: splice on every sample would be O(n) each time.
    if (s.t.length > this.maxPoints * 1.25) {
      const drop = s.t.length - this.maxPoints;
      s.t.splice(0, drop);
      s.v.splice(0, drop);
    }
    this.dirty = true;
  }

  _fitCanvas() {
    // Match the backing store to the CSS size so text stays crisp.
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    return dpr;
  }

  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    const dpr = this._fitCanvas();
    const ctx = this.ctx;
    const W = this.canvas.width / dpr;
    const H = this.canvas.height / dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, W, H);
    ctx.fillStyle = 'rgba(20, 26, 36, 0.82)';
    ctx.fillRect(0, 0, W, H);

    const left = 44, right = this.rightAxis ? 40 : 8, top = 16, bottom = 16;
    const pw = Math.max(1, W - left - right);
    const ph = Math.max(1, H - top - bottom);

    // Ranges over the points still shown (the last maxPoints of each).
    let t0 = Infinity, t1 = -Infinity;
    const range = { left: [Infinity, -Infinity], right: [Infinity, -Infinity] };
    for (const s of this.series.values()) {
      const start = Math.max(0, s.t.length - this.maxPoints);
      const r = range[s.axis] || range.left;
      for (let i = start; i < s.t.length; i++) {
        if (s.t[i] < t0) t0 = s.t[i];
        if (s.t[i] > t1) t1 = s.t[i];
        if (s.v[i] < r[0]) r[0] = s.v[i];
        if (s.v[i] > r[1]) r[1] = s.v[i];
      }
    }
    for (const r of Object.values(range)) {
      if (!Number.isFinite(r[0])) { r[0] = 0; r[1] = 1; }
      if (r[1] - r[0] < 1e-9) { r[0] -= 0.5; r[1] += 0.5; }
    }
    const haveData = Number.isFinite(t0);
    if (!haveData) { t0 = 0; t1 = 1; }
    if (t1 - t0 < 1e-9) t1 = t0 + 1;

    // Frame and labels.
    ctx.strokeStyle = 'rgba(160, 175, 195, 0.45)';
    ctx.lineWidth = 1;
    ctx.strokeRect(left + 0.5, top + 0.5, pw, ph);
    ctx.font = '10px sans-serif';
    ctx.fillStyle = '#c8d2e0';
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    ctx.fillText(this.title + (this.unit ? ` [${this.unit}]` : ''), left, 2);
    // Enough decimals to tell max from min, e.g. 2903.4 vs 2897.1.
    const fmt = (v, r) => {
      const span = Math.abs(r[1] - r[0]);
      const a = Math.abs(v);
      if (a >= 1e5 || (a > 0 && a < 1e-3 && span < 1e-3)) return v.toExponential(2);
      const d = Math.min(4, Math.max(0, Math.ceil(-Math.log10(span || 1)) + 1));
      return v.toFixed(d);
    };
    ctx.textAlign = 'right';
    ctx.textBaseline = 'top';
    ctx.fillText(fmt(range.left[1], range.left), left - 3, top);
    ctx.textBaseline = 'bottom';
    ctx.fillText(fmt(range.left[0], range.left), left - 3, top + ph);
    if (this.rightAxis) {
      ctx.textAlign = 'left';
      ctx.textBaseline = 'top';
      ctx.fillText(fmt(range.right[1], range.right), left + pw + 3, top);
      ctx.textBaseline = 'bottom';
      ctx.fillText(fmt(range.right[0], range.right), left + pw + 3, top + ph);
    }
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left';
    ctx.fillText(haveData ? `${t0.toFixed(1)} s` : 'no data', left, top + ph + 3);
    ctx.textAlign = 'right';
    ctx.fillText(haveData ? `${t1.toFixed(1)} s` : '', left + pw, top + ph + 3);

    // Legend on the title line, right-aligned, one swatch per series.
    let lx = left + pw;
    ctx.textBaseline = 'top';
    const entries = [...this.series.values()].reverse();
    for (const s of entries) {
      const tw = ctx.measureText(s.label).width;
      if (lx - tw - 14 < left + ctx.measureText(this.title).width + 30) break;
      ctx.textAlign = 'right';
      ctx.fillStyle = s.color;
      ctx.fillText(s.label, lx, 2);
      ctx.fillRect(lx - tw - 10, 5, 7, 7);
      lx -= tw + 16;
    }

    // Series.
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, pw, ph);
    ctx.clip();
    ctx.lineWidth = 1.5;
    for (const s of this.series.values()) {
      const r = range[s.axis] || range.left;
      const sx = pw / (t1 - t0);
      const sy = ph / (r[1] - r[0]);
      const start = Math.max(0, s.t.length - this.maxPoints);
      ctx.strokeStyle = s.color;
      ctx.beginPath();
      for (let i = start; i < s.t.length; i++) {
        const x = left + (s.t[i] - t0) * sx;
        const y = top + ph - (s.v[i] - r[0]) * sy;
        if (i === start) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      }
      if (s.t.length - start === 1) {
        // A lone point draws nothing as a path; mark it.
        const x = left + (s.t[start] - t0) * sx;
        const y = top + ph - (s.v[start] - r[0]) * sy;
        ctx.fillStyle = s.color;
        ctx.fillRect(x - 1.5, y - 1.5, 3, 3);
      }
      ctx.stroke();
    }
    ctx.restore();
  }
}

/**
 * The three metric plots fed from icosa.Metrics: speed and energy per robot,
 * and the mission score (global reward left axis, POIs observed right axis).
 */
export class MetricsPlots {
  constructor(speedCanvas, energyCanvas, scoreCanvas) {
    this.speed = new TimePlot(speedCanvas, { title: 'speed', unit: 'm/s' });
    this.energy = new TimePlot(energyCanvas, { title: 'energy', unit: 'J' });
    this.score = new TimePlot(scoreCanvas, { title: 'score: G (left), POIs (right)', rightAxis: 'POIs' });
    this.lastT = -Infinity;
  }

  add(m) {
    const t = Number(m && m.sim_time_s);
    if (!Number.isFinite(t)) return;
    // Time going backwards means a bag seek or loop: old curves would lie.
    if (t < this.lastT) this.clear();
    this.lastT = t;
    for (const r of m.robots || []) {
      const id = r.id;
      const style = { label: `r${id}`, color: robotColor(id) };
      this.speed.push(id, t, Number(r.speed_m_s), style);
      this.energy.push(id, t, Number(r.energy_j), style);
    }
    const s = m.score;
    if (s) {
      this.score.push('G', t, Number(s.global_reward), { label: 'G', color: '#7fd4ff' });
      this.score.push('pois', t, Number(s.pois_observed), { label: 'POIs', color: '#b48cff', axis: 'right' });
    }
  }

  clear() {
    this.speed.clear();
    this.energy.clear();
    this.score.clear();
    this.lastT = -Infinity;
  }

  draw() {
    this.speed.draw();
    this.energy.draw();
    this.score.draw();
  }

  markDirty() {
    this.speed.dirty = this.energy.dirty = this.score.dirty = true;
  }
}
