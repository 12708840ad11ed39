// A node-link view of a neighbourhood (GET /v1/nodes/{id}/neighbors) on Cytoscape.js, in
// the manner of the Neo4j Browser: tap a node to select it, double-tap to expand it.
//
// Positions are computed here in one pass (rings by hop distance around the centre), not
// by a force-directed layout: a 1,000-node neighbourhood is placed in linear time, and the
// page stays responsive while Cytoscape draws it.

import { labelColor } from "./colors.js";

const CYTOSCAPE = "../../vendor/cytoscape-3.35.0/cytoscape.esm.min.mjs";
const NODE_SPACING = 34; // px along a ring
const RING_GAP = 110; // px between rings
const RING_CAPACITY = 120; // most nodes on one ring
const LABELLED_EDGES = 80; // above this many edges, types show on selection only
const NAMED_NODES = 300; // above this many nodes, names show on selection only
const NEAR_LABELS = 120; // most elements a selection labels
const CHUNK = 250; // elements added per animation frame
const MAX_FIT_ZOOM = 1.5; // a small neighbourhood is not blown up to fill the canvas

function nextFrames(n) {
  return new Promise((resolve) => {
    const step = (left) => (left ? requestAnimationFrame(() => step(left - 1)) : resolve());
    step(n);
  });
}

let loading = null;
export function loadCytoscape() {
  loading ??= import(CYTOSCAPE).then((module) => module.default);
  return loading;
}

const STYLE = [
  {
    selector: "node",
    style: {
      "background-color": "data(color)",
      width: 16,
      height: 16,
      "font-size": 9,
      "min-zoomed-font-size": 7,
      "text-valign": "bottom",
      "text-margin-y": 3,
      "text-max-width": "90px",
      "text-wrap": "ellipsis",
      color: "#1a202c",
    },
  },
  // Names are drawn on small views, and on large ones for the centre, the selection and
  // their neighbours: a label texture per node is most of what a 1,000-node draw costs.
  { selector: "node.named, node.centre, node:selected, node.near", style: { label: "data(name)" } },
  { selector: "node.centre", style: { width: 26, height: 26, "border-width": 3, "border-color": "#1a202c" } },
  { selector: "node:selected", style: { "border-width": 3, "border-color": "#e53e3e" } },
  { selector: "edge", style: { width: 1, "line-color": "#a0aec0", "curve-style": "haystack", "haystack-radius": 0 } },
  {
    selector: "edge.labelled, edge:selected, edge.near",
    style: {
      label: "data(type)",
      "font-size": 7,
      "text-rotation": "autorotate",
      color: "#4a5568",
      "curve-style": "bezier",
      "target-arrow-shape": "triangle",
      "target-arrow-color": "#a0aec0",
    },
  },
];

function nodeData(node) {
  const name = node.properties?.name ?? node.id;
  return { id: node.id, name: String(name), label: node.label, color: labelColor(node.label) };
}

// Rings around `origin`: the nodes at distance k fill rings of at most RING_CAPACITY,
// evenly spaced, each wide enough that neighbouring nodes stay NODE_SPACING apart. A hub's
// 1,000 neighbours make a few rings, not one so wide that the fitted view shrinks the
// nodes to dots.
export function ringPositions(origin, nodes) {
  const byDistance = new Map();
  for (const node of nodes) {
    const k = Math.max(1, node.distance || 1);
    if (!byDistance.has(k)) byDistance.set(k, []);
    byDistance.get(k).push(node.id);
  }
  const positions = new Map();
  let radius = 0;
  for (const k of [...byDistance.keys()].sort((a, b) => a - b)) {
    const all = byDistance.get(k);
    for (let start = 0, ring = 0; start < all.length; start += RING_CAPACITY, ring += 1) {
      const ids = all.slice(start, start + RING_CAPACITY);
      const gap = ring === 0 ? RING_GAP : RING_GAP / 2;
      radius = Math.max(radius + gap, (ids.length * NODE_SPACING) / (2 * Math.PI));
      const offset = k * 0.7 + ring * 0.35;
      ids.forEach((id, i) => {
        const angle = offset + (2 * Math.PI * i) / ids.length;
        positions.set(id, { x: origin.x + radius * Math.cos(angle), y: origin.y + radius * Math.sin(angle) });
      });
    }
  }
  return positions;
}

