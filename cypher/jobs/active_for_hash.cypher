// A queued or running job for an equivalent configuration: a second identical train
// request joins it instead of training the same thing twice.
MATCH (j:Job)
WHERE j.config_hash = $config_hash AND j.status IN ['queued', 'running'] AND j.kind = 'training'
RETURN j.id AS id
ORDER BY j.created_ts
LIMIT 1
