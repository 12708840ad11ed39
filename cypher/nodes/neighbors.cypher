// Neighbours within depth hops (1..3, filled from a fixed set) over allow-listed relationship types.
// ANY SHORTEST finds one shortest path per reachable node (a breadth-first search), so the
// distance is exact and the work does not explode with the number of paths.
MATCH p = ANY SHORTEST (start:IkgNode {id: $id}){{left}}[{{rel_types}}]{{right}}{1,{{depth}}}(m:IkgNode)
WHERE m <> start
WITH m, length(p) AS distance
ORDER BY distance, m.id
LIMIT $limit
RETURN m.id AS id, [l IN labels(m) WHERE l <> 'IkgNode'][0] AS label,
       properties(m) AS properties, distance
