// Analytics refresh: the outgoing edges of one page of nodes, with their structural
// weight (default 1.0).
UNWIND $ids AS id
MATCH (a:IkgNode {id: id})-[r]->(b:IkgNode)
RETURN a.id AS s, b.id AS t, coalesce(r.weight, 1.0) AS w
