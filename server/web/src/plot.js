// A time plot of stored and streaming channels on uPlot (a canvas plotting library made for large series;
// docs/web.md "Plots"). Several runs' channels can be overlaid; one y scale per unit (the first on the left
// axis, the second on the right); drag to zoom, wheel to zoom about the cursor, shift-drag to pan,
// double-click to reset; the legend reads the values under the cursor.
//
// Series grow with append(); redraws are throttled to one per animation frame. Each series is drawn
// through decimate() at about two points per pixel column, so a million samples draw as fast as a thousand.
import uPlot from "uplot";
import { decimate } from "./decimate.js";
import { format_value } from "./dom.js";

const PALETTE = ["#1f6fd1", "#d1495b", "#2a9d8f", "#e9a03b", "#7b4bb7", "#5c6b73", "#c2185b", "#00838f"];

export class TimePlot {
  // opts: {x_label, height, on_zoom(t0, t1) | null}
  constructor(container, opts = {}) {
    this.container = container;
    this.opts = opts;
    this.series = [];  // {key, label, unit, t: [], v: []}
    this.detail = null;  // {t0, t1, series: Map key -> [t, v]} fetched for a zoomed range
    this.uplot = null;
    this.pending = false;
    this.last_draw_ms = 0;
    this.resize_observer = new ResizeObserver(() => this.resize());
    this.resize_observer.observe(container);
  }

  // Replaces the series (each {key, label, unit, t, v}) and rebuilds the plot.
  set_series(series) {
    this.series = series.map((s, i) => Object.assign({ color: PALETTE[i % PALETTE.length] }, s));
    this.detail = null;
    this.build();
  }

  append(key, t, v) {
    const s = this.series.find((x) => x.key === key);
    if (!s || !t.length) return;
    // The stream resumes after the history read's last stored chunk; skip samples already held.
    const last = s.t.length ? s.t[s.t.length - 1] : -Infinity;
    for (let i = 0; i < t.length; ++i) {
      if (t[i] > last) {
        s.t.push(t[i]);
        s.v.push(v[i]);
      }
    }
    this.schedule();
  }

  set_detail(detail) {
    this.detail = detail;
    this.schedule();
  }

