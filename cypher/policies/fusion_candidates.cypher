// Eq. 13 inputs: the configurations that have a (not fused-away) policy, with the best
// policy of each and the ids of their first-order neighbours (any type, both directions).
MATCH (c:Configuration)<-[:TRAINED_WITH]-(p:Policy)
WHERE c.fused_into IS NULL AND p.fused_into IS NULL
WITH c, p ORDER BY coalesce(p.success_rate, 0.0) DESC, coalesce(p.collision_rate, 1.0) ASC, p.id
WITH c, collect(p)[0] AS best
OPTIONAL MATCH (c)--(n:IkgNode)
WHERE NOT n:Job
RETURN c.id AS configuration_id, c.n_agents AS n_agents, best.id AS policy_id,
       best.success_rate AS success_rate, best.collision_rate AS collision_rate,
       collect(DISTINCT n.id) AS neighbours
LIMIT $limit
