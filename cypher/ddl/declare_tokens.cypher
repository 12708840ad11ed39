// Declare every label, relationship type and property key of the ontology as a token, so
// a query that names one no stored data uses yet (fused_into before the first fusion,
// CAN_USE before a tool is attached) plans without a "does not exist" warning.
CALL () { UNWIND $labels AS name CALL db.createLabel(name) }
CALL () { UNWIND $relationship_types AS name CALL db.createRelationshipType(name) }
CALL () { UNWIND $property_keys AS name CALL db.createProperty(name) }
