// Cosine vector index over one label's text blocks (the model's text features of name,
// aliases and description): what a bare-text Find_maxprob_task ranks on (label and name
// from the ontology).
CREATE VECTOR INDEX {{name}} IF NOT EXISTS
FOR (n:{{label}}) ON n.text_embedding
OPTIONS {indexConfig: {`vector.dimensions`: $dim, `vector.similarity_function`: 'cosine'}}
