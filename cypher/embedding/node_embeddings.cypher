// Stored embeddings of given nodes (null when a node has none for this version).
UNWIND $ids AS id
MATCH (n:IkgNode {id: id})
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'][0] AS label, n.name AS name,
       CASE WHEN n.embedding_version = $version THEN n.embedding END AS embedding
