// Which key? The key is checked with GET /v1/whoami, whose answer (read or write) decides
// whether the views show their actions.

import { ApiError, session, whoami } from "../api.js";
import { field, h, problemBox } from "../dom.js";

export const title = () => "API key";

export function render(main, { next }) {
  const input = h("input", {
    id: "api-key",
    name: "api-key",
    type: "password",
    autocomplete: "off",
    required: true,
    spellcheck: "false",
  });
  const status = h("div", { "aria-live": "polite" });
  const form = h(
    "form",
    { class: "card narrow", "aria-labelledby": "key-title" },
    h("h1", { id: "key-title" }, "Enter an API key"),
    h(
      "p",
      null,
      "The console uses the service's public API with your key (a key from IKG_API_KEYS; ",
      h("code", null, "make run"),
      " writes its dev key to ",
      h("code", null, "var/run/api-key"),
      "). A read key shows the views; a write key also allows training and cancelling.",
    ),
    field("API key", input, "Kept in this browser tab only (sessionStorage) and sent as X-API-Key."),
    h("button", { type: "submit", class: "primary" }, "Use this key"),
    status,
  );
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    status.replaceChildren(h("p", { class: "muted" }, "Checking the key…"));
    const key = input.value.trim();
    try {
      const me = await whoami(key);
      session.remember(key, me.scope);
      status.replaceChildren();
      const target = next && !next.startsWith("#/key") ? next : "#/task";
      if (location.hash === target) window.dispatchEvent(new HashChangeEvent("hashchange"));
      else location.hash = target;
    } catch (error) {
      const shown = error instanceof ApiError && error.status === 401 ? new ApiError(401, { title: "Not accepted", detail: error.message }) : error;
      status.replaceChildren(problemBox(shown));
      input.focus();
      input.select();
    }
  });
  main.append(form);
  input.focus();
}
