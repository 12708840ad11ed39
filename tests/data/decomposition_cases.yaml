description: 'Task cases for `ikg decompose eval` over the graph `make run` builds (schema/seed/ and the committed policies).
  Conventions of the expectations: docs/decomposition.md (Evaluation cases).'
cases:
- name: paper example (section 4)
  covers:
  - rule
  - paper
  request:
    name: Multi-robot reaching
    description: 4 UR5 robots perform their corresponding target pose without collision in a compact workspace
    resources:
    - name: UR5
      count: 4
  expect:
    subtasks: &id001
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    methods:
      component:ur5:wrist_1: rule
      component:ur5:gripper: rule
    config:
      n_agents: 4
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 2.0
      reward.individual: 1.0
      reward.penalty: 10.0
      layout.spacing_m: 1.0
    fallback: false
    configuration: config:four_ur5_square_2m
    context: &id002
    - task:multi_robot_reaching
  split: tune
- name: 'paraphrase: three arms, tight shared cell'
  covers:
  - rule
  - paraphrase
  request:
    name: Three-arm reaching cell
    description: three UR5 arms reach their goals in a tight shared cell without hitting each other
    resources:
    - name: UR5
      count: 3
  expect:
    subtasks: *id001
    config:
      n_agents: 3
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 1.0
      reward.individual: 1.0
      reward.penalty: 10.0
      layout.spacing_m: 1.0
    configuration: config:two_ur5_line_1m
    context: *id002
  split: tune
- name: 'paraphrase: count only in the description'
  covers:
  - rule
  - paraphrase
  request:
    name: Reaching
    description: Four UR5 robots move their tools to their target poses without collisions in a compact workspace
    resources:
    - name: UR5
  expect:
    subtasks: *id001
    config:
      n_agents: 4
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 2.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: config:four_ur5_square_2m
    context: *id002
  split: tune
- name: 'paraphrase: alias of the resource'
  covers:
  - rule
  - paraphrase
  request:
    name: Goal reaching
    description: 2 Universal Robots UR5 arms reach their goals side by side, avoiding collisions
    resources:
    - name: Universal Robots UR5
      count: 2
  expect:
    subtasks: *id001
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 1.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: config:two_ur5_line_1m
    context: *id002
  split: tune
- name: 'paraphrase: six arms'
  covers:
  - rule
  - paraphrase
  request:
    name: Six-arm reaching
    description: six UR-5 robots reach target poses in a compact cell without collision
    resources:
    - name: UR-5
      count: 6
  expect:
    subtasks: *id001
    config:
      n_agents: 6
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 2.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: config:four_ur5_square_2m
    context: *id002
  split: tune
- name: single arm reaching
  covers:
  - rule
  request:
    name: Single-arm reaching
    description: one UR5 reaches random target poses
    resources:
    - name: UR5
      count: 1
  expect:
    subtasks: &id004
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    config:
      n_agents: 1
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 0.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: config:single_ur5_reaching
    context: *id002
  split: tune
- name: 'pick and place at the same tray: fused conflict'
  covers:
  - rule
  - conflict_fused
  request:
    name: Tray pick and place
    description: one UR5 picks a workpiece from a tray and places it back on the tray
    resources:
    - name: UR5
      count: 1
    objects:
    - workpiece
  expect:
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    conflicts:
    - fused
    config:
      n_agents: 1
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 0.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: &id005
    - config:ur5_pick_tray
    - config:ur5_place_tray
    context: *id002
  split: tune
- name: battery disassembly (discussion)
  covers:
  - rule
  - maxprob
  - nothing_found
  - battery
  request:
    name: EV battery disassembly
    description: three UR5 robots disassemble an ageing EV battery pack guided by a machine vision system
    resources:
    - name: UR5
      count: 3
    - name: machine vision system
      count: 1
  expect:
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:locate_parts
    config:
      n_agents: 3
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 3.0
      reward.individual: 1.0
      reward.penalty: 20.0
      tolerance_m: 0.005
      horizon: 400
    unresolved:
    - component:ur5:base
    - component:ur5:elbow
    methods:
      object:battery_pack: maxprob
      component:vision:camera: rule
    configuration: config:three_ur5_battery_time
    context: &id003
    - task:ev_battery_disassembly
  split: tune
- name: battery modules pick and place
  covers:
  - rule
  - battery
  request:
    name: Module sorting
    description: two UR5 robots pick battery modules out of the opened pack and place them in the sorting rack
    resources:
    - name: UR5
      count: 2
  expect:
    subtasks:
    - task:pick_module
    - task:place_module
    - task:unscrew
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 1.0
      reward.individual: 2.0
      reward.penalty: 30.0
      action.mode: task
    configuration: config:two_ur5_module_cost
    context: *id003
  split: tune
- name: unscrew the cover
  covers:
  - rule
  - battery
  request:
    name: Unscrew the pack cover
    description: two UR5 robots unscrew the cover screws of a battery pack
    resources:
    - name: UR5
      count: 2
    objects:
    - cover screw
  expect:
    subtasks: &id006
    - task:unscrew
    - task:pick_module
    - task:place_module
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
    configuration: config:three_ur5_battery_time
    context: *id003
  split: tune
