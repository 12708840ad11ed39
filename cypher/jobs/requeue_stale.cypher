// Reconciler: a running job with a stale heartbeat goes back to queued (or fails once
// it used up its attempts). The lock and the repeated condition make this safe when
// the worker's last heartbeat lands at the same moment.
MATCH (j:Job {id: $id})
SET j._ikg_lock = true
REMOVE j._ikg_lock
WITH j
WHERE j.status = 'running' AND coalesce(j.heartbeat_ts, 0.0) < $stale_before
WITH j, coalesce(j.attempts, 0) >= $max_attempts AS exhausted
SET j.status = CASE WHEN exhausted THEN 'failed' ELSE 'queued' END,
    j.error = CASE WHEN exhausted THEN $error ELSE j.error END,
    j.finished_ts = CASE WHEN exhausted THEN $now ELSE j.finished_ts END,
    j.enqueued_ts = CASE WHEN exhausted THEN j.enqueued_ts ELSE $now END,
    j.claim = null
RETURN j.status AS status, properties(j) AS job
