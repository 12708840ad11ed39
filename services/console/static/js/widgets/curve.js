// Learning curves on uPlot: success and collision rates (0..1) over training timesteps.

const UPLOT = "../../vendor/uplot-1.6.32/uPlot.esm.js";
const UPLOT_CSS = new URL("../../vendor/uplot-1.6.32/uPlot.min.css", import.meta.url);

const SERIES = [
  { key: "success_rate", label: "success", stroke: "#2f855a" },
  { key: "eval_success_rate", label: "success (evaluation)", stroke: "#2b6cb0" },
  { key: "collision_rate", label: "collisions", stroke: "#c53030" },
];

let loading = null;
function loadUPlot() {
  if (!document.querySelector(`link[href="${UPLOT_CSS.href}"]`)) {
    document.head.append(Object.assign(document.createElement("link"), { rel: "stylesheet", href: UPLOT_CSS.href }));
  }
  loading ??= import(UPLOT).then((module) => module.default);
  return loading;
}

function finite(value) {
  return typeof value === "number" && Number.isFinite(value) ? value : null;
}

// Curve points as uPlot columns; series without a single finite value are left out.
export function columns(points) {
  const rows = (points || []).filter((p) => p && finite(p.timesteps) !== null).sort((a, b) => a.timesteps - b.timesteps);
  const used = SERIES.filter((s) => rows.some((p) => finite(p[s.key]) !== null));
  return { used, data: [rows.map((p) => p.timesteps), ...used.map((s) => rows.map((p) => finite(p[s.key])))] };
}

export async function curveView(container, points, { title = "Learning curve" } = {}) {
  const uPlot = await loadUPlot();
  let plot = null;
  const inner = () => Math.max(320, (container.clientWidth || 656) - 16);
  let width = inner();

  let shown = "";
  function draw(latest) {
    const { used, data } = columns(latest);
    container.dataset.points = String(data[0].length);
    const keys = used.map((s) => s.key).join(",");
    if (plot && keys === shown && data[0].length) {
      plot.setData(data);
      return;
    }
    if (plot) plot.destroy();
    plot = null;
    shown = keys;
    if (!data[0].length) return;
    plot = new uPlot(
      {
        title,
        width,
        height: 260,
        scales: { x: { time: false }, y: { range: [0, 1] } },
        axes: [{ label: "timesteps" }, { label: "rate", values: (u, ticks) => ticks.map((t) => `${Math.round(100 * t)} %`) }],
        series: [{ label: "timesteps" }, ...used.map((s) => ({ label: s.label, stroke: s.stroke, width: 2, spanGaps: true }))],
      },
      data,
      container,
    );
  }

  draw(points);
  const resize = new ResizeObserver(() => {
    const next = inner();
    if (plot && Math.abs(next - width) > 20) {
      width = next;
      plot.setSize({ width, height: 260 });
    }
  });
  resize.observe(container);
  return {
    update: draw,
    destroy() {
      resize.disconnect();
      if (plot) plot.destroy();
    },
  };
}
