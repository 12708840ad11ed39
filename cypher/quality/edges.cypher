// Quality check input: every relationship that touches an IKG node, with its endpoints.
MATCH (a)-[r]->(b)
WHERE a:IkgNode OR b:IkgNode
RETURN a.id AS source, b.id AS target, type(r) AS type, properties(r) AS properties,
       [l IN labels(a) WHERE l <> 'IkgNode'] AS source_labels, a:IkgNode AS source_is_ikg,
       [l IN labels(b) WHERE l <> 'IkgNode'] AS target_labels, b:IkgNode AS target_is_ikg
ORDER BY source, type, target
LIMIT $limit
