// $count Resource nodes (resource:q1 .. resource:q<count>) in one transaction: the large
// graph of the worst-case quality check (tests/security/worst_case.py). Not reachable from
// a request.
UNWIND range(1, $count) AS i
CREATE (:IkgNode:Resource {id: 'resource:q' + i, name: 'arm ' + i})
