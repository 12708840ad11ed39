// Eq. 13 fusion: the worse-performing configuration and its policy are fused into the
// better one: marked fused_into, linked SIMILAR_TO {similarity, fused: true}. Reuse then
// only ever answers with the better performer.
MATCH (worse:Configuration {id: $worse_configuration}), (better:Configuration {id: $better_configuration})
MATCH (wp:Policy {id: $worse_policy})
SET worse.fused_into = better.id, wp.fused_into = $better_policy
MERGE (worse)-[s:SIMILAR_TO]->(better)
SET s.similarity = $similarity, s.fused = true, s.source = 'Eq. 13 complement'
RETURN worse.id AS worse, better.id AS better
