// Cosine vector index over one label's embeddings (label and name from the ontology).
CREATE VECTOR INDEX {{name}} IF NOT EXISTS
FOR (n:{{label}}) ON n.embedding
OPTIONS {indexConfig: {`vector.dimensions`: $dim, `vector.similarity_function`: 'cosine'}}
