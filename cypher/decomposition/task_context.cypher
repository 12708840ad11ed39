// Divide_component: the top-level Tasks the posted task resembles. $anchors are the
// nodes it names (resources, objects, sub-tasks, spaces, ...) with a weight each; a Task
// collects the anchors it points at, or is itself named.
UNWIND $anchors AS anchor
MATCH (x:IkgNode {id: anchor.id})
MATCH (t:IkgNode:Task)-[r:USES_RESOURCE|REQUIREMENT|HAS_SUBTASK|OPERATES_ON|ENVIRONMENT|CONSTRAINED_BY|HAS_FUNCTION]->(x)
WHERE t.level = 'task'
RETURN t.id AS id, t.name AS name, anchor.id AS anchor, type(r) AS rel, anchor.weight AS weight
UNION
UNWIND $anchors AS anchor
MATCH (t:IkgNode:Task {id: anchor.id})
WHERE t.level = 'task'
RETURN t.id AS id, t.name AS name, anchor.id AS anchor, 'NAMED' AS rel, anchor.weight AS weight
