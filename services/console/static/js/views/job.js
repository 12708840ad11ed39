// How is this job doing? State, progress and ETA, polled every second while the job is not
// final, with its learning curve growing (the job's curve if the API gives one, else the
// latest points collected while the page is open). A write key can cancel it.

import { api, session } from "../api.js";
import { badge, duration, facts, h, link, num, pct, plain, problemBox, route, when } from "../dom.js";
import { curveView } from "../widgets/curve.js";
import { progressCell } from "./jobs.js";

export const title = (id) => id;

const FINAL = new Set(["succeeded", "failed", "cancelled"]);
const POLL_MS = 1000;

export async function render(main, { id }) {
  const heading = h("h1", null, id, " ");
  const stateBadge = h("span");
  heading.append(stateBadge);
  const progress = h("div", { class: "job-progress", id: "job-progress", "aria-live": "polite" });
  const details = h("div", { class: "grid2" });
  const chart = h("div", { class: "curve", id: "job-curve", role: "img", "aria-label": "Learning curve of the job" });
  const note = h("p", { class: "muted", id: "curve-note" });
  const actions = h("div", { class: "actions" });
  const errors = h("div");
  main.append(
    heading,
    h("p", null, link(route("jobs"), "All jobs")),
    progress,
    actions,
    errors,
    h("section", { "aria-labelledby": "curve-title" }, h("h2", { id: "curve-title" }, "Learning curve"), chart, note),
    details,
  );

  const seen = new Map(); // timesteps -> curve point, gathered while the page is open
  let curve = null;
  let timer = null;
  let stopped = false;

  const cancel = h("button", { type: "button", id: "cancel-job", class: "danger" }, "Cancel job");
  cancel.addEventListener("click", async () => {
    cancel.disabled = true;
    try {
      draw(await api(`/v1/jobs/${encodeURIComponent(id)}`, { method: "DELETE" }));
    } catch (error) {
      errors.replaceChildren(problemBox(error));
      cancel.disabled = false;
    }
  });

  function points(job) {
    if (Array.isArray(job.curve) && job.curve.length) return job.curve;
    const point = job.progress?.curve_point;
    if (point && typeof point.timesteps === "number") seen.set(point.timesteps, point);
    return [...seen.values()];
  }

  function draw(job) {
    stateBadge.replaceChildren(badge(job.state));
    main.dataset.state = job.state;
    const p = job.progress || {};
    progress.replaceChildren(
      progressCell(job),
      h("span", { id: "job-timesteps" }, ` ${(p.timesteps ?? 0).toLocaleString("en")} / ${p.total_timesteps?.toLocaleString("en") ?? "–"} timesteps`),
      h("span", { id: "job-eta" }, job.state === "running" ? ` · ETA ${duration(p.eta_s)}` : ""),
      job.cancel_requested && !FINAL.has(job.state) ? h("span", null, " · cancelling…") : null,
    );
    actions.replaceChildren(
      session.canWrite && !FINAL.has(job.state) && !job.cancel_requested ? cancel : null,
      job.policy_id ? link(route("policies", job.policy_id), `Open policy ${job.policy_id}`, { class: "button-link" }) : null,
    );
    if (job.error) errors.replaceChildren(h("div", { class: "problem", role: "alert" }, h("strong", null, "Failed: "), job.error));
    details.replaceChildren(
      facts("Job", [
        ["kind", job.kind],
        ["state", job.state],
        ["success (train)", pct(p.success_rate)],
        ["collisions (train)", pct(p.collision_rate)],
        ["attempts", plain(job.attempts)],
        ["worker", job.worker || "–"],
        ["task", job.task_id ? link(route("graph", job.task_id), job.task_id) : "–"],
        ["configuration hash", job.config_hash ? h("code", null, job.config_hash.slice(0, 16)) : "–"],
        ["budget", Object.entries(job.budget || {}).filter(([, v]) => v != null).map(([k, v]) => `${k} ${num(v)}`).join(", ") || "–"],
      ]),
      facts("Timing", [
        ["created", when(job.created_ts)],
        ["started", when(job.started_ts)],
        ["finished", when(job.finished_ts)],
        ["queue wait", duration(job.phases?.queue_wait_s)],
        ["training", duration(job.phases?.train_s)],
        ["evaluation", duration(job.phases?.eval_s)],
        ["write-back", duration(job.phases?.writeback_s)],
        ["last heartbeat", when(job.heartbeat_ts)],
      ]),
    );
    const shown = points(job);
    curve?.update(shown);
    note.textContent = shown.length
      ? `${shown.length} point(s)${Array.isArray(job.curve) ? "" : " since this page was opened"}.`
      : "No curve point yet: the first one comes with the first progress report.";
  }

  async function poll() {
    try {
      const job = await api(`/v1/jobs/${encodeURIComponent(id)}`);
      if (stopped) return;
      draw(job);
      if (FINAL.has(job.state)) return;
    } catch (error) {
      if (stopped) return;
      errors.replaceChildren(problemBox(error));
    }
    timer = setTimeout(poll, POLL_MS);
  }

  const first = await api(`/v1/jobs/${encodeURIComponent(id)}`);
  curve = await curveView(chart, points(first), { title: "" });
  draw(first);
  if (!FINAL.has(first.state)) timer = setTimeout(poll, POLL_MS);
  return () => {
    stopped = true;
    clearTimeout(timer);
    curve?.destroy();
  };
}
