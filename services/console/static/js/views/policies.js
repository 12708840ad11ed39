// Which policies are stored, and how good is each? The graph's Policy nodes (GET
// /v1/nodes?label=Policy) with their deterministic evaluation; open one for its curve,
// episode and downloads.

import { api } from "../api.js";
import { h, link, num, pct, plain, route, table } from "../dom.js";

export const title = () => "Policies";

const LISTED = 100; // policies on the page; the graph browser finds any other by name

export async function render(main) {
  main.append(
    h("h1", null, "Policies"),
    h("p", null, "Policies trained by the workers and written back into the graph, with their final evaluation."),
  );
  const page = await api("/v1/nodes", { query: { label: "Policy", limit: LISTED } });
  const more = page.next_cursor ? `, first ${LISTED} listed` : "";
  main.append(
    page.items.length
      ? table(
          `${page.items.length} polic${page.items.length === 1 ? "y" : "ies"}${more}`,
          ["Policy", "Id", "Success", "Collisions", "Agents", "Trained timesteps", "Action mode"],
          page.items.map(({ id, properties: p = {} }) => [
            link(route("policies", id), String(p.name ?? id)),
            h("code", null, id),
            pct(p.success_rate),
            pct(p.collision_rate),
            plain(p.n_agents),
            num(p.trained_steps),
            plain(p.action_mode),
          ]),
          { class: "results", id: "policies-list" },
        )
      : h("p", { class: "muted", id: "policies-list" }, "No policy is stored yet; a training job writes one back when it succeeds."),
  );
}
