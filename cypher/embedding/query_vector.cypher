// Approximate nearest neighbours by cosine through a label's vector index.
// score is Neo4j's cosine score (1 + cos) / 2, in [0, 1].
CALL db.index.vector.queryNodes($index, $k, $vector) YIELD node, score
WHERE node.embedding_version = $version
RETURN node.id AS id, node.name AS name, score
