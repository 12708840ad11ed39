// Reuse: stored policies with a recorded success rate of at least $min_success, with the
// configuration each was trained with.
MATCH (p:IkgNode:Policy)
WHERE coalesce(p.success_rate, 0.0) >= $min_success
  AND p.fused_into IS NULL  // Eq. 13 fusion kept the better performer instead
OPTIONAL MATCH (p)-[:TRAINED_WITH]->(c:Configuration)
RETURN p.id AS id, p.name AS name, p.success_rate AS success_rate, p.n_agents AS n_agents,
       coalesce(p.config_hash, c.config_hash) AS config_hash, c.id AS config_id, c.spec_json AS spec_json
ORDER BY p.success_rate DESC, p.id
LIMIT $limit