- name: cut cables with the tool rack
  covers:
  - rule
  - battery
  request:
    name: Cut the sense cables
    description: a UR5 with the insulated cable cutter cuts the sense cables of the battery
    resources:
    - name: UR5
      count: 1
    - name: tool changer rack
      count: 1
  expect:
    subtasks:
    - task:cut_cables
    - task:unscrew
    - task:remove_cover
    - task:pick_module
    - task:place_module
    config:
      n_agents: 1
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
    configuration: config:three_ur5_battery_time
    context: *id003
  split: tune
- name: 'spray painting: fallback to the UR5 specifications'
  covers:
  - semantic
  - fallback
  request:
    name: Paint a door
    description: two UR5 robots spray paint a car door panel
    resources:
    - name: UR5
      count: 2
  expect:
    subtasks:
    - task:rotate
    - task:move
    fallback: true
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 1.0
      reward.individual: 1.0
      reward.penalty: 10.0
    methods:
      component:ur5:elbow: semantic
    configuration: null
    context: &id009
    - task:spray_painting
  split: tune
- name: 'hold and weld: its own case and configuration'
  covers:
  - rule
  request:
    name: Hold and weld
    description: 'two UR5 robots: one holds a bracket still while the other welds the seam'
    resources:
    - name: UR5
      count: 2
  expect:
    subtasks:
    - task:hold
    - task:move
    conflicts: []
    config:
      n_agents: 2
      reward.group: 0.0
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
    configuration: config:two_ur5_hold_weld
    context: &id008
    - task:weld_with_held_part
  split: tune
- name: 'unknown robot: nothing to simulate'
  covers:
  - nothing_found
  - unknown_resource
  request:
    name: Weld a frame
    description: two KUKA KR16 robots weld a steel frame
    resources:
    - name: KUKA KR16
      count: 2
  expect:
    status: 422
    subtasks: []
    unresolved_resources:
    - KUKA KR16
  split: tune
- name: all components unknown
  covers:
  - nothing_found
  - all_unknown
  request:
    name: Flux alignment
    description: a Foobar 9000 aligns the flux capacitor
    resources:
    - name: Foobar 9000
    objects:
    - flux capacitor
    - quantum manifold
  expect:
    status: 422
    subtasks: []
    unresolved:
    - request.objects[0]
    - request.objects[1]
    unresolved_resources:
    - Foobar 9000
  split: tune
- name: known resource that is not a robot arm
  covers:
  - rule
  - not_simulatable
  request:
    name: Locate parts
    description: the machine vision system locates the battery parts
    resources:
    - name: machine vision system
  expect:
    status: 422
    subtasks:
    - task:locate_parts
  split: tune
- name: no resource at all
  covers:
  - nothing_found
  request:
    name: Something
    description: reach a target pose
  expect:
    status: 422
    subtasks:
    - task:reach
  split: tune
- name: new part nobody handled
  covers:
  - nothing_found
  request:
    name: Pick a new part
    description: two UR5 robots pick a new part they have never handled and reach their targets
    resources:
    - name: UR5
      count: 2
    objects:
    - new part
  expect:
    subtasks: *id004
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 1.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: config:two_ur5_line_1m
    context: *id002
  split: tune
- name: 'unseen object words: stay unresolved'
  covers:
  - nothing_found
  request:
    name: Grab a gear
    description: a UR5 grabs a gear wheel and puts it down on the conveyor
    resources:
    - name: UR5
      count: 1
    objects:
    - gear wheel
  expect:
    subtasks: *id004
    config:
      n_agents: 1
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
    unresolved:
    - request.objects[0]
    configuration: *id005
    context: *id002
  split: tune
- name: explicit layout and targets from the request
  covers:
  - rule
  - request_overrides
  request:
    name: Two arms, fixed targets
    description: two UR5 robots reach fixed target poses without collision
    resources:
    - name: UR5
      count: 2
    layout:
      spacing_m: 1.2
    targets:
    - - 0.3
      - 0.2
      - 0.4
    - - -0.3
      - -0.2
      - 0.4
  expect:
    subtasks: *id001
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 1.0
      reward.individual: 1.0
      reward.penalty: 10.0
      layout.spacing_m: 1.2
      targets.distribution: fixed
    configuration: config:two_ur5_line_1m
    context: *id002
  split: tune
- name: per-request thresholds
  covers:
  - rule
  - thresholds
  request:
    name: Reaching, strict
    description: 4 UR5 robots reach their target poses without collision in a compact workspace
    resources:
    - name: UR5
      count: 4
    thresholds:
      lambda_maxprob: 0.9
      rho: 0.1
      damping: 0.7
  expect:
    subtasks: *id001
    config:
      n_agents: 4
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 2.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: config:four_ur5_square_2m
    context: *id002
  split: tune
