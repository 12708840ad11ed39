// Nodes whose embedding is missing, from another model version, or out of date because
// an ingest changed their properties or an edge was added or removed (see stale_nodes).
MATCH (n:IkgNode)
WHERE NOT n:EmbeddingModel
  AND (n.embedding_version IS NULL OR n.embedding_version <> $version
       OR n.embedding_degree IS NULL
       OR COUNT { (n)--(m:IkgNode) WHERE NOT m:EmbeddingModel } <> n.embedding_degree)
RETURN count(n) AS stale
