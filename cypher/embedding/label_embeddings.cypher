// Every current embedding of one label: the brute-force search and its benchmark baseline.
MATCH (n:{{label}})
WHERE n.embedding_version = $version
RETURN n.id AS id, n.name AS name, n.embedding AS embedding