- name: painting words on a reaching task
  covers:
  - rule
  - paraphrase
  request:
    name: Reach for painting
    description: four UR5 robots reach the poses of a painting path in a compact workspace without collision
    resources:
    - name: UR5
      count: 4
  expect:
    subtasks: *id001
    config:
      n_agents: 4
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 2.0
      reward.individual: 1.0
      reward.penalty: 10.0
    configuration: config:four_ur5_square_2m
    context: *id002
  split: tune
- name: screws named in other words (semantic)
  covers:
  - semantic
  - battery
  request:
    name: Remove screws
    description: two UR5 robots take the screws out of the battery pack lid
    resources:
    - name: UR5
      count: 2
    objects:
    - screws
  expect:
    subtasks: *id006
    methods:
      request.objects[0]: semantic
    config:
      n_agents: 2
      action.dof: 6
      observation.radius_m: 0.85
    configuration: config:three_ur5_battery_time
    context: *id003
  split: tune
- name: 'battery and reaching configurations: unfusable conflict'
  covers:
  - rule
  - conflict_unfusable
  request:
    name: Battery disassembly and multi-robot reaching
    description: three UR5 robots do battery disassembly of an EV battery pack guided by the vision system, and multi-robot
      reaching of their target poses
    resources:
    - name: UR5
      count: 3
  expect:
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:locate_parts
    conflicts:
    - unfusable
    - unfusable
    config:
      n_agents: 3
      action.dof: 6
      observation.radius_m: 0.85
      reward.group: 3.0
      reward.penalty: 20.0
    configuration: config:three_ur5_battery_time
    context:
    - task:ev_battery_disassembly
    - task:multi_robot_reaching
  split: tune
- name: Four arms, cramped cell
  covers:
  - config:four_ur5_square_2m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Four arms, cramped cell
    description: Four UR5 arms each bring their tool to its own goal pose inside a cramped cell, never touching one another
    resources:
    - name: UR5
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:four_ur5_square_2m
    fallback: false
    config:
      n_agents: 4
      horizon: 250
    context: *id002
  split: tune
- name: Two cobots side by side
  covers:
  - config:two_ur5_line_1m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Two cobots side by side
    description: Two cobots move their flanges to assigned goal poses side by side while keeping apart
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
    context: *id002
  split: heldout
- name: Lone arm, random goals
  covers:
  - config:single_ur5_reaching
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Lone arm, random goals
    description: A lone UR5 arm drives its gripper to randomly drawn goal poses
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks: &id007
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    configuration: config:single_ur5_reaching
    fallback: false
    config:
      n_agents: 1
      horizon: 200
    context: *id002
  split: heldout
- name: Five manipulators, overlapping area
  covers:
  - config:four_ur5_square_2m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Five manipulators, overlapping area
    description: Five UR5 manipulators attain individual goal poses in an overlapping work area without bumping into each
      other
    resources:
    - name: UR5
      count: 5
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:four_ur5_square_2m
    fallback: false
    config:
      n_agents: 5
      horizon: 250
    context: *id002
  split: heldout
- name: Eight arms in one cell
  covers:
  - config:four_ur5_square_2m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Eight arms in one cell
    description: Eight arms share one cell and each must get its end effector onto its own goal without clashing
    resources:
    - name: UR5
      count: 8
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:four_ur5_square_2m
    fallback: false
    config:
      n_agents: 8
      horizon: 250
    context: *id002
  split: tune
- name: Three arms, crowded area
  covers:
  - config:two_ur5_line_1m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Three arms, crowded area
    description: Three arms get to their goal poses in a crowded shared area and must not clash
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 3
      horizon: 200
    context: *id002
  split: heldout
- name: Two units touch goal markers
  covers:
  - config:two_ur5_line_1m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Two units touch goal markers
    description: Two UR5 units touch their goal markers one after the other, staying clear of each other
    resources:
    - name: UR5
      count: 2
    objects:
    - goal marker
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
    context: *id002
  split: heldout
- name: Single arm pose test
  covers:
  - config:single_ur5_reaching
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Single arm pose test
    description: 'Single-arm pose test: one UR5 moves to poses sampled ahead of it'
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks: *id007
    configuration: config:single_ur5_reaching
    fallback: false
    config:
      n_agents: 1
      horizon: 200
    context: *id002
  split: heldout
- name: Two arms 150 cm apart
  covers:
  - config:two_ur5_line_1m
  - request_overrides
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Two arms 150 cm apart
    description: Two UR5 arms standing 150 cm apart attain goal poses without clashing
    resources:
    - name: UR5
      count: 2
    layout:
      spacing_m: 1.5
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
      layout.spacing_m: 1.5
    context: *id002
  split: heldout
- name: Three arms, given goals
  covers:
  - config:two_ur5_line_1m
  - request_overrides
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Three arms, given goals
    description: Three arms head for the goal positions given below, keeping clear of each other
    resources:
    - name: UR5
      count: 3
    targets:
    - - 0.3
      - 0.2
      - 0.4
    - - -0.3
      - 0.2
      - 0.4
    - - 0.0
      - -0.35
      - 0.4
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 3
      horizon: 200
      targets.distribution: fixed
    context: *id002
  split: heldout
