// The graph's vocabulary for Divide_component and fuzzy Task_search_rule: every node's
// name and aliases (Job and Policy nodes name runs, not things, and are left out), and
// its description, which only weighs how specific each word is. One page, keyset-paginated
// by id (index-backed order), so that each read fits the read timeout on a large graph.
MATCH (n:IkgNode)
WHERE ($after IS NULL OR n.id > $after) AND NOT n:Job AND NOT n:Policy
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'][0] AS label, n.name AS name,
       n.aliases AS aliases, n.level AS level, n.description AS description
ORDER BY n.id
LIMIT $limit
