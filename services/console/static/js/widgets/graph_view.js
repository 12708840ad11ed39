// A node-link view of a neighbourhood (GET /v1/nodes/{id}/neighbors), in the manner of
// the Neo4j Browser: click a node to select it, double-click to expand it, drag to pan,
// scroll to zoom.
//
// Drawn on a plain <canvas> by this module, not by a graph library. Cytoscape.js drew a
// 1,000-node hub in 0.8-1 s on an idle core, 100-150 ms per frame: every frame re-ran its
// style and element-texture caches for everything drawn so far, so the page froze on a
// loaded machine (main-thread tasks of 0.7-1 s). Here a frame is one path for all edges and
// one per node colour: a few milliseconds for 1,000 nodes, and nothing is kept per element
// but its position. One linear pass places the nodes (rings by hop distance); there is no
// force-directed layout.

import { labelColor } from "./colors.js";

const NODE_SPACING = 34; // px along a ring
const RING_GAP = 110; // px between rings
const RING_CAPACITY = 120; // most nodes on one ring
const RADIUS = 8; // a node's radius, px at zoom 1
const CENTRE_RADIUS = 13;
const MARKED_PX = { centre: 6, selected: 5, ring: 2 }; // the centre and the selection stay visible zoomed out
const HIT_SLACK = 3; // px around a node that still hits it
const LABELLED_EDGES = 80; // above this many edges, types show on selection only
const NAMED_NODES = 300; // above this many nodes, names show on selection only
const NEAR_LABELS = 120; // most elements a selection labels
const MIN_TEXT_PX = 7; // labels smaller than this on screen are not drawn
const MAX_FIT_ZOOM = 1.5; // a small neighbourhood is not blown up to fill the canvas
const ZOOM = { min: 0.05, max: 4 };
const MARGIN = 40; // px between the fitted drawing and the canvas edge
const DRAG_PX = 4; // a press that moves less than this is a click, not a pan
const CENTRE_MS = 200; // the animation that centres a selected node
const COLOURS = { edge: "#a0aec0", edgeText: "#4a5568", text: "#1a202c", centre: "#1a202c", selected: "#e53e3e" };

function nextFrames(n) {
  return new Promise((resolve) => {
    const step = (left) => (left ? requestAnimationFrame(() => step(left - 1)) : resolve());
    step(n);
  });
}

