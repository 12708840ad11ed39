// Reconciler: a queued job that may not run (it exceeds the limits, or its record is
// invalid) ends `failed` with the reason instead of being enqueued again.
MATCH (j:Job {id: $id})
WHERE j.status = 'queued'
SET j.status = 'failed', j.error = $error, j.finished_ts = $now
RETURN j.id AS id