- name: Tray to fixture (issue wording)
  covers:
  - config:ur5_pick_tray
  - config:ur5_place_tray
  - issue_wording
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Tray to fixture (issue wording)
    description: Two UR5 arms pick workpieces out of a tray and place them onto a fixture
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration: *id005
    fallback: false
    config:
      n_agents: 2
      horizon: 300
    context: *id002
  split: tune
- name: Grasp from a bin and set back
  covers:
  - config:ur5_pick_tray
  - config:ur5_place_tray
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Grasp from a bin and set back
    description: One arm grasps parts from a shallow bin and sets them back into the same bin
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration: *id005
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context: *id002
  split: heldout
- name: Collect from the feeder
  covers:
  - config:ur5_pick_tray
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Collect from the feeder
    description: Single arm collects workpieces from the feeder at x 0.4 m
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration:
    - config:ur5_pick_tray
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context: *id002
  split: heldout
- name: Deposit onto the feeder
  covers:
  - config:ur5_place_tray
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Deposit onto the feeder
    description: One arm deposits workpieces onto the feeder at x 0.4 m
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration:
    - config:ur5_place_tray
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context: *id002
  split: heldout
- name: Three arms unload bins
  covers:
  - config:ur5_pick_tray
  - config:ur5_place_tray
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Three arms unload bins
    description: Three UR5 arms take workpieces out of shallow bins and put them down on a conveyor without colliding
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    - task:avoid_collision
    configuration: *id005
    fallback: false
    config:
      n_agents: 3
      horizon: 300
    context: *id002
  split: tune
- name: Arms and an unknown conveyor
  covers:
  - config:ur5_pick_tray
  - config:ur5_place_tray
  - mixed_resources
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Arms and an unknown conveyor
    description: 'Two UR5 arms and a Festo belt: the arms take parts off the feeder and lay them on the belt'
    resources:
    - name: UR5
      count: 2
    - name: Festo conveyor
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration: *id005
    fallback: false
    config:
      n_agents: 2
      horizon: 300
    context: *id002
    unresolved_resources:
    - Festo conveyor
  split: heldout
- name: Small boxes back to the bin
  covers:
  - config:ur5_pick_tray
  - config:ur5_place_tray
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Small boxes back to the bin
    description: One UR5 takes small boxes from a shallow bin and puts them back
    resources:
    - name: UR5
      count: 1
    objects:
    - small boxes
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration: *id005
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context: *id002
  split: heldout
- name: Steady bracket, torch on the joint line
  covers:
  - config:two_ur5_hold_weld
  - task:hold
  - task:move
  - task:weld_with_held_part
  - unseen_wording
  request:
    name: Steady bracket, torch on the joint line
    description: 'Two arms: the first keeps a bracket steady, the second runs a torch along the joint line'
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:hold
    - task:move
    configuration: config:two_ur5_hold_weld
    fallback: false
    config:
      n_agents: 2
      horizon: 500
    context: *id008
  split: heldout
- name: Clamp and trace the seam
  covers:
  - config:two_ur5_hold_weld
  - task:hold
  - task:move
  - task:weld_with_held_part
  - unseen_wording
  request:
    name: Clamp and trace the seam
    description: 'A pair of arms fuse two steel plates: one clamps them still, the other traces the seam with the torch'
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:hold
    - task:move
    configuration: config:two_ur5_hold_weld
    fallback: false
    config:
      n_agents: 2
      horizon: 500
    context: *id008
  split: heldout
- name: Two keep a frame still, one joins it
  covers:
  - config:two_ur5_hold_weld
  - task:hold
  - task:move
  - task:weld_with_held_part
  - unseen_wording
  request:
    name: Two keep a frame still, one joins it
    description: 'Three arms: two keep a frame still while the third joins it by arc along the seam'
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks:
    - task:hold
    - task:move
    configuration: config:two_ur5_hold_weld
    fallback: false
    config:
      n_agents: 3
      horizon: 500
    context: *id008
  split: heldout
- name: Arc joining with an unknown torch
  covers:
  - config:two_ur5_hold_weld
  - mixed_resources
  - task:hold
  - task:move
  - task:weld_with_held_part
  - unseen_wording
  request:
    name: Arc joining with an unknown torch
    description: 'Two UR5 arms: one keeps the bracket motionless while the other lays an arc bead along the seam'
    resources:
    - name: UR5
      count: 2
    - name: Fronius TPS 400i
      count: 1
  expect:
    status: 200
    subtasks:
    - task:hold
    - task:move
    configuration: config:two_ur5_hold_weld
    fallback: false
    config:
      n_agents: 2
      horizon: 500
    context: *id008
    unresolved_resources:
    - Fronius TPS 400i
  split: heldout
