MATCH (j:Job {id: $id})
WHERE j.status = 'queued'
SET j.enqueued_ts = $now
RETURN j.id AS id
