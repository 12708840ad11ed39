// What is around this node? Its properties and its neighbourhood as a node-link view
// (GET /v1/nodes/{id} and /neighbors); expanding a node merges its neighbours in.

import { api } from "../api.js";
import { clear, facts, field, h, link, plain, problemBox, route, table } from "../dom.js";
import { labelColor } from "../widgets/colors.js";
import { graphView } from "../widgets/graph_view.js";

export const title = (id) => id;

// Rows of the neighbour table added at a time ("Show more" adds the next ones); the drawing
// holds all of them. Laying out a table costs time in its row count, and a few hundred rows
// at once is a long task on a busy machine.
const LISTED = 50;

// Lets the browser paint and answer input before more work: a new task, not a microtask.
const nextTask = () => new Promise((resolve) => setTimeout(resolve));

export function propertyRows(properties) {
  return Object.entries(properties || {})
    .filter(([name]) => name !== "id")
    .sort(([a], [b]) => a.localeCompare(b))
    .map(([name, value]) => [
      name,
      Array.isArray(value) && value.length > 8 ? `[${value.length} values]` : plain(value),
    ]);
}

function chip(label) {
  return h("span", { class: "label-chip", style: `--chip:${labelColor(label)}` }, label);
}

export async function render(main, { id, query }) {
  const node = await api(`/v1/nodes/${encodeURIComponent(id)}`);
  const name = String(node.properties?.name ?? node.id);
  const depth = h(
    "select",
    { id: "nb-depth", name: "depth" },
    [1, 2, 3].map((d) => h("option", { value: d, selected: String(d) === (query.get("depth") || "1") }, `${d} hop${d > 1 ? "s" : ""}`)),
  );
  const limit = h("input", {
    id: "nb-limit",
    name: "limit",
    type: "number",
    min: 1,
    max: 1000,
    value: query.get("limit") || 200,
  });
  const direction = h(
    "select",
    { id: "nb-direction", name: "direction" },
    ["both", "out", "in"].map((d) => h("option", { value: d, selected: d === (query.get("direction") || "both") }, d)),
  );
  const controls = h(
    "form",
    { class: "toolbar", "aria-label": "Neighbourhood" },
    field("Depth", depth),
    field("Most neighbours", limit),
    field("Direction", direction),
    h("button", { type: "submit" }, "Show"),
  );
  const canvas = h("div", {
    id: "graph-canvas",
    class: "graph-canvas",
    role: "img",
    "aria-label": `Node-link view of the neighbourhood of ${name}; the table below lists the same nodes.`,
  });
  const selected = h("aside", { class: "selected card", "aria-live": "polite", "aria-label": "Selected node" });
  const status = h("p", { class: "muted", id: "graph-status", "aria-live": "polite" });
  const listing = h("section", { "aria-label": "Neighbours" });
  main.append(
    h("h1", null, name, " ", chip(node.label)),
    h("p", null, h("code", null, node.id), " · ", link(route("quality"), "Quality report"), " · ", link(route("graph"), "Search")),
    controls,
    status,
    h("div", { class: "graph-layout" }, canvas, selected),
    h("details", { class: "props" }, h("summary", null, "Properties"), facts(null, propertyRows(node.properties))),
    listing,
  );

  const known = new Map([[node.id, node]]);
  let view = null;

  function showSelected(nodeId) {
    const item = known.get(nodeId);
    clear(selected);
    if (!item) return;
    selected.append(
      h("h2", null, String(item.properties?.name ?? item.id)),
      h("p", null, chip(item.label), " ", h("code", null, item.id)),
      h(
        "div",
        { class: "actions" },
        link(route("graph", item.id), "Open"),
        h("button", { type: "button", onclick: () => expand(item.id) }, "Expand neighbours"),
      ),
      facts(null, propertyRows(item.properties).slice(0, 12)),
    );
  }

  async function expand(nodeId) {
    status.textContent = `Loading the neighbours of ${nodeId}…`;
    try {
      const hood = await api(`/v1/nodes/${encodeURIComponent(nodeId)}/neighbors`, {
        query: { depth: depth.value, limit: limit.value, direction: direction.value },
      });
      for (const n of hood.neighbors) if (!known.has(n.id)) known.set(n.id, n);
      const added = await view.addNeighborhood(hood);
      const nearest = hood.neighbors_truncated ? " (the nearest; the limit left more out)" : "";
      status.textContent =
        `${hood.neighbors.length} neighbour(s) of ${nodeId}${nearest}, ` +
        `${added.nodes} new; ${hood.edges.length} edge(s)` +
        `${hood.edges_truncated ? " (more not shown)" : ""}; drawn in ${Math.round(added.ms)} ms.`;
      view.select(nodeId);
      showSelected(nodeId);
      if (nodeId === node.id) {
        await nextTask(); // the drawing is on screen before the table is built
        listNeighbours(hood);
      }
    } catch (error) {
      status.replaceChildren(problemBox(error));
    }
  }

  function neighbourRow(n) {
    return [
      link(route("graph", n.id), String(n.properties?.name ?? n.id)),
      chip(n.label),
      String(n.distance),
      h("button", { type: "button", class: "small", onclick: () => expand(n.id) }, "Expand"),
    ];
  }

  function listNeighbours(hood) {
    const all = hood.neighbors;
    const listed = table(null, ["Name", "Label", "Hops", ""], [], { class: "results" });
    const caption = h("caption");
    listed.prepend(caption);
    const body = listed.querySelector("tbody");
    const more = h("button", { type: "button", id: "more-neighbours" });
    function showMore() {
      const shown = body.rows.length;
      for (const cells of all.slice(shown, shown + LISTED).map(neighbourRow)) {
        body.append(h("tr", null, cells.map((cell) => h("td", null, cell))));
      }
      const count = body.rows.length;
      caption.textContent = `Neighbours (${all.length}${count < all.length ? `, first ${count} listed` : ""})`;
      more.textContent = `Show ${Math.min(LISTED, all.length - count)} more`;
      if (count >= all.length) more.remove();
    }
    more.addEventListener("click", showMore);
    clear(listing).append(listed, more);
    showMore();
  }

  controls.addEventListener("submit", (event) => {
    event.preventDefault();
    const params = new URLSearchParams({ depth: depth.value, limit: limit.value, direction: direction.value });
    location.hash = `${route("graph", node.id)}?${params}`;
  });

  try {
    view = await graphView(canvas, {
      onSelect: (nodeId, { expand: more }) => (more ? expand(nodeId) : showSelected(nodeId)),
    });
  } catch (error) {
    canvas.replaceChildren(problemBox(error));
    return undefined;
  }
  await expand(node.id);
  return () => view.destroy();
}