- name: Grip a bracket, seal its edges
  covers:
  - config:two_ur5_hold_weld
  - task:hold
  - task:move
  - task:weld_with_held_part
  - unseen_wording
  request:
    name: Grip a bracket, seal its edges
    description: 'Two arms: one grips a bracket motionless, the other seals its edges with an arc torch'
    resources:
    - name: UR5
      count: 2
    objects:
    - bracket
  expect:
    status: 200
    subtasks:
    - task:hold
    - task:move
    configuration: config:two_ur5_hold_weld
    fallback: false
    config:
      n_agents: 2
      horizon: 500
    context: *id008
  split: tune
- name: Lacquer a car door
  covers:
  - fallback
  - task:move
  - task:rotate
  - task:spray_painting
  - unseen_wording
  request:
    name: Lacquer a car door
    description: Two arms coat a car door with lacquer, sweeping the nozzle across its surface
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:move
    - task:rotate
    configuration: null
    fallback: true
    config:
      n_agents: 2
    context: *id009
  split: heldout
- name: Primer on a body panel
  covers:
  - fallback
  - task:move
  - task:rotate
  - task:spray_painting
  - unseen_wording
  request:
    name: Primer on a body panel
    description: Three UR5 arms apply primer to a body panel in overlapping passes
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks:
    - task:move
    - task:rotate
    configuration: null
    fallback: true
    config:
      n_agents: 3
    context: *id009
  split: heldout
- name: Varnish a cabinet door
  covers:
  - fallback
  - task:move
  - task:rotate
  - task:spray_painting
  - unseen_wording
  request:
    name: Varnish a cabinet door
    description: One arm varnishes a wooden cabinet door panel
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:move
    - task:rotate
    configuration: null
    fallback: true
    config:
      n_agents: 1
    context: *id009
  split: heldout
- name: Airbrush a bumper
  covers:
  - fallback
  - task:move
  - task:rotate
  - task:spray_painting
  - unseen_wording
  request:
    name: Airbrush a bumper
    description: Two arms lacquer a bumper, each sweeping an airbrush along its half
    resources:
    - name: UR5
      count: 2
    objects:
    - airbrush
  expect:
    status: 200
    subtasks:
    - task:move
    - task:rotate
    configuration: null
    fallback: true
    config:
      n_agents: 2
    context: *id009
  split: tune
- name: Coat a fender, unknown mixing station
  covers:
  - fallback
  - mixed_resources
  - task:move
  - task:rotate
  - task:spray_painting
  - unseen_wording
  request:
    name: Coat a fender, unknown mixing station
    description: Two UR5 arms coat a fender panel while a mixing station supplies the lacquer
    resources:
    - name: UR5
      count: 2
    - name: Graco mixing station
      count: 1
  expect:
    status: 200
    subtasks:
    - task:move
    - task:rotate
    configuration: null
    fallback: true
    config:
      n_agents: 2
    context: *id009
    unresolved_resources:
    - Graco mixing station
  split: heldout
- name: Take apart a traction unit, camera guided
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:locate_parts
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Take apart a traction unit, camera guided
    description: Three UR5 arms take apart a worn-out electric car traction unit for second-life sorting, a camera telling
      each arm where its target piece lies
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:locate_parts
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 3
      horizon: 400
    context: *id003
  split: tune
- name: Strip down with swappable tools and 3D vision
  covers:
  - config:three_ur5_battery_time
  - task:cut_cables
  - task:ev_battery_disassembly
  - task:locate_parts
  - task:pick_module
  - task:place_module
  - task:remove_cover
  - task:unscrew
  - unseen_wording
  request:
    name: Strip down with swappable tools and 3D vision
    description: Four UR5 arms strip down an aged traction unit with swappable end tools, guided by 3D vision
    resources:
    - name: UR5
      count: 4
    - name: tool changer rack
      count: 1
    - name: machine vision system
      count: 1
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:remove_cover
    - task:cut_cables
    - task:locate_parts
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 4
      horizon: 400
    context: *id003
  split: heldout
- name: Recycle with an unknown extra arm
  covers:
  - config:three_ur5_battery_time
  - mixed_resources
  - task:ev_battery_disassembly
  - task:locate_parts
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Recycle with an unknown extra arm
    description: Three UR5 arms and an ABB arm recycle a used car traction unit, guided by overhead cameras
    resources:
    - name: UR5
      count: 3
    - name: ABB IRB 120
      count: 1
    - name: machine vision system
      count: 1
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:locate_parts
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 3
      horizon: 400
    context: *id003
    unresolved_resources:
    - ABB IRB 120
  split: heldout
- name: Back out the lid fasteners
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Back out the lid fasteners
    description: Two UR5 arms loosen and back out the M6 fasteners holding the lid of a traction unit
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks: *id006
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 2
      horizon: 400
    context: *id003
  split: heldout
- name: Nutrunner on hex bolts
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Nutrunner on hex bolts
    description: One UR5 with a nutrunner backs out the hex bolts on a traction unit's lid
    resources:
    - name: UR5
      count: 1
    objects:
    - hex bolts
  expect:
    status: 200
    subtasks: *id006
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 1
      horizon: 400
    context: *id003
  split: tune
