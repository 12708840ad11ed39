// Every current text block of one label: the brute-force text search.
MATCH (n:{{label}})
WHERE n.embedding_version = $version AND n.text_embedding IS NOT NULL
RETURN n.id AS id, n.name AS name, n.text_embedding AS embedding
