// Nodes whose embedding is missing or from another model version (newer than the model).
MATCH (n:IkgNode)
WHERE NOT n:EmbeddingModel AND (n.embedding_version IS NULL OR n.embedding_version <> $version)
RETURN count(n) AS stale
