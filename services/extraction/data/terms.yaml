# Curated manufacturing term list: one part of the domain term corpus of the
# knowledge extraction (section 3.1.1, Figure 3: "manufacturing domain knowledge and
# terms as the keyword corpus"). The other parts are the ontology's vocabulary and the
# names already in the graph (services/extraction/terms.py).
#
# Each entry is one sense: a canonical `name`, the IKG `label` it has, optional
# `variants` (other surface forms, matched case-insensitively on tokens) and, for a
# surface shared by several senses, `cues`: context words that select this sense
# (entity disambiguation). `kind` fills the node's `kind` property.
terms:
  # --- Resources (robots, machines, systems) -------------------------------------------
  - {label: Resource, name: UR5, kind: robot, variants: ["UR-5", "UR 5", "UR5 CB3", "UR5e"]}
  - {label: Resource, name: UR10, kind: robot, variants: ["UR-10", "UR 10", "UR10e"]}
  - {label: Resource, name: UR3, kind: robot, variants: ["UR-3", "UR 3", "UR3e"]}
  - {label: Resource, name: KUKA KR 6, kind: robot, variants: ["KR 6", "KR6", "KUKA KR6", "KR 6 R900"]}
  - {label: Resource, name: ABB IRB 1200, kind: robot, variants: ["IRB 1200", "IRB1200"]}
  - {label: Resource, name: Fanuc CRX-10iA, kind: robot, variants: ["CRX-10iA", "CRX 10iA"]}
  - {label: Resource, name: Franka Panda, kind: robot, variants: ["Panda", "Franka Emika Panda"]}
  - {label: Resource, name: robot arm, kind: robot, generic: true, variants: ["robot arms", "robotic arm", "robotic arms", "robot", "robots", "manipulator", "manipulators", "cobot", "cobots", "collaborative robot", "collaborative robots", "industrial robot", "industrial robots"]}
  - {label: Resource, name: CNC machine, kind: cnc, variants: ["CNC machines", "CNC mill", "milling machine", "CNC lathe", "lathe"]}
  - {label: Resource, name: 3D printer, kind: printer, variants: ["3D printers"]}
  - {label: Resource, name: vision system, kind: vision_system, variants: ["machine vision system", "vision systems", "camera system"]}
  - {label: Resource, name: conveyor, kind: conveyor, variants: ["conveyors", "conveyor belt", "belt conveyor"]}
  - {label: Resource, name: AGV, kind: agv, variants: ["AGVs", "automated guided vehicle", "mobile robot"]}
  - {label: Resource, name: tool changer, kind: tool_changer, variants: ["tool changer rack", "tool rack", "tool changers"]}
  - {label: Resource, name: screw feeder, kind: feeder, variants: ["screw feeders"]}
  - {label: Resource, name: torque wrench, kind: tool, variants: ["torque wrenches"]}
  # --- Components (parts of resources, tools) ------------------------------------------
  - {label: Component, name: base, kind: base, variants: ["robot base", "base joint", "mounting base"], cues: [robot, arm, joint, mount, mounted, bolt, bolted, table, floor, shoulder, flange, cable, ur5, ur10, manipulator, rotates]}
  - {label: Component, name: shoulder, kind: joint, variants: ["shoulder joint"]}
  - {label: Component, name: elbow, kind: joint, variants: ["elbow joint"]}
  - {label: Component, name: wrist 1, kind: joint, variants: ["wrist 1 joint", "wrist one"]}
  - {label: Component, name: wrist 2, kind: joint, variants: ["wrist 2 joint", "wrist two"]}
  - {label: Component, name: wrist 3, kind: joint, variants: ["wrist 3 joint", "wrist three"]}
  - {label: Component, name: wrist, kind: joint, variants: ["wrist joint", "wrist joints"]}
  - {label: Component, name: joint, kind: joint, variants: ["joints", "rotating joint", "rotating joints", "revolute joint"]}
  - {label: Component, name: tool flange, kind: flange, variants: ["flange", "tool flanges"]}
  - {label: Component, name: gripper, kind: end_effector, variants: ["grippers", "two-finger gripper", "parallel gripper", "end effector", "end-effector", "end effectors"]}
  - {label: Component, name: vacuum gripper, kind: end_effector, variants: ["suction gripper", "suction cup", "suction cups", "vacuum cup", "vacuum cups"]}
  - {label: Component, name: screwdriver, kind: tool, variants: ["electric screwdriver", "screwdrivers", "nutrunner", "nut runner", "screwing tool"]}
  - {label: Component, name: cable cutter, kind: tool, variants: ["insulated cable cutter", "cutter", "cutters", "cutting tool"]}
  - {label: Component, name: camera, kind: sensor, variants: ["cameras", "3D camera", "overhead camera", "stereo camera"]}
  - {label: Component, name: force torque sensor, kind: sensor, variants: ["force/torque sensor", "F/T sensor", "force sensor", "torque sensor"]}
  - {label: Component, name: motor, kind: actuator, variants: ["motors", "servo motor", "servo motors", "drive motor"]}
  - {label: Component, name: gearbox, kind: transmission, variants: ["gearboxes", "harmonic drive", "gear"]}
  - {label: Component, name: brake, kind: brake, variants: ["brakes", "joint brake"]}
  - {label: Component, name: encoder, kind: sensor, variants: ["encoders", "joint encoder"]}
  - {label: Component, name: controller, kind: controller, variants: ["control box", "robot controller", "controllers"]}
  - {label: Component, name: teach pendant, kind: interface, variants: ["pendant"]}
  - {label: Component, name: spindle, kind: spindle, variants: ["spindles"]}
  - {label: Component, name: emergency stop, kind: safety, variants: ["e-stop", "emergency stop button"]}
  # --- Object entities (workpieces, battery parts, materials) --------------------------
  - {label: ObjectEntity, name: battery pack, kind: battery, variants: ["battery packs", "EV battery pack", "EV battery", "battery", "batteries", "traction battery"]}
  - {label: ObjectEntity, name: battery module, kind: battery, variants: ["battery modules", "module", "modules"]}
  - {label: ObjectEntity, name: battery cell, kind: battery, variants: ["battery cells", "pouch cell", "pouch cells", "cylindrical cell", "cylindrical cells"]}
  - {label: ObjectEntity, name: cover, kind: housing, variants: ["pack cover", "lid", "top cover", "battery cover", "covers", "housing cover"]}
  - {label: ObjectEntity, name: housing, kind: housing, variants: ["pack housing", "casing", "enclosure"]}
  - {label: ObjectEntity, name: screw, kind: fastener, variants: ["screws", "cover screw", "cover screws", "M6 screw", "M6 screws", "bolt", "bolts", "fastener", "fasteners"]}
  - {label: ObjectEntity, name: nut, kind: fastener, variants: ["nuts"]}
  - {label: ObjectEntity, name: cable, kind: cable, variants: ["cables", "sense cable", "sense cables", "wire", "wires", "wiring harness", "harness", "high-voltage cable", "high-voltage cables"]}
  - {label: ObjectEntity, name: busbar, kind: conductor, variants: ["busbars", "bus bar", "bus bars"]}
  - {label: ObjectEntity, name: connector, kind: connector, variants: ["connectors", "plug", "plugs"]}
  - {label: ObjectEntity, name: terminal, kind: conductor, variants: ["terminals", "high-voltage terminal", "high-voltage terminals"]}
  - {label: ObjectEntity, name: cooling plate, kind: thermal, variants: ["cooling plates", "cold plate"]}
  - {label: ObjectEntity, name: battery management system, kind: electronics, variants: ["BMS"]}
  - {label: ObjectEntity, name: workpiece, kind: workpiece, variants: ["workpieces"]}
  - {label: ObjectEntity, name: part, kind: workpiece, variants: ["parts"]}
  - {label: ObjectEntity, name: electrolyte, kind: material}
  - {label: ObjectEntity, name: base, kind: chemical, variants: ["alkaline base", "bases"], cues: [acid, acids, electrolyte, chemical, chemicals, neutralise, neutralize, neutralised, solution, ph, alkaline, spill, spills, leak, leaking, corrosive, lye]}
  - {label: ObjectEntity, name: acid, kind: chemical, variants: ["acids"]}
  - {label: ObjectEntity, name: adhesive, kind: material, variants: ["glue", "thermal paste"]}
  - {label: ObjectEntity, name: pallet, kind: carrier, variants: ["pallets", "tray", "trays", "bin", "bins", "sorting bin", "sorting bins"]}
  - {label: ObjectEntity, name: target pose, kind: target, variants: ["target poses", "target", "targets", "goal pose"]}
  - {label: ObjectEntity, name: aluminium, kind: material, variants: ["aluminum"]}
  - {label: ObjectEntity, name: steel, kind: material, variants: ["stainless steel"]}
  # --- Tasks (operations; verb forms since the blank pipeline has no lemmatizer) -------
  - {label: Task, name: Pick, kind: pick, variants: ["picks", "picking", "picked", "pick up", "picks up", "grasp", "grasps", "grasping", "grasped"]}
  - {label: Task, name: Place, kind: place, variants: ["places", "placing", "placed", "put down", "puts down", "deposit", "deposits"]}
  - {label: Task, name: Unscrew, kind: unscrew, variants: ["unscrews", "unscrewing", "unscrewed", "loosen", "loosens", "loosening"]}
  - {label: Task, name: Tighten, kind: screw, variants: ["screwing", "tightens", "tightening", "tightened", "fasten", "fastens", "fastening"]}
  - {label: Task, name: Remove, kind: remove, variants: ["removes", "removing", "removed", "removal", "detach", "detaches", "detaching", "take off", "takes off"]}
  - {label: Task, name: Lift, kind: lift, variants: ["lifts", "lifting", "lifted", "raise", "raises", "raising"]}
  - {label: Task, name: Cut, kind: cut, variants: ["cuts", "cutting", "snip", "snips"]}
  - {label: Task, name: Disconnect, kind: disconnect, variants: ["disconnects", "disconnecting", "disconnected", "unplug", "unplugs", "unplugging"]}
  - {label: Task, name: Reach, kind: reach, variants: ["reaches", "reaching"], cues: [target, targets, pose, poses, goal, move, moves], cue_required: true}
  - {label: Task, name: Rotate, kind: rotate, variants: ["rotates", "rotating", "rotated", "turn", "turns", "turning"]}
  - {label: Task, name: Move, kind: move, variants: ["moves", "moving", "moved", "transport", "transported", "transports", "transporting", "carry", "carries"]}
  - {label: Task, name: Hold, kind: hold, variants: ["holds", "holding", "held", "clamp", "clamps", "clamping", "clamped"]}
  - {label: Task, name: Insert, kind: insert, variants: ["inserts", "inserting", "inserted"]}
  - {label: Task, name: Inspect, kind: inspect, variants: ["inspects", "inspecting", "inspected", "inspection", "check", "checks", "checking", "checked"]}
  - {label: Task, name: Locate, kind: locate, variants: ["locates", "locating", "located", "detect", "detects", "detecting", "detected", "localise", "localises", "localize", "localizes"]}
  - {label: Task, name: Sort, kind: sort, variants: ["sorts", "sorting", "sorted"]}
  - {label: Task, name: Discharge, kind: discharge, variants: ["discharges", "discharging", "discharged"]}
  - {label: Task, name: Weld, kind: weld, variants: ["welds", "welded"]}
  - {label: Task, name: Clean, kind: clean, variants: ["cleans", "cleaning", "cleaned", "wipe", "wipes"]}
  - {label: Task, name: Calibrate, kind: calibrate, variants: ["calibrates", "calibrating", "calibrated", "calibration"]}
  - {label: Task, name: Lubricate, kind: lubricate, variants: ["lubricates", "lubricating", "lubrication", "lubricated", "grease", "greasing"]}
  - {label: Task, name: Replace, kind: replace, variants: ["replaces", "replacing", "replaced", "replacement", "exchange", "exchanging"]}
  - {label: Task, name: Avoid collision, kind: avoid_collision, variants: ["avoid collisions", "avoids collisions", "collision avoidance", "avoiding collisions"]}
  # --- Task functions (usages) ---------------------------------------------------------
  - {label: TaskFunction, name: Disassembly, kind: disassembly, variants: ["disassembling", "dismantling", "dismantle", "disassemble"]}
  - {label: TaskFunction, name: Assembly, kind: assembly, variants: ["assembling", "assemble"]}
  - {label: TaskFunction, name: Recycling, kind: recycling, variants: ["recycle"]}
  - {label: TaskFunction, name: Welding, kind: welding}
  - {label: TaskFunction, name: Painting, kind: painting}
  - {label: TaskFunction, name: Machining, kind: machining, variants: ["milling", "drilling"]}
  - {label: TaskFunction, name: Maintenance, kind: maintenance, variants: ["preventive maintenance", "servicing"]}
  - {label: TaskFunction, name: Palletising, kind: palletising, variants: ["palletizing"]}
  - {label: TaskFunction, name: Positioning, kind: positioning}
  # --- Environment factors --------------------------------------------------------------
  - {label: EnvironmentFactor, name: temperature, kind: temperature, variants: ["ambient temperature", "operating temperature", "cell temperature", "temperatures"]}
  - {label: EnvironmentFactor, name: humidity, kind: humidity, variants: ["relative humidity"]}
  - {label: EnvironmentFactor, name: lighting, kind: lighting, variants: ["illumination", "light"]}
  - {label: EnvironmentFactor, name: dust, kind: contamination, variants: ["dusty environment"]}
  - {label: EnvironmentFactor, name: noise, kind: noise, variants: ["noise level"]}
  - {label: EnvironmentFactor, name: ventilation, kind: ventilation, variants: ["fume extraction", "exhaust"]}
  - {label: EnvironmentFactor, name: high-voltage isolation, kind: safety, variants: ["insulation", "isolation", "high voltage isolation"]}
  - {label: EnvironmentFactor, name: voltage, kind: electrical, variants: ["pack voltage", "residual voltage", "state of charge"]}
  - {label: EnvironmentFactor, name: vibration, kind: vibration}
  - {label: EnvironmentFactor, name: clean room, kind: location, variants: ["cleanroom"]}
  - {label: EnvironmentFactor, name: safety fence, kind: safety, variants: ["fenced cell", "fence", "light curtain", "light curtains"]}
  # --- Object templates ----------------------------------------------------------------
  - {label: ObjectTemplate, name: size, kind: size, variants: ["dimensions", "bounding box"]}
  - {label: ObjectTemplate, name: shape, kind: shape, variants: ["geometry"]}
  # --- Task spaces ---------------------------------------------------------------------
  - {label: TaskSpace, name: workspace, kind: workspace, variants: ["workspaces", "work envelope", "working envelope", "work cell", "workcell", "cell"], cues: [robot, robots, arm, arms, shared, crowded, compact, share, overlap, layout, envelope]}
  - {label: TaskSpace, name: observation radius, kind: radius, variants: ["sensing radius"]}
  - {label: TaskSpace, name: field of view, kind: view, variants: ["camera field of view"]}
  # "cell" alone is a work cell unless battery words are around it.
  - {label: ObjectEntity, name: battery cell, kind: battery, variants: ["cell", "cells"], cues: [battery, batteries, pouch, cylindrical, module, modules, voltage, lithium, electrolyte, pack], cue_required: true}
  # --- Constraints ---------------------------------------------------------------------
  - {label: Constraint, name: payload limit, kind: payload_limit, variants: ["payload limits", "maximum payload limit"]}
  - {label: Constraint, name: safety distance, kind: safety_distance, variants: ["minimum distance", "safety distances", "clearance"]}
  - {label: Constraint, name: collision, kind: other, variants: ["collisions"]}
