// Every IKG node with its label and properties: the graph part of the term corpus and
// the entity-resolution index (section 3.1.1). Bounded by $limit. Nodes of the labels the
// service owns ($owned_labels: jobs, policies, models) are no extraction target.
MATCH (n:IkgNode)
WHERE none(l IN labels(n) WHERE l IN $owned_labels)
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'][0] AS label, properties(n) AS properties
ORDER BY n.id
LIMIT $limit
