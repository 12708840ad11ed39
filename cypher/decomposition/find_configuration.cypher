// Find_configuration: Configuration nodes a sub-task reaches through its own cases
// (HAS_CASE -> HAS_CONFIGURATION), direct HAS_CONFIGURATION / SOLVED_BY, or the cases of
// a context task it is part of (`via`: that task, of kind `via_kind`); with the case's
// success, the target distribution it was measured on (when recorded) and the resources it uses.
UNWIND $task_ids AS tid
MATCH (s:IkgNode:Task {id: tid})
CALL (s) {
  MATCH p = (s)-[:HAS_CASE]->(:Case)-[:HAS_CONFIGURATION]->(:Configuration)
  RETURN p, 'own' AS scope, null AS via, null AS via_kind
  UNION
  MATCH p = (s)-[:HAS_CONFIGURATION|SOLVED_BY]->(:Configuration)
  RETURN p, 'own' AS scope, null AS via, null AS via_kind
  UNION
  MATCH p = (s)<-[:HAS_SUBTASK]-(parent:Task)-[:HAS_CASE]->(:Case)-[:HAS_CONFIGURATION]->(:Configuration)
  WHERE parent.id IN $context_ids
  RETURN p, 'context' AS scope, parent.id AS via, parent.kind AS via_kind
}
WITH tid, s.kind AS kind, scope, via, via_kind, p, last(nodes(p)) AS cfg
WITH tid, kind, scope, via, via_kind, p, cfg, [x IN nodes(p) WHERE x:Case][0] AS c
OPTIONAL MATCH (cfg)-[u:USES_RESOURCE]->(r:Resource)
RETURN tid AS task, kind, scope, via, via_kind, cfg.id AS id, cfg.name AS name,
       cfg {.n_agents, .layout, .action_mode, .observation_radius_m, .tolerance_m, .horizon,
            .reward_individual_weight, .reward_group_weight, .collision_penalty, .objective,
            .config_hash, .pagerank, .community} AS properties,
       c.success_rate AS success_rate, c.target_distribution AS case_distribution,
       [x IN nodes(p) | {id: x.id, name: x.name, label: [l IN labels(x) WHERE l <> 'IkgNode'][0]}] AS nodes,
       [rel IN relationships(p) | type(rel)] AS types,
       collect(DISTINCT r.id) AS resources
LIMIT $limit
