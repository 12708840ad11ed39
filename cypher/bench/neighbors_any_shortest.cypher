// The baseline of the hub neighbourhood benchmark (bench/bench_worst_case_latency.py): the
// neighbourhood as one ANY SHORTEST statement over every type, both directions, 3 hops,
// which the service ran before it expanded level by level (nodes/neighbor_level). Not
// reachable from a request.
MATCH p = ANY SHORTEST (start:IkgNode {id: $id})-[]-{1,3}(m:IkgNode)
WHERE m <> start
WITH m, length(p) AS distance
ORDER BY distance, m.id
LIMIT $limit
RETURN m.id AS id, [l IN labels(m) WHERE l <> 'IkgNode'][0] AS label, properties(m) AS properties, distance
