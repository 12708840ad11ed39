# Seed batch: the paper's illustrative example (section 4, Steps 1-2).
#
# "4 UR5 robots reach their target poses without collision in a compact workspace":
# the UR5 resource with its technical specifications, the components Divide_component
# finds (base, shoulder, elbow, wrist 1-3, gripper), the sub-tasks each component
# carries (HAS_PROPERTY, what Task_search_rule follows), task functions, environment
# factors, object templates, task spaces, constraints (model conflict, workspace
# overlap) and empirical successful cases with their configurations (what
# Find_configuration, Conflict and Fusion work on). Ingest with POST /v1/ingest.
#
# Numbers the paper gives: 6 DOF, 5 kg payload, +/-0.1 mm repeatability, 18.4 kg,
# 850 mm reach, +/-360 deg, +/-180 deg/s, 85 cm observation radius, 4 agents.
# Link masses are Universal Robots' published UR5 dynamics parameters. Case metrics,
# dates and reward weights are illustrative seed values, not results from the paper.
nodes:
  # --- Resource and its components (Divide_component) -------------------------------
  - id: "resource:ur5"
    label: Resource
    properties:
      name: "UR5"
      aliases: ["UR5 CB3", "Universal Robots UR5", "UR-5"]
      description: >-
        Universal Robots UR5 (CB3) collaborative robot arm with six rotating joints,
        5 kg payload, 850 mm reach and +/-0.1 mm repeatability. The agent of the
        multi-robot reaching task.
      kind: robot
      model: "UR5 CB3"
      manufacturer: "Universal Robots"
      dof: 6
      payload_kg: 5.0
      repeatability_mm: 0.1
      weight_kg: 18.4
      reach_mm: 850.0
      joint_range_deg: 360.0
      max_speed_deg_s: 180.0
      source: "paper section 4, Step 2 action space; UR5 CB3 technical specifications"
  - id: "component:ur5:base"
    label: Component
    properties:
      name: "UR5 base joint"
      aliases: ["base", "joint 1", "shoulder pan joint"]
      description: >-
        Base joint of the UR5: swivels the whole arm about the vertical axis (shoulder
        pan). mass_kg is the 3.7 kg link it drives, from Universal Robots' published UR5
        dynamics parameters.
      kind: joint
      joint_index: 0
      mass_kg: 3.7
      source: "Universal Robots, UR5 parameters for kinematics and dynamics"
  - id: "component:ur5:shoulder"
    label: Component
    properties:
      name: "UR5 shoulder joint"
      aliases: ["shoulder", "joint 2", "shoulder lift joint"]
      description: >-
        Shoulder joint of the UR5: lifts the upper arm and extends the reach. mass_kg is
        the 8.393 kg upper arm link it drives (Universal Robots' published UR5 dynamics
        parameters).
      kind: joint
      joint_index: 1
      mass_kg: 8.393
      source: "Universal Robots, UR5 parameters for kinematics and dynamics"
  - id: "component:ur5:elbow"
    label: Component
    properties:
      name: "UR5 elbow joint"
      aliases: ["elbow", "joint 3"]
      description: >-
        Elbow joint of the UR5: supports and bends the forearm. mass_kg is the 2.33 kg
        forearm link it drives (Universal Robots' published UR5 dynamics parameters).
      kind: joint
      joint_index: 2
      mass_kg: 2.33
      source: "Universal Robots, UR5 parameters for kinematics and dynamics"
  - id: "component:ur5:wrist_1"
    label: Component
    properties:
      name: "UR5 wrist 1 joint"
      aliases: ["wrist 1", "joint 4"]
      description: >-
        First wrist joint of the UR5: rotates the wrist to pitch the tool. mass_kg is the
        1.219 kg wrist 1 link (Universal Robots' published UR5 dynamics parameters).
      kind: joint
      joint_index: 3
      mass_kg: 1.219
      source: "Universal Robots, UR5 parameters for kinematics and dynamics"
  - id: "component:ur5:wrist_2"
    label: Component
    properties:
      name: "UR5 wrist 2 joint"
      aliases: ["wrist 2", "joint 5"]
      description: >-
        Second wrist joint of the UR5: rotates the wrist to yaw the tool. mass_kg is the
        1.219 kg wrist 2 link (Universal Robots' published UR5 dynamics parameters).
      kind: joint
      joint_index: 4
      mass_kg: 1.219
      source: "Universal Robots, UR5 parameters for kinematics and dynamics"
  - id: "component:ur5:wrist_3"
    label: Component
    properties:
      name: "UR5 wrist 3 joint"
      aliases: ["wrist 3", "joint 6", "tool flange joint"]
      description: >-
        Third wrist joint of the UR5: rolls the tool flange, so it turns the gripper or a
        screwdriver. mass_kg is the 0.1879 kg wrist 3 link (Universal Robots' published
        UR5 dynamics parameters).
      kind: joint
      joint_index: 5
      mass_kg: 0.1879
      source: "Universal Robots, UR5 parameters for kinematics and dynamics"
  - id: "component:ur5:gripper"
    label: Component
    properties:
      name: "UR5 gripper"
      aliases: ["gripper", "end effector", "two-finger gripper"]
      description: >-
        Two-finger parallel gripper mounted on the UR5 tool flange; it picks, holds and
        places objects. It counts against the 5 kg payload.
      kind: end_effector
  # --- Tasks ------------------------------------------------------------------------
  - id: "task:multi_robot_reaching"
    label: Task
    properties:
      name: "Multi-robot reaching"
      aliases: ["multi-UR5 reaching", "collision-free reaching"]
      description: >-
        4 UR5 robots reach their target poses without collision in a compact workspace.
        Each robot must reach its own target pose while the workspaces of neighbouring
        robots overlap.
      kind: reach
      level: task
      n_agents: 4
      source: "paper section 4"
  - id: "task:reach"
    label: Task
    properties:
      name: "Reach"
      aliases: ["reaching", "reach target pose"]
      description: "Move the tool centre point of one robot to its target pose within tolerance."
      kind: reach
      level: subtask
  - id: "task:rotate"
    label: Task
    properties:
      name: "Rotate"
      aliases: ["rotation", "orient tool"]
      description: "Rotate the wrist so the tool reaches the required orientation of the target pose."
      kind: rotate
      level: subtask
  - id: "task:support"
    label: Task
    properties:
      name: "Support"
      aliases: ["supporting", "carry the forearm"]
      description: "Support and bend the forearm so the wrist arrives near the target."
      kind: support
      level: subtask
  - id: "task:lift"
    label: Task
    properties:
      name: "Lift"
      aliases: ["lifting", "raise the arm"]
      description: "Lift the upper arm against gravity to raise or extend the tool."
      kind: lift
      level: subtask
  - id: "task:pan"
    label: Task
    properties:
      name: "Pan"
      aliases: ["swivel", "turn the arm", "base rotation"]
      description: "Swivel the whole arm about the vertical base axis to face the target."
      kind: rotate
      level: subtask
  - id: "task:pick"
    label: Task
    properties:
      name: "Pick"
      aliases: ["picking", "grasp"]
      description: "Close the gripper on an object and take it up."
      kind: pick
      level: subtask
  - id: "task:place"
    label: Task
    properties:
      name: "Place"
      aliases: ["placing", "put down"]
      description: "Put a held object down at a target position and release it."
      kind: place
      level: subtask
  - id: "task:hold"
    label: Task
    properties:
      name: "Hold"
      aliases: ["holding", "fixture"]
      description: "Keep an object grasped and still, for example while another robot works on it."
      kind: hold
      level: subtask
  - id: "task:move"
    label: Task
    properties:
      name: "Move"
      aliases: ["transport", "carry"]
      description: "Carry a grasped object along a path from one position to another."
      kind: move
      level: subtask
  - id: "task:avoid_collision"
    label: Task
    properties:
      name: "Avoid collision"
      aliases: ["collision avoidance", "keep clear", "without collision"]
      description: >-
        Keep every link of a robot clear of the neighbouring robots and obstacles while it
        moves; a collision ends the episode with a penalty.
      kind: avoid_collision
      level: subtask
  # --- Task functions ---------------------------------------------------------------
  - id: "function:reaching"
    label: TaskFunction
    properties:
      name: "Reaching"
      description: "Bring a tool to a target pose; the underlying motion of most manipulation tasks."
      kind: reaching
  - id: "function:positioning"
    label: TaskFunction
    properties:
      name: "Positioning"
      aliases: ["pose control"]
      description: "Position and orient a tool or object precisely in the workspace."
      kind: positioning
  - id: "function:assembly"
    label: TaskFunction
    properties:
      name: "Assembly"
      description: "Join parts into a product; built from reaching, picking, placing and holding."
      kind: assembly
  - id: "function:disassembly"
    label: TaskFunction
    properties:
      name: "Disassembly"
      aliases: ["dismantling"]
      description: >-
        Take a product apart into its parts, for example an ageing electric vehicle
        battery pack for recycling.
      kind: disassembly
  - id: "function:painting"
    label: TaskFunction
    properties:
      name: "Painting"
      aliases: ["spray painting"]
      description: "Spray paint along a surface; the reaching motion generalises to painting paths."
      kind: painting
  - id: "function:welding"
    label: TaskFunction
    properties:
      name: "Welding"
      description: "Guide a welding torch along a seam while other robots hold the parts."
      kind: welding
  # --- Environment factors ----------------------------------------------------------
  - id: "env:compact_workspace_layout"
    label: EnvironmentFactor
    properties:
      name: "Compact workspace layout"
      aliases: ["square layout", "square_1m"]
      description: >-
        Four robot bases at the corners of a 1 m square, so neighbouring working envelopes
        (850 mm reach) overlap in the middle.
      kind: layout
      value: 1.0
      unit: m
      value_text: square_1m
  - id: "env:ambient_temperature"
    label: EnvironmentFactor
    properties:
      name: "Ambient temperature"
      description: >-
        Room temperature of the robot cell; the UR5 is specified for 0 to 50 degrees
        Celsius ambient.
      kind: temperature
      value: 22.0
      unit: degC
  - id: "env:lighting"
    label: EnvironmentFactor
    properties:
      name: "Cell lighting"
      description: "Even industrial lighting of the cell, enough for cameras that locate the targets."
      kind: lighting
      value: 500.0
      unit: lux
  - id: "env:humidity"
    label: EnvironmentFactor
    properties:
      name: "Relative humidity"
      description: "Relative humidity of the cell, non-condensing as the UR5 requires."
      kind: humidity
      value: 50.0
      unit: "%RH"
  - id: "env:table_mounting"
    label: EnvironmentFactor
    properties:
      name: "Table mounting"
      description: "Robots stand upright on a shared flat table at the same height."
      kind: location
      value_text: "upright on a shared table"
  - id: "env:simulation"
    label: EnvironmentFactor
    properties:
      name: "Physics simulation"
      aliases: ["simulator"]
      description: >-
        The reaching task runs in a physics simulation: PyBullet in the paper, a MuJoCo
        multi-UR5 scene in this service.
      kind: simulation
      value_text: mujoco
  # --- Object templates -------------------------------------------------------------
  - id: "template:target_pose_marker"
    label: ObjectTemplate
    properties:
      name: "Target pose marker"
      description: "Small sphere that marks the target position of each robot's tool."
      shape: sphere
      size_mm: [40.0, 40.0, 40.0]
  - id: "template:workpiece_box"
    label: ObjectTemplate
    properties:
      name: "Workpiece size and shape"
      aliases: ["small box workpiece"]
      description: "Small rectangular workpiece, 100 x 80 x 50 mm and 0.5 kg, well within the payload."
      shape: box
      size_mm: [100.0, 80.0, 50.0]
      mass_kg: 0.5
  - id: "template:ur5_footprint"
    label: ObjectTemplate
    properties:
      name: "UR5 footprint"
      description: >-
        Round mounting footprint of the UR5 base, 149 mm across; height up to the
        shoulder axis is about 89 mm (DH d1 = 89.159 mm).
      shape: cylinder
      size_mm: [149.0, 149.0, 89.159]
  # --- Task spaces ------------------------------------------------------------------
  - id: "space:compact_square_1m"
    label: TaskSpace
    properties:
      name: "Compact 1 m square workspace"
      aliases: ["compact workspace"]
      description: >-
        Shared workspace of the four robots: a 1 m square on the table, up to 1 m high,
        centred between the bases. The robots' workspaces overlap.
      bounds_min_m: [-0.5, -0.5, 0.0]
      bounds_max_m: [0.5, 0.5, 1.0]
      compact: true
  - id: "space:observation_radius_85cm"
    label: TaskSpace
    properties:
      name: "85 cm observation radius"
      aliases: ["observation radius"]
      description: >-
        Each UR robot observes the positions of the others within an 85 cm radius of its
        base, which matches its 850 mm reach.
      radius_m: 0.85
      compact: true
  - id: "space:ur5_working_envelope"
    label: TaskSpace
    properties:
      name: "UR5 working envelope"
      aliases: ["working radius"]
      description: "Sphere of 850 mm radius around the base joint that the UR5 tool can reach."
      radius_m: 0.85
      compact: false
  - id: "space:target_region"
    label: TaskSpace
    properties:
      name: "Target sampling region"
      description: >-
        Box in front of each robot where its target poses are sampled, inside its reach and
        above the table.
      bounds_min_m: [0.2, -0.3, 0.1]
      bounds_max_m: [0.6, 0.3, 0.6]
      compact: false
  # --- Object entities --------------------------------------------------------------
  - id: "object:target_pose"
    label: ObjectEntity
    properties:
      name: "Target pose"
      aliases: ["goal", "target"]
      description: "The pose one robot's tool must reach; given per robot, for example by a vision system."
      kind: target
  - id: "object:workpiece"
    label: ObjectEntity
    properties:
      name: "Workpiece"
      aliases: ["part"]
      description: "A small part the robots pick, move, hold and place."
      kind: workpiece
      mass_kg: 0.5
  - id: "object:new_part"
    label: ObjectEntity
    properties:
      name: "New part"
      aliases: ["unknown object"]
      description: >-
        An object the robots have not handled before; no rule links it to a task, so
        Find_maxprob_task has to find the most similar task from historical records.
      kind: workpiece
  # --- Constraints ------------------------------------------------------------------
  - id: "constraint:model_conflict"
    label: Constraint
    properties:
      name: "Robot model conflict"
      description: >-
        A configuration found for one robot model (kinematics, joint limits, payload) is
        not valid for another model; the UR5 cases cannot be reused for a different arm
        without retraining.
      kind: model_conflict
      severity: blocking
  - id: "constraint:workspace_overlap"
    label: Constraint
    properties:
      name: "Workspace overlap"
      aliases: ["shared workspace"]
      description: >-
        Neighbouring robots' working envelopes overlap in the compact layout; links of
        different robots must stay at least 5 cm apart.
      kind: workspace_overlap
      min_distance_m: 0.05
      severity: blocking
  - id: "constraint:payload_limit"
    label: Constraint
    properties:
      name: "UR5 payload limit"
      description: "Gripper plus object must not exceed the UR5's 5 kg payload."
      kind: payload_limit
      severity: blocking
  - id: "constraint:shared_place_coordinates"
    label: Constraint
    properties:
      name: "Same place, same time"
      description: >-
        Two configurations use the same coordinates at the same time, for example the
        gripper placing objects at similar coordinates, or two grippers picking and
        placing in the same place at the same time.
      kind: other
      min_distance_m: 0.1
      severity: warning
  - id: "constraint:table_clearance"
    label: Constraint
    properties:
      name: "Table clearance"
      description: "The tool and links must stay above the table surface."
      kind: safety_distance
      min_distance_m: 0.02
      severity: warning
  # --- Empirical cases and their configurations --------------------------------------
  - id: "case:two_ur5_reaching_1m"
    label: Case
    properties:
      name: "2 UR5 reaching, 1 m apart"
      description: >-
        Earlier successful configuration: two UR5 robots 1 m apart reached their target
        poses with few collisions.
      success_rate: 0.97
      collision_rate: 0.01
      recorded_at: "2022-03-14"
  - id: "config:two_ur5_line_1m"
    label: Configuration
    properties:
      name: "2 UR5 reaching, line layout 1 m"
      description: >-
        Two UR5 robots on a line 1 m apart, joint velocity actions, 85 cm observation
        radius, 2 cm tolerance, group and individual reward with a collision penalty.
      n_agents: 2
      layout: line_1m
      action_mode: joint_velocity
      observation_radius_m: 0.85
      tolerance_m: 0.02
      horizon: 200
      reward_individual_weight: 1.0
      reward_group_weight: 1.0
      collision_penalty: 10.0
  - id: "case:single_ur5_reaching"
    label: Case
    properties:
      name: "1 UR5 reaching"
      description: "Earlier successful configuration: a single UR5 reached random target poses."
      success_rate: 0.99
      collision_rate: 0.0
      recorded_at: "2021-11-02"
  - id: "config:single_ur5_reaching"
    label: Configuration
    properties:
      name: "1 UR5 reaching"
      description: "A single UR5, joint velocity actions, 2 cm tolerance, individual reward only."
      n_agents: 1
      layout: single
      action_mode: joint_velocity
      observation_radius_m: 0.85
      tolerance_m: 0.02
      horizon: 200
      reward_individual_weight: 1.0
      reward_group_weight: 0.0
      collision_penalty: 10.0
  - id: "case:four_ur5_reaching_2m"
    label: Case
    properties:
      name: "4 UR5 reaching, 2 m square"
      description: >-
        Earlier successful configuration: four UR5 robots at the corners of a spacious 2 m
        square, where the workspaces barely overlap.
      success_rate: 0.94
      collision_rate: 0.02
      recorded_at: "2022-06-20"
  - id: "config:four_ur5_square_2m"
    label: Configuration
    properties:
      name: "4 UR5 reaching, square layout 2 m"
      description: >-
        Four UR5 robots at the corners of a 2 m square, joint velocity actions, 85 cm
        observation radius, group reward when all robots reach their goals.
      n_agents: 4
      layout: square_2m
      action_mode: joint_velocity
      observation_radius_m: 0.85
      tolerance_m: 0.02
      horizon: 250
      reward_individual_weight: 1.0
      reward_group_weight: 2.0
      collision_penalty: 10.0
  - id: "case:ur5_pick_from_tray"
    label: Case
    properties:
      name: "UR5 pick from tray"
      description: "Earlier successful configuration: a UR5 gripper picked workpieces from a tray."
      success_rate: 0.92
      collision_rate: 0.01
      recorded_at: "2022-09-05"
  - id: "config:ur5_pick_tray"
    label: Configuration
    properties:
      name: "UR5 pick from tray at (0.4, 0.0)"
      description: "One UR5 picks workpieces from a tray at x 0.4 m, y 0.0 m, task space actions."
      n_agents: 1
      layout: tray_0.4m
      action_mode: task_space
      observation_radius_m: 0.85
      tolerance_m: 0.01
      horizon: 300
      reward_individual_weight: 1.0
      reward_group_weight: 0.0
      collision_penalty: 10.0
  - id: "case:ur5_place_on_tray"
    label: Case
    properties:
      name: "UR5 place on tray"
      description: "Earlier successful configuration: a UR5 gripper placed workpieces on a tray."
      success_rate: 0.9
      collision_rate: 0.01
      recorded_at: "2022-09-12"
  - id: "config:ur5_place_tray"
    label: Configuration
    properties:
      name: "UR5 place on tray at (0.4, 0.0)"
      description: >-
        One UR5 places workpieces on a tray at x 0.4 m, y 0.0 m, the same coordinates as
        the pick configuration, so the two conflict when used at the same time.
      n_agents: 1
      layout: tray_0.4m
      action_mode: task_space
      observation_radius_m: 0.85
      tolerance_m: 0.01
      horizon: 300
      reward_individual_weight: 1.0
      reward_group_weight: 0.0
      collision_penalty: 10.0

edges:
  # Divide_component: the UR5 is made of its joints and the gripper.
  - {source: "resource:ur5", target: "component:ur5:base", type: HAS_COMPONENT, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "component:ur5:shoulder", type: HAS_COMPONENT, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "component:ur5:elbow", type: HAS_COMPONENT, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "component:ur5:wrist_1", type: HAS_COMPONENT, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "component:ur5:wrist_2", type: HAS_COMPONENT, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "component:ur5:wrist_3", type: HAS_COMPONENT, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "component:ur5:gripper", type: HAS_COMPONENT, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "template:ur5_footprint", type: ATTRIBUTE, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "env:ambient_temperature", type: ATTRIBUTE, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "constraint:model_conflict", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "resource:ur5", target: "constraint:payload_limit", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  # Task_search_rule: each component's tasks (section 4, Step 2).
  - {source: "component:ur5:base", target: "task:pan", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:shoulder", target: "task:lift", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:shoulder", target: "task:reach", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:elbow", target: "task:support", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:wrist_1", target: "task:rotate", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:wrist_2", target: "task:rotate", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:wrist_3", target: "task:rotate", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:gripper", target: "task:pick", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:gripper", target: "task:place", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "component:ur5:gripper", target: "task:hold", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "object:target_pose", target: "task:reach", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "object:workpiece", target: "task:pick", type: HAS_PROPERTY, properties: {weight: 1.0}}
  - {source: "object:workpiece", target: "task:move", type: HAS_PROPERTY, properties: {weight: 1.0}}
  # The top task and its sub-tasks.
  - {source: "task:multi_robot_reaching", target: "task:reach", type: HAS_SUBTASK, properties: {order: 1, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:pan", type: HAS_SUBTASK, properties: {order: 2, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:lift", type: HAS_SUBTASK, properties: {order: 3, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:support", type: HAS_SUBTASK, properties: {order: 4, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:rotate", type: HAS_SUBTASK, properties: {order: 5, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:avoid_collision", type: HAS_SUBTASK, properties: {order: 6, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:pick", type: HAS_SUBTASK, properties: {order: 7, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:move", type: HAS_SUBTASK, properties: {order: 8, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:hold", type: HAS_SUBTASK, properties: {order: 9, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "task:place", type: HAS_SUBTASK, properties: {order: 10, weight: 1.0}}
  # Task functions.
  - {source: "task:multi_robot_reaching", target: "function:reaching", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "function:positioning", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "function:assembly", type: HAS_FUNCTION, properties: {weight: 2.0}}
  - {source: "task:multi_robot_reaching", target: "function:disassembly", type: HAS_FUNCTION, properties: {weight: 2.0}}
  - {source: "task:multi_robot_reaching", target: "function:painting", type: HAS_FUNCTION, properties: {weight: 2.0}}
  - {source: "task:multi_robot_reaching", target: "function:welding", type: HAS_FUNCTION, properties: {weight: 2.0}}
  - {source: "task:reach", target: "function:reaching", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:rotate", target: "function:positioning", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:pick", target: "function:assembly", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:pick", target: "function:disassembly", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:place", target: "function:assembly", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:hold", target: "function:welding", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:move", target: "function:painting", type: HAS_FUNCTION, properties: {weight: 1.0}}
  # Environment factors and object templates of the task (Find_configuration pathway).
  - {source: "task:multi_robot_reaching", target: "env:compact_workspace_layout", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "env:ambient_temperature", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "env:lighting", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "env:humidity", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "env:table_mounting", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "env:simulation", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "template:target_pose_marker", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "task:pick", target: "template:workpiece_box", type: ENVIRONMENT, properties: {weight: 1.0}}
  - {source: "object:target_pose", target: "template:target_pose_marker", type: ATTRIBUTE, properties: {weight: 1.0}}
  - {source: "object:workpiece", target: "template:workpiece_box", type: ATTRIBUTE, properties: {weight: 1.0}}
  - {source: "object:target_pose", target: "space:target_region", type: ENVIRONMENT, properties: {weight: 1.0}}
  # Task spaces, resources and constraints the task requires.
  - {source: "task:multi_robot_reaching", target: "space:compact_square_1m", type: REQUIREMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "space:observation_radius_85cm", type: REQUIREMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "resource:ur5", type: REQUIREMENT, properties: {quantity: 4, weight: 1.0}}
  - {source: "task:reach", target: "space:ur5_working_envelope", type: REQUIREMENT, properties: {weight: 1.0}}
  - {source: "task:reach", target: "space:target_region", type: REQUIREMENT, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 4, weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "constraint:workspace_overlap", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "constraint:model_conflict", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "constraint:table_clearance", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "task:avoid_collision", target: "constraint:workspace_overlap", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "task:pick", target: "constraint:payload_limit", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  # Objects the tasks handle.
  - {source: "task:multi_robot_reaching", target: "object:target_pose", type: OPERATES_ON, properties: {weight: 1.0}}
  - {source: "task:reach", target: "object:target_pose", type: OPERATES_ON, properties: {weight: 1.0}}
  - {source: "task:pick", target: "object:workpiece", type: OPERATES_ON, properties: {weight: 1.0}}
  - {source: "task:place", target: "object:workpiece", type: OPERATES_ON, properties: {weight: 1.0}}
  - {source: "task:hold", target: "object:workpiece", type: OPERATES_ON, properties: {weight: 1.0}}
  - {source: "task:move", target: "object:workpiece", type: OPERATES_ON, properties: {weight: 1.0}}
  # Empirical cases and their configurations.
  - {source: "task:multi_robot_reaching", target: "case:two_ur5_reaching_1m", type: HAS_CASE, properties: {weight: 1.0}}
  - {source: "task:multi_robot_reaching", target: "case:four_ur5_reaching_2m", type: HAS_CASE, properties: {weight: 1.0}}
  - {source: "task:reach", target: "case:single_ur5_reaching", type: HAS_CASE, properties: {weight: 1.0}}
  - {source: "task:reach", target: "case:two_ur5_reaching_1m", type: HAS_CASE, properties: {weight: 1.0}}
  - {source: "task:pick", target: "case:ur5_pick_from_tray", type: HAS_CASE, properties: {weight: 1.0}}
  - {source: "task:place", target: "case:ur5_place_on_tray", type: HAS_CASE, properties: {weight: 1.0}}
  - {source: "case:two_ur5_reaching_1m", target: "config:two_ur5_line_1m", type: HAS_CONFIGURATION, properties: {weight: 1.0}}
  - {source: "case:single_ur5_reaching", target: "config:single_ur5_reaching", type: HAS_CONFIGURATION, properties: {weight: 1.0}}
  - {source: "case:four_ur5_reaching_2m", target: "config:four_ur5_square_2m", type: HAS_CONFIGURATION, properties: {weight: 1.0}}
  - {source: "case:ur5_pick_from_tray", target: "config:ur5_pick_tray", type: HAS_CONFIGURATION, properties: {weight: 1.0}}
  - {source: "case:ur5_place_on_tray", target: "config:ur5_place_tray", type: HAS_CONFIGURATION, properties: {weight: 1.0}}
  - {source: "case:two_ur5_reaching_1m", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 2, weight: 1.0}}
  - {source: "case:single_ur5_reaching", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 1, weight: 1.0}}
  - {source: "case:four_ur5_reaching_2m", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 4, weight: 1.0}}
  - {source: "case:ur5_pick_from_tray", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 1, weight: 1.0}}
  - {source: "case:ur5_place_on_tray", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 1, weight: 1.0}}
  - {source: "config:two_ur5_line_1m", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 2, weight: 1.0}}
  - {source: "config:single_ur5_reaching", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 1, weight: 1.0}}
  - {source: "config:four_ur5_square_2m", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 4, weight: 1.0}}
  - {source: "config:ur5_pick_tray", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 1, weight: 1.0}}
  - {source: "config:ur5_place_tray", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 1, weight: 1.0}}
  # Conflict (Eq. 4): pick and place at the same coordinates at the same time.
  - {source: "config:ur5_pick_tray", target: "config:ur5_place_tray", type: CONFLICTS_WITH, properties: {weight: 1.0, confidence: 0.9}}
  - {source: "config:ur5_pick_tray", target: "constraint:shared_place_coordinates", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "config:ur5_place_tray", target: "constraint:shared_place_coordinates", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "config:four_ur5_square_2m", target: "constraint:workspace_overlap", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  - {source: "config:two_ur5_line_1m", target: "constraint:workspace_overlap", type: CONSTRAINED_BY, properties: {weight: 1.0}}
  # The single-robot configuration never saw a neighbour, so it conflicts with overlap.
  - {source: "config:single_ur5_reaching", target: "constraint:workspace_overlap", type: CONFLICTS_WITH, properties: {weight: 1.0, confidence: 0.8}}
