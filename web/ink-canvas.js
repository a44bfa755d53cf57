// A canvas to write one line on, with a mouse, a pen or a finger (Pointer Events). It keeps every
// point the browser reports (the coalesced ones between frames too) with its time, and each pen
// lift as the end of a stroke. Guide lines show the baseline and the x-height, so the line can be
// brought to millimetres the way the engines write: x-height 2.5 mm, baseline at y = 0.
'use strict';

class InkCanvas {
  // onChange(strokes) after each stroke ends, on clear and on setStrokes.
  constructor(canvas, onChange) {
    this.canvas = canvas;
    this.onChange = onChange || (() => {});
    this.strokes = [];     // [[[x_px, y_px, t_ms], ...], ...], t from the line's first point
    this.t0 = null;        // performance-clock time of the first point
    this.active = null;    // the stroke being drawn, and its pointer
    this.pointerId = null;
    canvas.style.touchAction = 'none';  // the finger writes; it does not scroll the page
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('pointercancel', (e) => this.up(e));
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  // The guides, in CSS pixels from the top: the baseline and the height of a lowercase x.
  guides() {
    const h = this.canvas.clientHeight || 200;
    return { baseline: Math.round(h * 0.62), xHeight: Math.round(h * 0.18) };
  }

  resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = this.canvas.clientWidth || 800, h = this.canvas.clientHeight || 200;
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.redraw();
  }

  point(e) {
    const r = this.canvas.getBoundingClientRect();
    if (this.t0 === null) this.t0 = e.timeStamp;
    return [e.clientX - r.left, e.clientY - r.top, e.timeStamp - this.t0];
  }

  down(e) {
    if (this.active) return;  // a second finger while writing is ignored
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    e.preventDefault();
    this.canvas.setPointerCapture(e.pointerId);  // keep the stroke when the pen leaves the canvas
    this.pointerId = e.pointerId;
    this.active = [this.point(e)];
    this.strokes.push(this.active);
    this.redraw();
  }

  move(e) {
    if (!this.active || e.pointerId !== this.pointerId) return;
    const events = e.getCoalescedEvents ? e.getCoalescedEvents() : [];
    for (const c of events.length ? events : [e]) this.active.push(this.point(c));
    this.redraw();
  }

  up(e) {
    if (!this.active || e.pointerId !== this.pointerId) return;
    if (this.canvas.hasPointerCapture(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
    this.active = null;
    this.pointerId = null;
    this.onChange(this.strokes);
  }

  clear() {
    this.strokes = [];
    this.active = null;
    this.t0 = null;
    this.redraw();
    this.onChange(this.strokes);
  }

  setStrokes(strokes) {
    this.strokes = strokes.map((s) => s.map((p) => p.slice()));
    this.active = null;
    const last = this.strokes.flat().pop();
    this.t0 = last ? performance.now() - last[2] - 1000 : null;  // new strokes come later in time
    this.redraw();
    this.onChange(this.strokes);
  }

  pointCount() { return this.strokes.reduce((n, s) => n + s.length, 0); }

  // The strokes as the server takes them: [x, y, t] in mm and seconds, x from the leftmost ink,
  // y down from the baseline guide, scaled so the guides' x-height is 2.5 mm.
  toMillimetres() {
    const { baseline, xHeight } = this.guides();
    const k = 2.5 / xHeight;
    const pts = this.strokes.flat();
    const minX = pts.length ? Math.min(...pts.map((p) => p[0])) : 0;
    const r = (v, d) => Math.round(v * d) / d;
    return this.strokes.filter((s) => s.length).map((s) => s.map(([x, y, t]) =>
      [r((x - minX) * k, 1000), r((y - baseline) * k, 1000), r(t / 1000, 10000)]));
  }

  redraw() {
    const ctx = this.canvas.getContext('2d');
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    ctx.clearRect(0, 0, w, h);
    const { baseline, xHeight } = this.guides();
    ctx.lineWidth = 1;
    ctx.strokeStyle = '#9bb3d9';
    ctx.setLineDash([]);
    ctx.beginPath(); ctx.moveTo(0, baseline + 0.5); ctx.lineTo(w, baseline + 0.5); ctx.stroke();
    ctx.setLineDash([4, 5]);
    ctx.beginPath(); ctx.moveTo(0, baseline - xHeight + 0.5); ctx.lineTo(w, baseline - xHeight + 0.5); ctx.stroke();
    ctx.setLineDash([]);
    ctx.strokeStyle = '#1a1a6e';
    ctx.lineWidth = 2.2;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    for (const s of this.strokes) {
      ctx.beginPath();
      s.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      if (s.length === 1) ctx.lineTo(s[0][0] + 0.1, s[0][1]);
      ctx.stroke();
    }
  }
}
