// Building DOM from data without innerHTML: every text the API returns is set as text,
// so a node name like "<img onerror=...>" stays a name.

export function h(tag, attrs, ...children) {
  const el = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs || {})) {
    if (value === undefined || value === null || value === false) continue;
    if (name === "class") el.className = value;
    else if (name === "dataset") Object.assign(el.dataset, value);
    else if (name.startsWith("on") && typeof value === "function") el.addEventListener(name.slice(2), value);
    else if (value === true) el.setAttribute(name, "");
    else el.setAttribute(name, String(value));
  }
  append(el, children);
  return el;
}

export function append(el, children) {
  for (const child of children.flat(Infinity)) {
    if (child === undefined || child === null || child === false) continue;
    el.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return el;
}

export function clear(el) {
  while (el.firstChild) el.firstChild.remove();
  return el;
}

export function link(href, text, attrs) {
  return h("a", { href, ...(attrs || {}) }, text);
}

// Links inside the console: #/<view>/<id>, ids percent-encoded (they hold ':').
export function route(view, id) {
  return id === undefined ? `#/${view}` : `#/${view}/${encodeURIComponent(id)}`;
}

export function pct(value, digits = 0) {
  return typeof value === "number" && Number.isFinite(value) ? `${(100 * value).toFixed(digits)} %` : "–";
}

export function num(value, digits = 3) {
  if (typeof value !== "number" || !Number.isFinite(value)) return "–";
  return Number.isInteger(value) ? value.toLocaleString("en") : value.toFixed(digits);
}

export function duration(seconds) {
  if (typeof seconds !== "number" || !Number.isFinite(seconds)) return "–";
  const s = Math.max(0, Math.round(seconds));
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${s % 60} s`;
  return `${Math.floor(s / 3600)} h ${Math.floor((s % 3600) / 60)} min`;
}

export function when(unixSeconds) {
  if (typeof unixSeconds !== "number" || !unixSeconds) return "–";
  return new Date(unixSeconds * 1000).toLocaleString("en-GB");
}

// A value of unknown shape (fields other services add later), shown readably.
export function plain(value) {
  if (value === null || value === undefined) return "–";
  if (typeof value === "number") return num(value);
  if (typeof value === "string" || typeof value === "boolean") return String(value);
  return JSON.stringify(value);
}

export function table(caption, headers, rows, attrs) {
  return h(
    "table",
    attrs,
    caption ? h("caption", null, caption) : null,
    h("thead", null, h("tr", null, headers.map((name) => h("th", { scope: "col" }, name)))),
    h("tbody", null, rows.map((cells) => h("tr", null, cells.map((cell) => h("td", null, cell))))),
  );
}

// A two-column table of name/value pairs (a policy's metrics, a node's properties).
export function facts(caption, pairs, attrs) {
  return h(
    "table",
    { class: "facts", ...(attrs || {}) },
    caption ? h("caption", null, caption) : null,
    h("tbody", null, pairs.map(([name, value]) => h("tr", null, h("th", { scope: "row" }, name), h("td", null, value)))),
  );
}

export function problemBox(error) {
  const box = h("div", { class: "problem", role: "alert" }, h("strong", null, error.title || "Error"), " ", error.message);
  if (error.violations?.length) {
    box.append(h("ul", null, error.violations.map((v) => h("li", null, h("code", null, v.path), ": ", v.message))));
  }
  return box;
}

export function field(labelText, control, hint) {
  const id = control.id || `f-${Math.random().toString(36).slice(2, 9)}`;
  control.id = id;
  const hintEl = hint ? h("span", { class: "hint", id: `${id}-hint` }, hint) : null;
  if (hintEl) control.setAttribute("aria-describedby", hintEl.id);
  return h("div", { class: "field" }, h("label", { for: id }, labelText), control, hintEl);
}

export function badge(text, kind) {
  return h("span", { class: `badge ${kind || text}` }, text);
}

// A download of an authenticated file: fetched with the key, saved from a blob: URL.
export function saveBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = h("a", { href: url, download: filename, hidden: true });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
