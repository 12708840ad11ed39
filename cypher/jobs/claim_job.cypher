// One delivery takes the job: a queued job, a running one whose heartbeat is stale
// (its worker died), or one whose claim this worker knows to be dead. Before any work,
// a taken job ends instead of running when
//   - a cancel was requested (it ends `cancelled`, even if its worker was lost),
//   - it was started $max_attempts times already (a poison job ends `failed`),
//   - $refusal is set (it exceeds the limits, or its record is invalid: `failed`).
// Duplicate deliveries of a claimed or finished job get no row and do nothing.
// The _ikg_lock write serialises concurrent claims on the node.
MATCH (j:Job {id: $id})
SET j._ikg_lock = true
REMOVE j._ikg_lock
WITH j
WHERE j.status = 'queued'
   OR (j.status = 'running' AND (coalesce(j.heartbeat_ts, 0.0) < $stale_before OR j.claim = $takeover_claim))
WITH j,
     coalesce(j.cancel_requested, false) AS cancel,
     coalesce(j.attempts, 0) >= $max_attempts AS exhausted,
     $refusal <> '' AS refused
WITH j, cancel, exhausted, refused,
     CASE WHEN cancel THEN 'cancelled' WHEN refused OR exhausted THEN 'failed' ELSE 'running' END AS next
SET j.status = next,
    j.claim = CASE WHEN next = 'running' THEN $claim ELSE null END,
    j.finished_ts = CASE WHEN next = 'running' THEN j.finished_ts ELSE $now END,
    j.error = CASE
      WHEN next <> 'failed' THEN j.error
      WHEN refused THEN $refusal
      ELSE $exhausted_error
    END,
    j.worker = CASE WHEN next = 'running' THEN $worker ELSE j.worker END,
    j.started_ts = CASE WHEN next = 'running' THEN $now ELSE j.started_ts END,
    j.heartbeat_ts = CASE WHEN next = 'running' THEN $now ELSE j.heartbeat_ts END,
    j.attempts = CASE WHEN next = 'running' THEN coalesce(j.attempts, 0) + 1 ELSE coalesce(j.attempts, 0) END,
    j.queue_wait_s = CASE WHEN next = 'running' THEN coalesce(j.queue_wait_s, $now - j.created_ts) ELSE j.queue_wait_s END,
    j.checkpoint_path = CASE WHEN next = 'running' THEN $checkpoint_path ELSE j.checkpoint_path END
RETURN next AS outcome, properties(j) AS job
