// What is running? Training jobs with their state and progress (GET /v1/jobs), refreshed
// every few seconds, in the manner of Flower; a write key can queue a job here.

import { api, session } from "../api.js";
import { badge, duration, field, h, link, pct, problemBox, route, table, when } from "../dom.js";

export const title = () => "Jobs";

export const STATES = ["queued", "running", "succeeded", "failed", "cancelled"];
const REFRESH_MS = 2000;

export function progressCell(job) {
  const fraction = Number(job.progress?.fraction) || 0;
  return h(
    "span",
    { class: "progress-cell" },
    h("progress", { max: 1, value: fraction, "aria-label": `Progress of ${job.id}` }),
    ` ${Math.round(100 * fraction)} %`,
  );
}

function newJobForm() {
  const arms = h("input", { id: "job-arms", name: "n_arms", type: "number", min: 1, max: 8, value: 2, required: true });
  const timesteps = h("input", { id: "job-timesteps", name: "timesteps", type: "number", min: 100, step: 100, value: 2000, required: true });
  const wall = h("input", { id: "job-wall", name: "wall_clock_s", type: "number", min: 10, step: 10, placeholder: "none" });
  const seed = h("input", { id: "job-seed", name: "seed", type: "number", min: 0, value: 0 });
  const status = h("div", { "aria-live": "polite" });
  const form = h(
    "form",
    { class: "card", id: "new-job", "aria-labelledby": "new-job-title" },
    h("h2", { id: "new-job-title" }, "Queue a training job"),
    h("p", { class: "muted" }, "Shared SAC on the MuJoCo multi-UR5 scene with the default training options; the budget bounds it."),
    h("div", { class: "toolbar" }, field("Arms", arms), field("Budget (timesteps)", timesteps), field("Wall-clock limit (s)", wall), field("Seed", seed)),
    h("button", { type: "submit", class: "primary" }, "Queue job"),
    status,
  );
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    const budget = { timesteps: Number(timesteps.value) };
    if (wall.value) budget.wall_clock_s = Number(wall.value);
    try {
      const job = await api("/v1/jobs", {
        method: "POST",
        body: { spec: { env: { n_arms: Number(arms.value) } }, budget, seed: Number(seed.value || 0) },
      });
      location.hash = route("jobs", job.id);
    } catch (error) {
      status.replaceChildren(problemBox(error));
    }
  });
  return form;
}

export function render(main, { query }) {
  const wanted = query.get("state") || "";
  const state = h(
    "select",
    { id: "jobs-state", name: "state" },
    h("option", { value: "" }, "every state"),
    STATES.map((s) => h("option", { value: s, selected: s === wanted }, s)),
  );
  state.addEventListener("change", () => {
    location.hash = state.value ? `#/jobs?state=${state.value}` : "#/jobs";
  });
  const listing = h("section", { id: "jobs-list", "aria-live": "polite", "aria-busy": "true" });
  const updated = h("p", { class: "muted", id: "jobs-updated" });
  main.append(
    h("h1", null, "Training jobs"),
    h("div", { class: "toolbar" }, field("State", state), updated),
    listing,
    session.canWrite ? newJobForm() : h("p", { class: "muted" }, "A write key can queue and cancel jobs."),
  );

  let timer = null;
  let stopped = false;
  async function refresh() {
    try {
      const page = await api("/v1/jobs", { query: { state: wanted || undefined, limit: 50 } });
      if (stopped) return;
      listing.replaceChildren(
        page.items.length
          ? table(
              `${page.items.length}${page.next_cursor ? "+" : ""} job(s)`,
              ["Job", "State", "Progress", "Timesteps", "Success", "ETA", "Created", "Worker"],
              page.items.map((job) => [
                link(route("jobs", job.id), job.id),
                badge(job.state),
                progressCell(job),
                `${(job.progress?.timesteps ?? 0).toLocaleString("en")} / ${job.progress?.total_timesteps?.toLocaleString("en") ?? "–"}`,
                pct(job.progress?.success_rate),
                job.state === "running" ? duration(job.progress?.eta_s) : "–",
                when(job.created_ts),
                job.worker || "–",
              ]),
              { class: "results" },
            )
          : h("p", { class: "muted" }, wanted ? `No ${wanted} job.` : "No job yet."),
      );
      listing.setAttribute("aria-busy", "false");
      updated.textContent = `Updated ${new Date().toLocaleTimeString("en-GB")}; refreshes every ${REFRESH_MS / 1000} s.`;
    } catch (error) {
      if (!stopped) listing.replaceChildren(problemBox(error));
    }
    if (!stopped) timer = setTimeout(refresh, REFRESH_MS);
  }
  refresh();
  return () => {
    stopped = true;
    clearTimeout(timer);
  };
}
