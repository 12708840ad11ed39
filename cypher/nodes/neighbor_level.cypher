// One level of a breadth-first neighbourhood: the nodes one hop from $frontier over
// allow-listed relationship types, not in $visited, nearest ids first, at most $limit.
// services/nodes/service.py runs it once per level (1..3) in one read transaction; every
// node it returns is first reached at this level, so its distance is the level (exact).
// Work is linear in the relationships of the frontier: a constant list's IN is a hash
// lookup, DISTINCT hashes, and ORDER BY ... LIMIT keeps only the $limit smallest ids
// (a top-k sort), so properties are read for the returned nodes only.
UNWIND $frontier AS frontier_id
MATCH (:IkgNode {id: frontier_id}){{left}}[{{rel_types}}]{{right}}(m:IkgNode)
WITH DISTINCT m
WITH m, m.id AS id
WHERE NOT id IN $visited
ORDER BY id
LIMIT $limit
RETURN id, [l IN labels(m) WHERE l <> 'IkgNode'][0] AS label, properties(m) AS properties
