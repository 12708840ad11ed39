// Analytics refresh: every IKG edge with its structural weight (default 1.0).
MATCH (a:IkgNode)-[r]->(b:IkgNode)
RETURN a.id AS s, b.id AS t, coalesce(r.weight, 1.0) AS w
