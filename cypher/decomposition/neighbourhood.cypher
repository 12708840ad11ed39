// STR_D (Dijkstra) and per-request PageRank run on this bounded two-hop neighbourhood of
// the candidate configurations: at most $fanout edges per node and $max_edges in all.
MATCH (n:IkgNode)
WHERE n.id IN $ids
CALL (n) {
  MATCH (n)-[]-(m:IkgNode)
  RETURN m LIMIT $fanout
}
WITH collect(DISTINCT n) + collect(DISTINCT m) AS frontier
UNWIND frontier AS a
CALL (a) {
  MATCH (a)-[r]-(:IkgNode)
  RETURN r LIMIT $fanout
}
WITH DISTINCT r
RETURN startNode(r).id AS s, endNode(r).id AS t, type(r) AS type, coalesce(r.weight, 1.0) AS w
LIMIT $max_edges
