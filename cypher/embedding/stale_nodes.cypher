// A page of nodes without a current embedding (what an incremental refresh updates):
// none yet, another model's, properties changed by an ingest, or edges added or removed.
MATCH (n:IkgNode)
WHERE NOT n:EmbeddingModel
  AND (n.embedding_version IS NULL OR n.embedding_version <> $version
       OR n.embedding_degree IS NULL
       OR COUNT { (n)--(m:IkgNode) WHERE NOT m:EmbeddingModel } <> n.embedding_degree)
  AND ($after IS NULL OR n.id > $after)
RETURN n.id AS id
ORDER BY n.id
LIMIT $limit
