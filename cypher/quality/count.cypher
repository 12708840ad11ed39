// Sizes of the quality check's input, from Neo4j's count store (no scan): a graph too large
// for one check is refused before anything is read.
CALL { MATCH (n:IkgNode) RETURN count(n) AS nodes }
CALL { MATCH ()-[r]->() RETURN count(r) AS edges }
RETURN nodes, edges
