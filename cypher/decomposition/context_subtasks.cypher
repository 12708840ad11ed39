// Task_search_rule's structural condition: the sub-tasks of the task context.
MATCH (t:IkgNode:Task)-[:HAS_SUBTASK*1..2]->(s:Task)
WHERE t.id IN $ids
RETURN DISTINCT s.id AS id
