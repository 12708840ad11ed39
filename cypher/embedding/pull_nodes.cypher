// One page of the training graph's nodes, keyset-paginated by id (index-backed order).
// The embedding service's own nodes (EmbeddingModel) and properties are left out.
MATCH (n:IkgNode)
WHERE ($after IS NULL OR n.id > $after) AND NOT n:EmbeddingModel
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'][0] AS label,
       n {.*, embedding: null, embedding_version: null} AS properties
ORDER BY n.id
LIMIT $limit
