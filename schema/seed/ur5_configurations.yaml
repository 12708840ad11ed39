# Seed batch: more UR5 tasks and configurations for task decomposition and configuration
# searching (Algorithm 1), loaded after ur5_reaching.yaml (it points at its nodes).
#
# - spray painting: a known task the UR5 can do, with sub-tasks but no recorded case or
#   configuration yet, so /v1/configure falls back to the UR5's specifications (the
#   paper's "it will go directly to Section 3.2");
# - welding with a held part: a recorded case whose configuration (one arm holds, the
#   other welds, no shared goal) is recorded as conflicting with the shared-goal reaching
#   configuration of two arms.
# Case metrics, dates and reward weights are illustrative seed values, not paper results.
nodes:
  - id: "task:spray_painting"
    label: Task
    properties:
      name: "Spray painting"
      aliases: ["paint a panel", "spray paint"]
      description: >-
        UR5 robots spray paint a panel: each moves the spray gun along its part of the
        surface and turns the nozzle to keep it normal to the surface.
      kind: paint
      level: task
  - id: "object:car_panel"
    label: ObjectEntity
    properties:
      name: "Car door panel"
      aliases: ["panel", "door panel"]
      description: "A car door panel held in a fixture, to be painted."
      kind: panel
      mass_kg: 6.0
  - id: "task:weld_with_held_part"
    label: Task
    properties:
      name: "Weld a held part"
      aliases: ["welding fixture", "hold and weld"]
      description: >-
        One UR5 holds a part still while a second UR5 guides the welding torch along the
        seam; the two never aim at a common goal.
      kind: weld
      level: task
      n_agents: 2
  - id: "object:weld_seam"
    label: ObjectEntity
    properties:
      name: "Weld seam"
      aliases: ["seam"]
      description: "The joint line between two parts that the torch follows."
      kind: seam
  - id: "case:two_ur5_hold_and_weld"
    label: Case
    properties:
      name: "2 UR5 hold and weld"
      description: "Earlier successful configuration: one UR5 held a bracket while another welded it."
      success_rate: 0.9
      collision_rate: 0.02
      recorded_at: "2023-06-01"
  - id: "config:two_ur5_hold_weld"
    label: Configuration
    properties:
      name: "2 UR5 hold and weld, individual rewards"
      description: >-
        Two UR5 robots, one holding and one welding: individual rewards only (no group
        goal), task space actions, long horizon for the seam.
      n_agents: 2
      layout: line_1m
      action_mode: task_space
      observation_radius_m: 0.85
      tolerance_m: 0.005
      horizon: 500
      reward_individual_weight: 1.0
      reward_group_weight: 0.0
      collision_penalty: 15.0
      objective: success

edges:
  - {source: "task:spray_painting", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 2, weight: 1.0}}
  - {source: "task:spray_painting", target: "task:move", type: HAS_SUBTASK, properties: {order: 1, weight: 1.0}}
  - {source: "task:spray_painting", target: "task:rotate", type: HAS_SUBTASK, properties: {order: 2, weight: 1.0}}
  - {source: "task:spray_painting", target: "function:painting", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:spray_painting", target: "object:car_panel", type: OPERATES_ON, properties: {weight: 1.0}}
  - {source: "task:weld_with_held_part", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 2, weight: 1.0}}
  - {source: "task:weld_with_held_part", target: "task:hold", type: HAS_SUBTASK, properties: {order: 1, weight: 1.0}}
  - {source: "task:weld_with_held_part", target: "task:move", type: HAS_SUBTASK, properties: {order: 2, weight: 1.0}}
  - {source: "task:weld_with_held_part", target: "function:welding", type: HAS_FUNCTION, properties: {weight: 1.0}}
  - {source: "task:weld_with_held_part", target: "object:weld_seam", type: OPERATES_ON, properties: {weight: 1.0}}
  - {source: "task:hold", target: "case:two_ur5_hold_and_weld", type: HAS_CASE, properties: {weight: 1.0}}
  - {source: "case:two_ur5_hold_and_weld", target: "config:two_ur5_hold_weld", type: HAS_CONFIGURATION, properties: {weight: 1.0}}
  - {source: "case:two_ur5_hold_and_weld", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 2, weight: 1.0}}
  - {source: "config:two_ur5_hold_weld", target: "resource:ur5", type: USES_RESOURCE, properties: {quantity: 2, weight: 1.0}}
  # One arm holding a part still cannot share a group goal with the reaching arms.
  - {source: "config:two_ur5_hold_weld", target: "config:two_ur5_line_1m", type: CONFLICTS_WITH, properties: {weight: 1.0, confidence: 0.8}}
