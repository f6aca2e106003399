// Submit (#/submit): pick an example, edit its JSON, see the server's field violations beside the lines
// they name (checked as you type with CreateRun validate_only), submit, and go to the run to watch it.
import { get_json, post_json, ApiError } from "./api.js";
import { h, clear } from "./dom.js";

// The line (0-based) of the JSON text where a violation's field path (proto names, `a.b[2].c`) is written;
// the deepest key found, so `rig.pendulum.length` marks `"length"` inside `"pendulum"` inside `"rig"`.
export function line_of_field(text, field) {
  let pos = 0, found = -1;
  for (const part of field.split(".")) {
    const m = /^([^\[]+)(?:\[(\d+)\])?$/.exec(part);
    if (!m) break;
    const keys = [m[1], m[1].replace(/_([a-z])/g, (_, c) => c.toUpperCase())];
    let at = -1;
    for (const k of keys) {
      const i = text.indexOf(`"${k}"`, pos);
      if (i >= 0 && (at < 0 || i < at)) at = i;
    }
    if (at < 0) break;
    pos = at + 1;
    found = at;
  }
  return found < 0 ? -1 : text.slice(0, found).split("\n").length - 1;
}

export function submit_view(root, params) {
  const editor = h("textarea", { id: "spec-editor", spellcheck: "false", wrap: "off" });
  const gutter = h("div", { class: "gutter", id: "spec-errors" });
  const picker = h("select", { id: "example", onchange: () => pick(picker.value) }, h("option", { value: "" }, "— pick an example —"));
  const labels = h("input", { type: "text", id: "labels", placeholder: "labels: campaign=a, note=b" });
  const priority = h("input", { type: "number", id: "priority", value: 0, step: 1, class: "narrow" });
  const message = h("div", { class: "message", id: "submit-message" });
  const submit = h("button", { class: "primary", id: "submit", onclick: () => send(false) }, "Submit run");
  let examples = [];
  let timer = null;

  clear(root).append(
    h("section", { class: "card" },
      h("div", { class: "card-head" }, h("h1", {}, "Submit a run"), h("span", { class: "spacer" }), picker),
      h("div", { class: "editor" }, editor, gutter),
      h("div", { class: "toolbar" }, labels, h("label", {}, "priority ", priority), h("span", { class: "spacer" }),
        h("button", { class: "ghost", onclick: () => send(true) }, "Check"), submit),
      message));

  editor.addEventListener("input", () => {
    clearTimeout(timer);
    timer = setTimeout(() => send(true), 700);
  });
  editor.addEventListener("scroll", () => (gutter.scrollTop = editor.scrollTop));

  function labels_of() {
    const out = {};
    for (const part of labels.value.split(",").map((s) => s.trim()).filter(Boolean)) {
      const i = part.indexOf("=");
      if (i <= 0) throw new ApiError(400, { error: { message: "labels: write key=value pairs separated by commas", details: [{ fieldViolations: [{ field: "labels", description: `"${part}" is not key=value` }] }] } });
      out[part.slice(0, i).trim()] = part.slice(i + 1).trim();
    }
    return out;
  }

  function show_violations(err) {
    clear(gutter);
    clear(message);
    if (!err) return;
    message.className = "message error";
    message.append(h("strong", {}, err.message));
    if (err.violations.length) {
      const list = h("ul", { class: "violations" });
      const lh = parseFloat(getComputedStyle(editor).lineHeight) || 18;
      const pad = parseFloat(getComputedStyle(editor).paddingTop) || 0;
      const inner = h("div", { class: "gutter-inner", style: `height:${editor.scrollHeight}px` });
      gutter.append(inner);
      for (const v of err.violations) {
        list.append(h("li", {}, h("code", {}, v.field), `: ${v.description}`));
        const line = line_of_field(editor.value, v.field);
        if (line >= 0)
          inner.append(h("div", { class: "violation", style: `top:${pad + line * lh}px`, title: v.field }, `◀ ${v.field.split(".").pop()}: ${v.description}`));
      }
      message.append(list);
    }
  }

  async function send(validate_only) {
    let spec;
    try {
      spec = JSON.parse(editor.value);
    } catch (e) {
      show_violations(new ApiError(400, { error: { message: `not valid JSON: ${e.message}` } }));
      return;
    }
    try {
      const body = { spec, labels: labels_of(), priority: Number(priority.value) || 0, validateOnly: validate_only };
      const run = await post_json("/v1/runs", body);
      show_violations(null);
      if (validate_only) {
        message.className = "message ok";
        message.textContent = "The spec is valid.";
      } else {
        location.hash = `#/run/${run.id}`;
      }
    } catch (e) {
      if (e instanceof ApiError) show_violations(e);
      else show_violations(new ApiError(0, { error: { message: e.message } }));
    }
  }

  function pick(name) {
    const ex = examples.find((e) => e.name === name);
    if (!ex) return;
    editor.value = JSON.stringify(ex.spec, null, 2);
    show_violations(null);
  }

  const draft = params.get("draft") && sessionStorage.getItem("fsdyn.draft");
  if (draft) editor.value = draft;
  get_json("/v1/examples").then((r) => {
    examples = r.examples || [];
    const by_kind = new Map();
    for (const e of examples) (by_kind.get(e.kind) || by_kind.set(e.kind, []).get(e.kind)).push(e);
    for (const [kind, list] of by_kind)
      picker.append(h("optgroup", { label: kind }, list.map((e) => h("option", { value: e.name, title: e.title || "" }, e.name))));
    const want = params.get("example");
    if (want) { picker.value = want; pick(want); }
  }, (e) => show_violations(e instanceof ApiError ? e : new ApiError(0, { error: { message: e.message } })));
  return () => clearTimeout(timer);
}
