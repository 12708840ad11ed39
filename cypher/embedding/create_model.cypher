// Record a trained model (version, hyper-parameters, metrics, snapshot hash, relation vectors).
CREATE (m:IkgNode:EmbeddingModel {id: $id})
SET m += $props
RETURN m.id AS id
