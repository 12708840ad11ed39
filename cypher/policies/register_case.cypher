// Step 4 packaging as empirical knowledge: a Case (the measured success of a trained
// policy) with HAS_CONFIGURATION to the configuration it was trained with, under its
// Task (HAS_CASE), where Find_configuration looks for earlier successful cases.
MATCH (c:Configuration {id: $configuration_id})
MERGE (k:IkgNode {id: $case_id})
  ON CREATE SET k:Case
SET k += $case
MERGE (k)-[:HAS_CONFIGURATION]->(c)
WITH k
OPTIONAL MATCH (t:Task {id: $task_id})
FOREACH (_ IN CASE WHEN t IS NULL THEN [] ELSE [1] END | MERGE (t)-[:HAS_CASE]->(k))
RETURN k.id AS id
