// Analytics refresh: cache PageRank (Eq. 5) and the Louvain community (Eq. 6) on the nodes.
UNWIND $rows AS row
MATCH (n:IkgNode {id: row.id})
SET n.pagerank = row.pagerank, n.community = row.community
