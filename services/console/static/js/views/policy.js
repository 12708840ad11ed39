// How good is this policy, and what does it do? Its evaluation, its learning curve, a
// rendered evaluation episode, and downloads of the artifact and its ONNX export.

import { ApiError, api, apiBlob } from "../api.js";
import { facts, h, link, num, pct, plain, problemBox, route, saveBlob } from "../dom.js";
import { curveView } from "../widgets/curve.js";

export const title = (id) => id;

function evaluationRows(policy) {
  const m = policy.metrics || {};
  const rows = [
    ["success (deterministic evaluation)", pct(m.success_rate)],
    ["collisions", pct(m.collision_rate)],
    ["evaluation episodes", plain(m.eval_episodes)],
    ["success at the end of training", pct(m.train_success_rate)],
    ["trained timesteps", plain(m.trained_steps)],
    ["training wall clock", m.wall_time_s != null ? `${num(m.wall_time_s, 0)} s` : "–"],
    ["seed", plain(m.seed)],
  ];
  return rows;
}

// The `evaluation` object (measured on the configuration the policy answers), field by field.
function evaluationTable(evaluation) {
  if (!evaluation || typeof evaluation !== "object") return null;
  const rows = Object.entries(evaluation).map(([key, value]) => [
    key.replaceAll("_", " "),
    key.endsWith("_rate") ? pct(value, 1) : plain(value),
  ]);
  return facts("Evaluation on the configuration it answers", rows, { id: "policy-evaluation" });
}

function download(path, filename, text) {
  const status = h("span", { class: "muted", "aria-live": "polite" });
  const button = h("button", { type: "button" }, text);
  button.addEventListener("click", async () => {
    status.textContent = " downloading…";
    try {
      saveBlob(await apiBlob(path), filename);
      status.textContent = " saved.";
    } catch (error) {
      status.textContent = ` ${error.status === 404 ? "not in the store" : error.message}.`;
    }
  });
  return h("span", null, button, status);
}

async function episode(policy, base) {
  const box = h("figure", { class: "episode", id: "policy-episode" });
  if (policy.episode_available === false) {
    box.append(h("figcaption", { class: "muted" }, "No rendered episode was recorded for this policy."));
    return box;
  }
  try {
    const blob = await apiBlob(`${base}/episode`);
    const url = URL.createObjectURL(blob);
    const media = blob.type.startsWith("video/")
      ? h("video", { src: url, controls: true, loop: true, muted: true, autoplay: true })
      : h("img", { src: url, alt: `A rendered evaluation episode of ${policy.id}: the arms reaching their targets` });
    box.append(media, h("figcaption", null, "The last episode of its final evaluation, rendered by the worker."));
  } catch (error) {
    box.append(h("figcaption", { class: "muted" }, error instanceof ApiError && error.status === 404 ? "No rendered episode was recorded for this policy." : error.message));
  }
  return box;
}

export async function render(main, { id }) {
  const policy = await api(`/v1/policies/${encodeURIComponent(id)}`);
  const base = `/v1/policies/${encodeURIComponent(id)}`;
  const filename = id.replace(/[^A-Za-z0-9_-]+/g, "_");
  const chart = h("div", { class: "curve", id: "policy-curve", role: "img", "aria-label": "Learning curve of the policy" });
  main.append(
    h("h1", null, policy.name || policy.id),
    h(
      "p",
      null,
      h("code", null, policy.id),
      policy.job_id ? [" · trained by ", link(route("jobs", policy.job_id), policy.job_id)] : null,
      policy.fused_into ? [" · fused into ", link(route("policies", policy.fused_into), policy.fused_into)] : null,
    ),
    h(
      "div",
      { class: "actions", id: "policy-downloads" },
      policy.artifact_available
        ? download(`${base}/artifact`, `${filename}.zip`, "Download artifact (SB3 zip)")
        : h("span", { class: "muted" }, "The artifact is not in this service's store."),
      policy.onnx_available === false ? null : download(`${base}/onnx`, `${filename}.onnx`, "Download ONNX actor"),
    ),
    h(
      "div",
      { class: "grid2" },
      h("section", null, evaluationTable(policy.evaluation), facts("Metrics", evaluationRows(policy), { id: "policy-metrics" })),
      await episode(policy, base),
    ),
    h("section", { "aria-labelledby": "policy-curve-title" }, h("h2", { id: "policy-curve-title" }, "Learning curve"), chart),
    h(
      "div",
      { class: "grid2" },
      facts("Policy", [
        ["algorithm", policy.algorithm || "–"],
        ["agents", plain(policy.n_agents)],
        ["action mode", policy.action_mode || "–"],
        ["configuration hash", policy.config_hash ? h("code", null, policy.config_hash.slice(0, 16)) : "–"],
        ["artifact sha256", policy.sha256 ? h("code", null, policy.sha256.slice(0, 16)) : "–"],
        ["created", policy.created_at || "–"],
      ]),
      facts("Solves", (policy.solved_for || []).map((nodeId) => ["solves", link(route("graph", nodeId), nodeId)]).concat(
        (policy.configurations || []).map((nodeId) => ["trained with", link(route("graph", nodeId), nodeId)]),
      )),
    ),
    Object.keys(policy.versions || {}).length
      ? h("details", null, h("summary", null, "Library versions"), facts(null, Object.entries(policy.versions)))
      : null,
  );
  if (policy.curve?.length) {
    const view = await curveView(chart, policy.curve, { title: "" });
    return () => view.destroy();
  }
  try {
    const png = URL.createObjectURL(await apiBlob(`${base}/curve.png`));
    chart.append(h("img", { src: png, alt: `Learning curve of ${policy.id}` }));
  } catch (error) {
    chart.append(error.status === 404 ? h("p", { class: "muted" }, "No learning curve was recorded.") : problemBox(error));
  }
  return undefined;
}
