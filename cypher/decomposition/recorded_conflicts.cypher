// Conflict: conflicts the IKG records between configurations, directly (CONFLICTS_WITH)
// or through a constraint one conflicts with and the other is CONSTRAINED_BY.
MATCH (a:IkgNode:Configuration)-[:CONFLICTS_WITH]-(b:Configuration)
WHERE a.id IN $ids AND b.id IN $ids
RETURN a.id AS a, b.id AS b, null AS via
UNION
MATCH (a:IkgNode:Configuration)-[:CONFLICTS_WITH]-(k:Constraint)<-[:CONSTRAINED_BY]-(b:Configuration)
WHERE a.id IN $ids AND b.id IN $ids AND a <> b
RETURN a.id AS a, b.id AS b, k.id AS via
