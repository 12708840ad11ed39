// What does the service make of this task? A task form; the answers of /v1/decompose and
// /v1/configure as a sub-task list (method, score, graph path); and the decision, plainly:
// a stored policy reused (with its evaluation), a training job queued, or training needed
// (with the candidates that were rejected and why).

import { api, session } from "../api.js";
import { append, clear, facts, field, h, link, num, pct, plain, problemBox, route, table } from "../dom.js";
import { pathView } from "../widgets/path_view.js";

export const title = () => "Task";

const PAPER_EXAMPLE = {
  name: "Multi-robot reaching",
  description: "4 UR5 robots perform their corresponding target pose without collision in a compact workspace",
  resources: [{ name: "UR5", count: 4 }],
};
const DRAFT_ITEM = "ikg.taskDraft";

function resourceRow(resource, index, onRemove) {
  const name = h("input", { name: "resource-name", value: resource.name || "", required: true, maxlength: 100, autocomplete: "off" });
  const count = h("input", { name: "resource-count", type: "number", min: 1, max: 30, value: resource.count ?? "" });
  return h(
    "div",
    { class: "resource-row", role: "group", "aria-label": `Resource ${index + 1}` },
    field(`Resource ${index + 1} name`, name),
    field(`Resource ${index + 1} count`, count),
    h("button", { type: "button", class: "small", onclick: onRemove, "aria-label": `Remove resource ${index + 1}` }, "Remove"),
  );
}

// The request as the form says it; counts left empty mean "as the description says".
function readForm(form) {
  const names = [...form.querySelectorAll('[name="resource-name"]')];
  const counts = [...form.querySelectorAll('[name="resource-count"]')];
  const resources = names
    .map((input, i) => ({ name: input.value.trim(), count: counts[i].value ? Number(counts[i].value) : undefined }))
    .filter((r) => r.name);
  return {
    name: form.elements.namedItem("task-name").value.trim(),
    description: form.elements.namedItem("task-description").value.trim(),
    resources,
  };
}

// Candidates that reuse turned down, in whichever shape the answer carries them.
export function rejectedCandidates(answer) {
  const places = [
    answer?.training_needed?.rejected,
    answer?.training_needed?.candidates,
    answer?.rejected_candidates,
    answer?.rejected,
    answer?.reuse?.rejected,
    answer?.reuse?.rejected_candidates,
  ];
  return places.find((p) => Array.isArray(p)) || [];
}

export function policyIdOf(candidate) {
  for (const value of [candidate?.policy_id, candidate?.policy?.id, candidate?.id, candidate?.policy]) {
    if (typeof value === "string" && value.startsWith("policy:")) return value;
  }
  return null;
}

function trainingNeeded(answer) {
  const t = answer?.training_needed;
  return t === true || (t && typeof t === "object" && t.needed !== false);
}

function evaluationPairs(policy) {
  const evaluation = policy.evaluation && typeof policy.evaluation === "object" ? policy.evaluation : null;
  const m = policy.metrics || {};
  const pairs = [
    ["success", pct(evaluation?.success_rate ?? m.success_rate)],
    ["collisions", pct(evaluation?.collision_rate ?? m.collision_rate)],
    ["evaluation episodes", plain(evaluation?.episodes ?? m.eval_episodes)],
  ];
  for (const [key, value] of Object.entries(evaluation || {})) {
    if (!["success_rate", "collision_rate", "episodes"].includes(key)) pairs.push([key.replaceAll("_", " "), plain(value)]);
  }
  return pairs;
}