export async function graphView(container, { onSelect } = {}) {
  const cytoscape = await loadCytoscape();
  const cy = cytoscape({
    container,
    elements: [],
    style: STYLE,
    layout: { name: "preset" },
    minZoom: 0.05,
    maxZoom: 4,
    boxSelectionEnabled: false,
    textureOnViewport: true,
    hideEdgesOnViewport: true,
    pixelRatio: 1,
  });
  // The viewport that shows every given position, computed from the positions themselves:
  // cy.fit() would first measure every element and label, the costliest step of a large draw.
  function fitTo(points) {
    const xs = points.map((p) => p.x);
    const ys = points.map((p) => p.y);
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const margin = 40;
    const fits = Math.min((cy.width() - 2 * margin) / (x1 - x0 || 1), (cy.height() - 2 * margin) / (y1 - y0 || 1));
    const zoom = Math.max(cy.minZoom(), Math.min(MAX_FIT_ZOOM, fits));
    cy.viewport({ zoom, pan: { x: cy.width() / 2 - (zoom * (x0 + x1)) / 2, y: cy.height() / 2 - (zoom * (y0 + y1)) / 2 } });
  }

  cy.on("tap", "node", (event) => onSelect?.(event.target.id(), { expand: false }));
  cy.on("dbltap", "node", (event) => onSelect?.(event.target.id(), { expand: true }));
  // A selected node shows its neighbours' names and edge types, unless it is a hub.
  cy.on("select", "node", (event) => {
    const around = event.target.closedNeighborhood();
    if (around.length <= NEAR_LABELS) around.addClass("near");
  });
  cy.on("unselect", "node", (event) => event.target.closedNeighborhood().removeClass("near"));

  // Adds what is new in a neighbourhood; returns how many nodes and edges were added and
  // how long adding and drawing took (the first frame after the add).
  async function addNeighborhood(neighborhood) {
    const started = performance.now();
    performance.mark("ikg:draw-start");
    const centre = neighborhood.node;
    const existing = cy.getElementById(centre.id);
    const origin = existing.nonempty() ? existing.position() : { x: 0, y: 0 };
    const fresh = neighborhood.neighbors.filter((n) => cy.getElementById(n.id).empty());
    const positions = ringPositions(origin, fresh);
    const elements = [];
    if (existing.empty()) elements.push({ group: "nodes", data: nodeData(centre), position: origin, classes: "centre named" });
    const named = cy.nodes().length + fresh.length <= NAMED_NODES;
    if (!named) cy.nodes(".named").removeClass("named");
    for (const node of fresh) {
      elements.push({ group: "nodes", data: nodeData(node), position: positions.get(node.id), classes: named ? "named" : "" });
    }
    const known = new Set([centre.id, ...neighborhood.neighbors.map((n) => n.id)]);
    const total = cy.edges().length + neighborhood.edges.length;
    for (const edge of neighborhood.edges) {
      const id = `${edge.source}|${edge.type}|${edge.target}`;
      if (!known.has(edge.source) || !known.has(edge.target) || cy.getElementById(id).nonempty()) continue;
      elements.push({
        group: "edges",
        data: { id, source: edge.source, target: edge.target, type: edge.type },
        classes: total <= LABELLED_EDGES ? "labelled" : "",
      });
    }
    const nodes = elements.filter((e) => e.group === "nodes");
    const edges = elements.filter((e) => e.group === "edges");
    if (existing.empty()) fitTo(nodes.map((e) => e.position));
    // Nodes, then the edges between them, a slice per animation frame: the page keeps
    // drawing and answering input while a large neighbourhood comes in.
    let slices = 0;
    for (const group of [nodes, edges]) {
      for (let i = 0; i < group.length; i += CHUNK) {
        cy.batch(() => cy.add(group.slice(i, i + CHUNK)));
        slices += 1;
        await nextFrames(1);
      }
    }
    cy.getElementById(centre.id).addClass("centre");
    if (existing.nonempty()) cy.animate({ center: { eles: existing }, duration: 200 });
    await nextFrames(2); // Cytoscape draws on the next animation frame; the one after shows it
    const ms = performance.now() - started;
    performance.mark("ikg:draw-end");
    container.dataset.nodes = String(cy.nodes().length);
    container.dataset.renderMs = ms.toFixed(1);
    container.dataset.slices = String(slices);
    return { nodes: fresh.length, edges: elements.length - fresh.length, ms };
  }

  return {
    cy,
    addNeighborhood,
    select(id) {
      cy.$(":selected").unselect();
      const node = cy.getElementById(id);
      if (node.nonempty()) {
        node.select();
        cy.animate({ center: { eles: node }, duration: 200 });
      }
    },
    destroy() {
      cy.destroy();
    },
  };
}
