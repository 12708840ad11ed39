// Newest first; keyset pagination on (created_ts, id).
MATCH (j:Job)
WHERE ($status IS NULL OR j.status = $status)
  AND ($after_ts IS NULL OR j.created_ts < $after_ts OR (j.created_ts = $after_ts AND j.id < $after_id))
RETURN properties(j) AS job
ORDER BY j.created_ts DESC, j.id DESC
LIMIT $limit
