// A queued job is cancelled at once; a running one gets cancel_requested, which its
// worker reads with the next heartbeat and stops training cleanly (checkpoint kept).
// The _ikg_lock write takes the node's lock first, so the status read below is current.
MATCH (j:Job {id: $id})
SET j._ikg_lock = true
REMOVE j._ikg_lock
WITH j, j.status AS before
SET j.cancel_requested = CASE WHEN before IN ['queued', 'running'] THEN true ELSE j.cancel_requested END,
    j.status = CASE WHEN before = 'queued' THEN 'cancelled' ELSE before END,
    j.finished_ts = CASE WHEN before = 'queued' THEN $now ELSE j.finished_ts END
RETURN before, properties(j) AS job
