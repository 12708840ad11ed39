# Open-vocabulary set: written before the open-vocabulary extraction existed, from
# vocabulary the term list (services/extraction/data/terms.yaml) does not hold: joints,
# tools, consumables, fixtures, workpieces and process parameters, with angular speeds,
# temperatures, repeatabilities and "within X of" distances. Frozen: its sha256 is
# recorded in tests/extraction/test_open_vocab_set.py. Nothing may be changed here to fit
# the extractor; a correction of an annotation error changes the digest and says so in
# its commit.
#
# Annotation follows README.md, plus: joints and axes ("axis 4", "forearm") and fixtures
# (jigs, clamps, vises, locating pins) are Component; consumables (shielding gas, wire,
# sealant, grease, coolant) are ObjectEntity; a process parameter (welding current,
# tightening torque, spindle speed, preheat temperature) is an EnvironmentFactor whose
# value is in SI (A, kg*m^2/s^2 for N*m, Pa, rad/s, m/s, m^3/s, K, s); "within X of Y" is
# a Constraint written "within X" with max_distance_m; a joint's own speed or range is on
# the joint (Component max_speed_deg_s, joint_range_deg). A verb is a Task when it
# does something to something ("tilts the workpiece"), not when it states a spec ("axis
# 1 rotates at up to 300 °/s", "carries 600 kg"), nor structure ("carries a clamp"). A
# task done to a component is that component's: [component, HAS_PROPERTY, task]
# (OPERATES_ON takes an ObjectEntity). Points and surfaces that are only references
# ("the bin centre") are not entities.
documents:
  - id: ov-spec-kr10
    kind: spec_sheet
    text: |
      KUKA KR 10 R1100 data sheet.
      The KR 10 R1100 has a rated payload of 10 kg, a maximum reach of 1101 mm and a pose repeatability of ±0.02 mm.
      Axis 1 rotates at up to 300 °/s and axis 6 at up to 615 °/s.
    entities:
      - [Resource, KUKA KR 10 R1100|KR 10 R1100]
      - [Component, axis 1]
      - [Component, axis 6]
    attributes:
      - [KR 10 R1100, payload_kg, 10.0]
      - [KR 10 R1100, reach_mm, 1101.0]
      - [KR 10 R1100, repeatability_mm, 0.02]
      - [axis 1, max_speed_deg_s, 300.0]
      - [axis 6, max_speed_deg_s, 615.0]
  - id: ov-spec-yaskawa
    kind: spec_sheet
    text: |
      The Yaskawa GP8 is a compact handling robot with a payload of 8 kg and a reach of 727 mm.
      Its repeatability is ±0.01 mm.
      The forearm and the upper arm are cast aluminium.
    entities:
      - [Resource, Yaskawa GP8]
      - [Resource, handling robot|compact handling robot]
      - [Component, forearm]
      - [Component, upper arm]
      - [ObjectEntity, aluminium|cast aluminium]
    attributes:
      - [Yaskawa GP8, payload_kg, 8.0]
      - [Yaskawa GP8, reach_mm, 727.0]
      - [Yaskawa GP8, repeatability_mm, 0.01]
  - id: ov-spec-joint-speeds
    kind: spec_sheet
    text: |
      Joint speeds of the Doosan M1013: the shoulder joint turns at 120 deg/s, the elbow joint at 150 deg/s and the wrist roll at 225 deg/s.
      The base axis has a range of ±360°.
    entities:
      - [Resource, Doosan M1013]
      - [Component, shoulder joint]
      - [Component, elbow joint]
      - [Component, wrist roll]
      - [Component, base axis]
    attributes:
      - [shoulder joint, max_speed_deg_s, 120.0]
      - [elbow joint, max_speed_deg_s, 150.0]
      - [wrist roll, max_speed_deg_s, 225.0]
      - [base axis, joint_range_deg, 360.0]
  - id: ov-spec-scara
    kind: spec_sheet
    text: |
      Epson T6 SCARA robot. The robot weighs 22 kg and has four axes.
      The ball screw spline moves the quill over a stroke of 200 mm, and joint 4 rotates at up to 2200 degrees per second.
    entities:
      - [Resource, Epson T6]
      - [Resource, SCARA robot|robot]
      - [Component, ball screw spline]
      - [Task, moves]
      - [Component, quill]
      - [Component, joint 4]
    relations:
      - [Epson T6, HAS_COMPONENT, ball screw spline]
      - [ball screw spline, HAS_PROPERTY, moves]
    attributes:
      - [robot, weight_kg, 22.0]
      - [Epson T6, dof, 4]
      - [joint 4, max_speed_deg_s, 2200.0]
  - id: ov-spec-delta
    kind: spec_sheet
    text: |
      The delta picker handles up to 3 kg at 150 picks per minute.
      Its carbon-fibre parallel arms connect the travelling plate to three servo drives, and the travelling plate carries a rotary axis with 3000 °/s.
    entities:
      - [Resource, delta picker]
      - [Component, parallel arms|carbon-fibre parallel arms]
      - [Component, travelling plate]
      - [Component, servo drives]
      - [Component, rotary axis]
    relations:
      - [delta picker, HAS_COMPONENT, parallel arms]
      - [travelling plate, HAS_COMPONENT, rotary axis]
    attributes:
      - [delta picker, payload_kg, 3.0]
      - [rotary axis, max_speed_deg_s, 3000.0]
  - id: ov-spec-torch
    kind: spec_sheet
    text: |
      The water-cooled welding torch is rated for 400 A at 100 % duty cycle.
      The torch neck is bent 45° and the contact tip takes 1.2 mm wire.
      Coolant temperature must stay below 40 °C.
    entities:
      - [Component, welding torch|water-cooled welding torch|torch]
      - [Component, torch neck]
      - [Component, contact tip]
      - [ObjectEntity, wire]
      - [EnvironmentFactor, coolant temperature]
    relations:
      - [welding torch, HAS_COMPONENT, torch neck]
    attributes:
      - [coolant temperature, value_max, 313.15]
  - id: ov-spec-screwdriver
    kind: spec_sheet
    text: |
      The servo screwdriver delivers a tightening torque from 0.5 to 12 N·m.
      It accepts hex bits and a vacuum nosepiece that holds the screw before it is driven.
    entities:
      - [Component, servo screwdriver]
      - [EnvironmentFactor, tightening torque]
      - [Component, hex bits]
      - [Component, vacuum nosepiece]
      - [Task, holds]
      - [ObjectEntity, screw]
      - [Task, driven]
    relations:
      - [vacuum nosepiece, HAS_PROPERTY, holds]
      - [holds, OPERATES_ON, screw]
      - [driven, OPERATES_ON, screw]
    attributes:
      - [tightening torque, value_min, 0.5]
      - [tightening torque, value_max, 12.0]
  - id: ov-spec-spindle
    kind: spec_sheet
    text: |
      The deburring spindle runs at 40000 rpm and weighs 1.8 kg.
      A compliant holder keeps the burr in contact with the edge at a contact force of 20 N.
    entities:
      - [Component, deburring spindle]
      - [Component, compliant holder]
      - [Component, burr]
      - [ObjectEntity, edge]
      - [EnvironmentFactor, contact force]
    attributes:
      - [deburring spindle, mass_kg, 1.8]
      - [contact force, value, 20.0]
  - id: ov-spec-camera
    kind: spec_sheet
    text: |
      The laser line scanner measures the seam profile at 2 kHz.
      It must be mounted within 150 mm of the torch tip, and its lens is protected by a cover glass.
    entities:
      - [Component, laser line scanner]
      - [Task, measures]
      - [ObjectTemplate, seam profile]
      - [Constraint, within 150 mm]
      - [Component, torch tip]
      - [Component, lens]
      - [Component, cover glass]
    relations:
      - [laser line scanner, HAS_PROPERTY, measures]
      - [laser line scanner, CONSTRAINED_BY, within 150 mm]
    attributes:
      - [within 150 mm, max_distance_m, 0.15]
  - id: ov-spec-gantry
    kind: spec_sheet
    text: |
      The three-axis gantry has a repeatability of 0.05 mm over a stroke of 2 m.
      Its Z-axis carries a pneumatic clamp and travels at 1.5 m/s.
    entities:
      - [Resource, gantry|three-axis gantry]
      - [Component, Z-axis]
      - [Component, pneumatic clamp]
    relations:
      - [gantry, HAS_COMPONENT, Z-axis]
      - [Z-axis, HAS_COMPONENT, pneumatic clamp]
    attributes:
      - [gantry, repeatability_mm, 0.05]
  - id: ov-spec-positioner
    kind: spec_sheet
    text: |
      The two-axis welding positioner tilts the workpiece by ±135° and rotates it at 180°/s.
      The faceplate carries a clamping fixture for loads up to 250 kg.
    entities:
      - [Resource, welding positioner|two-axis welding positioner]
      - [Task, tilts]
      - [ObjectEntity, workpiece]
      - [Task, rotates]
      - [Component, faceplate]
      - [Component, clamping fixture]
    relations:
      - [tilts, OPERATES_ON, workpiece]
      - [tilts, USES_RESOURCE, welding positioner]
      - [rotates, USES_RESOURCE, welding positioner]
      - [faceplate, HAS_COMPONENT, clamping fixture]
    attributes:
      - [welding positioner, joint_range_deg, 135.0]
      - [welding positioner, max_speed_deg_s, 180.0]
      - [welding positioner, payload_kg, 250.0]
  - id: ov-spec-dispenser
    kind: spec_sheet
    text: |
      The volumetric dispenser applies a bead of polyurethane sealant 4 mm wide.
      The cartridge heater keeps the sealant temperature between 30 and 45 °C.
    entities:
      - [Component, volumetric dispenser|dispenser]
      - [Task, applies]
      - [ObjectEntity, bead|bead of polyurethane sealant]
      - [ObjectEntity, polyurethane sealant|sealant]
      - [Component, cartridge heater]
      - [EnvironmentFactor, sealant temperature]
    relations:
      - [volumetric dispenser, HAS_PROPERTY, applies]
      - [applies, OPERATES_ON, bead]
    attributes:
      - [sealant temperature, value_min, 303.15]
      - [sealant temperature, value_max, 318.15]
  - id: ov-wi-mig-welding
    kind: work_instruction
    text: |
      Welding the bracket: clamp the bracket in the welding jig and check the shielding gas.
      Set the welding current to 180 A and the wire feed speed to 8 m/min.
      The torch must stay within 15 mm of the seam.
    entities:
      - [TaskFunction, Welding]
      - [ObjectEntity, bracket]
      - [Task, clamp]
      - [Component, welding jig]
      - [Task, check]
      - [ObjectEntity, shielding gas]
      - [EnvironmentFactor, welding current]
      - [EnvironmentFactor, wire feed speed]
      - [Component, torch]
      - [Constraint, within 15 mm]
      - [ObjectEntity, seam]
    relations:
      - [clamp, OPERATES_ON, bracket]
      - [check, OPERATES_ON, shielding gas]
      - [torch, CONSTRAINED_BY, within 15 mm]
    attributes:
      - [welding current, value, 180.0]
      - [wire feed speed, value, 0.133333]
      - [within 15 mm, max_distance_m, 0.015]
  - id: ov-wi-gas
    kind: work_instruction
    text: |
      Open the argon cylinder and set the gas flow rate to 15 l/min.
      Replace the gas nozzle when spatter covers the diffuser.
    entities:
      - [Task, Open]
      - [ObjectEntity, argon cylinder]
      - [EnvironmentFactor, gas flow rate]
      - [Task, Replace]
      - [Component, gas nozzle]
      - [ObjectEntity, spatter]
      - [Component, diffuser]
    relations:
      - [Open, OPERATES_ON, argon cylinder]
      - [gas nozzle, HAS_PROPERTY, Replace]
    attributes:
      - [gas flow rate, value, 0.00025]
  - id: ov-wi-preheat
    kind: work_instruction
    text: |
      Preheat the steel flange to 150 °C before welding.
      The interpass temperature must not exceed 250 °C.
    entities:
      - [Task, Preheat]
      - [ObjectEntity, steel flange|flange]
      - [TaskFunction, welding]
      - [EnvironmentFactor, interpass temperature]
    relations:
      - [Preheat, OPERATES_ON, steel flange]
    attributes:
      - [interpass temperature, value_max, 523.15]
  - id: ov-wi-deburr
    kind: work_instruction
    text: |
      The robot deburrs the gear housing with a carbide burr.
      Feed rate is 20 mm/s along every edge, and the spindle speed is 30000 rpm.
    entities:
      - [Resource, robot]
      - [Task, deburrs]
      - [ObjectEntity, gear housing]
      - [Component, carbide burr]
      - [EnvironmentFactor, feed rate]
      - [ObjectEntity, edge]
      - [EnvironmentFactor, spindle speed]
    relations:
      - [deburrs, USES_RESOURCE, robot]
      - [deburrs, OPERATES_ON, gear housing]
      - [carbide burr, HAS_PROPERTY, deburrs]
    attributes:
      - [feed rate, value, 0.02]
      - [spindle speed, value, 3141.5927]
  - id: ov-wi-grinding
    kind: work_instruction
    text: |
      Grinding of the weld seam: the robot presses the flap disc against the seam with 40 N.
      Change the flap disc after 30 parts.
    entities:
      - [TaskFunction, Grinding]
      - [ObjectEntity, weld seam|seam]
      - [Resource, robot]
      - [Task, presses]
      - [Component, flap disc]
      - [Task, Change]
      - [ObjectEntity, parts]
    relations:
      - [presses, USES_RESOURCE, robot]
      - [presses, OPERATES_ON, seam]
      - [flap disc, HAS_PROPERTY, Change]
  - id: ov-wi-polishing
    kind: work_instruction
    text: |
      For polishing, load the faucet body into the collet chuck.
      The robot guides it along the buffing wheel while the polishing compound is sprayed every 20 s.
    entities:
      - [TaskFunction, polishing]
      - [Task, load]
      - [ObjectEntity, faucet body]
      - [Component, collet chuck]
      - [Resource, robot]
      - [Task, guides]
      - [Component, buffing wheel]
      - [ObjectEntity, polishing compound]
    relations:
      - [load, OPERATES_ON, faucet body]
      - [guides, USES_RESOURCE, robot]
      - [guides, OPERATES_ON, faucet body]
  - id: ov-wi-peg
    kind: work_instruction
    text: |
      The gripper inserts the peg into the hole with a clearance of 0.02 mm.
      The force sensor stops the insertion when the contact force exceeds 30 N.
    entities:
      - [Component, gripper]
      - [Task, inserts]
      - [ObjectEntity, peg]
      - [ObjectEntity, hole]
      - [Component, force sensor]
      - [Task, stops]
      - [EnvironmentFactor, contact force]
    relations:
      - [gripper, HAS_PROPERTY, inserts]
      - [inserts, OPERATES_ON, peg]
      - [force sensor, HAS_PROPERTY, stops]
    attributes:
      - [contact force, value_min, 30.0]
  - id: ov-wi-press-fit
    kind: work_instruction
    text: |
      Press-fitting the bearing: place the shaft in the V-block and align the bearing with the locating pin.
      The servo press applies at most 5 kN.
    entities:
      - [Task, Press-fitting]
      - [ObjectEntity, bearing]
      - [Task, place]
      - [ObjectEntity, shaft]
      - [Component, V-block]
      - [Task, align]
      - [Component, locating pin]
      - [Resource, servo press]
      - [Task, applies]
    relations:
      - [Press-fitting, OPERATES_ON, bearing]
      - [place, OPERATES_ON, shaft]
      - [align, OPERATES_ON, bearing]
      - [applies, USES_RESOURCE, servo press]
  - id: ov-wi-screwing
    kind: work_instruction
    text: |
      The nutrunner tightens the four wheel nuts to 120 N·m in a star pattern.
      A socket extension reaches the recessed nuts on the hub.
    entities:
      - [Component, nutrunner]
      - [Task, tightens]
      - [ObjectEntity, wheel nuts]
      - [Component, socket extension]
      - [ObjectEntity, recessed nuts|nuts]
      - [ObjectEntity, hub]
    relations:
      - [nutrunner, HAS_PROPERTY, tightens]
      - [tightens, OPERATES_ON, wheel nuts]
  - id: ov-wi-gluing
    kind: work_instruction
    text: |
      Clean the windscreen flange with primer before gluing.
      The robot dispenses a triangular bead of adhesive through the heated nozzle, and the glass is set within 8 minutes.
    entities:
      - [Task, Clean]
      - [ObjectEntity, windscreen flange]
      - [ObjectEntity, primer]
      - [TaskFunction, gluing]
      - [Resource, robot]
      - [Task, dispenses]
      - [ObjectEntity, bead|triangular bead]
      - [ObjectEntity, adhesive]
      - [Component, heated nozzle|nozzle]
      - [ObjectEntity, glass]
      - [Task, set]
    relations:
      - [Clean, OPERATES_ON, windscreen flange]
      - [dispenses, USES_RESOURCE, robot]
      - [dispenses, OPERATES_ON, bead]
      - [set, OPERATES_ON, glass]
  - id: ov-wi-curing
    kind: work_instruction
    text: |
      Cure the bonded panel in the oven at a curing temperature of 80 °C for 20 min.
      The panel must cool below 35 °C before the robot unloads it.
    entities:
      - [Task, Cure]
      - [ObjectEntity, bonded panel|panel]
      - [Resource, oven]
      - [EnvironmentFactor, curing temperature]
      - [Resource, robot]
      - [Task, unloads]
    relations:
      - [Cure, OPERATES_ON, bonded panel]
      - [Cure, REQUIREMENT, curing temperature]
      - [unloads, USES_RESOURCE, robot]
      - [unloads, OPERATES_ON, panel]
    attributes:
      - [curing temperature, value, 353.15]
  - id: ov-wi-drilling
    kind: work_instruction
    text: |
      The drilling end effector drills the rivet holes in the wing skin.
      A pressure foot clamps the skin against the drilling template, and the swarf is removed by the vacuum hose.
    entities:
      - [Component, drilling end effector|end effector]
      - [Task, drills]
      - [ObjectEntity, rivet holes]
      - [ObjectEntity, wing skin|skin]
      - [Component, pressure foot]
      - [Task, clamps]
      - [Component, drilling template]
      - [ObjectEntity, swarf]
      - [Task, removed]
      - [Component, vacuum hose]
    relations:
      - [drilling end effector, HAS_PROPERTY, drills]
      - [drills, OPERATES_ON, rivet holes]
      - [pressure foot, HAS_PROPERTY, clamps]
      - [clamps, OPERATES_ON, skin]
      - [removed, OPERATES_ON, swarf]
      - [vacuum hose, HAS_PROPERTY, removed]
  - id: ov-wi-riveting
    kind: work_instruction
    text: |
      The riveting tool sets blind rivets in the aluminium bracket.
      Keep the nose piece within 2 mm of the rivet head, and empty the mandrel collector every shift.
    entities:
      - [Component, riveting tool]
      - [Task, sets]
      - [ObjectEntity, blind rivets]
      - [ObjectEntity, aluminium bracket|bracket]
      - [Component, nose piece]
      - [Constraint, within 2 mm]
      - [ObjectEntity, rivet head]
      - [Task, empty]
      - [Component, mandrel collector]
    relations:
      - [riveting tool, HAS_PROPERTY, sets]
      - [sets, OPERATES_ON, blind rivets]
      - [nose piece, CONSTRAINED_BY, within 2 mm]
      - [mandrel collector, HAS_PROPERTY, empty]
    attributes:
      - [within 2 mm, max_distance_m, 0.002]
  - id: ov-wi-crimping
    kind: work_instruction
    text: |
      The crimping tool crimps the ring terminal onto the stripped lead.
      The crimp height must be 1.6 mm; check it with the micrometer after every 50 crimps.
    entities:
      - [Component, crimping tool]
      - [Task, crimps]
      - [ObjectEntity, ring terminal]
      - [ObjectEntity, stripped lead|lead]
      - [EnvironmentFactor, crimp height]
      - [Task, check]
      - [Component, micrometer]
    relations:
      - [crimping tool, HAS_PROPERTY, crimps]
      - [crimps, OPERATES_ON, ring terminal]
      - [micrometer, HAS_PROPERTY, check]
    attributes:
      - [crimp height, value, 0.0016]
  - id: ov-wi-sanding
    kind: work_instruction
    text: |
      The random orbital sander smooths the primed bumper with a P400 abrasive pad.
      The pad is changed automatically at the pad station.
    entities:
      - [Component, random orbital sander|sander]
      - [Task, smooths]
      - [ObjectEntity, primed bumper|bumper]
      - [ObjectEntity, abrasive pad|P400 abrasive pad|pad]
      - [Task, changed]
      - [TaskSpace, pad station]
    relations:
      - [random orbital sander, HAS_PROPERTY, smooths]
      - [smooths, OPERATES_ON, bumper]
      - [changed, OPERATES_ON, pad]
  - id: ov-wi-painting
    kind: work_instruction
    text: |
      The paint robot sprays the base coat with a rotary bell atomiser at 45000 rpm.
      Booth temperature stays between 20 and 26 °C and the bell cup is cleaned after each body.
    entities:
      - [Resource, paint robot]
      - [Task, sprays]
      - [ObjectEntity, base coat]
      - [Component, rotary bell atomiser|atomiser]
      - [EnvironmentFactor, booth temperature]
      - [Component, bell cup]
      - [Task, cleaned]
      - [ObjectEntity, body]
    relations:
      - [sprays, USES_RESOURCE, paint robot]
      - [sprays, OPERATES_ON, base coat]
      - [rotary bell atomiser, HAS_PROPERTY, sprays]
      - [bell cup, HAS_PROPERTY, cleaned]
    attributes:
      - [booth temperature, value_min, 293.15]
      - [booth temperature, value_max, 299.15]
  - id: ov-wi-machine-tending
    kind: work_instruction
    text: |
      The cobot loads raw billets into the lathe chuck and unloads the finished shafts onto the outfeed rack.
      Coolant must be switched off while the door is open.
    entities:
      - [Resource, cobot]
      - [Task, loads]
      - [ObjectEntity, raw billets|billets]
      - [Component, lathe chuck]
      - [Task, unloads]
      - [ObjectEntity, finished shafts|shafts]
      - [ObjectEntity, outfeed rack]
      - [ObjectEntity, Coolant]
      - [Component, door]
    relations:
      - [loads, USES_RESOURCE, cobot]
      - [loads, OPERATES_ON, raw billets]
      - [unloads, USES_RESOURCE, cobot]
      - [unloads, OPERATES_ON, finished shafts]
      - [loads, PRECEDES, unloads]
  - id: ov-wi-tool-change
    kind: work_instruction
    text: |
      Before the deburring job the robot picks up the spindle from the tool stand.
      The quick-change coupling locks with 6 bar of compressed air.
    entities:
      - [TaskFunction, deburring]
      - [Resource, robot]
      - [Task, picks up]
      - [Component, spindle]
      - [Component, tool stand]
      - [Component, quick-change coupling]
      - [Task, locks]
      - [EnvironmentFactor, compressed air]
    relations:
      - [picks up, USES_RESOURCE, robot]
      - [spindle, HAS_PROPERTY, picks up]
      - [quick-change coupling, HAS_PROPERTY, locks]
      - [locks, REQUIREMENT, compressed air]
    attributes:
      - [compressed air, value, 600000.0]
  - id: ov-wi-palletising
    kind: work_instruction
    text: |
      The layer gripper picks a full layer of cartons from the infeed conveyor.
      Slip sheets are placed between the layers by the sheet dispenser.
    entities:
      - [Component, layer gripper]
      - [Task, picks]
      - [ObjectEntity, cartons]
      - [Resource, infeed conveyor|conveyor]
      - [ObjectEntity, slip sheets]
      - [Task, placed]
      - [Component, sheet dispenser]
    relations:
      - [layer gripper, HAS_PROPERTY, picks]
      - [picks, OPERATES_ON, cartons]
      - [placed, OPERATES_ON, slip sheets]
      - [sheet dispenser, HAS_PROPERTY, placed]
  - id: ov-wi-bin-picking
    kind: work_instruction
    text: |
      The 3D sensor locates the castings in the bin, and the magnetic gripper picks one at a time.
      Pick poses must lie within 400 mm of the bin centre.
    entities:
      - [Component, 3D sensor]
      - [Task, locates]
      - [ObjectEntity, castings]
      - [ObjectEntity, bin]
      - [Component, magnetic gripper]
      - [Task, picks]
      - [ObjectEntity, Pick poses]
      - [Constraint, within 400 mm]
    relations:
      - [3D sensor, HAS_PROPERTY, locates]
      - [locates, OPERATES_ON, castings]
      - [magnetic gripper, HAS_PROPERTY, picks]
      - [picks, OPERATES_ON, castings]
      - [Pick poses, REQUIREMENT, within 400 mm]
    attributes:
      - [within 400 mm, max_distance_m, 0.4]
  - id: ov-wi-soldering
    kind: work_instruction
    text: |
      The soldering robot feeds solder wire to the soldering iron tip.
      Tip temperature is 350 °C, and the flux residue is removed with isopropyl alcohol.
    entities:
      - [Resource, soldering robot]
      - [Task, feeds]
      - [ObjectEntity, solder wire]
      - [Component, soldering iron tip|soldering iron]
      - [EnvironmentFactor, Tip temperature]
      - [ObjectEntity, flux residue]
      - [Task, removed]
      - [ObjectEntity, isopropyl alcohol]
    relations:
      - [feeds, USES_RESOURCE, soldering robot]
      - [feeds, OPERATES_ON, solder wire]
      - [removed, OPERATES_ON, flux residue]
    attributes:
      - [Tip temperature, value, 623.15]
  - id: ov-wi-bending
    kind: work_instruction
    text: |
      The robot feeds the sheet-metal blank into the press brake.
      The back gauge positions the blank to within 0.1 mm, and the punch bends it to 90°.
    entities:
      - [Resource, robot]
      - [Task, feeds]
      - [ObjectEntity, sheet-metal blank|blank]
      - [Resource, press brake]
      - [Component, back gauge]
      - [Task, positions]
      - [Constraint, within 0.1 mm]
      - [Component, punch]
      - [Task, bends]
    relations:
      - [feeds, USES_RESOURCE, robot]
      - [feeds, OPERATES_ON, sheet-metal blank]
      - [back gauge, HAS_PROPERTY, positions]
      - [positions, OPERATES_ON, blank]
      - [punch, HAS_PROPERTY, bends]
    attributes:
      - [within 0.1 mm, max_distance_m, 0.0001]
  - id: ov-wi-inspection
    kind: work_instruction
    text: |
      The coordinate measuring arm probes the bore diameter of the pump housing.
      The probe tip must stay within 0.5 mm of the nominal surface.
    entities:
      - [Resource, coordinate measuring arm|measuring arm]
      - [Task, probes]
      - [ObjectTemplate, bore diameter]
      - [ObjectEntity, pump housing]
      - [Component, probe tip]
      - [Constraint, within 0.5 mm]
    relations:
      - [probes, USES_RESOURCE, coordinate measuring arm]
      - [probes, OPERATES_ON, pump housing]
      - [pump housing, ATTRIBUTE, bore diameter]
      - [probe tip, CONSTRAINED_BY, within 0.5 mm]
    attributes:
      - [within 0.5 mm, max_distance_m, 0.0005]
  - id: ov-cell-welding
    kind: cell_description
    text: |
      The welding cell holds two robots on a shared turntable.
      A fume extractor hood sits above each station, and the light curtain stops both robots when an operator comes within 0.85 m of the torch.
    entities:
      - [TaskSpace, welding cell]
      - [Resource, robots]
      - [Component, turntable|shared turntable]
      - [Component, fume extractor hood]
      - [TaskSpace, station]
      - [EnvironmentFactor, light curtain]
      - [Task, stops]
      - [Constraint, within 0.85 m]
      - [Component, torch]
    relations:
      - [robots, CONSTRAINED_BY, within 0.85 m]
    attributes:
      - [within 0.85 m, max_distance_m, 0.85]
  - id: ov-cell-assembly
    kind: cell_description
    text: |
      The gearbox assembly cell has a rotary index table with four nests.
      Station 1 presses the needle bearing, station 2 inserts the planet gears and station 3 screws down the module cover.
    entities:
      - [TaskSpace, gearbox assembly cell|assembly cell]
      - [Component, rotary index table|index table]
      - [Component, nests]
      - [TaskSpace, Station 1]
      - [Task, presses]
      - [ObjectEntity, needle bearing]
      - [TaskSpace, station 2]
      - [Task, inserts]
      - [ObjectEntity, planet gears]
      - [TaskSpace, station 3]
      - [Task, screws down]
      - [ObjectEntity, module cover]
    relations:
      - [rotary index table, HAS_COMPONENT, nests]
      - [presses, OPERATES_ON, needle bearing]
      - [inserts, OPERATES_ON, planet gears]
      - [screws down, OPERATES_ON, module cover]
  - id: ov-cell-layout
    kind: cell_description
    text: |
      The robot sits on a linear track 6 m long between the two milling machines.
      Raw parts arrive in drawers of the part buffer, and the parts washer dries finished parts at a drying temperature of 50 °C.
    entities:
      - [Resource, robot]
      - [Resource, linear track]
      - [Resource, milling machines]
      - [ObjectEntity, Raw parts]
      - [Component, drawers]
      - [Resource, part buffer]
      - [Resource, parts washer]
      - [Task, dries]
      - [ObjectEntity, finished parts]
      - [EnvironmentFactor, drying temperature]
    relations:
      - [part buffer, HAS_COMPONENT, drawers]
      - [dries, USES_RESOURCE, parts washer]
      - [dries, OPERATES_ON, finished parts]
      - [dries, REQUIREMENT, drying temperature]
    attributes:
      - [drying temperature, value, 323.15]
  - id: ov-cell-battery
    kind: cell_description
    text: |
      In the module disassembly cell the robot removes the module cover and lifts the cell stack out of the tray.
      The laser cutter opens the weld joints of the cell connectors.
    entities:
      - [TaskSpace, module disassembly cell|disassembly cell]
      - [Resource, robot]
      - [Task, removes]
      - [ObjectEntity, module cover]
      - [Task, lifts]
      - [ObjectEntity, cell stack]
      - [ObjectEntity, tray]
      - [Resource, laser cutter]
      - [Task, opens]
      - [ObjectEntity, weld joints]
      - [ObjectEntity, cell connectors]
    relations:
      - [removes, USES_RESOURCE, robot]
      - [removes, OPERATES_ON, module cover]
      - [lifts, USES_RESOURCE, robot]
      - [lifts, OPERATES_ON, cell stack]
      - [removes, PRECEDES, lifts]
      - [opens, USES_RESOURCE, laser cutter]
      - [opens, OPERATES_ON, weld joints]
  - id: ov-cell-fixture
    kind: cell_description
    text: |
      Each fixture plate carries toggle clamps, two locating pins and a part-present sensor.
      The zero-point clamping system locates the fixture plate on the machine table within 5 µm.
    entities:
      - [Component, fixture plate]
      - [Component, toggle clamps]
      - [Component, locating pins]
      - [Component, part-present sensor]
      - [Component, zero-point clamping system]
      - [Task, locates]
      - [Component, machine table]
      - [Constraint, within 5 µm]
    relations:
      - [fixture plate, HAS_COMPONENT, toggle clamps]
      - [fixture plate, HAS_COMPONENT, locating pins]
      - [fixture plate, HAS_COMPONENT, part-present sensor]
      - [zero-point clamping system, HAS_PROPERTY, locates]
    attributes:
      - [within 5 µm, max_distance_m, 0.000005]
  - id: ov-cell-safety
    kind: cell_description
    text: |
      The cobot works without a fence, so its speed is limited to 250 mm/s when a person is within 1.2 m of the table.
      The safety laser scanner monitors the floor area around the cell.
    entities:
      - [Resource, cobot]
      - [EnvironmentFactor, fence]
      - [Constraint, within 1.2 m]
      - [Component, table]
      - [Component, safety laser scanner]
      - [Task, monitors]
      - [TaskSpace, floor area]
      - [TaskSpace, cell]
    relations:
      - [cobot, CONSTRAINED_BY, within 1.2 m]
      - [safety laser scanner, HAS_PROPERTY, monitors]
    attributes:
      - [within 1.2 m, max_distance_m, 1.2]
  - id: ov-cell-conveyor
    kind: cell_description
    text: |
      Parts arrive on a roller conveyor that stops them against a pneumatic stopper.
      A lift-and-locate unit raises each pallet 20 mm so the robot can screw the housing shut.
    entities:
      - [ObjectEntity, Parts]
      - [Resource, roller conveyor]
      - [Task, stops]
      - [Component, pneumatic stopper]
      - [Component, lift-and-locate unit]
      - [Task, raises]
      - [ObjectEntity, pallet]
      - [Resource, robot]
      - [Task, screw]
      - [ObjectEntity, housing]
    relations:
      - [stops, USES_RESOURCE, roller conveyor]
      - [stops, OPERATES_ON, Parts]
      - [lift-and-locate unit, HAS_PROPERTY, raises]
      - [raises, OPERATES_ON, pallet]
      - [screw, USES_RESOURCE, robot]
      - [screw, OPERATES_ON, housing]
  - id: ov-maint-gearbox
    kind: maintenance_note
    text: |
      Every 20000 hours, drain the gear oil of axis 2 and refill 1.2 l of synthetic oil.
      The oil temperature during the run-in must stay below 70 °C.
    entities:
      - [Task, drain]
      - [ObjectEntity, gear oil]
      - [Component, axis 2]
      - [Task, refill]
      - [ObjectEntity, synthetic oil]
      - [EnvironmentFactor, oil temperature]
    relations:
      - [drain, OPERATES_ON, gear oil]
      - [refill, OPERATES_ON, synthetic oil]
      - [drain, PRECEDES, refill]
    attributes:
      - [oil temperature, value_max, 343.15]
  - id: ov-maint-cable
    kind: maintenance_note
    text: |
      Check the dress pack on the forearm for wear and replace the protective sleeve if it is torn.
      Grease the balancer cylinder every 6 months.
    entities:
      - [Task, Check]
      - [Component, dress pack]
      - [Component, forearm]
      - [Task, replace]
      - [Component, protective sleeve]
      - [Task, Grease]
      - [Component, balancer cylinder]
    relations:
      - [dress pack, HAS_PROPERTY, Check]
      - [protective sleeve, HAS_PROPERTY, replace]
      - [balancer cylinder, HAS_PROPERTY, Grease]
  - id: ov-maint-tip-dresser
    kind: maintenance_note
    text: |
      The tip dresser mills the electrode caps of the spot welding gun after every 200 welds.
      Replace the dresser blade when the cap diameter falls below 5 mm.
    entities:
      - [Component, tip dresser]
      - [Task, mills]
      - [ObjectEntity, electrode caps]
      - [Component, spot welding gun|welding gun]
      - [Task, Replace]
      - [Component, dresser blade]
      - [EnvironmentFactor, cap diameter]
    relations:
      - [tip dresser, HAS_PROPERTY, mills]
      - [mills, OPERATES_ON, electrode caps]
      - [dresser blade, HAS_PROPERTY, Replace]
    attributes:
      - [cap diameter, value_max, 0.005]
  - id: ov-maint-calibration
    kind: maintenance_note
    text: |
      After a crash, recalibrate the tool centre point with the calibration spike.
      The deviation must be within 0.3 mm of the reference pin.
    entities:
      - [Task, recalibrate]
      - [Component, tool centre point]
      - [Component, calibration spike]
      - [Constraint, within 0.3 mm]
      - [Component, reference pin]
    relations:
      - [tool centre point, HAS_PROPERTY, recalibrate]
    attributes:
      - [within 0.3 mm, max_distance_m, 0.0003]
  - id: ov-maint-vacuum
    kind: maintenance_note
    text: |
      Clean the suction pads and the vacuum ejector filter weekly.
      The vacuum generator needs 5 bar at the inlet, and the gripper must hold the glass sheet at -0.6 bar.
    entities:
      - [Task, Clean]
      - [Component, suction pads]
      - [Component, vacuum ejector filter]
      - [Component, vacuum generator]
      - [Component, gripper]
      - [Task, hold]
      - [ObjectEntity, glass sheet]
    relations:
      - [suction pads, HAS_PROPERTY, Clean]
      - [vacuum ejector filter, HAS_PROPERTY, Clean]
      - [gripper, HAS_PROPERTY, hold]
      - [hold, OPERATES_ON, glass sheet]
  - id: ov-maint-spindle
    kind: maintenance_note
    text: |
      Warm up the milling spindle for 10 min at 6000 rpm before machining aluminium housings.
      The spindle bearings are lubricated with an oil mist.
    entities:
      - [Task, Warm up]
      - [Component, milling spindle|spindle]
      - [TaskFunction, machining]
      - [ObjectEntity, aluminium housings]
      - [Component, spindle bearings]
      - [Task, lubricated]
      - [ObjectEntity, oil mist]
    relations:
      - [milling spindle, HAS_PROPERTY, Warm up]
      - [spindle bearings, HAS_PROPERTY, lubricated]
  - id: ov-spec-agv
    kind: spec_sheet
    text: |
      The autonomous mobile robot carries 600 kg on its lifting deck at 2 m/s.
      Its safety scanners stop it within 0.5 m of an obstacle, and the battery is charged at the charging station.
    entities:
      - [Resource, autonomous mobile robot|mobile robot]
      - [Component, lifting deck]
      - [Component, safety scanners]
      - [Task, stop]
      - [Constraint, within 0.5 m]
      - [ObjectEntity, obstacle]
      - [ObjectEntity, battery]
      - [Task, charged]
      - [TaskSpace, charging station]
    relations:
      - [safety scanners, HAS_PROPERTY, stop]
      - [autonomous mobile robot, HAS_COMPONENT, lifting deck]
      - [autonomous mobile robot, CONSTRAINED_BY, within 0.5 m]
      - [charged, OPERATES_ON, battery]
    attributes:
      - [autonomous mobile robot, payload_kg, 600.0]
      - [within 0.5 m, max_distance_m, 0.5]
  - id: ov-spec-gripper-fingers
    kind: spec_sheet
    text: |
      The electric parallel gripper has a stroke of 40 mm per finger and a gripping force of 140 N.
      Custom fingertips are 3D-printed in polyamide, and the gripper works between 5 and 55 °C.
    entities:
      - [Component, electric parallel gripper|parallel gripper|gripper]
      - [Component, finger]
      - [EnvironmentFactor, gripping force]
      - [Component, fingertips|Custom fingertips]
      - [ObjectEntity, polyamide]
    attributes:
      - [gripping force, value, 140.0]
  - id: ov-spec-turntable
    kind: spec_sheet
    text: |
      The servo turntable indexes 90° in 0.6 s and holds a repeatability of ±0.03 mm at the outer diameter.
      The Nachi MZ07 beside it rotates its J1 axis at up to 450 degrees per second.
    entities:
      - [Resource, servo turntable|turntable]
      - [Resource, Nachi MZ07]
      - [Component, J1 axis]
    relations:
      - [Nachi MZ07, HAS_COMPONENT, J1 axis]
    attributes:
      - [servo turntable, repeatability_mm, 0.03]
      - [J1 axis, max_speed_deg_s, 450.0]
  - id: ov-spec-denso
    kind: spec_sheet
    text: |
      Denso VS-060: six axes, payload 4 kg, reach 605 mm, position repeatability ±0.02 mm.
      Maximum composite speed is 8200 mm/s, and the ambient temperature range is 0 to 40 °C.
    entities:
      - [Resource, Denso VS-060]
      - [EnvironmentFactor, ambient temperature]
    attributes:
      - [Denso VS-060, dof, 6]
      - [Denso VS-060, payload_kg, 4.0]
      - [Denso VS-060, reach_mm, 605.0]
      - [Denso VS-060, repeatability_mm, 0.02]
      - [ambient temperature, value_min, 273.15]
      - [ambient temperature, value_max, 313.15]
  - id: ov-spec-staubli
    kind: spec_sheet
    text: |
      The Stäubli TX2-60 has a repeatability of ±0.02 mm; joint 6 turns at 1500 °/s over ±270°.
      Its enclosed wrist is rated IP67 for washdown.
    entities:
      - [Resource, Stäubli TX2-60]
      - [Component, joint 6]
      - [Component, wrist|enclosed wrist]
    relations:
      - [Stäubli TX2-60, HAS_COMPONENT, wrist]
    attributes:
      - [Stäubli TX2-60, repeatability_mm, 0.02]
      - [joint 6, max_speed_deg_s, 1500.0]
      - [joint 6, joint_range_deg, 270.0]
  - id: ov-wi-packaging
    kind: work_instruction
    text: |
      The case erector folds the corrugated blank, and the tape head seals the bottom flaps.
      The robot then drops six bottles into each case.
    entities:
      - [Resource, case erector]
      - [Task, folds]
      - [ObjectEntity, corrugated blank|blank]
      - [Component, tape head]
      - [Task, seals]
      - [ObjectEntity, bottom flaps]
      - [Resource, robot]
      - [Task, drops]
      - [ObjectEntity, bottles]
      - [ObjectEntity, case]
    relations:
      - [folds, USES_RESOURCE, case erector]
      - [folds, OPERATES_ON, corrugated blank]
      - [tape head, HAS_PROPERTY, seals]
      - [seals, OPERATES_ON, bottom flaps]
      - [drops, USES_RESOURCE, robot]
      - [drops, OPERATES_ON, bottles]
  - id: ov-wi-laser-marking
    kind: work_instruction
    text: |
      Place the anodised cover plate in the marking fixture.
      The fibre laser engraves the serial number, and the focal distance is 160 mm.
    entities:
      - [Task, Place]
      - [ObjectEntity, anodised cover plate|cover plate]
      - [Component, marking fixture]
      - [Resource, fibre laser]
      - [Task, engraves]
      - [EnvironmentFactor, focal distance]
    relations:
      - [Place, OPERATES_ON, anodised cover plate]
      - [engraves, USES_RESOURCE, fibre laser]
    attributes:
      - [focal distance, value, 0.16]
  - id: ov-wi-cable-routing
    kind: work_instruction
    text: |
      Route the encoder cable through the hollow shaft of joint 5 and fix it with cable ties.
      The bend radius of the cable must be at least 40 mm.
    entities:
      - [Task, Route]
      - [ObjectEntity, encoder cable|cable]
      - [Component, hollow shaft]
      - [Component, joint 5]
      - [Task, fix]
      - [ObjectEntity, cable ties]
      - [EnvironmentFactor, bend radius]
    relations:
      - [Route, OPERATES_ON, encoder cable]
      - [fix, OPERATES_ON, cable]
      - [joint 5, HAS_COMPONENT, hollow shaft]
    attributes:
      - [bend radius, value_min, 0.04]
  - id: ov-wi-injection-moulding
    kind: work_instruction
    text: |
      The sprue picker removes the runner from the injection moulding machine and drops it into the granulator.
      The mould temperature is 60 °C, so the end-of-arm tooling uses heat-resistant silicone cups.
    entities:
      - [Resource, sprue picker]
      - [Task, removes]
      - [ObjectEntity, runner]
      - [Resource, injection moulding machine]
      - [Task, drops]
      - [Resource, granulator]
      - [EnvironmentFactor, mould temperature]
      - [Component, end-of-arm tooling]
      - [Component, silicone cups|heat-resistant silicone cups]
    relations:
      - [removes, USES_RESOURCE, sprue picker]
      - [removes, OPERATES_ON, runner]
      - [drops, OPERATES_ON, runner]
      - [end-of-arm tooling, HAS_COMPONENT, silicone cups]
    attributes:
      - [mould temperature, value, 333.15]
