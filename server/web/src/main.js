// The fsdynd web page (docs/web.md): a hash router over three views, and the token sign-in. The page holds
// no data of its own; every view reads the HTTP/JSON API as the signed-in user.
import { get_json, token, set_token, ApiError } from "./api.js";
import { h, clear } from "./dom.js";
import { runs_view } from "./runs_list.js";
import { run_view } from "./run_page.js";
import { submit_view } from "./submit.js";

const main = document.getElementById("main");
const nav_runs = document.getElementById("nav-runs");
const nav_submit = document.getElementById("nav-submit");
const who = document.getElementById("who");
let leave = null;

function sign_in_view(message) {
  const input = h("input", { type: "password", id: "token", placeholder: "bearer token", autocomplete: "off" });
  const go = () => {
    set_token(input.value.trim());
    route();
  };
  input.addEventListener("keydown", (e) => e.key === "Enter" && go());
  clear(main).append(
    h("section", { class: "card sign-in" },
      h("h1", {}, "Sign in"),
      h("p", {}, "This server asks for a token (", h("code", {}, "fsdynd --token-file"), "). It is kept in this tab's session storage only."),
      message ? h("div", { class: "error-box" }, message) : null,
      h("div", { class: "toolbar" }, input, h("button", { class: "primary", id: "sign-in", onclick: go }, "Sign in"))));
  input.focus();
}

function render_who() {
  clear(who);
  if (token()) who.append(h("span", { class: "muted" }, "token set "), h("button", { class: "ghost small", onclick: () => { set_token(""); route(); } }, "sign out"));
}

async function route() {
  if (leave) leave();
  leave = null;
  render_who();
  // One cheap call tells whether the token (or no token) is accepted.
  try {
    await get_json("/v1/runs?page_size=1");
  } catch (e) {
    if (e instanceof ApiError && e.status === 401) return sign_in_view(token() ? "That token was not accepted." : "");
  }
  const [path, query] = (location.hash.slice(1) || "/runs").split("?");
  const params = new URLSearchParams(query || "");
  nav_runs.classList.toggle("active", !path.startsWith("/submit"));
  nav_submit.classList.toggle("active", path.startsWith("/submit"));
  const m = /^\/run\/([^/]+)$/.exec(path);
  if (m) leave = run_view(main, decodeURIComponent(m[1]), params);
  else if (path.startsWith("/submit")) leave = submit_view(main, params);
  else leave = runs_view(main, params);
}

// The views change their own query with history.replaceState, which fires no hashchange; every hashchange
// is a navigation.
window.addEventListener("hashchange", route);
route();
