// Divide_component: the resolved resources' technical specifications, with their
// components (HAS_COMPONENT, two levels deep) and the swappable tools they CAN_USE, each
// with the path that reaches it.
MATCH (r:IkgNode:Resource)
WHERE r.id IN $ids
CALL (r) {
  OPTIONAL MATCH p = (r)-[:HAS_COMPONENT|CAN_USE*1..2]->(c:Component)
  WITH c, p ORDER BY length(p)
  WITH c, collect(p)[0] AS p
  WHERE c IS NOT NULL
  RETURN collect({
    id: c.id, name: c.name,
    nodes: [x IN nodes(p) | {id: x.id, name: x.name, label: [l IN labels(x) WHERE l <> 'IkgNode'][0]}],
    types: [rel IN relationships(p) | type(rel)]
  })[..$limit] AS components
}
RETURN r.id AS id, r.name AS name, r.kind AS kind, r.model AS model, r.dof AS dof,
       r.payload_kg AS payload_kg, r.repeatability_mm AS repeatability_mm, r.weight_kg AS weight_kg,
       r.reach_mm AS reach_mm, r.joint_range_deg AS joint_range_deg, r.max_speed_deg_s AS max_speed_deg_s,
       components
