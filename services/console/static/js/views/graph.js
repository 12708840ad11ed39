// What is in the graph? Fuzzy search by name and description (GET /v1/nodes?q=), by label.

import { api } from "../api.js";
import { field, h, link, num, problemBox, route, table } from "../dom.js";
import { labelColor } from "../widgets/colors.js";

export const title = () => "Graph browser";

let labelsCache = null;
export async function ontologyLabels() {
  labelsCache ??= api("/v1/ontology").then((o) => Object.keys(o.labels || {}).sort());
  return labelsCache;
}

export async function render(main, { query }) {
  const q = query.get("q") || "";
  const label = query.get("label") || "";
  const search = h("input", { id: "node-q", name: "q", type: "search", value: q, maxlength: 200, autocomplete: "off" });
  const labelSelect = h("select", { id: "node-label", name: "label" }, h("option", { value: "" }, "any label"));
  const form = h(
    "form",
    { class: "toolbar", role: "search", "aria-label": "Search the graph" },
    field("Search nodes", search, "Name or description; typos are forgiven."),
    field("Label", labelSelect),
    h("button", { type: "submit", class: "primary" }, "Search"),
  );
  const results = h("section", { "aria-live": "polite", "aria-label": "Search results" });
  main.append(
    h("h1", null, "Graph browser"),
    h(
      "p",
      null,
      "Search the knowledge graph, open a node, expand its neighbours. ",
      link(route("quality"), "Quality report", { class: "button-link" }),
    ),
    form,
    results,
  );
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    const params = new URLSearchParams();
    if (search.value.trim()) params.set("q", search.value.trim());
    if (labelSelect.value) params.set("label", labelSelect.value);
    location.hash = `#/graph${params.size ? `?${params}` : ""}`;
  });
  ontologyLabels()
    .then((labels) => {
      for (const name of labels) labelSelect.append(h("option", { value: name, selected: name === label }, name));
    })
    .catch(() => {});
  try {
    const page = await api("/v1/nodes", { query: { q, label, limit: 50 } });
    results.append(
      page.items.length
        ? table(
            `${page.items.length}${page.next_cursor ? "+" : ""} node(s)${q ? ` for “${q}”` : ""}`,
            ["Name", "Label", "Id", "Score"],
            page.items.map((node) => [
              link(route("graph", node.id), String(node.properties?.name ?? node.id)),
              h("span", { class: "label-chip", style: `--chip:${labelColor(node.label)}` }, node.label),
              h("code", null, node.id),
              num(node.score, 2),
            ]),
            { class: "results" },
          )
        : h("p", { class: "muted" }, q ? `No node matches “${q}”.` : "The graph is empty."),
    );
  } catch (error) {
    results.append(problemBox(error));
  }
  if (!q) search.focus();
}
