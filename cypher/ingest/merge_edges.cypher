// Batched idempotent upsert of edges of one allow-listed type; (source, type, target) is the key.
// A property the edge does not have yet is a change (`r[k] = v` alone would be null, and the
// row would count as neither updated nor unchanged).
// row.s / row.t are the endpoints' internal ids from this same transaction (see create_edges).
UNWIND $rows AS row
MATCH (a) WHERE id(a) = row.s
MATCH (b) WHERE id(b) = row.t
MERGE (a)-[r:{{rel_type}}]->(b)
  ON CREATE SET r._ikg_new = true
WITH r, row,
     r._ikg_new IS NOT NULL AS created,
     all(k IN keys(row.props) WHERE r[k] IS NOT NULL AND r[k] = row.props[k]) AS same
SET r += row.props
REMOVE r._ikg_new
RETURN sum(CASE WHEN created THEN 1 ELSE 0 END) AS created,
       sum(CASE WHEN NOT created AND NOT same THEN 1 ELSE 0 END) AS updated,
       sum(CASE WHEN NOT created AND same THEN 1 ELSE 0 END) AS unchanged
