// One run (#/run/ID): its header (state, progress, times, error; cancel and delete), a live plot of chosen
// channels with other runs overlaid, the kind's own pictures (kind_views.js), the summary, the spec and the
// downloads. While the run is live the plot grows from the result stream (SSE, resumed after the last seq),
// and the header is re-read every 2 s. docs/web.md "Run page".
import { get_json, post_json, delete_run, follow_results, download, ApiError } from "./api.js";
import { h, clear, state_badge, progress_cell, format_time, format_value, seconds_of, format_duration, TERMINAL } from "./dom.js";
import { TimePlot } from "./plot.js";
import { kind_view } from "./kind_views.js";

// Channels shown first, per kind, when they exist (else the first two).
const DEFAULT_CHANNELS = {
  rig: ["lambda1", "beta"],
  flex: ["lambda1", "beta"],
  slosh: ["h_inside.outboard", "h_inside.inboard", "kinetic_energy"],
  swim: ["com_x", "com_y"],
  sweep: ["max_real_part"],
};

const run_path = (id) => `/v1/runs/${encodeURIComponent(id)}`;

export async function read_history(id, channels, { t0, t1, max_points } = {}) {
  const q = new URLSearchParams({ channels: channels.join(",") });
  if (t0 !== undefined) q.set("t0", String(t0));
  if (t1 !== undefined) q.set("t1", String(t1));
  if (max_points) q.set("max_points", String(max_points));
  const r = await get_json(`${run_path(id)}/history?${q}`);
  return r.series || [];
}

