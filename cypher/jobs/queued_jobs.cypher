// Queued jobs enqueued before $before (the reconciler checks Redis still holds them).
MATCH (j:Job)
WHERE j.status = 'queued' AND coalesce(j.enqueued_ts, 0.0) < $before
RETURN j.id AS id, j.kind AS kind
ORDER BY j.created_ts
