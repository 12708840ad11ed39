// The current model: the highest version whose embeddings were fully written. A node
// whose version is not an integer is not one the service wrote, and is never current.
MATCH (m:EmbeddingModel)
WHERE m.status = 'ready' AND m.version IS :: INTEGER NOT NULL
RETURN properties(m) AS model
ORDER BY m.version DESC
LIMIT 1
