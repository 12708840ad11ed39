# The IKG ontology as data: the one source of truth for validation, the Cypher
# allow-lists, the Neo4j constraints/indexes and the ontology page of the docs.
#
# Labels and relationship types of the paper's Table 1 (section 3.1.1) come first;
# the rest are what the self-configuration loop needs (Algorithm 1 and section 3.3).
# Property types: string, integer, float, boolean, string_list, float_list.
# Every node has an `id` (string, unique across the whole graph) and the common
# properties below; every relationship may carry the common edge properties.
version: 1

common_node_properties:
  name: {type: string, required: true, description: "Human-readable name; indexed and full-text searchable."}
  description: {type: string, description: "Free text; full-text searchable."}
  aliases: {type: string_list, description: "Other names for entity resolution (section 3.1.1)."}
  source: {type: string, description: "Where the knowledge came from (document, sensor, operator, training run)."}
  # Provenance of knowledge extracted from text and tables (section 3.1.1, Figure 3).
  provenance_documents: {type: string_list, description: "Ids of the documents this node was extracted from."}
  provenance_spans: {type: string_list, description: "Mentions as `document#start-end` (character offsets, end exclusive)."}
  extractor: {type: string, description: "What produced the node, e.g. `spacy-rules/1` or `spec-sheet/1`."}
  confidence: {type: float, description: "Extraction or resolution confidence in [0, 1]."}
  pagerank: {type: float, description: "Cached node importance, PageRank of Eq. 5 (Fusion); written by `ikg decompose refresh`."}
  community: {type: integer, description: "Cached Louvain community (Eq. 6, Fusion); written by `ikg decompose refresh`."}
  embedding: {type: float_list, description: "Node embedding of the GCN + TransE model (Eq. 1-2); written by `ikg embed train` and the refresh after training."}
  embedding_version: {type: integer, description: "Version of the EmbeddingModel that wrote `embedding`."}
  embedding_degree: {type: integer, description: "Degree of the node when `embedding` was written; a different degree marks the embedding stale."}
  text_embedding: {type: float_list, description: "Text block of the node's name, aliases and description in the features of the EmbeddingModel of `embedding_version`: what a bare-text semantic search ranks on."}

common_edge_properties:
  weight: {type: float, description: "Structural cost used by STR_D (Dijkstra, Eq. 4); default 1.0."}
  confidence: {type: float, description: "Extraction or rule confidence in [0, 1]."}
  source: {type: string, description: "Where the relationship came from."}
  provenance_document: {type: string, description: "Id of the document the relationship was extracted from."}
  provenance_span: {type: string, description: "Character span `start-end` of the sentence that states it."}
  extractor: {type: string, description: "What produced the relationship, e.g. `spacy-rules/1`."}

