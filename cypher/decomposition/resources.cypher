// Divide_component: the technical specifications of the resolved resources.
MATCH (r:IkgNode:Resource)
WHERE r.id IN $ids
RETURN r.id AS id, r.name AS name, r.kind AS kind, r.model AS model, r.dof AS dof,
       r.payload_kg AS payload_kg, r.repeatability_mm AS repeatability_mm, r.weight_kg AS weight_kg,
       r.reach_mm AS reach_mm, r.joint_range_deg AS joint_range_deg, r.max_speed_deg_s AS max_speed_deg_s
