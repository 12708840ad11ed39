// Find_configuration's semantic pathway: what the context tasks and their objects point at
// through ENVIRONMENT and REQUIREMENT edges (layout, task spaces, resources, templates).
MATCH (t:IkgNode)
WHERE t.id IN $ids
MATCH (t)-[r:ENVIRONMENT|REQUIREMENT]->(x:IkgNode)
RETURN t.id AS source, [l IN labels(t) WHERE l <> 'IkgNode'][0] AS source_label, type(r) AS rel, x.id AS id, [l IN labels(x) WHERE l <> 'IkgNode'][0] AS label,
       x {.name, .kind, .value, .value_text, .unit, .radius_m, .compact, .bounds_min_m, .bounds_max_m} AS properties,
       r.quantity AS quantity
UNION
MATCH (t:IkgNode:Task)
WHERE t.id IN $ids
MATCH (t)-[:OPERATES_ON]->(o:ObjectEntity)-[r:ENVIRONMENT|REQUIREMENT]->(x:IkgNode)
RETURN o.id AS source, 'ObjectEntity' AS source_label, type(r) AS rel, x.id AS id, [l IN labels(x) WHERE l <> 'IkgNode'][0] AS label,
       x {.name, .kind, .value, .value_text, .unit, .radius_m, .compact, .bounds_min_m, .bounds_max_m} AS properties,
       r.quantity AS quantity