- name: Lift the lid off
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:remove_cover
  - task:unscrew
  - unseen_wording
  request:
    name: Lift the lid off
    description: Two UR5 arms lift the lid off an opened traction unit and set it aside
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:remove_cover
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 2
      horizon: 400
    context: *id003
  split: heldout
- name: Suction cup raises the sheet-metal top
  covers:
  - config:three_ur5_battery_time
  - task:cut_cables
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:remove_cover
  - task:unscrew
  - unseen_wording
  request:
    name: Suction cup raises the sheet-metal top
    description: A UR5 swaps to its suction cup and raises the sheet-metal top of the traction unit
    resources:
    - name: UR5
      count: 1
    - name: tool changer rack
      count: 1
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:remove_cover
    - task:cut_cables
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 1
      horizon: 400
    context: *id003
  split: tune
- name: Snip the sense wiring
  covers:
  - config:three_ur5_battery_time
  - task:cut_cables
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Snip the sense wiring
    description: Two UR5 arms snip the sense wiring between the cell blocks of a discharged traction unit
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:cut_cables
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 2
      horizon: 400
    context: *id003
  split: heldout
- name: Sever the harness
  covers:
  - config:three_ur5_battery_time
  - task:cut_cables
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Sever the harness
    description: One UR5 severs the harness that links the cell blocks of a traction unit
    resources:
    - name: UR5
      count: 1
    objects:
    - wiring harness
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:cut_cables
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 1
      horizon: 400
    context: *id003
  split: heldout
- name: Camera finds every fastener (no arm)
  covers:
  - not_simulatable
  - task:ev_battery_disassembly
  - task:locate_parts
  - unseen_wording
  request:
    name: Camera finds every fastener (no arm)
    description: The overhead 3D camera finds where every screw and cell block sits on the traction unit
    resources:
    - name: machine vision system
      count: 1
  expect:
    status: 422
    subtasks:
    - task:locate_parts
    context: *id003
  split: heldout
- name: Arms told where each piece sits
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:locate_parts
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Arms told where each piece sits
    description: Three UR5 arms are told by an overhead camera where each fastener, wire and cell block sits before they open
      the traction unit
    resources:
    - name: UR5
      count: 3
    - name: machine vision system
      count: 1
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:locate_parts
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 3
      horizon: 400
    context: *id003
  split: tune
- name: Lift cell blocks into the sorting rack
  covers:
  - config:two_ur5_module_cost
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Lift cell blocks into the sorting rack
    description: Two UR5 arms lift the cell blocks out of the opened traction unit and set them into the sorting rack
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks: *id006
    configuration: config:two_ur5_module_cost
    fallback: false
    config:
      n_agents: 2
      horizon: 300
    context: *id003
  split: heldout
- name: Unload cell blocks onto a test shelf
  covers:
  - config:two_ur5_module_cost
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Unload cell blocks onto a test shelf
    description: Three UR5 arms unload cell blocks from the opened traction unit onto a test shelf
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks: *id006
    configuration: config:two_ur5_module_cost
    fallback: false
    config:
      n_agents: 3
      horizon: 300
    context: *id003
  split: heldout
- name: Grab the cell blocks
  covers:
  - config:two_ur5_module_cost
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Grab the cell blocks
    description: One UR5 grabs the cell blocks out of the opened traction unit
    resources:
    - name: UR5
      count: 1
    objects:
    - cell blocks
  expect:
    status: 200
    subtasks: *id006
    configuration: config:two_ur5_module_cost
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context: *id003
  split: heldout
- name: Set freed cell blocks down
  covers:
  - config:two_ur5_module_cost
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Set freed cell blocks down
    description: Two UR5 arms set the freed cell blocks down in the sorting rack for second-life testing
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks: *id006
    configuration: config:two_ur5_module_cost
    fallback: false
    config:
      n_agents: 2
      horizon: 300
    context: *id003
  split: heldout
- name: Unknown arms at the tool rack
  covers:
  - mixed_resources
  - task:cut_cables
  - task:ev_battery_disassembly
  - task:remove_cover
  - task:unscrew
  - unknown_resource
  - unseen_wording
  request:
    name: Unknown arms at the tool rack
    description: Two KUKA arms change tools at the rack and unbolt a traction unit's lid
    resources:
    - name: KUKA KR16
      count: 2
    - name: tool changer rack
      count: 1
  expect:
    status: 422
    subtasks:
    - task:unscrew
    - task:remove_cover
    - task:cut_cables
    context: *id003
    unresolved_resources:
    - KUKA KR16
  split: heldout
- name: Goal poses and a shift schedule
  covers:
  - config:two_ur5_line_1m
  - nothing_found
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Goal poses and a shift schedule
    description: Two UR5 arms go to their goal poses while a PLC logs the shift schedule
    resources:
    - name: UR5
      count: 2
    objects:
    - shift schedule
  expect:
    status: 200
    subtasks: *id007
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
    context: *id002
    unresolved:
    - request.objects[0]
  split: heldout
