// Write one batch of embeddings back as a node property, tagged with the model version
// and with the degree it was computed at: a later edge added or deleted by any writer
// changes the degree, which makes the node stale (stale_nodes), as its GCN input changed.
// The text block (null for a node without text, or a model without text features) is
// written in the same statement, so both always belong to the same version.
UNWIND $rows AS row
MATCH (n:IkgNode {id: row.id})
SET n.embedding = row.embedding, n.embedding_version = $version,
    n.text_embedding = row.text_embedding,
    n.embedding_degree = COUNT { (n)--(m:IkgNode) WHERE NOT m:EmbeddingModel }
RETURN count(n) AS written
