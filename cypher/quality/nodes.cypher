// Quality check input: every IKG node with all its labels, properties and degree.
MATCH (n:IkgNode)
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'] AS labels, properties(n) AS properties,
       COUNT { (n)--() } AS degree
ORDER BY n.id
LIMIT $limit