- name: Arms and an unknown PLC
  covers:
  - config:two_ur5_line_1m
  - mixed_resources
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Arms and an unknown PLC
    description: Two UR5 arms attain their goal poses without clashing, sequenced by a PLC
    resources:
    - name: UR5
      count: 2
    - name: Siemens S7-1500
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
    context: *id002
    unresolved_resources:
    - Siemens S7-1500
  split: heldout
- name: Unknown arm, unknown part
  covers:
  - all_unknown
  - nothing_found
  - unseen_wording
  request:
    name: Unknown arm, unknown part
    description: A Fanuc arm deburrs a gear housing
    resources:
    - name: Fanuc M-10iA
      count: 1
    objects:
    - gear housing
  expect:
    status: 422
    subtasks: []
    unresolved_resources:
    - Fanuc M-10iA
    unresolved:
    - request.objects[0]
  split: tune
- name: Known and unknown arms together
  covers:
  - config:two_ur5_line_1m
  - mixed_resources
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Known and unknown arms together
    description: Two UR5 and two KUKA arms attain goal poses together without clashing
    resources:
    - name: UR5
      count: 2
    - name: KUKA KR16
      count: 2
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
    context: *id002
    unresolved_resources:
    - KUKA KR16
  split: tune
- name: Unknown grippers on known arms
  covers:
  - config:ur5_pick_tray
  - mixed_resources
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Unknown grippers on known arms
    description: Two UR5 CB3 arms with Robotiq grippers collect parts from the feeder
    resources:
    - name: UR5 CB3
      count: 2
    - name: Robotiq 2F-85
      count: 2
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration:
    - config:ur5_pick_tray
    fallback: false
    config:
      n_agents: 2
      horizon: 300
    context: *id002
    unresolved_resources:
    - Robotiq 2F-85
  split: heldout
- name: Steer flanges onto goals
  covers:
  - config:two_ur5_line_1m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Steer flanges onto goals
    description: Two arms each steer their flange onto an assigned goal without brushing against the other
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
    context:
    - task:multi_robot_reaching
  split: tune
- name: Home in on random goals
  covers:
  - config:single_ur5_reaching
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Home in on random goals
    description: A single UR5 repeatedly homes in on random goal poses in front of it
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    configuration: config:single_ur5_reaching
    fallback: false
    config:
      n_agents: 1
      horizon: 200
    context:
    - task:multi_robot_reaching
  split: tune
- name: Seven arms at one table
  covers:
  - config:four_ur5_square_2m
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Seven arms at one table
    description: Seven UR5 arms share a table and every one must arrive at its own goal pose without contact
    resources:
    - name: UR5
      count: 7
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:four_ur5_square_2m
    fallback: false
    config:
      n_agents: 7
      horizon: 250
    context:
    - task:multi_robot_reaching
  split: tune
- name: Take parts out of a crate
  covers:
  - config:ur5_pick_tray
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Take parts out of a crate
    description: One arm takes parts out of a shallow crate at x 0.4 m
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration:
    - config:ur5_pick_tray
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context:
    - task:multi_robot_reaching
  split: tune
- name: Unload crates onto a pallet
  covers:
  - config:ur5_pick_tray
  - config:ur5_place_tray
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Unload crates onto a pallet
    description: Two UR5 arms unload parts from crates and stack them on a pallet
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration:
    - config:ur5_pick_tray
    - config:ur5_place_tray
    fallback: false
    config:
      n_agents: 2
      horizon: 300
    context:
    - task:multi_robot_reaching
  split: tune
- name: Drop workpieces into the feeder
  covers:
  - config:ur5_place_tray
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Drop workpieces into the feeder
    description: One arm drops workpieces into the feeder bin at x 0.4 m
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration:
    - config:ur5_place_tray
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context:
    - task:multi_robot_reaching
  split: tune
- name: Clamp a flange, run a bead
  covers:
  - config:two_ur5_hold_weld
  - task:hold
  - task:move
  - task:weld_with_held_part
  - unseen_wording
  request:
    name: Clamp a flange, run a bead
    description: 'Two arms: one clamps a pipe flange in position while the other runs a bead along its joint'
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:hold
    - task:move
    configuration: config:two_ur5_hold_weld
    fallback: false
    config:
      n_agents: 2
      horizon: 500
    context:
    - task:weld_with_held_part
  split: tune
- name: Three fixture a rail, one fuses it
  covers:
  - config:two_ur5_hold_weld
  - task:hold
  - task:move
  - task:weld_with_held_part
  - unseen_wording
  request:
    name: Three fixture a rail, one fuses it
    description: 'Four arms: three fixture a chassis rail, the fourth fuses it with an arc torch'
    resources:
    - name: UR5
      count: 4
  expect:
    status: 200
    subtasks:
    - task:hold
    - task:move
    configuration: config:two_ur5_hold_weld
    fallback: false
    config:
      n_agents: 4
      horizon: 500
    context:
    - task:weld_with_held_part
  split: tune
