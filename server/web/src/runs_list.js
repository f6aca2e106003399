// The runs list (#/runs): state, kind, title, labels, progress with ETA, creation time; filters by kind,
// state and label (the server's ListRuns filter, docs/api.md "Filters"), a text search in the title (here,
// over the runs the server lists: the API has no title filter), order, paging; refreshed every 2 s while the
// tab is visible, so progress and states move live. Ticked runs open together, overlaid on one plot.
import { get_json } from "./api.js";
import { h, clear, state_badge, progress_cell, format_time } from "./dom.js";

const KINDS = ["", "rig", "sweep", "flex", "slosh", "swim"];
const STATES = ["", "QUEUED", "RUNNING", "CANCELLING", "SUCCEEDED", "FAILED", "CANCELLED"];
const ORDERS = [["create_time desc", "newest first"], ["create_time", "oldest first"], ["priority desc", "priority"]];
const PAGE_SIZE = 50;
const SEARCH_SCAN = 2000;  // runs scanned for a title search

// The ListRuns filter of the form's fields, or throws with the field's rule.
export function filter_of(f) {
  const terms = [];
  if (f.kind) terms.push(`kind = "${f.kind}"`);
  if (f.state) terms.push(`state = ${f.state}`);
  if (f.label) {
    const m = /^\s*([A-Za-z0-9_.\-/]+)\s*=\s*(.*?)\s*$/.exec(f.label);
    if (!m) throw new Error('label: write KEY=VALUE, e.g. campaign=a');
    terms.push(`labels.${m[1]} = "${m[2].replace(/"/g, '\\"')}"`);
  }
  return terms.join(" AND ");
}