labels:
  # --- Table 1 -------------------------------------------------------------
  Task:
    description: "A manufacturing task or sub-task (Table 1)."
    properties:
      kind: {type: string, description: "Verb class, e.g. reach, rotate, support, pick, place, unscrew."}
      level: {type: string, enum: [task, subtask], description: "Top-level task or sub-task."}
      n_agents: {type: integer, description: "How many agents (robots) the task involves."}
  ObjectEntity:
    description: "An operable object in a task (Table 1), e.g. a workpiece or a battery module."
    properties:
      kind: {type: string}
      mass_kg: {type: float}
  EnvironmentFactor:
    description: "An environment the task requires, e.g. temperature, location, layout (Table 1)."
    properties:
      kind: {type: string, description: "temperature, location, layout, lighting, ..."}
      value: {type: float}
      value_min: {type: float, description: "Lower end of an admissible range."}
      value_max: {type: float, description: "Upper end of an admissible range."}
      unit: {type: string}
      value_text: {type: string}
  ObjectTemplate:
    description: "Characteristics of a task's objects, such as size and shape (Table 1)."
    properties:
      shape: {type: string}
      size_mm: {type: float_list, description: "Bounding box [x, y, z] in millimetres."}
      mass_kg: {type: float}
  TaskFunction:
    description: "The usage of a task, such as assembly or disassembly (Table 1)."
    properties:
      kind: {type: string}
  TaskSpace:
    description: "The spatial restriction of a task (Table 1)."
    properties:
      bounds_min_m: {type: float_list, description: "Lower corner [x, y, z] in metres."}
      bounds_max_m: {type: float_list, description: "Upper corner [x, y, z] in metres."}
      radius_m: {type: float, description: "Observation or working radius in metres."}
      compact: {type: boolean, description: "Workspaces of neighbouring resources overlap."}
  # --- What the self-configuration loop needs --------------------------------
  Resource:
    description: "A manufacturing resource that can act as an agent, e.g. a UR5 robot."
    properties:
      kind: {type: string, description: "robot, cnc, printer, vision_system, ..."}
      model: {type: string}
      manufacturer: {type: string}
      dof: {type: integer, description: "Degrees of freedom (rotating joints)."}
      payload_kg: {type: float}
      repeatability_mm: {type: float}
      weight_kg: {type: float}
      reach_mm: {type: float}
      joint_range_deg: {type: float, description: "Motion range of each joint, +/- degrees."}
      max_speed_deg_s: {type: float, description: "Maximum joint speed, +/- degrees per second."}
  Component:
    description: "A part of a resource (base, shoulder, elbow, wrist, gripper) used by Divide_component."
    properties:
      kind: {type: string, description: "base, joint, link, end_effector, ..."}
      joint_index: {type: integer, description: "Index of the joint it carries, 0-based, if any."}
      mass_kg: {type: float}
      joint_range_deg: {type: float, description: "Motion range of the joint, +/- degrees."}
      max_speed_deg_s: {type: float, description: "Maximum speed of the joint, +/- degrees per second."}
  Configuration:
    description: "A MARL configuration: reward, observation and action spaces, agents and layout (Algorithm 1 output)."
    properties:
      n_agents: {type: integer, minimum: 1, maximum: 30}
      layout: {type: string, description: "Named layout, e.g. square_1m."}
      action_mode: {type: string, enum: [joint_velocity, task_space, cylindrical], description: "joint_velocity, task_space or cylindrical: the simulator's joint, task and cylindrical action modes, in that order (services.decomposition.marl_spec.GRAPH_ACTION_MODES)."}
      # The ranges are the marl_spec's (services.decomposition.marl_spec), which a stored
      # Configuration must build: tests/decomposition/test_marl_spec.py checks that they agree.
      observation_radius_m: {type: float, exclusive_minimum: 0, maximum: 5}
      tolerance_m: {type: float, exclusive_minimum: 0, maximum: 0.5}
      horizon: {type: integer, minimum: 1, maximum: 10000}
      reward_individual_weight: {type: float, minimum: 0, maximum: 50}
      reward_group_weight: {type: float, minimum: 0, maximum: 200}
      collision_penalty: {type: float, minimum: 0, maximum: 1000}
      objective: {type: string, enum: [success, time, cost, energy], description: "What the shaped reward favours (section 4 discussion)."}
      spec_json: {type: string, description: "The full environment configuration as JSON."}
      config_hash: {type: string, description: "sha256 of the canonical configuration; equal hashes are equivalent tasks."}
      fused_into: {type: string, description: "Eq. 13 fusion: id of the better-performing configuration this one was fused into."}
  Constraint:
    description: "A restriction between entities, e.g. a model conflict or a workspace overlap."
    properties:
      kind: {type: string, enum: [model_conflict, workspace_overlap, payload_limit, safety_distance, sequence, other]}
      min_distance_m: {type: float}
      max_distance_m: {type: float, description: "Largest admissible distance (\"within 0.85 m of the torch\")."}
      severity: {type: string, enum: [info, warning, blocking]}
  Case:
    description: "An empirical successful case: an earlier configuration that worked."
    properties:
      success_rate: {type: float}
      collision_rate: {type: float}
      target_distribution:
        type: string
        enum: [spread, contested, fixed]
        description: "The targets the success was measured on; Find_configuration counts it only for requests of the same."
      recorded_at: {type: string, description: "ISO 8601 date."}
  Policy:
    description: "A trained policy artifact with metrics and provenance (Step 4 packaging)."
    properties:
      algorithm: {type: string}
      artifact_uri: {type: string}
      sha256: {type: string}
      success_rate: {type: float}
      collision_rate: {type: float}
      n_agents: {type: integer}
      trained_steps: {type: integer}
      config_hash: {type: string}
      # Written by the worker at write-back (section 3.3, Step 4 packaging).
      wall_time_s: {type: float, description: "Training wall-clock time in seconds."}
      seed: {type: integer, description: "Training seed."}
      eval_episodes: {type: integer, description: "Deterministic evaluation episodes behind success_rate."}
      eval_seed: {type: integer, description: "First seed of the evaluation episodes (EvalConfig.seed)."}
      eval_target_distribution: {type: string, enum: [spread, contested], description: "Target distribution of the evaluation episodes."}
      eval_n_arms: {type: integer, description: "Arms in the evaluation episodes."}
      task_id: {type: string, description: "The Task the policy was trained for (reuse answers only that task)."}
      train_success_rate: {type: float, description: "Rolling training success at the end of training."}
      action_mode: {type: string, description: "joint, task or cylindrical action space of the policy."}
      versions_json: {type: string, description: "Library versions the policy was trained with, as JSON."}
      curve_json: {type: string, description: "Learning curve points (timesteps, success, collision) as JSON."}
      curve_sha256: {type: string, description: "sha256 of the learning-curve PNG in the artifact store."}
      episode_sha256: {type: string, description: "sha256 of the rendered evaluation episode (GIF) in the artifact store."}
      onnx_sha256: {type: string, description: "sha256 of the deterministic actor exported as ONNX, in the artifact store."}
      job_id: {type: string, description: "The training job that produced the policy."}
      created_at: {type: string, description: "ISO 8601 time of the write-back."}
      fused_into: {type: string, description: "Eq. 13 fusion: id of the better policy this one was fused into."}
  Job:
    description: "A queued or running training job."
    properties:
      status: {type: string, enum: [queued, running, succeeded, failed, cancelled]}
      progress: {type: float}
      created_at: {type: string}
      config_hash: {type: string}
      error: {type: string}
      # Lifecycle and progress, written by the API (create, cancel), the worker and the reconciler.
      kind: {type: string, enum: [training, noop], description: "training runs Algorithm 2; noop only exercises the queue."}
      spec_json: {type: string, description: "The validated training spec (environment and training overrides) as JSON."}
      marl_spec_json: {type: string, description: "The marl_spec of /v1/configure the job trains, as JSON."}
      budget_json: {type: string, description: "The training budget (timesteps, wall_clock_s) as JSON."}
      seed: {type: integer}
      configuration_id: {type: string, description: "The Configuration the job trains for, if any."}
      task_id: {type: string, description: "The Task the job trains for, if any."}
      resource_ids: {type: string_list, description: "Resources (agents) the trained policy is linked to with SOLVED_BY."}
      created_ts: {type: float, description: "Unix time of creation."}
      enqueued_ts: {type: float, description: "Unix time of the latest enqueue."}
      started_ts: {type: float, description: "Unix time the latest attempt started."}
      finished_ts: {type: float, description: "Unix time the job reached a final state."}
      heartbeat_ts: {type: float, description: "Unix time of the running worker's latest heartbeat."}
      attempts: {type: integer, description: "Deliveries that started the job."}
      worker: {type: string, description: "Host and pid of the worker running the job."}
      claim: {type: string, description: "Token of the attempt that owns the job; stale attempts cannot write."}
      cancel_requested: {type: boolean}
      timesteps: {type: integer}
      total_timesteps: {type: integer}
      resumed_from_timesteps: {type: integer, description: "Transitions of the checkpoint the latest attempt resumed from (0: it started from scratch)."}
      success_rate: {type: float}
      collision_rate: {type: float}
      eta_s: {type: float}
      curve_point_json: {type: string, description: "The latest learning-curve point as JSON."}
      policy_id: {type: string, description: "The Policy the job produced."}
      checkpoint_path: {type: string, description: "Run directory holding the (partial) checkpoint of the latest attempt."}
      queue_wait_s: {type: float}
      train_s: {type: float}
      eval_s: {type: float}
      writeback_s: {type: float}
      complement_json: {type: string, description: "Eq. 13 complement after write-back: nodes embedded, configurations compared and fused."}

  # --- Embeddings (Eq. 1-3) ----------------------------------------------------
  EmbeddingModel:
    description: "A trained GCN + TransE embedding of the IKG (Eq. 1-2), written by the embedding service; node embeddings carry its version."
    properties:
      version: {type: integer, description: "Increases by one per training run; nodes store it as embedding_version."}
      status: {type: string, enum: [writing, ready], description: "ready once every embedding is written and indexed."}
      trained_at: {type: string, description: "ISO 8601 time the training finished."}
      train_seconds: {type: float}
      params_json: {type: string, description: "All hyper-parameters (EmbeddingConfig) as JSON."}
      features_json: {type: string, description: "The fitted feature layout (labels, n-gram hashing, numeric statistics) as JSON."}
      metrics_json: {type: string, description: "Training loss and held-out link-prediction metrics as JSON."}
      mrr: {type: float, description: "Filtered MRR on held-out edges, if evaluated."}
      hits_at_10: {type: float}
      snapshot_hash: {type: string, description: "sha256 over the nodes and edges the model was trained on."}
      n_nodes: {type: integer}
      n_edges: {type: integer}
      dim: {type: integer}
      relation_types: {type: string_list, description: "Relationship types, in the order of relation_vectors_json."}
      relation_vectors_json: {type: string, description: "TransE relation vectors e_r (Eq. 2) as a JSON list of lists."}
      artifact_uri: {type: string, description: "Where the encoder weights are stored (needed to embed unseen nodes)."}
      sha256: {type: string, description: "sha256 of the weights artifact."}

