// The outgoing edges of one page of nodes (typed triples head, relation, tail).
UNWIND $ids AS id
MATCH (a:IkgNode {id: id})-[r]->(b:IkgNode)
WHERE NOT b:EmbeddingModel
RETURN a.id AS source, type(r) AS type, b.id AS target
