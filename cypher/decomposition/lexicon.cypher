// The graph's vocabulary for Divide_component and fuzzy Task_search_rule: every node's
// name and aliases (Job and Policy nodes name runs, not things, and are left out), and
// its description, which only weighs how specific each word is.
MATCH (n:IkgNode)
WHERE NOT n:Job AND NOT n:Policy
RETURN n.id AS id, [l IN labels(n) WHERE l <> 'IkgNode'][0] AS label, n.name AS name,
       n.aliases AS aliases, n.level AS level, n.description AS description