relationships:
  # --- Table 1 -------------------------------------------------------------
  HAS_PROPERTY:
    description: "Between a component or object entity and its task (Table 1); Task_search_rule follows it."
    from: [Component, ObjectEntity]
    to: [Task]
  ATTRIBUTE:
    description: "A feature or attribute belonging to an object (Table 1)."
    from: [ObjectEntity, Component, Resource]
    to: [ObjectTemplate, EnvironmentFactor]
  REQUIREMENT:
    description: "A capability or restriction a task requires (Table 1); part of Find_configuration's pathway."
    from: [Task, ObjectEntity]
    to: [TaskSpace, Resource, Constraint, EnvironmentFactor, ObjectTemplate]
    properties:
      quantity: {type: integer, description: "How many of the required resource."}
  ENVIRONMENT:
    description: "The environment and object templates of a task (Table 1); part of Find_configuration's pathway."
    from: [Task, ObjectEntity]
    to: [EnvironmentFactor, ObjectTemplate, TaskSpace]
  HAS_FUNCTION:
    description: "The capability (function) of a task (Table 1)."
    from: [Task]
    to: [TaskFunction]
  # --- Structure -------------------------------------------------------------
  HAS_COMPONENT:
    description: "A resource or component is made of components (Divide_component)."
    from: [Resource, Component]
    to: [Component]
  HAS_SUBTASK:
    description: "A task decomposes into sub-tasks."
    from: [Task]
    to: [Task]
    properties:
      order: {type: integer}
  PRECEDES:
    description: "A sub-task must finish before another starts (e.g. unscrew before removing a cover)."
    from: [Task]
    to: [Task]
  CAN_USE:
    description: "A resource can mount or use a swappable component, such as a tool."
    from: [Resource]
    to: [Component]
  OPERATES_ON:
    description: "A task handles an object."
    from: [Task]
    to: [ObjectEntity]
  USES_RESOURCE:
    description: "A task, case or configuration uses a resource."
    from: [Task, Case, Configuration]
    to: [Resource]
    properties:
      quantity: {type: integer}
  HAS_CONFIGURATION:
    description: "A task or case has a configuration (Find_configuration)."
    from: [Task, Case]
    to: [Configuration]
  HAS_CASE:
    description: "A task has an empirical case."
    from: [Task]
    to: [Case]
  CONSTRAINED_BY:
    description: "A task, configuration or resource is subject to a constraint."
    from: [Task, Configuration, Resource, Component]
    to: [Constraint]
  CONFLICTS_WITH:
    description: "Two entities cannot be used together (Conflict, Eq. 4)."
    from: [Configuration, Task, Resource, Component, Constraint]
    to: [Configuration, Task, Resource, Component, Constraint]
  SOLVED_BY:
    description: "A task, case, configuration or the resources it used are solved by a configuration or policy."
    from: [Task, Case, Configuration, Resource]
    to: [Configuration, Policy]
  SIMILAR_TO:
    description: "Semantic similarity found by embedding or entity resolution (Eq. 3, Eq. 13)."
    from: [Task, Configuration, ObjectEntity, Component, Policy]
    to: [Task, Configuration, ObjectEntity, Component, Policy]
    properties:
      similarity: {type: float}
      fused: {type: boolean, description: "Eq. 13 complement fused the two ends (the target is the better performer)."}
  TRAINED_WITH:
    description: "A policy was trained with a configuration."
    from: [Policy]
    to: [Configuration]
  FOR_TASK:
    description: "A job trains for a task or configuration."
    from: [Job]
    to: [Task, Configuration]
  PRODUCED:
    description: "A job produced a policy."
    from: [Job]
    to: [Policy]

# Service-managed knowledge: the service's own catalog, kept apart from the knowledge
# clients bring (as a database keeps its system catalog apart from user tables). No
# ingest path (POST /v1/ingest, /v1/ingest/csv with spec sheets, /v1/ingest/text, its dry
# run, `ikg seed`) may create or set any of it: each is refused with a 422 naming it, and
# nothing is written. The service writes these through its own repositories
# (services/jobs, services/policies, services/embedding, the analytics refresh of
# services/decomposition); every read returns them.
owned:
  # Whole labels: every property of their nodes, and every edge that touches one.
  labels: [Job, Policy, EmbeddingModel]
  # Properties the service writes on nodes of any label.
  node_properties: [pagerank, community, embedding, embedding_version, embedding_degree, text_embedding]
  # Properties the service writes on nodes of one label.
  label_properties:
    # Step 4 packaging and Eq. 13 fusion: the hash and spec that reuse compares, and the fusion mark.
    Configuration: [config_hash, spec_json, fused_into]
  # Relationship types only the service creates (training provenance, job links).
  relationships: [PRODUCED, TRAINED_WITH, FOR_TASK]
  # Properties the service writes on relationships of one type.
  relationship_properties:
    SIMILAR_TO: [fused]  # Eq. 13 complement
