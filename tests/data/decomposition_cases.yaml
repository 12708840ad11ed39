description: Task cases for `ikg decompose eval` over the seed IKG (schema/seed/). Each names what it covers.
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
    subtasks: &id002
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
    - fused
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
    subtasks:
    - task:unscrew
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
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
- name: 'new part nobody handled: stays unresolved'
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
    subtasks: *id002
    config:
      n_agents: 2
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
      reward.group: 1.0
      reward.individual: 1.0
      reward.penalty: 10.0
    unresolved:
    - request.objects[0]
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
    subtasks: *id002
    config:
      n_agents: 1
      action.dof: 6
      action.joint_range_deg: 360.0
      action.max_speed_deg_s: 180.0
      observation.radius_m: 0.85
    unresolved:
    - request.objects[0]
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
    subtasks:
    - task:unscrew
    - task:remove_cover
    - task:locate_parts
    methods:
      request.objects[0]: semantic
    config:
      n_agents: 2
      action.dof: 6
      observation.radius_m: 0.85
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
    conflicts:
    - unfusable
    - unfusable
    config:
      n_agents: 3
      action.dof: 6
      observation.radius_m: 0.85
      reward.group: 3.0
      reward.penalty: 20.0
