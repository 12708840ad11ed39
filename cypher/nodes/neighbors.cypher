// Neighbours within {{depth}} hops (1..3, filled from a fixed set) over allow-listed
// relationship types, found level by level (breadth-first). Each level expands only the
// nodes first reached at the level before; a node's distance is the first level that
// reached it, found by grouping (hashing), never by searching a list. So the work is
// linear in the relationships the levels touch, and a level is not expanded at all once
// the levels before it hold $limit nodes (they are already the $limit nearest).
// Deterministic: ties are broken by id.
MATCH (start:IkgNode {id: $id})
CALL (start) {
  MATCH (start){{left}}[{{rel_types}}]{{right}}(m:IkgNode)
  WHERE m <> start
  RETURN collect(DISTINCT m) AS level1
}
CALL (start, level1) {
  WITH start, level1
  WHERE {{depth}} >= 2 AND size(level1) < $limit
  UNWIND level1 AS f
  MATCH (f){{left}}[{{rel_types}}]{{right}}(m:IkgNode)
  WHERE m <> start
  RETURN collect(DISTINCT m) AS reached2
}
CALL (level1, reached2) {
  UNWIND CASE WHEN size(reached2) = 0 THEN [] ELSE [n IN level1 | [n, 1]] + [n IN reached2 | [n, 2]] END AS entry
  WITH entry[0] AS n, min(entry[1]) AS first
  WHERE first = 2
  RETURN collect(n) AS level2
}
CALL (start, level1, level2) {
  WITH start, level1, level2
  WHERE {{depth}} >= 3 AND size(level2) > 0 AND size(level1) + size(level2) < $limit
  UNWIND level2 AS f
  MATCH (f){{left}}[{{rel_types}}]{{right}}(m:IkgNode)
  WHERE m <> start
  RETURN collect(DISTINCT m) AS reached3
}
CALL (level1, level2, reached3) {
  UNWIND CASE WHEN size(reached3) = 0 THEN [] ELSE
    [n IN level1 | [n, 1]] + [n IN level2 | [n, 2]] + [n IN reached3 | [n, 3]] END AS entry
  WITH entry[0] AS n, min(entry[1]) AS first
  WHERE first = 3
  RETURN collect(n) AS level3
}
UNWIND [n IN level1 | [n, 1]] + [n IN level2 | [n, 2]] + [n IN level3 | [n, 3]] AS entry
WITH entry[0] AS m, entry[1] AS distance
ORDER BY distance, m.id
LIMIT $limit
RETURN m.id AS id, [l IN labels(m) WHERE l <> 'IkgNode'][0] AS label,
       properties(m) AS properties, distance