export function run_view(root, id, params) {
  let alive = true;
  let run = null;
  let stop_stream = null;
  let header_timer = null;
  const chosen = new Set((params.get("channels") || "").split(",").filter(Boolean));
  const overlays = (params.get("compare") || "").split(",").filter(Boolean);

  const header = h("section", { class: "card run-header" });
  const plot_box = h("div", { class: "plot", id: "plot" });
  const picker = h("div", { class: "channel-picker" });
  const compare_input = h("input", { type: "text", id: "compare", placeholder: "run ids to overlay, comma-separated", value: overlays.join(",") });
  const plot_note = h("span", { class: "muted", id: "plot-note" });
  const kind_box = h("section", { class: "card", id: "kind-view" });
  const summary_box = h("section", { class: "card" });
  const spec_box = h("section", { class: "card" });
  const files_box = h("section", { class: "card" });
  const error = h("div", { class: "error-box", hidden: true });

  clear(root).append(
    error, header,
    h("section", { class: "card" },
      h("div", { class: "card-head" }, h("h2", {}, "Time histories"), h("span", { class: "spacer" }), plot_note),
      h("div", { class: "plot-layout" },
        h("div", { class: "plot-side" }, h("h3", {}, "Channels"), picker,
          h("h3", {}, "Compare"), compare_input,
          h("button", { class: "ghost", onclick: () => { set_overlays(compare_input.value); } }, "overlay"),
          h("p", { class: "hint" }, "Drag to zoom · wheel zooms · shift-drag pans · double-click resets")),
        plot_box)),
    kind_box, summary_box, spec_box, files_box,
  );

  // A sweep stores one row per point with t = the point's index (docs/results.md "sweep").
  const x_label = () => (run && run.kind === "sweep" ? "sweep point" : "t [s]");
  const plot = new TimePlot(plot_box, { height: 380, x_label, on_zoom: (t0, t1) => zoom(t0, t1), on_redraw: () => note() });
  let stored_at_load = 0, held_at_load = 0;
  function note() {
    // Samples stored grow with the stream as the held ones do.
    if (!chosen.size) return (plot_note.textContent = "Pick channels to plot.");
    const held = plot.series.filter((s) => s.run === id).reduce((n, s) => n + s.t.length, 0);
    const decimated = stored_at_load > held_at_load;
    plot_note.textContent = `${held.toLocaleString()} samples` +
      (decimated ? ` (min-max decimated from ${stored_at_load.toLocaleString()} stored; zoom in for detail)` : "");
  }

  function show_error(e) {
    error.hidden = false;
    error.textContent = e.message || String(e);
  }

  function render_header() {
    const p = run.progress || {};
    const err = run.error && run.error.message;
    const actions = [];
    if (!TERMINAL.has(run.state))
      actions.push(h("button", { class: "danger", id: "cancel", onclick: async () => { try { render_run(await post_json(`${run_path(id)}:cancel`, {})); } catch (e) { show_error(e); } } }, "Cancel"));
    else
      actions.push(h("button", { class: "danger ghost", id: "delete", onclick: async () => {
        if (!confirm(`Delete run ${id} and its stored results?`)) return;
        try { await delete_run(id); location.hash = "#/runs"; } catch (e) { show_error(e); }
      } }, "Delete"));
    clear(header).append(
      h("div", { class: "card-head" },
        h("h1", {}, (run.spec && run.spec.title) || `Run ${run.id}`),
        h("span", { class: "spacer" }), state_badge(run.state), ...actions),
      h("dl", { class: "facts" },
        fact("id", h("span", { class: "mono" }, run.id)), fact("kind", run.kind), fact("owner", run.owner || "–"),
        fact("labels", Object.entries(run.labels || {}).map(([k, v]) => h("span", { class: "chip" }, `${k}=${v}`))),
        fact("created", format_time(run.createTime)), fact("started", format_time(run.startTime)),
        fact("ended", format_time(run.endTime)),
        run.kind === "sweep"
          ? fact("points", p.simTime !== undefined ? format_value(p.simTime) : "–")
          : fact("simulated", p.simTime !== undefined ? `${format_value(p.simTime)} s` : "–"),
        fact("progress", progress_cell(run)),
        run.state === "RUNNING" && seconds_of(p.eta) !== null ? fact("ETA", format_duration(seconds_of(p.eta))) : null),
      ...(err ? [h("div", { class: "error-box" }, `${run.error.status || ""} ${err}`)] : []),
    );
  }

  function render_run(r) {
    const was_live = run && !TERMINAL.has(run.state);
    run = r;
    render_header();
    if (was_live && TERMINAL.has(run.state)) {
      render_summary();
      kind_view(kind_box, run);
      render_files();
    }
  }

  function fact(name, ...value) {
    return h("div", {}, h("dt", {}, name), h("dd", {}, ...value));
  }

  function render_picker() {
    clear(picker);
    for (const c of run.channels || []) {
      picker.append(h("label", { class: "check" },
        h("input", { type: "checkbox", value: c.name, checked: chosen.has(c.name), onchange: (e) => {
          if (e.target.checked) chosen.add(c.name); else chosen.delete(c.name);
          load_plot();
        } }),
        h("span", {}, c.name), h("span", { class: "muted" }, ` ${c.unit || "-"}`)));
    }
    if (!(run.channels || []).length) picker.append(h("p", { class: "muted" }, "No channels yet."));
  }

  function set_overlays(text) {
    overlays.length = 0;
    for (const x of text.split(",").map((s) => s.trim()).filter(Boolean)) if (x !== id) overlays.push(x);
    load_plot();
  }

  function remember_choice() {
    const q = new URLSearchParams();
    if (chosen.size) q.set("channels", [...chosen].join(","));
    if (overlays.length) q.set("compare", overlays.join(","));
    history_replace(`#/run/${id}` + (q.toString() ? "?" + q : ""));
  }

  // Reads the chosen channels of this run and the overlaid runs, then follows this run's stream if live.
  async function load_plot() {
    if (stop_stream) stop_stream();
    stop_stream = null;
    remember_choice();
    const names = [...chosen];
    const max_points = 4 * Math.ceil(plot_box.clientWidth || 800);
    const started = performance.now();
    const fresh = await get_json(run_path(id));
    const t_run = performance.now();
    const series = [];
    const units = new Map((fresh.channels || []).map((c) => [c.name, c.unit]));
    if (names.length) {
      for (const s of await read_history(id, names, { max_points }))
        series.push({ key: `${id}/${s.channel}`, run: id, channel: s.channel, label: overlays.length ? `${run_label(fresh)}: ${s.channel}` : s.channel, unit: s.unit || units.get(s.channel) || "", t: s.t || [], v: s.values || [] });
      for (const other of overlays) {
        try {
          const o = await get_json(run_path(other));
          const have = new Set((o.channels || []).map((c) => c.name));
          const common = names.filter((n) => have.has(n));
          if (!common.length) continue;
          for (const s of await read_history(other, common, { max_points }))
            series.push({ key: `${other}/${s.channel}`, run: other, channel: s.channel, label: `${run_label(o)}: ${s.channel}`, unit: s.unit || "", t: s.t || [], v: s.values || [] });
        } catch (e) {
          show_error(new Error(`compare ${other}: ${e.message}`));
        }
      }
    }
    if (!alive) return;
    const t_history = performance.now();
    plot.set_series(series);
    // bench/web: GetRun + ReadTimeHistory + first draw, and each part.
    const t_drawn = performance.now();
    window.__fsdyn_plot_timing = { get_run: t_run - started, history: t_history - t_run, draw: t_drawn - t_history };
    window.__fsdyn_plot_ms = t_drawn - started;
    window.__fsdyn_plot_points = series.reduce((n, s) => n + s.t.length, 0);
    held_at_load = series.filter((s) => s.run === id).reduce((n, s) => n + s.t.length, 0);
    stored_at_load = (fresh.channels || []).filter((c) => chosen.has(c.name)).reduce((n, c) => n + Number(c.samples || 0), 0);
    note();
    if (!TERMINAL.has(fresh.state) && names.length) {
      stop_stream = follow_results(id, Number(fresh.lastSeq || 0), names, {
        on_chunk: (c) => { if (c.channel) plot.append(`${id}/${c.channel}`, c.t || [], c.values || []); },
        on_end: (r) => render_run(r),
        on_error: show_error,
      });
    }
  }

  async function zoom(t0, t1) {
    // A zoomed range is re-read at full detail (the first read was decimated to the plot's width).
    if (t0 === null || t1 === null) return;
    const max_points = 4 * Math.ceil(plot_box.clientWidth || 800);
    const by_run = new Map();
    for (const s of plot.series) (by_run.get(s.run) || by_run.set(s.run, []).get(s.run)).push(s.channel);
    const detail = new Map();
    try {
      for (const [rid, chans] of by_run)
        for (const s of await read_history(rid, chans, { t0, t1, max_points })) detail.set(`${rid}/${s.channel}`, [s.t || [], s.values || []]);
      plot.set_detail({ t0, t1, series: detail });
    } catch (e) {
      show_error(e);
    }
  }

  function render_summary() {
    const rows = (run.summary || []).map((e) => {
      // proto3 JSON omits zeros: an entry without text is a number, 0 when absent.
      const v = e.text !== undefined && e.text !== "" ? e.text : format_value(e.number || 0);
      return h("tr", {}, h("td", {}, e.key), h("td", { class: "val" }, v), h("td", { class: "muted" }, e.unit || ""));
    });
    clear(summary_box).append(h("h2", {}, "Summary"),
      rows.length ? h("table", { class: "summary" }, h("tbody", {}, rows)) : h("p", { class: "muted" }, "No summary yet (written when the run ends)."));
  }

  function render_spec() {
    const text = JSON.stringify(run.spec || {}, null, 2);
    clear(spec_box).append(
      h("div", { class: "card-head" }, h("h2", {}, "Spec"), h("span", { class: "spacer" }),
        h("button", { class: "ghost", onclick: () => { sessionStorage.setItem("fsdyn.draft", text); location.hash = "#/submit?draft=1"; } }, "Edit as new run")),
      h("pre", { class: "json" }, text));
  }

  async function render_files() {
    const base = `${run_path(id)}`;
    const buttons = [
      h("button", { class: "ghost", onclick: () => download(`${base}/export.csv`, `${id}.csv`).catch(show_error) }, "CSV"),
      h("button", { class: "ghost", onclick: () => download(`${base}/export.h5`, `${id}.h5`).catch(show_error) }, "HDF5"),
    ];
    const list = h("ul", { class: "files" });
    clear(files_box).append(h("h2", {}, "Downloads"), h("div", { class: "buttons" }, buttons), h("h3", {}, "Field files"), list);
    try {
      const a = await get_json(`${base}/artifacts`);
      const items = a.artifacts || [];
      if (!items.length) list.append(h("li", { class: "muted" }, "This run wrote no field files."));
      for (const f of items)
        list.append(h("li", {}, h("a", { href: "#", onclick: (e) => { e.preventDefault(); download(`${base}/artifacts/${encodeURIComponent(f.name)}`, f.name).catch(show_error); } }, f.name),
          h("span", { class: "muted" }, f.sizeBytes ? ` ${(Number(f.sizeBytes) / 1024).toFixed(1)} KiB` : "")));
    } catch (e) {
      list.append(h("li", { class: "muted" }, e.message));
    }
  }

  async function refresh_header() {
    if (!alive) return;
    try {
      render_run(await get_json(run_path(id)));
      if (run.channels && picker.childElementCount !== run.channels.length) render_picker();
    } catch (e) {
      if (e instanceof ApiError && e.status === 404) return show_error(e);
    }
    if (!TERMINAL.has(run.state)) header_timer = setTimeout(refresh_header, 2000);
  }

  (async () => {
    try {
      run = await get_json(run_path(id));
    } catch (e) {
      return show_error(e);
    }
    if (!chosen.size) {
      const names = (run.channels || []).map((c) => c.name);
      const want = (DEFAULT_CHANNELS[run.kind] || []).filter((n) => names.includes(n));
      for (const n of want.length ? want : names.slice(0, 2)) chosen.add(n);
    }
    render_header();
    render_picker();
    render_summary();
    render_spec();
    render_files();
    kind_view(kind_box, run);
    await load_plot().catch(show_error);
    if (!TERMINAL.has(run.state)) header_timer = setTimeout(refresh_header, 2000);
  })();

  return () => {
    alive = false;
    clearTimeout(header_timer);
    if (stop_stream) stop_stream();
    plot.destroy();
  };
}

// A run's name in a legend: its title, shortened, else its id.
function run_label(run) {
  const t = (run.spec && run.spec.title) || "";
  return t ? (t.length > 32 ? t.slice(0, 31) + "…" : t) : run.id;
}

function history_replace(hash) {
  if (location.hash !== hash) history.replaceState(null, "", hash);
}
