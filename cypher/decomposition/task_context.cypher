// Divide_component: the top-level Tasks the posted task resembles. $anchors are the
// nodes it names (resources, objects, sub-tasks, spaces, ...) with a weight each; a Task
// collects the anchors it points at, or is itself named. Each comes with its sub-tasks
// (two levels), the structural condition of Task_search_rule.
CALL () {
  UNWIND $anchors AS anchor
  MATCH (x:IkgNode {id: anchor.id})
  MATCH (t:IkgNode:Task)-[r:USES_RESOURCE|REQUIREMENT|HAS_SUBTASK|OPERATES_ON|ENVIRONMENT|CONSTRAINED_BY|HAS_FUNCTION]->(x)
  WHERE t.level = 'task'
  RETURN t, anchor, type(r) AS rel
  UNION
  UNWIND $anchors AS anchor
  MATCH (t:IkgNode:Task {id: anchor.id})
  WHERE t.level = 'task'
  RETURN t, anchor, 'NAMED' AS rel
}
WITH t, collect({anchor: anchor.id, rel: rel, weight: anchor.weight}) AS evidence
CALL (t) {
  OPTIONAL MATCH (t)-[:HAS_SUBTASK*1..2]->(s:Task)
  RETURN collect(DISTINCT s.id) AS subtasks
}
RETURN t.id AS id, t.name AS name, evidence, subtasks