  schedule() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.redraw();
    });
  }

  width() {
    return Math.max(300, this.container.clientWidth || 800);
  }

  units() {
    const out = [];
    for (const s of this.series) if (!out.includes(s.unit)) out.push(s.unit);
    return out;
  }

  build() {
    if (this.uplot) this.uplot.destroy();
    this.uplot = null;
    if (!this.series.length) return;
    const units = this.units();
    const scale_of = (u) => "y_" + (units.indexOf(u) < 2 ? units.indexOf(u) : 1);
    // "h_inside.outboard [m]" when one channel (of any number of runs) has the axis, else its units.
    const axis_label = (k) => {
      const mine = units.filter((_, i) => (k === 0 ? i === 0 : i >= 1));
      const names = [...new Set(this.series.filter((s) => mine.includes(s.unit)).map((s) => s.channel || s.label))];
      const unit_text = mine.map((u) => `[${u || "-"}]`).join(" ");
      return names.length === 1 ? `${names[0]} ${unit_text}` : unit_text;
    };
    const self = this;
    const x_label = typeof this.opts.x_label === "function" ? this.opts.x_label() : this.opts.x_label || "t [s]";
    const axes = [
      { label: x_label, stroke: "#444", grid: { stroke: "#eee" }, ticks: { stroke: "#ddd" } },
      { scale: "y_0", label: axis_label(0), stroke: "#444", grid: { stroke: "#eee" }, ticks: { stroke: "#ddd" }, size: 64 },
    ];
    if (units.length > 1)
      axes.push({ scale: "y_1", side: 1, label: axis_label(1), stroke: "#444", grid: { show: false }, size: 64 });
    const opts = {
      width: this.width(),
      height: this.opts.height || 360,
      scales: { x: { time: false }, y_0: { auto: true }, y_1: { auto: true } },
      axes,
      series: [
        { label: x_label, value: (u, v) => (v === null || v === undefined ? "–" : format_value(v)) },
        ...this.series.map((s) => ({
          label: `${s.label} [${s.unit || "-"}]`,
          scale: scale_of(s.unit),
          stroke: s.color,
          width: 1.5,
          spanGaps: true,
          points: { show: false },
          value: (u, v) => (v === null || v === undefined ? "–" : format_value(v)),
        })),
      ],
      cursor: { drag: { x: true, y: false, setScale: true }, sync: { key: "fsdyn" } },
      legend: { live: true },
      hooks: {
        setScale: [
          (u, key) => {
            // Only the user's zoom, wheel and pan count (uPlot runs these hooks later, batched, so the
            // user's actions mark themselves: setSelect and the wheel/pan plugin).
            if (key !== "x" || !self.user_zoomed || !self.opts.on_zoom) return;
            const { min, max } = u.scales.x;
            clearTimeout(self.zoom_timer);
            self.zoom_timer = setTimeout(() => self.opts.on_zoom(min, max), 250);
          },
        ],
        setSelect: [
          (u) => {
            if (u.select.width > 0) self.user_zoomed = true;
          },
        ],
      },
      plugins: [wheel_zoom_and_pan(() => (self.user_zoomed = true))],
    };
    this.user_zoomed = false;
    this.uplot = new uPlot(opts, this.data(), this.container);
    this.uplot.over.addEventListener("dblclick", () => {
      this.detail = null;
      this.user_zoomed = false;
      this.redraw(true);
    });
  }

  // The aligned table uPlot draws: [x, y1, y2, ...], decimated to the plot's width. Within a zoomed `range`
  // that the detail read covers, the detail's samples; elsewhere (panned beyond it, reset) the full series.
  data(range = null) {
    const buckets = Math.ceil(this.width());
    const detail = this.detail && range && range.min >= this.detail.t0 && range.max <= this.detail.t1 ? this.detail : null;
    const cols = this.series.map((s) => {
      const d = detail && detail.series.get(s.key);
      return d ? decimate(d[0], d[1], buckets, 4 * buckets) : decimate(s.t, s.v, buckets, 4 * buckets);
    });
    if (!cols.length) return [[]];
    const same = cols.every((c) => c[0] === cols[0][0] || (c[0].length === cols[0][0].length && c[0][0] === cols[0][0][0] && c[0][c[0].length - 1] === cols[0][0][cols[0][0].length - 1]));
    if (same) return [cols[0][0], ...cols.map((c) => c[1])];
    return uPlot.join(cols.map((c) => [c[0], c[1]]));
  }

  // Redraws with the current data: a range the user zoomed to stays (unless `reset`), else the x axis
  // follows the data as it grows.
  redraw(reset = false) {
    if (!this.uplot) return;
    const t_start = performance.now();
    const keep = !reset && this.user_zoomed ? { min: this.uplot.scales.x.min, max: this.uplot.scales.x.max } : null;
    this.uplot.setData(this.data(keep), !keep);
    if (keep) this.uplot.setScale("x", keep);
    this.last_draw_ms = performance.now() - t_start;
    if (this.opts.on_redraw) this.opts.on_redraw(this);
  }

  resize() {
    if (this.uplot) this.uplot.setSize({ width: this.width(), height: this.opts.height || 360 });
  }

  destroy() {
    this.resize_observer.disconnect();
    if (this.uplot) this.uplot.destroy();
  }
}

// Wheel zooms the x axis about the cursor; shift-drag pans it; each calls on_user_zoom first.
function wheel_zoom_and_pan(on_user_zoom) {
  return {
    hooks: {
      ready: (u) => {
        const over = u.over;
        over.addEventListener("wheel", (e) => {
          e.preventDefault();
          const { min, max } = u.scales.x;
          if (min === null) return;
          const x = u.posToVal(e.offsetX, "x");
          const f = e.deltaY < 0 ? 0.8 : 1.25;
          on_user_zoom();
          u.setScale("x", { min: x - (x - min) * f, max: x + (max - x) * f });
        }, { passive: false });
        over.addEventListener("mousedown", (e) => {
          if (!e.shiftKey) return;
          e.stopPropagation();
          e.preventDefault();
          const x0 = e.clientX;
          const { min, max } = u.scales.x;
          const per_px = (max - min) / u.bbox.width * devicePixelRatio;
          const move = (m) => {
            const dx = (m.clientX - x0) * per_px;
            on_user_zoom();
            u.setScale("x", { min: min - dx, max: max - dx });
          };
          const up = () => {
            document.removeEventListener("mousemove", move);
            document.removeEventListener("mouseup", up);
          };
          document.addEventListener("mousemove", move);
          document.addEventListener("mouseup", up);
        }, true);
      },
    },
  };
}
