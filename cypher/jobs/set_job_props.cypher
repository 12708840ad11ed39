// Bookkeeping on a job after it reached its final state (e.g. the Eq. 13 complement report).
MATCH (j:Job {id: $id})
SET j += $props
RETURN j.id AS id
