// Batched idempotent upsert of nodes of one allow-listed label.
// refs: [id, internal id] pairs for the edges of this transaction (see create_nodes).
// A node is "unchanged" when every given property already has the given value.
UNWIND $rows AS row
MERGE (n:IkgNode {id: row.id})
  ON CREATE SET n._ikg_new = true
WITH n, row,
     n._ikg_new IS NOT NULL AS created,
     all(k IN keys(row.props) WHERE n[k] IS NOT NULL AND n[k] = row.props[k]) AS same
SET n:{{label}}, n += row.props,
    // Changed features: the stored embedding is out of date until a refresh.
    n.embedding_version = CASE WHEN created OR same THEN n.embedding_version END
REMOVE n._ikg_new
RETURN sum(CASE WHEN created THEN 1 ELSE 0 END) AS created,
       sum(CASE WHEN NOT created AND NOT same THEN 1 ELSE 0 END) AS updated,
       sum(CASE WHEN NOT created AND same THEN 1 ELSE 0 END) AS unchanged,
       collect([row.id, id(n)]) AS refs