export function runs_view(root, params) {
  const form = {
    kind: params.get("kind") || "",
    state: params.get("state") || "",
    label: params.get("label") || "",
    q: params.get("q") || "",
    order: params.get("order") || "create_time desc",
  };
  let tokens = [""];  // page tokens of the pages seen, for "previous"
  let page = 0;
  let total = 0;
  let timer = null;
  let alive = true;

  const select = (name, options) =>
    h("select", { name, onchange: (e) => { form[name] = e.target.value; restart(); } },
      options.map((o) => {
        const [v, label] = Array.isArray(o) ? o : [o, o || `any ${name}`];
        return h("option", { value: v, selected: form[name] === v }, label);
      }));
  const text = (name, placeholder) =>
    h("input", { name, type: "search", placeholder, value: form[name], onchange: (e) => { form[name] = e.target.value.trim(); restart(); } });

  const selected = new Set();  // run ids ticked for comparison (kept across refreshes)
  const compare = h("button", { class: "primary", id: "compare-selected", disabled: true, onclick: () => {
    const [first, ...rest] = [...selected];
    location.hash = `#/run/${first}?compare=${rest.join(",")}`;
  } }, "Compare");
  const update_compare = () => {
    compare.disabled = selected.size < 2;
    compare.textContent = selected.size >= 2 ? `Compare ${selected.size} runs` : "Compare (tick 2+)";
  };
  update_compare();
  const status = h("span", { class: "muted", id: "runs-status" });
  const error = h("div", { class: "error-box", hidden: true });
  const tbody = h("tbody");
  const prev = h("button", { class: "ghost", onclick: () => { if (page > 0) { page--; load(); } } }, "‹ newer");
  const next = h("button", { class: "ghost", onclick: () => { if (tokens[page + 1]) { page++; load(); } } }, "older ›");

  clear(root).append(
    h("div", { class: "toolbar" },
      select("kind", KINDS), select("state", STATES), text("label", "label  key=value"), text("q", "search titles"),
      select("order", ORDERS), compare, h("span", { class: "spacer" }), status, prev, next),
    error,
    h("table", { class: "runs", id: "runs-table" },
      h("thead", {}, h("tr", {}, ["", "state", "kind", "title", "labels", "progress", "created", "id"].map((c) => h("th", {}, c)))),
      tbody),
  );

  function restart() {
    tokens = [""];
    page = 0;
    const q = new URLSearchParams();
    for (const [k, v] of Object.entries(form)) if (v && !(k === "order" && v === "create_time desc")) q.set(k, v);
    history.replaceState(null, "", "#/runs" + (q.toString() ? "?" + q : ""));
    load();
  }

  async function fetch_page() {
    const filter = filter_of(form);
    const q = new URLSearchParams({ page_size: String(form.q ? 1000 : PAGE_SIZE), order_by: form.order });
    if (filter) q.set("filter", filter);
    if (!form.q) {
      if (tokens[page]) q.set("page_token", tokens[page]);
      const r = await get_json(`/v1/runs?${q}`);
      tokens[page + 1] = r.nextPageToken || "";
      total = r.totalSize || 0;
      return r.runs || [];
    }
    // Title search: scan up to SEARCH_SCAN runs in the chosen order, keep the matches, page them here.
    const needle = form.q.toLowerCase();
    const found = [];
    let token = "";
    for (let scanned = 0; scanned < SEARCH_SCAN;) {
      if (token) q.set("page_token", token);
      const r = await get_json(`/v1/runs?${q}`);
      const runs = r.runs || [];
      scanned += runs.length;
      for (const run of runs) if (((run.spec && run.spec.title) || "").toLowerCase().includes(needle)) found.push(run);
      token = r.nextPageToken || "";
      if (!token) break;
    }
    const start = page * PAGE_SIZE;
    tokens[page + 1] = found.length > start + PAGE_SIZE ? "more" : "";
    total = found.length;
    return found.slice(start, start + PAGE_SIZE);
  }

  async function load() {
    clearTimeout(timer);
    if (!alive) return;
    try {
      const runs = await fetch_page();
      if (!alive) return;
      error.hidden = true;
      render(runs);
      const first = page * PAGE_SIZE;
      status.textContent = runs.length
        ? `${(first + 1).toLocaleString()}–${(first + runs.length).toLocaleString()} of ${total.toLocaleString()}${form.q ? " matching (of the newest " + SEARCH_SCAN + ")" : ""}`
        : "";
    } catch (e) {
      error.hidden = false;
      error.textContent = e.message;
    }
    prev.disabled = page === 0;
    next.disabled = !tokens[page + 1];
    timer = setTimeout(load, document.hidden ? 10000 : 2000);
  }

  let shown = "";
  function render(runs) {
    // Rebuild the rows only when something shown changed (a refresh must not steal a click or a hover).
    const signature = JSON.stringify(runs.map((r) => [r.id, r.state, r.progress, r.labels, r.spec && r.spec.title]));
    if (signature === shown) return;
    shown = signature;
    clear(tbody);
    if (!runs.length) tbody.append(h("tr", {}, h("td", { colspan: 8, class: "empty" }, "No runs match. Submit one from the Submit tab.")));
    for (const run of runs) {
      const labels = Object.entries(run.labels || {}).map(([k, v]) => h("span", { class: "chip" }, `${k}=${v}`));
      tbody.append(
        h("tr", { class: "run-row", dataset: { id: run.id }, onclick: () => (location.hash = `#/run/${run.id}`) },
          h("td", { class: "pick", onclick: (e) => e.stopPropagation() },
            h("input", { type: "checkbox", title: "compare", checked: selected.has(run.id), onchange: (e) => {
              if (e.target.checked) selected.add(run.id); else selected.delete(run.id);
              update_compare();
            } })),
          h("td", {}, state_badge(run.state)),
          h("td", {}, h("span", { class: "kind" }, run.kind)),
          h("td", { class: "title" }, (run.spec && run.spec.title) || h("span", { class: "muted" }, "(untitled)")),
          h("td", {}, labels),
          h("td", {}, progress_cell(run)),
          h("td", { class: "num" }, format_time(run.createTime)),
          h("td", { class: "mono" }, run.id)),
      );
    }
    if (!window.__fsdyn_first_rows) {
      // For bench/web: when the first rows were painted, from navigation start.
      requestAnimationFrame(() => (window.__fsdyn_first_rows = performance.now()));
    }
  }

  load();
  return () => {
    alive = false;
    clearTimeout(timer);
  };
}
