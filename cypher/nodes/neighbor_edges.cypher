// The edges among a node and its returned neighbours, for drawing the subgraph; at most $limit.
MATCH (a:IkgNode)-[r]->(b:IkgNode)
WHERE a.id IN $ids AND b.id IN $ids AND type(r) IN $types
RETURN a.id AS source, b.id AS target, type(r) AS type, properties(r) AS properties
ORDER BY source, type, target
LIMIT $limit
