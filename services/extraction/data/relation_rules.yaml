# Relation rules of the surface patterns (services/extraction/relations.py), in priority
# order: the first rule that links a pair of mentions in a sentence wins.
#
# For each rule, a mention of a `right` label takes the nearest earlier mention of the
# `left` labels (in that priority: the nearest of the first label wins) and the rule fires
# when the words in between, at most `max_gap` of them, carry one of its `triggers`
# (phrases, matched on lower-cased tokens; the first one that occurs is recorded). A rule
# without triggers is an adjacency rule: it fires when no other mention and none of its
# `forbid` phrases stand in between. No rule crosses a clause break (; : . ! ? ( )) other
# than those in `breaks_ok`. With `reverse` the edge goes from the later mention to the
# earlier one. `confidence` (default 0.8) is the extracted edge's confidence. Every edge
# is still checked against the ontology's endpoint labels (schema/ontology.yaml).

# Words that end a verb's object ("tighten the screw with the nutrunner").
object_stops: &object_stops [",", with, using, by, before, after, then, requires, require, and, while, in, at]
# Words that join clauses: an adjacency rule does not reach across them.
clause_joiners: &clause_joiners [",", and, which, that]

rules:
  - type: PRECEDES
    left: [Task]
    right: [Task]
    triggers: [before, then, prior to, followed by, afterwards, next]
    max_gap: 14
  - type: PRECEDES
    left: [Task]
    right: [Task]
    triggers: [after, once]
    max_gap: 14
    reverse: true
  - type: REQUIREMENT
    left: [Task, ObjectEntity]
    right: [Constraint, EnvironmentFactor, ObjectTemplate, Resource, TaskSpace]
    triggers: [require, requires, required, need, needs, needed, demand, demands, calls for, only]
    max_gap: 10
  - type: REQUIREMENT
    left: [Resource, EnvironmentFactor, TaskSpace, Constraint, ObjectTemplate]
    right: [Task]
    triggers: [required for, needed for, required to, needed to, necessary for, required during]
    max_gap: 8
    reverse: true
  - type: CONSTRAINED_BY
    left: [Task, Resource, Component]
    right: [Constraint]
    triggers: [must, keep, keeps, respect, observe, limited, subject, within, exceed, maintain, below]
    max_gap: 10
  - type: CONFLICTS_WITH
    left: [Resource, Component, Task]
    right: [Component, Resource, Task]
    triggers: [conflicts with, conflict with, cannot be used with, interferes with, collides with, incompatible]
    max_gap: 8
  - type: CAN_USE
    left: [Resource]
    right: [Component]
    triggers: [can use, uses, use, mount, mounts, switches to, swaps, changes to, can be fitted, picks up]
    max_gap: 8
  - type: HAS_COMPONENT
    left: [Resource, Component]
    right: [Component]
    triggers: [has, have, with, equipped, features, consists, comprises, includes, "'s", fitted, contains]
    max_gap: 14
  - type: HAS_COMPONENT
    left: [Component]
    right: [Component, Resource]
    triggers: [of the, of, on the, of each]
    max_gap: 3
    reverse: true
  - type: HAS_COMPONENT
    left: [Resource]
    right: [Component]
    max_gap: 0
    confidence: 0.7
  - type: ATTRIBUTE
    left: [ObjectEntity, Component, Resource]
    right: [EnvironmentFactor, ObjectTemplate]
    triggers: [has a, have a, with a, sensitive, depends on, needs, requires, affected by, rated]
    max_gap: 8
  - type: OPERATES_ON
    left: [ObjectEntity]
    right: [Task]
    triggers: [is, are, was, were, be, been, gets, get]
    max_gap: 4
    reverse: true
  - type: HAS_PROPERTY
    left: [Task]
    right: [Component]
    triggers: [with, using, by, via]
    max_gap: 6
    reverse: true
  - type: USES_RESOURCE
    left: [Task]
    right: [Resource]
    triggers: [with, using, by]
    max_gap: 6
  - type: HAS_PROPERTY
    left: [Component]
    right: [Task]
    max_gap: 4
    forbid: *clause_joiners
    confidence: 0.7
  - type: USES_RESOURCE
    left: [Resource]
    right: [Task]
    max_gap: 4
    reverse: true
    forbid: *clause_joiners
    confidence: 0.7
  - type: OPERATES_ON
    left: [Task]
    right: [ObjectEntity]
    max_gap: 5
    forbid: *object_stops
    confidence: 0.7
  # A task done to a part ("lubricate the gearbox"): OPERATES_ON cannot end at a Component.
  - type: HAS_PROPERTY
    left: [Task]
    right: [Component]
    max_gap: 4
    reverse: true
    forbid: *object_stops
    confidence: 0.7
  - type: ENVIRONMENT
    left: [Task, ObjectEntity]
    right: [EnvironmentFactor, ObjectTemplate, TaskSpace]
    triggers: [in, inside, within, under, at, takes place, performed, carried out, done]
    max_gap: 10
  - type: HAS_FUNCTION
    left: [Task]
    right: [TaskFunction]
    triggers: [for, during, part of, in, of, step]
    max_gap: 12
  - type: HAS_FUNCTION
    left: [TaskFunction]
    right: [Task]
    triggers: [during, in, ",", ":", starts, step, begins]
    max_gap: 14
    reverse: true
    breaks_ok: [":"]
