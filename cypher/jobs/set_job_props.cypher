// Extra bookkeeping on a job after it reached its final state (e.g. write-back timing).
MATCH (j:Job {id: $id})
SET j += $props
RETURN j.id AS id
