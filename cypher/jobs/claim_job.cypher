// One attempt claims the job: a queued job, a running one whose heartbeat is stale
// (its worker died), or one whose claim this worker knows to be dead. Duplicate
// deliveries of a claimed or finished job get no row and do nothing.
// The _ikg_lock write serialises concurrent claims on the node.
MATCH (j:Job {id: $id})
SET j._ikg_lock = true
REMOVE j._ikg_lock
WITH j
WHERE (j.status = 'queued' AND NOT coalesce(j.cancel_requested, false))
   OR (j.status = 'running' AND (coalesce(j.heartbeat_ts, 0.0) < $stale_before OR j.claim = $takeover_claim))
SET j.status = 'running',
    j.claim = $claim,
    j.worker = $worker,
    j.started_ts = $now,
    j.heartbeat_ts = $now,
    j.attempts = coalesce(j.attempts, 0) + 1,
    j.queue_wait_s = coalesce(j.queue_wait_s, $now - j.created_ts),
    j.checkpoint_path = $checkpoint_path
RETURN properties(j) AS job
