// Nodes the batch introduces (the same transaction saw no node with these ids).
// CREATE skips MERGE's look-up-and-lock per row: about twice as fast (bench_ingest_throughput).
// refs: [id, internal id] pairs, so the edges of this transaction need no index seek.
UNWIND $rows AS row
CREATE (n:IkgNode:{{label}} {id: row.id})
SET n += row.props
RETURN count(n) AS created, collect([row.id, id(n)]) AS refs
