// The owning attempt records a final state (failed, cancelled, or succeeded without a policy).
MATCH (j:Job {id: $id})
WHERE j.claim = $claim AND j.status = 'running'
SET j.status = $status, j.finished_ts = $now, j += $props
RETURN properties(j) AS job
