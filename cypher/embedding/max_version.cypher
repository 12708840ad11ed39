// The highest model version recorded, ready or not (the next one is this plus one).
MATCH (m:EmbeddingModel)
WHERE m.version IS :: INTEGER NOT NULL
RETURN max(m.version) AS version
