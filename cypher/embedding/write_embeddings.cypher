// Write one batch of embeddings back as a node property, tagged with the model version.
UNWIND $rows AS row
MATCH (n:IkgNode {id: row.id})
SET n.embedding = row.embedding, n.embedding_version = $version
RETURN count(n) AS written
