// Small DOM and formatting helpers shared by the views.

// h("div", {class: "x", onclick: f}, child, "text", ...): an element; null/false children are skipped.
export function h(tag, attrs, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k.startsWith("on")) el.addEventListener(k.slice(2), v);
    else if (k === "class") el.className = v;
    else if (k === "dataset") Object.assign(el.dataset, v);
    else el.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : String(c));
  }
  return el;
}

export function clear(el) {
  while (el.firstChild) el.firstChild.remove();
  return el;
}

export const TERMINAL = new Set(["SUCCEEDED", "FAILED", "CANCELLED"]);

export function state_badge(state) {
  return h("span", { class: "badge state-" + (state || "STATE_UNSPECIFIED").toLowerCase() }, state || "?");
}

// Protobuf JSON durations are "12.5s".
export function seconds_of(duration) {
  if (!duration) return null;
  const s = parseFloat(String(duration));
  return Number.isFinite(s) ? s : null;
}

export function format_duration(s) {
  if (s === null || s === undefined) return "";
  if (s < 1) return "<1 s";
  if (s < 90) return `${Math.round(s)} s`;
  if (s < 5400) return `${Math.round(s / 60)} min`;
  return `${(s / 3600).toFixed(1)} h`;
}

export function format_time(ts) {
  if (!ts) return "";
  const d = new Date(ts);
  const pad = (n) => String(n).padStart(2, "0");
  return `${d.getFullYear()}-${pad(d.getMonth() + 1)}-${pad(d.getDate())} ${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}`;
}

// A number with 4 significant digits, or as text.
export function format_value(v) {
  if (typeof v !== "number") return String(v);
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-3) return v.toExponential(3);
  return String(Number(v.toPrecision(4)));
}

// The progress cell: a bar with the fraction and the ETA while running.
export function progress_cell(run) {
  const p = run.progress || {};
  const f = Math.max(0, Math.min(1, p.fraction || (run.state === "SUCCEEDED" ? 1 : 0)));
  const eta = seconds_of(p.eta);
  const live = run.state === "RUNNING";
  return h(
    "div",
    { class: "progress" },
    h("div", { class: "bar" }, h("div", { class: "fill" + (live ? " live" : ""), style: `width:${(f * 100).toFixed(1)}%` })),
    h("span", { class: "pct" }, `${Math.round(f * 100)} %`, live && eta !== null ? ` · ETA ${format_duration(eta)}` : ""),
  );
}
