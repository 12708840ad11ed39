// The highest model version recorded, ready or not (the next one is this plus one).
MATCH (m:EmbeddingModel)
RETURN max(m.version) AS version
