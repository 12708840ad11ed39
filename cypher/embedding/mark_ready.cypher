// A model becomes current once all of its embeddings are written and indexed.
MATCH (m:EmbeddingModel {id: $id})
SET m.status = 'ready'
