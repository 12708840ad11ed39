# Held-out half: written after the rules and the term list were fixed, and only evaluated.
# Nothing in services/extraction/ was changed to fit these documents.
documents:
  - id: ho-spec-ur3
    kind: spec_sheet
    text: |
      UR3 datasheet. The UR3 offers a payload of 3 kg, a reach of 500 mm and a repeatability of ±0.1 mm.
      It weighs 11 kg and has six rotating joints.
    entities:
      - [Resource, UR3]
      - [Component, rotating joints]
    relations:
      - [UR3, HAS_COMPONENT, rotating joints]
    attributes:
      - [UR3, payload_kg, 3.0]
      - [UR3, reach_mm, 500.0]
      - [UR3, repeatability_mm, 0.1]
      - [UR3, weight_kg, 11.0]
      - [UR3, dof, 6]
  - id: ho-spec-irb1200
    kind: spec_sheet
    text: |
      ABB IRB 1200 industrial robot.
      Payload: 7 kg. Reach: 703 mm. Position repeatability: ±0.02 mm.
      The IRB 1200 has a compact base and a hollow wrist.
    entities:
      - [Resource, ABB IRB 1200|IRB 1200]
      - [Resource, industrial robot]
      - [Component, base]
      - [Component, wrist]
    relations:
      - [IRB 1200, HAS_COMPONENT, base]
      - [IRB 1200, HAS_COMPONENT, wrist]
    attributes:
      - [IRB 1200, payload_kg, 7.0]
      - [IRB 1200, reach_mm, 703.0]
      - [IRB 1200, repeatability_mm, 0.02]
  - id: ho-spec-crx
    kind: spec_sheet
    text: |
      The Fanuc CRX-10iA cobot lifts up to 10 kg with a reach of 1249 mm.
      Maximum joint speed is 120°/s. The robot weighs 40 kg.
    entities:
      - [Resource, Fanuc CRX-10iA]
      - [Task, lifts]
      - [Resource, robot]
      - [Component, joint]
    relations:
      - [lifts, USES_RESOURCE, Fanuc CRX-10iA]
    attributes:
      - [Fanuc CRX-10iA, reach_mm, 1249.0]
      - [Fanuc CRX-10iA, max_speed_deg_s, 120.0]
      - [robot, weight_kg, 40.0]
  - id: ho-spec-panda
    kind: spec_sheet
    text: |
      Franka Panda: 7 degrees of freedom, payload 3 kg, reach 855 mm.
      The Panda is fitted with a force torque sensor in every joint.
    entities:
      - [Resource, Franka Panda|Panda]
      - [Component, force torque sensor]
      - [Component, joint]
    relations:
      - [Panda, HAS_COMPONENT, force torque sensor]
    attributes:
      - [Franka Panda, dof, 7]
      - [Franka Panda, payload_kg, 3.0]
      - [Franka Panda, reach_mm, 855.0]
  - id: ho-wi-palletising
    kind: work_instruction
    text: |
      Palletising cell: the vacuum gripper picks each box from the conveyor and places it on the pallet.
      The cell temperature must stay between 10 and 35 °C.
    entities:
      - [TaskFunction, Palletising]
      - [TaskSpace, cell]
      - [Component, vacuum gripper]
      - [Task, picks]
      - [Resource, conveyor]
      - [Task, places]
      - [ObjectEntity, pallet]
      - [EnvironmentFactor, cell temperature]
    relations:
      - [vacuum gripper, HAS_PROPERTY, picks]
      - [vacuum gripper, HAS_PROPERTY, places]
      - [places, OPERATES_ON, pallet]
    attributes:
      - [cell temperature, value_min, 283.15]
      - [cell temperature, value_max, 308.15]
  - id: ho-wi-assembly
    kind: work_instruction
    text: |
      During assembly, the robot holds the housing while the screwdriver fastens four screws.
      Afterwards the camera inspects the housing.
    entities:
      - [TaskFunction, assembly]
      - [Resource, robot]
      - [Task, holds]
      - [ObjectEntity, housing]
      - [Component, screwdriver]
      - [Task, fastens]
      - [ObjectEntity, screws]
      - [Component, camera]
      - [Task, inspects]
    relations:
      - [holds, HAS_FUNCTION, assembly]
      - [holds, USES_RESOURCE, robot]
      - [holds, OPERATES_ON, housing]
      - [screwdriver, HAS_PROPERTY, fastens]
      - [fastens, OPERATES_ON, screws]
      - [fastens, PRECEDES, inspects]
      - [camera, HAS_PROPERTY, inspects]
      - [inspects, OPERATES_ON, housing]
  - id: ho-wi-machining
    kind: work_instruction
    text: |
      The UR10 loads the workpiece into the CNC machine. After machining, the gripper removes the part and the robot transports it to the tray.
    entities:
      - [Resource, UR10]
      - [ObjectEntity, workpiece]
      - [Resource, CNC machine]
      - [TaskFunction, machining]
      - [Component, gripper]
      - [Task, removes]
      - [ObjectEntity, part]
      - [Resource, robot]
      - [Task, transports]
      - [ObjectEntity, tray]
    relations:
      - [gripper, HAS_PROPERTY, removes]
      - [removes, OPERATES_ON, part]
      - [transports, USES_RESOURCE, robot]
  - id: ho-wi-welding
    kind: work_instruction
    text: |
      Welding of steel brackets requires ventilation and a humidity below 60 %. The robot welds the brackets in a fenced cell.
    entities:
      - [TaskFunction, Welding]
      - [ObjectEntity, steel]
      - [EnvironmentFactor, ventilation]
      - [EnvironmentFactor, humidity]
      - [Resource, robot]
      - [Task, welds]
      - [EnvironmentFactor, fenced cell]
    relations:
      - [welds, USES_RESOURCE, robot]
      - [welds, ENVIRONMENT, fenced cell]
    attributes:
      - [humidity, value_max, 0.6]
  - id: ho-mn-cables
    kind: maintenance_note
    text: |
      Inspect the cables of the robot every week. A worn cable must be replaced before the robot restarts.
    entities:
      - [Task, Inspect]
      - [ObjectEntity, cables|cable]
      - [Resource, robot]
      - [Task, replaced]
    relations:
      - [Inspect, OPERATES_ON, cables]
      - [replaced, OPERATES_ON, cable]
  - id: ho-mn-motor
    kind: maintenance_note
    text: |
      The elbow motor of the UR5 overheated at 80 °C. Replace the motor and calibrate the elbow joint afterwards.
    entities:
      - [Component, elbow]
      - [Component, motor]
      - [Resource, UR5]
      - [Task, Replace]
      - [Task, calibrate]
      - [Component, elbow joint]
    relations:
      - [UR5, HAS_COMPONENT, motor]
      - [motor, HAS_PROPERTY, Replace]
      - [elbow joint, HAS_PROPERTY, calibrate]
      - [Replace, PRECEDES, calibrate]
  - id: ho-mn-estop
    kind: maintenance_note
    text: |
      Test the emergency stop of the controller monthly. The light curtain of the cell was cleaned and checked.
    entities:
      - [Component, emergency stop]
      - [Component, controller]
      - [EnvironmentFactor, light curtain]
      - [TaskSpace, cell]
      - [Task, cleaned]
      - [Task, checked]
    relations:
      - [controller, HAS_COMPONENT, emergency stop]
  - id: ho-mn-spindle
    kind: maintenance_note
    text: |
      Maintenance of the CNC mill: grease the spindle and replace the coolant filter. The spindle requires a clean room.
    entities:
      - [TaskFunction, Maintenance]
      - [Resource, CNC mill]
      - [Task, grease]
      - [Component, spindle]
      - [Task, replace]
      - [EnvironmentFactor, clean room]
    relations:
      - [grease, HAS_FUNCTION, Maintenance]
      - [spindle, HAS_PROPERTY, grease]
      - [CNC mill, HAS_COMPONENT, spindle]
      - [spindle, ATTRIBUTE, clean room]
  - id: ho-bd-pack
    kind: battery_disassembly
    text: |
      Battery pack dismantling: first the vision system locates the screws on the lid. The nutrunner loosens the screws, then the gripper removes the lid.
    entities:
      - [ObjectEntity, Battery pack]
      - [TaskFunction, dismantling]
      - [Resource, vision system]
      - [Task, locates]
      - [ObjectEntity, screws]
      - [ObjectEntity, lid]
      - [Component, nutrunner]
      - [Task, loosens]
      - [Component, gripper]
      - [Task, removes]
    relations:
      - [locates, USES_RESOURCE, vision system]
      - [locates, OPERATES_ON, screws]
      - [nutrunner, HAS_PROPERTY, loosens]
      - [loosens, OPERATES_ON, screws]
      - [loosens, PRECEDES, removes]
      - [gripper, HAS_PROPERTY, removes]
      - [removes, OPERATES_ON, lid]
  - id: ho-bd-electrolyte
    kind: battery_disassembly
    text: |
      If electrolyte leaks from a pouch cell, neutralise the spill with a base before the robot picks the cell.
      The fume extraction must run during the disassembly.
    entities:
      - [ObjectEntity, electrolyte]
      - [ObjectEntity, pouch cell|cell]
      - [ObjectEntity, base]
      - [Resource, robot]
      - [Task, picks]
      - [EnvironmentFactor, fume extraction]
      - [TaskFunction, disassembly]
    relations:
      - [picks, USES_RESOURCE, robot]
      - [picks, OPERATES_ON, cell]
  - id: ho-bd-modules
    kind: battery_disassembly
    text: |
      Two UR5 robots disassemble the modules. The suction gripper lifts each module, which weighs 8 kg, and the second robot sorts the cells.
    entities:
      - [Resource, UR5]
      - [TaskFunction, disassemble]
      - [ObjectEntity, modules|module]
      - [Component, suction gripper]
      - [Task, lifts]
      - [Resource, robot]
      - [Task, sorts]
      - [ObjectEntity, cells]
    relations:
      - [suction gripper, HAS_PROPERTY, lifts]
      - [lifts, OPERATES_ON, module]
      - [sorts, USES_RESOURCE, robot]
      - [sorts, OPERATES_ON, cells]
    attributes:
      - [module, mass_kg, 8.0]
  - id: ho-bd-cutting
    kind: battery_disassembly
    text: |
      The cutter cuts the high-voltage cables after the pack voltage drops below 50 V. Cutting requires insulated tools and a safety distance of 0.5 m.
    entities:
      - [Component, cutter]
      - [Task, cuts|Cutting]
      - [ObjectEntity, high-voltage cables]
      - [EnvironmentFactor, pack voltage]
      - [Constraint, safety distance]
    relations:
      - [cutter, HAS_PROPERTY, cuts]
      - [cuts, OPERATES_ON, high-voltage cables]
      - [Cutting, REQUIREMENT, safety distance]
    attributes:
      - [pack voltage, value_max, 50.0]
      - [safety distance, min_distance_m, 0.5]
