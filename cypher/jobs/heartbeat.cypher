// The owning attempt records progress and learns whether a cancel was requested.
// No row back means the attempt lost its claim (the reconciler re-queued the job).
MATCH (j:Job {id: $id})
WHERE j.status = 'running' AND j.claim = $claim
SET j.heartbeat_ts = $now, j += $progress
RETURN coalesce(j.cancel_requested, false) AS cancel
