// A policy with the ids of what it is linked to.
MATCH (p:Policy {id: $id})
OPTIONAL MATCH (p)-[:TRAINED_WITH]->(c:Configuration)
OPTIONAL MATCH (solver:IkgNode)-[:SOLVED_BY]->(p)
RETURN properties(p) AS policy,
       collect(DISTINCT c.id) AS configurations,
       collect(DISTINCT solver.id) AS solved_for