- name: Clear coat on a hood
  covers:
  - fallback
  - task:move
  - task:rotate
  - task:spray_painting
  - unseen_wording
  request:
    name: Clear coat on a hood
    description: Two arms put a clear coat on a hood, the gun kept square to the surface
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:move
    - task:rotate
    configuration: null
    fallback: true
    config:
      n_agents: 2
    context:
    - task:spray_painting
  split: tune
- name: Enamel on a tailgate panel
  covers:
  - fallback
  - task:move
  - task:rotate
  - task:spray_painting
  - unseen_wording
  request:
    name: Enamel on a tailgate panel
    description: One arm applies enamel to a tailgate panel in even strokes
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:move
    - task:rotate
    configuration: null
    fallback: true
    config:
      n_agents: 1
    context:
    - task:spray_painting
  split: tune
- name: Dismantle a traction unit
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Dismantle a traction unit
    description: Three UR5 arms dismantle a used car traction unit, each handling one part
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 3
      horizon: 400
    context:
    - task:ev_battery_disassembly
  split: tune
- name: Undo the top plate bolts
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Undo the top plate bolts
    description: Two UR5 arms undo the bolts that fasten the top plate of a traction unit
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 2
      horizon: 400
    context:
    - task:ev_battery_disassembly
  split: tune
- name: Suction tool takes the top plate off
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:remove_cover
  - task:unscrew
  - unseen_wording
  request:
    name: Suction tool takes the top plate off
    description: One UR5 with a suction tool takes the top plate off an opened traction unit
    resources:
    - name: UR5
      count: 1
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:remove_cover
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 1
      horizon: 400
    context:
    - task:ev_battery_disassembly
  split: tune
- name: Clip the voltage sense leads
  covers:
  - config:three_ur5_battery_time
  - task:cut_cables
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Clip the voltage sense leads
    description: Two UR5 arms clip the voltage sense leads between the cell blocks of a traction unit
    resources:
    - name: UR5
      count: 2
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:cut_cables
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 2
      horizon: 400
    context:
    - task:ev_battery_disassembly
  split: tune
- name: Carry cell blocks to a shelf
  covers:
  - config:two_ur5_module_cost
  - task:ev_battery_disassembly
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Carry cell blocks to a shelf
    description: Three UR5 arms carry cell blocks from an opened traction unit to a sorting shelf
    resources:
    - name: UR5
      count: 3
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    configuration: config:two_ur5_module_cost
    fallback: false
    config:
      n_agents: 3
      horizon: 300
    context:
    - task:ev_battery_disassembly
  split: tune
- name: Camera spots each fastener
  covers:
  - config:three_ur5_battery_time
  - task:ev_battery_disassembly
  - task:locate_parts
  - task:pick_module
  - task:place_module
  - task:unscrew
  - unseen_wording
  request:
    name: Camera spots each fastener
    description: 'Two UR5 arms and an overhead camera: the camera spots each fastener and cell block on a traction unit'
    resources:
    - name: UR5
      count: 2
    - name: machine vision system
      count: 1
  expect:
    status: 200
    subtasks:
    - task:unscrew
    - task:pick_module
    - task:place_module
    - task:locate_parts
    configuration: config:three_ur5_battery_time
    fallback: false
    config:
      n_agents: 2
      horizon: 400
    context:
    - task:ev_battery_disassembly
  split: tune
- name: Known arms and an unknown arm head for goals
  covers:
  - config:two_ur5_line_1m
  - mixed_resources
  - task:avoid_collision
  - task:hold
  - task:lift
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Known arms and an unknown arm head for goals
    description: Two UR5 arms and a Kawasaki arm each head for a goal pose, keeping clear of one another
    resources:
    - name: UR5
      count: 2
    - name: Kawasaki RS007N
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:avoid_collision
    configuration: config:two_ur5_line_1m
    fallback: false
    config:
      n_agents: 2
      horizon: 200
    context:
    - task:multi_robot_reaching
    unresolved_resources:
    - Kawasaki RS007N
  split: tune
- name: Known arm with an unknown gripper
  covers:
  - config:ur5_pick_tray
  - mixed_resources
  - task:hold
  - task:lift
  - task:move
  - task:multi_robot_reaching
  - task:pan
  - task:pick
  - task:place
  - task:reach
  - task:rotate
  - task:support
  - unseen_wording
  request:
    name: Known arm with an unknown gripper
    description: One UR5 with a Schunk gripper takes workpieces from a crate
    resources:
    - name: UR5
      count: 1
    - name: Schunk EGP 40
      count: 1
  expect:
    status: 200
    subtasks:
    - task:pan
    - task:lift
    - task:reach
    - task:support
    - task:rotate
    - task:pick
    - task:place
    - task:hold
    - task:move
    configuration:
    - config:ur5_pick_tray
    fallback: false
    config:
      n_agents: 1
      horizon: 300
    context:
    - task:multi_robot_reaching
    unresolved_resources:
    - Schunk EGP 40
  split: tune
