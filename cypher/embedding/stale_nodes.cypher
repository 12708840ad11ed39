// A page of nodes without a current embedding (what an incremental refresh updates).
MATCH (n:IkgNode)
WHERE NOT n:EmbeddingModel AND (n.embedding_version IS NULL OR n.embedding_version <> $version)
  AND ($after IS NULL OR n.id > $after)
RETURN n.id AS id
ORDER BY n.id
LIMIT $limit
