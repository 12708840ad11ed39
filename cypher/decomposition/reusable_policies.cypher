// Reuse: every stored policy with its recorded evaluation, the Task it was trained for
// and the configuration it was trained with (the caller applies the reuse rules and
// says why each one is rejected).
MATCH (p:IkgNode:Policy)
WHERE p.fused_into IS NULL  // Eq. 13 fusion kept the better performer instead
OPTIONAL MATCH (p)-[:TRAINED_WITH]->(c:Configuration)
WITH p, head(collect(c)) AS c
RETURN p.id AS id, p.name AS name, p.success_rate AS success_rate, p.collision_rate AS collision_rate,
       p.n_agents AS n_agents, p.task_id AS task_id, p.sha256 AS sha256,
       coalesce(p.config_hash, c.config_hash) AS config_hash, c.id AS config_id, c.spec_json AS spec_json
ORDER BY coalesce(p.success_rate, 0.0) DESC, p.id
LIMIT $limit
