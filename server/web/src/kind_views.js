// Pictures that say more than time plots, per kind, drawn by the server's own views (GET .../plot.svg|png,
// docs/results.md "Views") and fetched with the token: the sweep's stability map; the swim beam's shapes,
// animated over frames at evenly spaced times; a slosh run's free surface (probe profiles in boxes), the wall
// heights of tanks and the volume-fraction slices of its field files, animated over the files.
import { blob_url, get_json } from "./api.js";
import { h, clear, format_value, TERMINAL } from "./dom.js";

const W = 760, H = 420;

export function kind_view(box, run) {
  clear(box);
  const base = `/v1/runs/${encodeURIComponent(run.id)}`;
  if (run.kind === "sweep") {
    box.append(h("h2", {}, "Stability map"));
    if (!TERMINAL.has(run.state)) return box.append(h("p", { class: "muted" }, "Drawn when the sweep has ended."));
    return box.append(picture(`${base}/plot.svg?view=map&width=${W}&height=${H}`, "sweep stability map"));
  }
  if (run.kind === "swim") {
    box.append(h("h2", {}, "Beam shapes"));
    const end = (run.progress && run.progress.simTime) || 0;
    if (!(end > 0)) return box.append(h("p", { class: "muted" }, "No samples yet."));
    const times = Array.from({ length: 24 }, (_, k) => (end * k) / 23);
    return box.append(animation(times.map((t) => ({
      label: `t = ${format_value(t)} s`,
      path: `${base}/plot.svg?view=shapes&times=${t}&width=${W}&height=${H}&title=${encodeURIComponent(`t = ${format_value(t)} s`)}`,
    }))));
  }
  if (run.kind === "slosh") {
    box.append(h("h2", {}, "Free surface"));
    const names = (run.channels || []).map((c) => c.name);
    const row = h("div", { class: "pictures" });
    box.append(row);
    if (names.some((n) => n.startsWith("probe.")))
      row.append(picture(`${base}/plot.svg?view=surface&width=${W}&height=${H}`, "free-surface profiles from the probes"));
    const walls = names.filter((n) => n.startsWith("h_"));
    if (walls.length)
      row.append(picture(`${base}/plot.svg?channels=${encodeURIComponent(walls.join(","))}&width=${W}&height=${H}&title=${encodeURIComponent("Wall heights")}`, "wall heights"));
    const slices = h("div", {});
    box.append(h("h3", {}, "Volume fraction"), slices);
    get_json(`${base}/artifacts`).then((a) => {
      const files = (a.artifacts || []).map((f) => f.name).filter((n) => n.endsWith(".vti"));
      if (!files.length) return slices.append(h("p", { class: "muted" }, "No field files (the spec's output writes them)."));
      slices.append(animation(files.map((f) => ({ label: f, path: `${base}/plot.png?view=vof&artifact=${encodeURIComponent(f)}&width=${W}&height=${H}` }))));
    }, (e) => slices.append(h("p", { class: "muted" }, e.message)));
  }
}

// An image of a server view, fetched with the token; the server's message if it has no such picture.
function picture(path, alt) {
  const img = h("img", { class: "view", alt });
  const fig = h("figure", {}, img);
  const why = (e) => [e.message, ...(e.violations || []).map((v) => `${v.field}: ${v.description}`)].join("; ");
  blob_url(path).then((u) => (img.src = u), (e) => fig.replaceChildren(h("p", { class: "muted" }, `${alt}: ${why(e)}`)));
  return fig;
}

// Frames (label, path) with a slider and play/pause; each frame is fetched once, when first shown.
function animation(frames) {
  const cache = new Map();
  const img = h("img", { class: "view", alt: "frame" });
  const label = h("span", { class: "mono" });
  const slider = h("input", { type: "range", min: 0, max: frames.length - 1, value: 0, oninput: () => show(+slider.value) });
  let timer = null;
  const play = h("button", { class: "ghost", onclick: () => {
    if (timer) { clearInterval(timer); timer = null; play.textContent = "▶ play"; return; }
    play.textContent = "❚❚ pause";
    timer = setInterval(() => { if (!img.isConnected) return clearInterval(timer); show((+slider.value + 1) % frames.length); }, 300);
  } }, "▶ play");
  async function show(k) {
    slider.value = k;
    label.textContent = frames[k].label;
    try {
      if (!cache.has(k)) cache.set(k, await blob_url(frames[k].path));
      if (+slider.value === k) img.src = cache.get(k);
    } catch (e) {
      label.textContent = `${frames[k].label}: ${e.message}`;
    }
  }
  show(0);
  return h("div", { class: "animation" }, img, h("div", { class: "controls" }, play, slider, label));
}