async function decisionBox(answer) {
  const box = h("section", { class: "decision card", id: "decision", "aria-labelledby": "decision-title", role: "status" });
  if (answer.reused && answer.policy_id) {
    box.classList.add("reused");
    box.dataset.decision = "reused";
    append(box, [
      h("h2", { id: "decision-title" }, "Decision: reused a stored policy"),
      h("p", null, "No training: ", link(route("policies", answer.policy_id), answer.policy_id), " already solves an equivalent configuration",
        answer.reuse?.similarity != null ? ` (similarity ${num(answer.reuse.similarity, 2)}, ${answer.reuse.method})` : "", "."),
    ]);
    try {
      const policy = await api(`/v1/policies/${encodeURIComponent(answer.policy_id)}`);
      box.append(facts("Its evaluation", evaluationPairs(policy)));
    } catch (error) {
      box.append(problemBox(error));
    }
    return box;
  }
  if (answer.job_id) {
    box.classList.add("queued");
    box.dataset.decision = "queued";
    append(box, [
      h("h2", { id: "decision-title" }, "Decision: a training job is queued"),
      h("p", null, "No stored policy answers this configuration; ", link(route("jobs", answer.job_id), answer.job_id),
        " trains one, and writes it back so that the next equivalent task is answered by reuse."),
    ]);
    return box;
  }
  box.classList.add("needed");
  box.dataset.decision = "training-needed";
  const rejected = rejectedCandidates(answer);
  append(box, [
    h("h2", { id: "decision-title" }, "Decision: training needed"),
    h("p", null, trainingNeeded(answer) ? "No stored policy is good enough for this configuration." : "No policy was chosen.",
      session.canWrite ? " Tick “Queue training” and configure again to start a job." : " A write key can queue the training."),
  ]);
  if (typeof answer.training_needed === "object" && answer.training_needed?.reason) {
    box.append(h("p", null, String(answer.training_needed.reason)));
  }
  if (rejected.length) {
    box.append(
      table(
        "Rejected candidates",
        ["Policy", "Why not", "Details"],
        rejected.map((c) => {
          const id = policyIdOf(c);
          const rest = Object.entries(c || {}).filter(([k]) => !["policy_id", "id", "policy", "reason", "reasons"].includes(k));
          return [
            id ? link(route("policies", id), id) : plain(c?.id ?? c?.policy),
            plain(c?.reason ?? c?.reasons),
            rest.map(([k, v]) => `${k.replaceAll("_", " ")}: ${plain(v)}`).join("; "),
          ];
        }),
        { class: "results" },
      ),
    );
  } else {
    box.append(h("p", { class: "muted" }, `${answer.reuse?.candidates ?? 0} stored candidate(s) were compared; none was rejected by name.`));
  }
  return box;
}

function subtaskTable(decomposition) {
  const components = new Map((decomposition.components || []).map((c) => [c.key, c]));
  const rows = (decomposition.subtasks || []).map((s) => [
    String(components.get(s.component)?.text ?? s.component),
    link(route("graph", s.task.id), s.task.name || s.task.id),
    h("span", { class: `badge method-${s.method}` }, s.method),
    num(s.score, 2),
    pathView(s.path),
  ]);
  return rows.length
    ? table(`Sub-tasks (${rows.length})`, ["Component", "Sub-task", "Method", "Score", "Graph path"], rows, { class: "subtasks", id: "subtasks" })
    : h("p", { class: "muted", id: "subtasks" }, "No sub-task was found.");
}

function extras(decomposition, answer) {
  const out = [];
  if (decomposition.unresolved?.length) {
    out.push(
      table(
        "Components without a sub-task",
        ["Component", "Why", "Closest"],
        decomposition.unresolved.map((u) => [u.component, u.reason, u.best ? `${u.best.name} (${num(u.best_score, 2)})` : "–"]),
      ),
    );
  }
  if (decomposition.unresolved_resources?.length) {
    out.push(h("p", { class: "problem" }, "Resources the graph does not know: ", decomposition.unresolved_resources.join(", ")));
  }
  if (answer?.configurations?.length) {
    out.push(
      h(
        "details",
        null,
        h("summary", null, `Configurations found (${answer.configurations.length})`),
        table(
          null,
          ["Configuration", "Agents", "Fit", "Case success", "Path"],
          answer.configurations.map((c) => [
            link(route("graph", c.node.id), c.node.name || c.node.id),
            plain(c.n_agents),
            num(c.fit, 2),
            pct(c.success_rate),
            pathView(c.path),
          ]),
        ),
      ),
    );
  }
  if (answer?.conflicts?.length) {
    out.push(
      h(
        "details",
        null,
        h("summary", null, `Conflicts (${answer.conflicts.length})`),
        table(null, ["A", "B", "φ", "Resolution", "Why"], answer.conflicts.map((c) => [c.a, c.b, num(c.phi, 2), c.resolution, c.reason])),
      ),
    );
  }
  if (answer?.marl_spec) {
    out.push(
      h(
        "details",
        null,
        h("summary", null, "MARL spec (what a training would use)"),
        h("pre", null, JSON.stringify(answer.marl_spec, null, 2)),
        answer.defaults?.length ? h("p", { class: "muted" }, "From defaults, not the graph: ", answer.defaults.join(", ")) : null,
      ),
    );
  }
  return out;
}

