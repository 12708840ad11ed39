// Labels and internal ids of the nodes an ingest batch references that already exist.
// The internal id lets the edge statements of the same transaction MATCH without an index seek.
UNWIND $ids AS id
MATCH (n:IkgNode {id: id})
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'] AS labels, id(n) AS ref
