// Analytics refresh: every IKG node id.
MATCH (n:IkgNode)
RETURN n.id AS id
