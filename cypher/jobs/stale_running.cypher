// Running jobs whose worker stopped sending heartbeats.
MATCH (j:Job)
WHERE j.status = 'running' AND coalesce(j.heartbeat_ts, 0.0) < $stale_before
RETURN j.id AS id, coalesce(j.attempts, 0) AS attempts
