// Features and full degree of given nodes (inductive embedding of a neighbourhood).
UNWIND $ids AS id
MATCH (n:IkgNode {id: id})
WHERE NOT n:EmbeddingModel
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'][0] AS label,
       n {.*, embedding: null, embedding_version: null} AS properties,
       COUNT { (n)--(m:IkgNode) WHERE NOT m:EmbeddingModel } AS degree
