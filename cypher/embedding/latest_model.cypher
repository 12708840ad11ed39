// The current model: the highest version whose embeddings were fully written.
MATCH (m:EmbeddingModel)
WHERE m.status = 'ready'
RETURN properties(m) AS model
ORDER BY m.version DESC
LIMIT 1
