// Divide_component: a resource's components (HAS_COMPONENT, two levels deep) and the
// swappable tools it CAN_USE, each with the path that reaches it.
MATCH (r:IkgNode:Resource)
WHERE r.id IN $ids
MATCH p = (r)-[:HAS_COMPONENT|CAN_USE*1..2]->(c:Component)
WITH r, c, p ORDER BY length(p)
WITH r, c, collect(p)[0] AS p
RETURN r.id AS resource, c.id AS id, c.name AS name,
       [x IN nodes(p) | {id: x.id, name: x.name, label: [l IN labels(x) WHERE l <> 'IkgNode'][0]}] AS nodes,
       [rel IN relationships(p) | type(rel)] AS types
ORDER BY resource, id
LIMIT $limit
