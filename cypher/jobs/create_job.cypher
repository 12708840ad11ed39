// Create a Job (idempotent by id) and link it to the Task / Configuration it trains for.
// Returns created=false with the stored job when the id already exists, and no row
// when $max_queued jobs are queued already (the queue is full; nothing is written).
OPTIONAL MATCH (existing:IkgNode {id: $id})
CALL () {
  MATCH (q:Job)
  WHERE q.status = 'queued'
  RETURN count(q) AS queued
}
WITH existing, queued
WHERE existing IS NOT NULL OR queued < $max_queued
MERGE (j:IkgNode {id: $id})
  ON CREATE SET j:Job, j += $props, j._ikg_new = true
WITH j, j._ikg_new IS NOT NULL AS created
REMOVE j._ikg_new
WITH j, created
CALL (j, created) {
  OPTIONAL MATCH (target:IkgNode)
  WHERE created AND target.id IN [$task_id, $configuration_id] AND (target:Task OR target:Configuration)
  FOREACH (_ IN CASE WHEN target IS NULL THEN [] ELSE [1] END | MERGE (j)-[:FOR_TASK]->(target))
  RETURN count(*) AS linked
}
RETURN created, j:Job AS is_job, properties(j) AS job
