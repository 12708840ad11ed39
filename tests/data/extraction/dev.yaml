# Development half: the curated term list and the relation rules were written from these.
documents:
  - id: dev-spec-ur5
    kind: spec_sheet
    text: |
      UR5 technical specifications.
      The UR5 is a collaborative robot with six rotating joints.
      Payload: 5 kg. Reach: 850 mm. Repeatability: ±0.1 mm. Weight: 18.4 kg.
      Joint speed of the UR5 is 180°/s.
    entities:
      - [Resource, UR5]
      - [Resource, collaborative robot]
      - [Component, rotating joints|joint]
    relations:
      - [UR5, HAS_COMPONENT, rotating joints]
    attributes:
      - [UR5, dof, 6]
      - [UR5, payload_kg, 5.0]
      - [UR5, reach_mm, 850.0]
      - [UR5, repeatability_mm, 0.1]
      - [UR5, weight_kg, 18.4]
      - [UR5, max_speed_deg_s, 180.0]
  - id: dev-spec-ur10
    kind: spec_sheet
    text: |
      The UR10 robot arm has a payload of 10 kg and a reach of 1300 mm.
      Its repeatability is ±0.1 mm. The UR10 weighs 28.9 kg.
    entities:
      - [Resource, UR10]
    attributes:
      - [UR10, payload_kg, 10.0]
      - [UR10, reach_mm, 1300.0]
      - [UR10, repeatability_mm, 0.1]
      - [UR10, weight_kg, 28.9]
  - id: dev-spec-kr6
    kind: spec_sheet
    text: |
      KUKA KR 6 R900: six-axis industrial robot.
      Rated payload 6 kg, maximum reach 901 mm, pose repeatability ±0.03 mm.
      The KR 6 is equipped with a tool flange and a controller.
    entities:
      - [Resource, KUKA KR 6|KR 6]
      - [Resource, industrial robot]
      - [Component, tool flange]
      - [Component, controller]
    relations:
      - [KR 6, HAS_COMPONENT, tool flange]
      - [KR 6, HAS_COMPONENT, controller]
    attributes:
      - [KR 6, dof, 6]
      - [KR 6, payload_kg, 6.0]
      - [KR 6, reach_mm, 901.0]
      - [KR 6, repeatability_mm, 0.03]
  - id: dev-spec-gripper
    kind: spec_sheet
    text: |
      Two-finger gripper datasheet. The gripper weighs 0.9 kg and is mounted on the tool flange.
      Operating temperature: 5 to 50 °C.
    entities:
      - [Component, two-finger gripper|gripper]
      - [Component, tool flange]
      - [EnvironmentFactor, operating temperature]
    relations:
      - [gripper, ATTRIBUTE, operating temperature]
    attributes:
      - [gripper, mass_kg, 0.9]
      - [operating temperature, value_min, 278.15]
      - [operating temperature, value_max, 323.15]
  - id: dev-wi-pick-place
    kind: work_instruction
    text: |
      Step 1: The gripper picks the battery module from the tray.
      Step 2: The robot places the module on the conveyor.
    entities:
      - [Component, gripper]
      - [Task, picks]
      - [ObjectEntity, battery module|module]
      - [ObjectEntity, tray]
      - [Resource, robot]
      - [Task, places]
      - [Resource, conveyor]
    relations:
      - [gripper, HAS_PROPERTY, picks]
      - [picks, OPERATES_ON, battery module]
      - [places, USES_RESOURCE, robot]
      - [places, OPERATES_ON, module]
  - id: dev-wi-screw
    kind: work_instruction
    text: |
      The screwdriver tightens the M6 screws to 8 N·m. Then the robot inserts the connector.
    entities:
      - [Component, screwdriver]
      - [Task, tightens]
      - [ObjectEntity, M6 screws]
      - [Resource, robot]
      - [Task, inserts]
      - [ObjectEntity, connector]
    relations:
      - [screwdriver, HAS_PROPERTY, tightens]
      - [tightens, OPERATES_ON, M6 screws]
      - [tightens, PRECEDES, inserts]
      - [inserts, USES_RESOURCE, robot]
      - [inserts, OPERATES_ON, connector]
  - id: dev-wi-reaching
    kind: work_instruction
    text: |
      Four UR5 robots share a compact workspace. Each robot reaches its target pose and must avoid collisions.
      Reaching requires an observation radius of 0.85 m.
    entities:
      - [Resource, UR5]
      - [TaskSpace, compact workspace|workspace]
      - [Resource, robot]
      - [Task, reaches|Reaching]
      - [ObjectEntity, target pose]
      - [Task, avoid collisions]
      - [TaskSpace, observation radius]
    relations:
      - [reaches, OPERATES_ON, target pose]
      - [reaches, USES_RESOURCE, robot]
      - [avoid collisions, USES_RESOURCE, robot]
      - [Reaching, REQUIREMENT, observation radius]
    attributes:
      - [observation radius, radius_m, 0.85]
  - id: dev-wi-inspection
    kind: work_instruction
    text: |
      The camera inspects each workpiece under the lighting of the cell. The vision system locates the parts.
    entities:
      - [Component, camera]
      - [Task, inspects]
      - [ObjectEntity, workpiece]
      - [EnvironmentFactor, lighting]
      - [Resource, vision system]
      - [Task, locates]
      - [ObjectEntity, parts]
      - [TaskSpace, cell]
    relations:
      - [camera, HAS_PROPERTY, inspects]
      - [inspects, OPERATES_ON, workpiece]
      - [inspects, ENVIRONMENT, lighting]
      - [locates, USES_RESOURCE, vision system]
      - [locates, OPERATES_ON, parts]
  - id: dev-mn-gearbox
    kind: maintenance_note
    text: |
      Maintenance: lubricate the gearbox of the UR5 every 5000 hours. Replace the brake if it slips.
    entities:
      - [TaskFunction, Maintenance]
      - [Task, lubricate]
      - [Component, gearbox]
      - [Resource, UR5]
      - [Task, Replace]
      - [Component, brake]
    relations:
      - [lubricate, HAS_FUNCTION, Maintenance]
      - [UR5, HAS_COMPONENT, gearbox]
      - [gearbox, HAS_PROPERTY, lubricate]
      - [brake, HAS_PROPERTY, Replace]
  - id: dev-mn-encoder
    kind: maintenance_note
    text: |
      The encoder of wrist 3 was replaced after a fault. Calibrate the joint before the robot moves the part.
    entities:
      - [Component, encoder]
      - [Component, wrist 3]
      - [Task, replaced]
      - [Task, Calibrate]
      - [Component, joint]
      - [Resource, robot]
      - [Task, moves]
      - [ObjectEntity, part]
    relations:
      - [wrist 3, HAS_COMPONENT, encoder]
      - [encoder, HAS_PROPERTY, replaced]
      - [joint, HAS_PROPERTY, Calibrate]
      - [Calibrate, PRECEDES, moves]
      - [moves, USES_RESOURCE, robot]
      - [moves, OPERATES_ON, part]
  - id: dev-mn-base
    kind: maintenance_note
    text: |
      Check the bolts of the robot base every month. The base of the UR5 must be bolted to the table.
    entities:
      - [Task, Check]
      - [ObjectEntity, bolts]
      - [Component, robot base|base]
      - [Resource, UR5]
    relations:
      - [Check, OPERATES_ON, bolts]
      - [UR5, HAS_COMPONENT, base]
  - id: dev-mn-controller
    kind: maintenance_note
    text: |
      Clean the controller in a dusty environment. The teach pendant of the CNC machine needs a new cable.
    entities:
      - [Task, Clean]
      - [Component, controller]
      - [EnvironmentFactor, dusty environment]
      - [Component, teach pendant]
      - [Resource, CNC machine]
      - [ObjectEntity, cable]
    relations:
      - [controller, HAS_PROPERTY, Clean]
      - [Clean, ENVIRONMENT, dusty environment]
      - [CNC machine, HAS_COMPONENT, teach pendant]
  - id: dev-bd-cover
    kind: battery_disassembly
    text: |
      EV battery disassembly. The nutrunner unscrews the cover screws. Unscrewing requires a temperature below 40 °C.
      Then the vacuum gripper lifts the pack cover.
    entities:
      - [ObjectEntity, EV battery]
      - [TaskFunction, disassembly]
      - [Component, nutrunner]
      - [Task, unscrews|Unscrewing]
      - [ObjectEntity, cover screws]
      - [EnvironmentFactor, temperature]
      - [Component, vacuum gripper]
      - [Task, lifts]
      - [ObjectEntity, pack cover]
    relations:
      - [nutrunner, HAS_PROPERTY, unscrews]
      - [unscrews, OPERATES_ON, cover screws]
      - [Unscrewing, REQUIREMENT, temperature]
      - [vacuum gripper, HAS_PROPERTY, lifts]
      - [lifts, OPERATES_ON, pack cover]
    attributes:
      - [temperature, value_max, 313.15]
  - id: dev-bd-cables
    kind: battery_disassembly
    text: |
      Before cutting, discharge the battery pack below 60 V. The cable cutter cuts the sense cables.
    entities:
      - [Task, cutting|cuts]
      - [Task, discharge]
      - [ObjectEntity, battery pack]
      - [Component, cable cutter]
      - [ObjectEntity, sense cables]
    relations:
      - [discharge, OPERATES_ON, battery pack]
      - [cable cutter, HAS_PROPERTY, cuts]
      - [cuts, OPERATES_ON, sense cables]
  - id: dev-bd-modules
    kind: battery_disassembly
    text: |
      The gripper grasps each battery module and places it in the sorting bin. Each module weighs 12 kg,
      so the task requires a UR10 robot.
    entities:
      - [Component, gripper]
      - [Task, grasps]
      - [ObjectEntity, battery module|module]
      - [Task, places]
      - [ObjectEntity, sorting bin]
      - [Resource, UR10]
    relations:
      - [gripper, HAS_PROPERTY, grasps]
      - [grasps, OPERATES_ON, battery module]
      - [gripper, HAS_PROPERTY, places]
    attributes:
      - [module, mass_kg, 12.0]
  - id: dev-bd-safety
    kind: battery_disassembly
    text: |
      Disconnecting the busbars requires high-voltage isolation. The robot must keep a safety distance of 0.3 m from the terminals.
    entities:
      - [Task, Disconnecting]
      - [ObjectEntity, busbars]
      - [EnvironmentFactor, high-voltage isolation]
      - [Resource, robot]
      - [Constraint, safety distance]
      - [ObjectEntity, terminals]
    relations:
      - [Disconnecting, OPERATES_ON, busbars]
      - [Disconnecting, REQUIREMENT, high-voltage isolation]
      - [robot, CONSTRAINED_BY, safety distance]
    attributes:
      - [safety distance, min_distance_m, 0.3]
