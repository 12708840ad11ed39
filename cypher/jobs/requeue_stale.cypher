// Reconciler: a running job with a stale heartbeat lost its worker. It ends `cancelled`
// if a cancel was requested, `failed` once it used up its attempts or when $refusal is
// set (it exceeds the limits), and goes back to `queued` otherwise. The lock and the
// repeated condition make this safe when the worker's last heartbeat lands at the same moment.
MATCH (j:Job {id: $id})
SET j._ikg_lock = true
REMOVE j._ikg_lock
WITH j
WHERE j.status = 'running' AND coalesce(j.heartbeat_ts, 0.0) < $stale_before
WITH j,
     CASE
       WHEN coalesce(j.cancel_requested, false) THEN 'cancelled'
       WHEN $refusal <> '' OR coalesce(j.attempts, 0) >= $max_attempts THEN 'failed'
       ELSE 'queued'
     END AS next
SET j.status = next,
    j.error = CASE
      WHEN next <> 'failed' THEN j.error
      WHEN $refusal <> '' THEN $refusal
      ELSE $error
    END,
    j.finished_ts = CASE WHEN next = 'queued' THEN j.finished_ts ELSE $now END,
    j.enqueued_ts = CASE WHEN next = 'queued' THEN $now ELSE j.enqueued_ts END,
    j.claim = null
RETURN j.status AS status, properties(j) AS job
