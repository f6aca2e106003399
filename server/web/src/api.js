// The page's one way to the server: the same HTTP/JSON API as every other client (docs/api.md), with the
// bearer token the user entered once, kept in this tab's session storage (no cookie, so no CSRF exposure:
// a foreign page cannot make the browser attach the token). docs/web.md "Authentication".

const TOKEN_KEY = "fsdyn.token";

export function token() {
  return sessionStorage.getItem(TOKEN_KEY) || "";
}

export function set_token(t) {
  if (t) sessionStorage.setItem(TOKEN_KEY, t);
  else sessionStorage.removeItem(TOKEN_KEY);
}

// An API error: HTTP status, the server's message and its field violations ([{field, description}]).
export class ApiError extends Error {
  constructor(status, body) {
    const e = (body && body.error) || {};
    super(e.message || `HTTP ${status}`);
    this.status = status;
    this.code = e.status || "";
    this.violations = [];
    for (const d of e.details || []) {
      for (const v of d.fieldViolations || []) this.violations.push({ field: v.field, description: v.description });
    }
  }
}

function headers(extra) {
  const h = Object.assign({}, extra || {});
  const t = token();
  if (t) h["Authorization"] = "Bearer " + t;
  return h;
}

// fetch with the token; throws ApiError on a non-2xx answer. Returns the Response.
export async function request(path, options = {}) {
  const res = await fetch(path, Object.assign({}, options, { headers: headers(options.headers), cache: "no-store" }));
  if (!res.ok) {
    let body = null;
    try {
      body = await res.json();
    } catch (_) {}
    throw new ApiError(res.status, body);
  }
  return res;
}

export async function get_json(path) {
  return (await request(path)).json();
}

export async function post_json(path, body) {
  const res = await request(path, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body || {}),
  });
  return res.json();
}

export async function delete_run(id) {
  return (await request(`/v1/runs/${encodeURIComponent(id)}`, { method: "DELETE" })).json();
}

// A blob: URL of a binary route (plots, exports, artifacts), fetched with the token: an <img src> or an
// <a href> cannot carry an Authorization header.
export async function blob_url(path) {
  const res = await request(path);
  return URL.createObjectURL(await res.blob());
}

// Saves a route's answer as a file named `name`.
export async function download(path, name) {
  const url = await blob_url(path);
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// Follows GET /v1/runs/{id}/results:stream (SSE) from after_seq, calling on_chunk(ResultChunk) for each
// stored chunk and heartbeat, and on_end(run) with the terminal run. EventSource cannot send a bearer token,
// so this reads the event stream through fetch; a dropped connection resumes after the last seq received
// (docs/api.md "Result streams": a closed stream means "finished" only after its `end` event).
// Returns a function that stops following.
export function follow_results(id, after_seq, channels, { on_chunk, on_end, on_error }) {
  let last_seq = after_seq;
  let stopped = false;
  let controller = null;
  const run_once = async () => {
    controller = new AbortController();
    const q = new URLSearchParams({ after_seq: String(last_seq), format: "sse" });
    if (channels && channels.length) q.set("channels", channels.join(","));
    const res = await request(`/v1/runs/${encodeURIComponent(id)}/results:stream?${q}`, { signal: controller.signal });
    const reader = res.body.getReader();
    const decoder = new TextDecoder();
    let buffer = "";
    for (;;) {
      const { value, done } = await reader.read();
      if (done) return false;
      buffer += decoder.decode(value, { stream: true });
      let cut;
      while ((cut = buffer.indexOf("\n\n")) >= 0) {
        const block = buffer.slice(0, cut);
        buffer = buffer.slice(cut + 2);
        let event = "message", data = "";
        for (const line of block.split("\n")) {
          if (line.startsWith("event: ")) event = line.slice(7);
          else if (line.startsWith("data: ")) data += line.slice(6);
        }
        if (!data) continue;
        const msg = JSON.parse(data);
        // The stream's own error (docs/api.md "Errors"): its HTTP code decides whether to retry.
        if (event === "error") throw new ApiError((msg.error && Number(msg.error.code)) || 500, msg);
        if (msg.seq !== undefined && Number(msg.seq) > last_seq) last_seq = Number(msg.seq);
        if (event === "end") {
          on_end && on_end(msg.run);
          return true;
        }
        on_chunk && on_chunk(msg);
      }
    }
  };
  (async () => {
    let delay = 500;
    while (!stopped) {
      try {
        if (await run_once()) return;
        delay = 500;
      } catch (e) {
        if (stopped) return;
        if (e instanceof ApiError && e.status >= 400 && e.status < 500 && e.status !== 429) {
          on_error && on_error(e);
          return;
        }
      }
      await new Promise((r) => setTimeout(r, delay));
      delay = Math.min(delay * 2, 5000);
    }
  })();
  return () => {
    stopped = true;
    if (controller) controller.abort();
  };
}
