// Fusion: the cached importance and community of some nodes.
MATCH (n:IkgNode)
WHERE n.id IN $ids
RETURN n.id AS id, n.pagerank AS pagerank, n.community AS community