export function render(main) {
  const draft = JSON.parse(sessionStorage.getItem(DRAFT_ITEM) || "null") || PAPER_EXAMPLE;
  const resources = h("fieldset", { class: "resources" }, h("legend", null, "Resources"));
  const list = h("div");
  resources.append(list);
  function drawResources(items) {
    clear(list);
    items.forEach((r, i) =>
      list.append(
        resourceRow(r, i, () => {
          const current = readForm(form).resources;
          current.splice(i, 1);
          drawResources(current.length ? current : [{ name: "" }]);
        }),
      ),
    );
  }
  const addResource = h("button", { type: "button", class: "small" }, "Add resource");
  addResource.addEventListener("click", () => {
    drawResources([...readForm(form).resources, { name: "" }]);
    list.querySelector('.resource-row:last-child input[name="resource-name"]').focus();
  });
  resources.append(addResource);

  const trainBox = h("input", { type: "checkbox", id: "task-train", name: "train" });
  const forceBox = h("input", { type: "checkbox", id: "task-force", name: "force_train" });
  const budget = h("input", { id: "task-budget", name: "budget", type: "number", min: 100, step: 100, placeholder: "the spec's budget" });
  const writeOptions = session.canWrite
    ? h(
        "fieldset",
        { class: "write-only", id: "training-options" },
        h("legend", null, "Training (write key)"),
        h("div", { class: "check" }, trainBox, h("label", { for: "task-train" }, "Queue training when no stored policy answers")),
        h("div", { class: "check" }, forceBox, h("label", { for: "task-force" }, "Train even if a stored policy is reusable")),
        field("Training budget (timesteps)", budget),
      )
    : null;
  const form = h(
    "form",
    { class: "card", id: "task-form", "aria-labelledby": "task-title" },
    h("h1", { id: "task-title" }, "Configure a task"),
    h("p", { class: "muted" }, "Algorithm 1 decomposes the task, searches the graph for a configuration, then reuses a stored policy or trains one."),
    field("Name", h("input", { id: "task-name", name: "task-name", required: true, maxlength: 200, value: draft.name })),
    field("Description", h("textarea", { id: "task-description", name: "task-description", rows: 3, maxlength: 2000 }, draft.description)),
    resources,
    writeOptions,
    h(
      "div",
      { class: "actions" },
      h("button", { type: "submit", class: "primary", value: "configure" }, "Configure"),
      h("button", { type: "submit", value: "decompose" }, "Decompose only"),
      h("button", { type: "button", id: "paper-example" }, "Use the paper's example"),
    ),
  );
  drawResources(draft.resources?.length ? draft.resources : [{ name: "" }]);
  const answerBox = h("div", { id: "answer", "aria-live": "polite" });
  main.append(form, answerBox);

  form.querySelector("#paper-example").addEventListener("click", () => {
    form.elements.namedItem("task-name").value = PAPER_EXAMPLE.name;
    form.elements.namedItem("task-description").value = PAPER_EXAMPLE.description;
    drawResources(PAPER_EXAMPLE.resources);
  });

  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    const task = readForm(form);
    sessionStorage.setItem(DRAFT_ITEM, JSON.stringify(task));
    const mode = event.submitter?.value || "configure";
    const body = { ...task };
    if (mode === "configure" && session.canWrite) {
      if (trainBox.checked) body.train = true;
      if (forceBox.checked) body.force_train = true;
      if (budget.value && (body.train || body.force_train)) body.budget = { timesteps: Number(budget.value) };
    }
    answerBox.replaceChildren(h("p", { class: "muted" }, mode === "configure" ? "Configuring…" : "Decomposing…"));
    const started = performance.now();
    try {
      const answer = await api(mode === "configure" ? "/v1/configure" : "/v1/decompose", { method: "POST", body });
      const decomposition = mode === "configure" ? answer.decomposition : answer;
      const took = Math.round(performance.now() - started);
      const parts = [
        h("p", { class: "muted" }, `${mode === "configure" ? "Configured" : "Decomposed"} in ${took} ms`,
          decomposition.semantic_available === false ? " (rules only: no embedding model yet)." : "."),
      ];
      if (mode === "configure") parts.push(await decisionBox(answer));
      parts.push(h("section", { "aria-label": "Sub-tasks" }, subtaskTable(decomposition)), ...extras(decomposition, mode === "configure" ? answer : null));
      answerBox.replaceChildren(...parts);
    } catch (error) {
      answerBox.replaceChildren(problemBox(error));
    }
  });
}
