// A hub task with $leaves sub-tasks (task:0 .. task:<leaves - 1>), for the hub neighbourhood
// benchmark (bench/bench_worst_case_latency.py). Not reachable from a request.
CREATE (hub:IkgNode:Task {id: 'task:hub', name: 'hub'})
WITH hub
UNWIND range(0, $leaves - 1) AS i
CREATE (hub)-[:HAS_SUBTASK]->(:IkgNode:Task {id: 'task:' + i, name: 't' + i})
