// Edges with at least one endpoint created in this transaction: they cannot exist yet.
// row.s / row.t are the endpoints' internal ids, returned to this same transaction by
// create_nodes, merge_nodes or existing_nodes: a direct record access, no index seek.
UNWIND $rows AS row
MATCH (a) WHERE id(a) = row.s
MATCH (b) WHERE id(b) = row.t
CREATE (a)-[r:{{rel_type}}]->(b)
SET r = row.props
RETURN count(r) AS created
