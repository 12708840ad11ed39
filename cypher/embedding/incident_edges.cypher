// Every edge touching the given nodes, in its stored direction.
UNWIND $ids AS id
MATCH (a:IkgNode {id: id})-[r]-(b:IkgNode)
WHERE NOT b:EmbeddingModel
RETURN startNode(r).id AS source, type(r) AS type, endNode(r).id AS target
