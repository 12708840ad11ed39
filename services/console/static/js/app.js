// The router: one small view per question, chosen by the URL's hash (#/jobs/job:abc).
// A view module exports `title` and `render(main, params)`; render may return a function
// that stops what the view started (polling), called when the user navigates away.

import { session } from "./api.js";
import { clear, h, problemBox } from "./dom.js";

const VIEWS = {
  key: () => import("./views/key.js"),
  task: () => import("./views/task.js"),
  jobs: () => import("./views/jobs.js"),
  job: () => import("./views/job.js"),
  policies: () => import("./views/policies.js"),
  policy: () => import("./views/policy.js"),
  graph: () => import("./views/graph.js"),
  node: () => import("./views/node.js"),
  quality: () => import("./views/quality.js"),
};

// #/<first>[/<id>] -> view name; an id turns a list view into its item view.
const ITEM_VIEW = { jobs: "job", policies: "policy", graph: "node" };
const NAV_OF = { job: "jobs", policy: "policies", node: "graph" };

let stopCurrent = null;
let renderCount = 0;

function parse(hash) {
  const [path, search = ""] = hash.replace(/^#\/?/, "").split("?");
  const [first = "", ...rest] = path.split("/");
  const id = rest.length ? decodeURIComponent(rest.join("/")) : undefined;
  const name = id !== undefined ? ITEM_VIEW[first] : first;
  return { name: VIEWS[name] ? name : "task", id, query: new URLSearchParams(search) };
}

function showSession() {
  const badgeEl = document.getElementById("scope-badge");
  const forget = document.getElementById("forget-key");
  const scope = session.key ? session.scope : null;
  badgeEl.hidden = forget.hidden = !scope;
  if (scope) {
    badgeEl.textContent = scope === "write" ? "write key" : "read key";
    badgeEl.className = `badge scope-${scope}`;
    badgeEl.title = scope === "write" ? "Views and actions" : "Views only; actions need a write key";
  }
}

function markNav(name) {
  const active = NAV_OF[name] || name;
  for (const a of document.querySelectorAll("nav a[data-view]")) {
    if (a.dataset.view === active) a.setAttribute("aria-current", "page");
    else a.removeAttribute("aria-current");
  }
}

async function navigate() {
  const main = document.getElementById("main");
  const mine = ++renderCount;
  if (stopCurrent) stopCurrent();
  stopCurrent = null;
  let { name, id, query } = parse(location.hash);
  if (!session.key) name = "key";
  markNav(name);
  showSession();
  try {
    const view = await VIEWS[name]();
    if (mine !== renderCount) return; // the user navigated again meanwhile
    clear(main);
    document.title = `${view.title(id)} · IKG console`;
    const stop = await view.render(main, { id, query, next: name === "key" ? location.hash : undefined });
    if (mine !== renderCount) {
      if (typeof stop === "function") stop();
      return;
    }
    stopCurrent = typeof stop === "function" ? stop : null;
  } catch (error) {
    if (mine !== renderCount) return;
    clear(main).append(h("h1", null, "Something went wrong"), problemBox(error));
  }
  // Move focus to the new page so keyboard and screen-reader users start at its heading.
  const heading = main.querySelector("h1");
  if (heading && document.activeElement?.closest("main") === null) {
    heading.setAttribute("tabindex", "-1");
    heading.focus({ preventScroll: true });
  }
  document.body.dataset.view = name;
  document.body.dataset.ready = String(renderCount);
}

window.addEventListener("hashchange", navigate);
// The skip link moves focus to the content without touching the hash (the hash is the view).
document.querySelector(".skip-link").addEventListener("click", (event) => {
  event.preventDefault();
  document.getElementById("main").focus();
});
window.addEventListener("ikg:unauthorized", () => {
  session.forget();
  navigate();
});
document.getElementById("forget-key").addEventListener("click", () => {
  session.forget();
  location.hash = "#/task";
  navigate();
});
navigate();
