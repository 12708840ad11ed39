// Is the stored knowledge sound? The quality report (GET /v1/quality): uniqueness,
// validity, consistency, dangling and orphan issues, each naming its nodes.

import { api } from "../api.js";
import { facts, field, h, link, problemBox, route, table } from "../dom.js";

export const title = () => "Quality report";

const CHECKS = ["uniqueness", "validity", "consistency", "dangling", "orphan"];

export async function render(main, { query }) {
  const wanted = query.get("check") || "";
  const check = h(
    "select",
    { id: "quality-check", name: "check" },
    h("option", { value: "" }, "every check"),
    CHECKS.map((c) => h("option", { value: c, selected: c === wanted }, c)),
  );
  const form = h("form", { class: "toolbar", "aria-label": "Filter issues" }, field("Check", check), h("button", { type: "submit" }, "Filter"));
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    location.hash = check.value ? `#/quality?check=${check.value}` : "#/quality";
  });
  const body = h("section", { "aria-live": "polite" }, h("p", { class: "muted" }, "Checking the graph…"));
  main.append(h("h1", null, "Quality report"), h("p", null, link(route("graph"), "Graph browser")), form, body);
  try {
    const report = await api("/v1/quality", { query: { check: wanted || undefined, limit: 500 } });
    body.replaceChildren(
      facts("Summary", [
        ["nodes checked", report.nodes.toLocaleString("en")],
        ["edges checked", report.edges.toLocaleString("en")],
        ...CHECKS.map((c) => [c, String(report.summary?.[c] ?? 0)]),
      ]),
      report.issues.length
        ? table(
            `Issues (${report.issues.length} listed)`,
            ["Check", "Severity", "Kind", "Message", "Nodes"],
            report.issues.map((issue) => [
              issue.check,
              h("span", { class: `badge ${issue.severity}` }, issue.severity),
              issue.kind,
              issue.message,
              (issue.nodes || []).slice(0, 6).map((id, i) => [i ? ", " : "", link(route("graph", id), id)]),
            ]),
            { class: "results" },
          )
        : h("p", { class: "ok" }, "No issue found."),
    );
  } catch (error) {
    body.replaceChildren(problemBox(error));
  }
}
