// Analytics refresh: one page of IKG node ids, keyset-paginated by id (index-backed order),
// so a 100k-node graph is read in transactions that each fit the read timeout.
MATCH (n:IkgNode)
WHERE $after IS NULL OR n.id > $after
RETURN n.id AS id
ORDER BY n.id
LIMIT $limit
