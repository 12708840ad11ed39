// Approximate nearest text blocks by cosine through a label's text vector index
// (candidates; the service rescores them exactly from the returned vectors).
CALL db.index.vector.queryNodes($index, $k, $vector) YIELD node, score
WHERE node.embedding_version = $version
RETURN node.id AS id, node.name AS name, node.text_embedding AS embedding, score
