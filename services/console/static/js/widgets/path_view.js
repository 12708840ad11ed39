// A graph path (Algorithm 1's explanation of a sub-task) as a small node-link drawing:
// the nodes in a row, the relationship type on each link. Each node is a link to the
// graph browser, so the drawing is reachable with the keyboard.

import { route } from "../dom.js";
import { labelColor } from "./colors.js";

const SVG = "http://www.w3.org/2000/svg";
const STEP = 150;
const R = 9;
const HEIGHT = 62;
let drawn = 0;

function svg(tag, attrs, ...children) {
  const el = document.createElementNS(SVG, tag);
  for (const [name, value] of Object.entries(attrs || {})) el.setAttribute(name, String(value));
  for (const child of children) el.append(child instanceof Node ? child : document.createTextNode(String(child)));
  return el;
}

function shorten(text, max = 22) {
  const s = String(text ?? "");
  return s.length > max ? `${s.slice(0, max - 1)}…` : s;
}

export function describePath(path) {
  return path
    .map((step, i) => `${i && step.via ? `-${step.via}-> ` : ""}${step.node?.name ?? step.node?.id} (${step.node?.label})`)
    .join(" ");
}

export function pathView(path) {
  const steps = Array.isArray(path) ? path.filter((s) => s && s.node) : [];
  const width = Math.max(1, steps.length) * STEP;
  const root = svg("svg", {
    class: "path-view",
    viewBox: `0 0 ${width} ${HEIGHT}`,
    width,
    height: HEIGHT,
    role: "group",
    "aria-label": `Graph path: ${describePath(steps)}`,
  });
  const y = 22;
  const marker = `path-arrow-${++drawn}`;
  steps.forEach((step, i) => {
    const x = STEP / 2 + i * STEP;
    if (i > 0) {
      const x0 = x - STEP + R + 2;
      const x1 = x - R - 2;
      root.append(
        svg("line", { x1: x0, y1: y, x2: x1, y2: y, class: "path-edge", "marker-end": `url(#${marker})` }),
        svg("text", { x: (x0 + x1) / 2, y: y - 6, class: "path-via", "text-anchor": "middle" }, shorten(step.via || "", 20)),
      );
    }
    const node = svg(
      "a",
      { href: route("graph", step.node.id), class: "path-node" },
      svg("title", null, `${step.node.label} ${step.node.id}`),
      svg("circle", { cx: x, cy: y, r: R, fill: labelColor(step.node.label) }),
      svg("text", { x, y: y + R + 14, "text-anchor": "middle" }, shorten(step.node.name || step.node.id)),
      svg("text", { x, y: y + R + 26, "text-anchor": "middle", class: "path-label" }, step.node.label),
    );
    root.append(node);
  });
  const defs = svg(
    "defs",
    null,
    svg(
      "marker",
      { id: marker, viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: "auto-start-reverse" },
      svg("path", { d: "M 0 0 L 10 5 L 0 10 z", class: "path-arrow" }),
    ),
  );
  root.prepend(defs);
  return root;
}
