// Approximate nearest neighbours by cosine through a label's vector index (candidates;
// the service rescores them exactly from the returned embeddings: the index quantises).
CALL db.index.vector.queryNodes($index, $k, $vector) YIELD node, score
WHERE node.embedding_version = $version
RETURN node.id AS id, node.name AS name, node.embedding AS embedding, score
