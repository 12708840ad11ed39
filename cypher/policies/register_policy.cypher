// Register a policy trained outside the job queue (the committed one): the Policy
// node, its Configuration, TRAINED_WITH / SOLVED_BY links from the configuration, the
// Task and the Resources. Idempotent (MERGE by id), so seeding twice changes nothing.
MERGE (p:IkgNode {id: $policy_id})
  ON CREATE SET p:Policy
SET p += $policy
MERGE (c:IkgNode {id: $configuration_id})
  ON CREATE SET c:Configuration, c += $configuration
MERGE (p)-[:TRAINED_WITH]->(c)
// SOLVED_BY only for a policy whose evaluation meets the reuse thresholds ($solves);
// below them it is stored (TRAINED_WITH, PRODUCED) and links nothing it does not solve.
FOREACH (_ IN CASE WHEN $solves THEN [1] ELSE [] END | MERGE (c)-[:SOLVED_BY]->(p))
WITH p, c
CALL (p, c) {
  OPTIONAL MATCH (t:Task {id: $task_id})
  FOREACH (_ IN CASE WHEN t IS NULL THEN [] ELSE [1] END | MERGE (t)-[:HAS_CONFIGURATION]->(c))
  FOREACH (_ IN CASE WHEN t IS NULL OR NOT $solves THEN [] ELSE [1] END | MERGE (t)-[:SOLVED_BY]->(p))
  RETURN count(t) AS tasks
}
CALL (p, c) {
  UNWIND $resource_ids AS rid
  MATCH (r:Resource {id: rid})
  FOREACH (_ IN CASE WHEN $solves THEN [1] ELSE [] END | MERGE (r)-[:SOLVED_BY]->(p))
  MERGE (c)-[:USES_RESOURCE]->(r)
  RETURN count(r) AS resources
}
RETURN p.id AS id, tasks, resources