function nodeOf(node) {
  const name = node.properties?.name ?? node.id;
  return { id: node.id, name: String(name), label: node.label, color: labelColor(node.label), x: 0, y: 0 };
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

// The drawing's state: nodes by id (insertion order is drawing order), edges, the
// neighbours of each node (for a selection's labels), and the viewport (screen = world *
// zoom + pan).
function graphState() {
  return {
    nodes: new Map(),
    edges: new Map(),
    adjacent: new Map(),
    centres: new Set(),
    selected: null,
    near: new Set(),
    zoom: 1,
    pan: { x: 0, y: 0 },
  };
}

function link(state, a, b) {
  for (const [from, to] of [[a, b], [b, a]]) {
    if (!state.adjacent.has(from)) state.adjacent.set(from, new Set());
    state.adjacent.get(from).add(to);
  }
}

function radiusOf(state, node) {
  if (state.centres.has(node.id)) return Math.max(CENTRE_RADIUS, MARKED_PX.centre / state.zoom);
  if (state.selected === node.id) return Math.max(RADIUS, MARKED_PX.selected / state.zoom);
  return RADIUS;
}

function drawEdges(ctx, state, labelled) {
  ctx.beginPath();
  for (const edge of state.edges.values()) {
    const a = state.nodes.get(edge.source);
    const b = state.nodes.get(edge.target);
    ctx.moveTo(a.x, a.y);
    ctx.lineTo(b.x, b.y);
  }
  ctx.lineWidth = 1 / state.zoom;
  ctx.strokeStyle = COLOURS.edge;
  ctx.stroke();
  // Direction and type on small views, and around the selection.
  const fontPx = 7;
  const withText = fontPx * state.zoom >= MIN_TEXT_PX;
  ctx.font = `${fontPx}px system-ui, sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "bottom";
  for (const edge of state.edges.values()) {
    if (!labelled && !(state.near.has(edge.source) && state.near.has(edge.target))) continue;
    const a = state.nodes.get(edge.source);
    const b = state.nodes.get(edge.target);
    const angle = Math.atan2(b.y - a.y, b.x - a.x);
    const r = radiusOf(state, b);
    const tip = { x: b.x - r * Math.cos(angle), y: b.y - r * Math.sin(angle) };
    ctx.save();
    ctx.translate(tip.x, tip.y);
    ctx.rotate(angle);
    ctx.beginPath();
    ctx.moveTo(0, 0);
    ctx.lineTo(-6, -3);
    ctx.lineTo(-6, 3);
    ctx.closePath();
    ctx.fillStyle = COLOURS.edge;
    ctx.fill();
    ctx.restore();
    if (!withText) continue;
    ctx.save();
    ctx.translate((a.x + b.x) / 2, (a.y + b.y) / 2);
    // Text reads left to right whichever way the edge points.
    ctx.rotate(Math.abs(angle) > Math.PI / 2 ? angle + Math.PI : angle);
    ctx.fillStyle = COLOURS.edgeText;
    ctx.fillText(edge.type, 0, -1);
    ctx.restore();
  }
}

function drawNodes(ctx, state, named) {
  const byColour = new Map();
  for (const node of state.nodes.values()) {
    if (!byColour.has(node.color)) byColour.set(node.color, new Path2D());
    const path = byColour.get(node.color);
    const r = radiusOf(state, node);
    path.moveTo(node.x + r, node.y);
    path.arc(node.x, node.y, r, 0, 2 * Math.PI);
  }
  for (const [colour, path] of byColour) {
    ctx.fillStyle = colour;
    ctx.fill(path);
  }
  ctx.lineWidth = Math.max(3, MARKED_PX.ring / state.zoom);
  for (const id of state.centres) ring(ctx, state, id, COLOURS.centre);
  if (state.selected) ring(ctx, state, state.selected, COLOURS.selected);
  // Names: on small views all of them; on large ones the centres, the selection and its
  // neighbours (1,000 names on top of each other are no help).
  const fontPx = 9;
  if (fontPx * state.zoom < MIN_TEXT_PX) return;
  ctx.font = `${fontPx}px system-ui, sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  ctx.fillStyle = COLOURS.text;
  for (const node of state.nodes.values()) {
    if (!named && !state.centres.has(node.id) && !state.near.has(node.id)) continue;
    const text = node.name.length > 18 ? `${node.name.slice(0, 17)}…` : node.name;
    ctx.fillText(text, node.x, node.y + radiusOf(state, node) + 3);
  }
}

function ring(ctx, state, id, colour) {
  const node = state.nodes.get(id);
  if (!node) return;
  ctx.beginPath();
  ctx.arc(node.x, node.y, radiusOf(state, node), 0, 2 * Math.PI);
  ctx.strokeStyle = colour;
  ctx.stroke();
}

// The node under a point in world coordinates, the topmost (last drawn) first.
function nodeAt(state, point) {
  let hit = null;
  for (const node of state.nodes.values()) {
    const r = radiusOf(state, node) + HIT_SLACK / state.zoom;
    if ((node.x - point.x) ** 2 + (node.y - point.y) ** 2 <= r * r) hit = node;
  }
  return hit;
}

export async function graphView(container, { onSelect } = {}) {
  const canvas = document.createElement("canvas");
  canvas.setAttribute("aria-hidden", "true"); // the container is the described image
  container.replaceChildren(canvas);
  const ctx = canvas.getContext("2d");
  const state = graphState();
  let size = { width: 0, height: 0, ratio: 1 };
  let queued = false;
  let animation = null;

  function draw() {
    queued = false;
    const { width, height, ratio } = size;
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, width, height);
    ctx.translate(state.pan.x, state.pan.y);
    ctx.scale(state.zoom, state.zoom);
    drawEdges(ctx, state, state.edges.size <= LABELLED_EDGES);
    drawNodes(ctx, state, state.nodes.size <= NAMED_NODES);
  }
  function redraw() {
    if (!queued) requestAnimationFrame(draw);
    queued = true;
  }
  function resize() {
    const ratio = window.devicePixelRatio || 1;
    size = { width: container.clientWidth, height: container.clientHeight, ratio };
    canvas.width = Math.max(1, Math.round(size.width * ratio));
    canvas.height = Math.max(1, Math.round(size.height * ratio));
    redraw();
  }
  resize();
  const observer = new ResizeObserver(resize);
  observer.observe(container);

  const toWorld = (event) => {
    const box = canvas.getBoundingClientRect();
    return { x: (event.clientX - box.left - state.pan.x) / state.zoom, y: (event.clientY - box.top - state.pan.y) / state.zoom };
  };

  // The viewport that shows every given position, computed from the positions themselves.
  function fitTo(points) {
    const xs = points.map((p) => p.x);
    const ys = points.map((p) => p.y);
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const fits = Math.min((size.width - 2 * MARGIN) / (x1 - x0 || 1), (size.height - 2 * MARGIN) / (y1 - y0 || 1));
    state.zoom = Math.max(ZOOM.min, Math.min(MAX_FIT_ZOOM, fits));
    state.pan = { x: size.width / 2 - (state.zoom * (x0 + x1)) / 2, y: size.height / 2 - (state.zoom * (y0 + y1)) / 2 };
    redraw();
  }

  function centreOn(id) {
    const node = state.nodes.get(id);
    if (!node) return;
    const from = { ...state.pan };
    const to = { x: size.width / 2 - state.zoom * node.x, y: size.height / 2 - state.zoom * node.y };
    const started = performance.now();
    const mine = (animation = {});
    const step = (now) => {
      if (animation !== mine) return; // a newer animation or a pan took over
      const t = Math.min(1, (now - started) / CENTRE_MS);
      const ease = t * (2 - t);
      state.pan = { x: from.x + (to.x - from.x) * ease, y: from.y + (to.y - from.y) * ease };
      draw();
      if (t < 1) requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }

  function select(id) {
    state.selected = state.nodes.has(id) ? id : null;
    const around = state.selected ? [id, ...(state.adjacent.get(id) || [])] : [];
    // A selected node shows its neighbours' names and edge types, unless it is a hub.
    state.near = new Set(around.length <= NEAR_LABELS ? around : []);
    redraw();
  }

  // Pointer: a press that stays put is a click (select), one that moves pans the view.
  let press = null;
  canvas.addEventListener("pointerdown", (event) => {
    press = { x: event.clientX, y: event.clientY, pan: { ...state.pan }, moved: false };
    canvas.setPointerCapture(event.pointerId);
  });
  canvas.addEventListener("pointermove", (event) => {
    if (!press) return;
    const dx = event.clientX - press.x;
    const dy = event.clientY - press.y;
    if (!press.moved && Math.hypot(dx, dy) < DRAG_PX) return;
    press.moved = true;
    animation = null;
    canvas.classList.add("panning");
    state.pan = { x: press.pan.x + dx, y: press.pan.y + dy };
    redraw();
  });
  canvas.addEventListener("pointerup", (event) => {
    const clicked = press && !press.moved;
    press = null;
    canvas.classList.remove("panning");
    if (!clicked) return;
    const node = nodeAt(state, toWorld(event));
    select(node?.id ?? null);
    if (node) onSelect?.(node.id, { expand: false });
  });
  canvas.addEventListener("dblclick", (event) => {
    const node = nodeAt(state, toWorld(event));
    if (node) onSelect?.(node.id, { expand: true });
  });
  canvas.addEventListener(
    "wheel",
    (event) => {
      event.preventDefault();
      const box = canvas.getBoundingClientRect();
      const at = { x: event.clientX - box.left, y: event.clientY - box.top };
      const zoom = Math.max(ZOOM.min, Math.min(ZOOM.max, state.zoom * Math.exp(-event.deltaY * 0.0015)));
      // Zoom about the pointer: the world point under it stays under it.
      state.pan = { x: at.x - ((at.x - state.pan.x) * zoom) / state.zoom, y: at.y - ((at.y - state.pan.y) * zoom) / state.zoom };
      state.zoom = zoom;
      animation = null;
      redraw();
    },
    { passive: false },
  );

  // Adds what is new in a neighbourhood; returns how many nodes and edges were added and
  // how long adding and drawing took (until the frame after the one that drew it).
  async function addNeighborhood(neighborhood) {
    const started = performance.now();
    performance.mark("ikg:draw-start");
    const centre = neighborhood.node;
    const existing = state.nodes.get(centre.id);
    const origin = existing ? { x: existing.x, y: existing.y } : { x: 0, y: 0 };
    if (!existing) state.nodes.set(centre.id, { ...nodeOf(centre), ...origin });
    state.centres.add(centre.id);
    const fresh = neighborhood.neighbors.filter((n) => !state.nodes.has(n.id));
    const positions = ringPositions(origin, fresh);
    for (const node of fresh) state.nodes.set(node.id, { ...nodeOf(node), ...positions.get(node.id) });
    let edges = 0;
    for (const edge of neighborhood.edges) {
      const id = `${edge.source}|${edge.type}|${edge.target}`;
      if (!state.nodes.has(edge.source) || !state.nodes.has(edge.target) || state.edges.has(id)) continue;
      state.edges.set(id, { source: edge.source, target: edge.target, type: edge.type });
      link(state, edge.source, edge.target);
      edges += 1;
    }
    if (existing) centreOn(centre.id);
    else fitTo([origin, ...fresh.map((n) => positions.get(n.id))]);
    redraw();
    await nextFrames(2); // drawn on the next animation frame; the one after shows it
    const ms = performance.now() - started;
    performance.mark("ikg:draw-end");
    container.dataset.nodes = String(state.nodes.size);
    container.dataset.edges = String(state.edges.size);
    container.dataset.renderMs = ms.toFixed(1);
    return { nodes: fresh.length, edges, ms };
  }

  return {
    addNeighborhood,
    select(id) {
      select(id);
      centreOn(id);
    },
    destroy() {
      observer.disconnect();
      animation = null;
      canvas.remove();
    },
  };
}
