// Step 4 packaging, in one transaction, only by the attempt that owns the job:
// the Policy node with its metrics, its Configuration (created from the spec if the
// job named none), TRAINED_WITH / PRODUCED links, SOLVED_BY from the Configuration,
// the Task and the Resources when $solves, and the job marked succeeded. MERGE keeps a redelivery idempotent.
MATCH (j:Job {id: $job_id})
WHERE j.claim = $claim AND j.status = 'running'
MERGE (p:IkgNode {id: $policy_id})
  ON CREATE SET p:Policy
SET p += $policy
MERGE (c:IkgNode {id: $configuration_id})
  ON CREATE SET c:Configuration, c += $configuration
MERGE (p)-[:TRAINED_WITH]->(c)
// SOLVED_BY only for a policy whose evaluation meets the reuse thresholds ($solves);
// below them it is stored (TRAINED_WITH, PRODUCED) and links nothing it does not solve.
FOREACH (_ IN CASE WHEN $solves THEN [1] ELSE [] END | MERGE (c)-[:SOLVED_BY]->(p))
MERGE (j)-[:PRODUCED]->(p)
WITH j, p, c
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
SET j.status = 'succeeded', j.policy_id = $policy_id, j.finished_ts = $now, j += $job
RETURN properties(p) AS policy, tasks, resources
