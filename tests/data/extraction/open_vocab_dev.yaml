# Open-vocabulary DEVELOPMENT set: written for tuning the open-vocabulary extraction
# (services/extraction/open_vocab.py), so its figures are optimistic by construction.
# It is NOT the frozen evaluation set (open_vocab.yaml), and was written without reading
# that set's sentences. Vocabulary the term list does not hold, annotated by README.md
# and open_vocab.yaml's header guideline: joints, axes, tools and fixtures are Component;
# workpieces and consumables are ObjectEntity; machines and systems Resource; process
# parameters EnvironmentFactor with their value in SI; "within X" a Constraint with
# max_distance_m; a spec verb ("swivels at up to 250 °/s") is not a Task.
documents:
  - id: ovdev-deburr
    text: |
      The deburring spindle removes burrs from the cast hub. Its spindle speed is 12000 rpm.
    entities:
      - [Component, deburring spindle]
      - [Task, removes]
      - [ObjectEntity, burrs]
      - [ObjectEntity, cast hub|hub]
      - [EnvironmentFactor, spindle speed]
    relations:
      - [deburring spindle, HAS_PROPERTY, removes]
      - [removes, OPERATES_ON, burrs]
    attributes:
      - [spindle speed, value, 1256.6370614]
  - id: ovdev-glue
    text: |
      The dispensing nozzle applies a bead of polyurethane sealant along the window frame.
      The sealant temperature must stay between 20 and 35 °C.
    entities:
      - [Component, dispensing nozzle]
      - [Task, applies]
      - [ObjectEntity, polyurethane sealant|sealant]
      - [ObjectEntity, window frame]
      - [EnvironmentFactor, sealant temperature]
    relations:
      - [dispensing nozzle, HAS_PROPERTY, applies]
      - [applies, OPERATES_ON, polyurethane sealant]
    attributes:
      - [sealant temperature, value_min, 293.15]
      - [sealant temperature, value_max, 308.15]
  - id: ovdev-scara
    text: |
      The SCARA arm has four axes. Joint 2 swivels at up to 250 °/s and covers ±145°.
    entities:
      - [Resource, SCARA arm]
      - [Component, axes]
      - [Component, Joint 2]
    relations:
      - [SCARA arm, HAS_COMPONENT, axes]
    attributes:
      - [Joint 2, max_speed_deg_s, 250.0]
      - [Joint 2, joint_range_deg, 145.0]
  - id: ovdev-press
    text: |
      An operator must not come within 1.2 m of the press brake. The press brake bends the steel sheet.
    entities:
      - [Constraint, within 1.2 m]
      - [Resource, press brake]
      - [Task, bends]
      - [ObjectEntity, steel sheet]
    relations:
      - [bends, OPERATES_ON, steel sheet]
    attributes:
      - [within 1.2 m, max_distance_m, 1.2]
  - id: ovdev-screw
    text: |
      The screwdriving unit drives self-tapping screws into the plastic bracket. The tightening torque is 2.5 N·m.
    entities:
      - [Component, screwdriving unit]
      - [Task, drives]
      - [ObjectEntity, self-tapping screws]
      - [ObjectEntity, plastic bracket]
      - [EnvironmentFactor, tightening torque]
    relations:
      - [screwdriving unit, HAS_PROPERTY, drives]
      - [drives, OPERATES_ON, self-tapping screws]
    attributes:
      - [tightening torque, value, 2.5]
  - id: ovdev-grind
    text: |
      Grind the weld seam with a flap wheel. Replace the flap wheel after eight parts.
    entities:
      - [Task, Grind]
      - [ObjectEntity, weld seam]
      - [Component, flap wheel]
      - [Task, Replace]
    relations:
      - [Grind, OPERATES_ON, weld seam]
      - [flap wheel, HAS_PROPERTY, Grind]
  - id: ovdev-vise
    text: |
      The machine vise clamps the aluminium billet. Coolant flow is 20 l/min during milling.
    entities:
      - [Component, machine vise]
      - [Task, clamps]
      - [ObjectEntity, aluminium billet|billet]
      - [EnvironmentFactor, Coolant flow]
      - [TaskFunction, milling]
    relations:
      - [machine vise, HAS_PROPERTY, clamps]
      - [clamps, OPERATES_ON, aluminium billet]
    attributes:
      - [Coolant flow, value, 0.000333333]
  - id: ovdev-paint
    text: |
      The paint robot sprays primer onto the bumper. The atomiser rotates at 40000 rpm.
    entities:
      - [Resource, paint robot]
      - [Task, sprays]
      - [ObjectEntity, primer]
      - [ObjectEntity, bumper]
      - [Component, atomiser]
    relations:
      - [sprays, OPERATES_ON, primer]
  - id: ovdev-rivet
    text: |
      The riveting tool sets pop rivets in the aluminium profile. Each rivet needs a pull force of 4 kN.
    entities:
      - [Component, riveting tool]
      - [Task, sets]
      - [ObjectEntity, pop rivets|rivet]
      - [ObjectEntity, aluminium profile]
      - [EnvironmentFactor, pull force]
    relations:
      - [riveting tool, HAS_PROPERTY, sets]
      - [sets, OPERATES_ON, pop rivets]
    attributes:
      - [pull force, value, 4000.0]
  - id: ovdev-solder
    text: |
      The soldering iron melts tin solder on the circuit board. Tip temperature: 340 °C.
    entities:
      - [Component, soldering iron]
      - [Task, melts]
      - [ObjectEntity, tin solder]
      - [ObjectEntity, circuit board]
      - [EnvironmentFactor, Tip temperature]
    relations:
      - [soldering iron, HAS_PROPERTY, melts]
      - [melts, OPERATES_ON, tin solder]
    attributes:
      - [Tip temperature, value, 613.15]
  - id: ovdev-delta
    text: |
      The delta robot picks chocolate bars from the belt. Its repeatability is ±0.05 mm.
    entities:
      - [Resource, delta robot]
      - [Task, picks]
      - [ObjectEntity, chocolate bars]
      - [Component, belt]
    relations:
      - [picks, OPERATES_ON, chocolate bars]
    attributes:
      - [delta robot, repeatability_mm, 0.05]
  - id: ovdev-laser
    text: |
      The laser head cuts the stainless tube. Laser power is 2 kW and the assist gas pressure is 12 bar.
    entities:
      - [Component, laser head]
      - [Task, cuts]
      - [ObjectEntity, stainless tube]
      - [EnvironmentFactor, Laser power]
      - [EnvironmentFactor, assist gas pressure]
    relations:
      - [laser head, HAS_PROPERTY, cuts]
      - [cuts, OPERATES_ON, stainless tube]
    attributes:
      - [Laser power, value, 2000.0]
      - [assist gas pressure, value, 1200000.0]
  - id: ovdev-fixture
    text: |
      Load the gearbox housing into the locating fixture. Two locating pins align the housing.
    entities:
      - [Task, Load]
      - [ObjectEntity, gearbox housing]
      - [Component, locating fixture]
      - [Component, locating pins]
      - [Task, align]
    relations:
      - [Load, OPERATES_ON, gearbox housing]
  - id: ovdev-wrist
    text: |
      The wrist flange carries a quick-change plate. Axis 5 has a range of ±120° and a speed of 360 deg/s.
    entities:
      - [Component, wrist flange]
      - [Component, quick-change plate]
      - [Component, Axis 5]
    relations:
      - [wrist flange, HAS_COMPONENT, quick-change plate]
    attributes:
      - [Axis 5, joint_range_deg, 120.0]
      - [Axis 5, max_speed_deg_s, 360.0]
  - id: ovdev-polish
    text: |
      The polishing pad buffs the lacquered panel with a fine compound. Change the pad daily.
    entities:
      - [Component, polishing pad|pad]
      - [Task, buffs]
      - [ObjectEntity, lacquered panel]
      - [ObjectEntity, fine compound|compound]
      - [Task, Change]
    relations:
      - [polishing pad, HAS_PROPERTY, buffs]
      - [buffs, OPERATES_ON, lacquered panel]
  - id: ovdev-gantry
    text: |
      The gantry loader transfers crankshafts between the lathe and the washing station.
      Its travel speed is 2 m/s.
    entities:
      - [Resource, gantry loader]
      - [Task, transfers]
      - [ObjectEntity, crankshafts]
      - [Resource, lathe]
      - [Resource, washing station]
      - [EnvironmentFactor, travel speed]
    relations:
      - [transfers, OPERATES_ON, crankshafts]
    attributes:
      - [travel speed, value, 2.0]
  - id: ovdev-glovebox
    text: |
      Inside the glove box the oxygen level stays below 10 ppm. The operator seals the pouch with a heat sealer.
    entities:
      - [Resource, glove box]
      - [EnvironmentFactor, oxygen level]
      - [Task, seals]
      - [ObjectEntity, pouch]
      - [Component, heat sealer]
    relations:
      - [seals, OPERATES_ON, pouch]
      - [heat sealer, HAS_PROPERTY, seals]
  - id: ovdev-tig
    text: |
      The TIG torch joins the titanium tubes with filler rod. Argon flow is 8 l/min.
    entities:
      - [Component, TIG torch]
      - [Task, joins]
      - [ObjectEntity, titanium tubes]
      - [ObjectEntity, filler rod]
      - [EnvironmentFactor, Argon flow]
    relations:
      - [TIG torch, HAS_PROPERTY, joins]
      - [joins, OPERATES_ON, titanium tubes]
    attributes:
      - [Argon flow, value, 0.000133333]
  - id: ovdev-linear
    text: |
      The linear axis moves the sensor carriage. Its positioning repeatability is ±0.02 mm.
    entities:
      - [Component, linear axis]
      - [Task, moves]
      - [Component, sensor carriage]
    relations:
      - [linear axis, HAS_PROPERTY, moves]
  - id: ovdev-sand
    text: |
      The orbital sander smooths the oak tabletop. Dust extraction runs at 300 m³/h.
    entities:
      - [Component, orbital sander]
      - [Task, smooths]
      - [ObjectEntity, oak tabletop]
      - [EnvironmentFactor, Dust extraction]
    relations:
      - [orbital sander, HAS_PROPERTY, smooths]
      - [smooths, OPERATES_ON, oak tabletop]
  - id: ovdev-pallet
    text: |
      A stretch wrapper winds film around the finished pallet. Film tension is 30 N.
    entities:
      - [Resource, stretch wrapper]
      - [Task, winds]
      - [ObjectEntity, film]
      - [ObjectEntity, finished pallet|pallet]
      - [EnvironmentFactor, Film tension]
    relations:
      - [winds, OPERATES_ON, film]
    attributes:
      - [Film tension, value, 30.0]
  - id: ovdev-drill
    text: |
      The drill bit bores holes into the composite skin. Feed rate: 0.1 mm per revolution.
    entities:
      - [Component, drill bit]
      - [Task, bores]
      - [ObjectEntity, holes]
      - [ObjectEntity, composite skin]
      - [EnvironmentFactor, Feed rate]
    relations:
      - [drill bit, HAS_PROPERTY, bores]
      - [bores, OPERATES_ON, holes]
  - id: ovdev-turntable
    text: |
      The rotary table indexes the fixture plate by 90°. It turns at up to 120 °/s.
    entities:
      - [Component, rotary table]
      - [Task, indexes]
      - [Component, fixture plate]
    relations:
      - [rotary table, HAS_PROPERTY, indexes]
    attributes:
      - [rotary table, max_speed_deg_s, 120.0]
  - id: ovdev-oven
    text: |
      Cure the adhesive joint in the curing oven. The oven temperature is 180 °C for 20 min.
    entities:
      - [Task, Cure]
      - [ObjectEntity, adhesive joint]
      - [Resource, curing oven|oven]
      - [EnvironmentFactor, oven temperature]
    relations:
      - [Cure, OPERATES_ON, adhesive joint]
    attributes:
      - [oven temperature, value, 453.15]
  - id: ovdev-magazine
    text: |
      The tool magazine stores twelve cutting inserts. Swap the worn insert after each shift.
    entities:
      - [Component, tool magazine]
      - [ObjectEntity, cutting inserts|insert]
      - [Task, Swap]
    relations:
      - [Swap, OPERATES_ON, insert]
  - id: ovdev-hoist
    text: |
      The chain hoist raises the engine block onto the assembly stand. Keep out within 2 m of the hoist.
    entities:
      - [Resource, chain hoist|hoist]
      - [Task, raises]
      - [ObjectEntity, engine block]
      - [Component, assembly stand]
      - [Constraint, within 2 m]
    relations:
      - [raises, OPERATES_ON, engine block]
    attributes:
      - [within 2 m, max_distance_m, 2.0]
  - id: ovdev-crimp
    text: |
      The crimping die presses ring lugs onto copper leads. Crimp force is 8 kN.
    entities:
      - [Component, crimping die]
      - [Task, presses]
      - [ObjectEntity, ring lugs]
      - [ObjectEntity, copper leads]
      - [EnvironmentFactor, Crimp force]
    relations:
      - [crimping die, HAS_PROPERTY, presses]
      - [presses, OPERATES_ON, ring lugs]
    attributes:
      - [Crimp force, value, 8000.0]
  - id: ovdev-label
    text: |
      The labelling head prints barcodes on shipping cartons. Print speed is 300 mm/s.
    entities:
      - [Component, labelling head]
      - [Task, prints]
      - [ObjectEntity, barcodes]
      - [ObjectEntity, shipping cartons]
      - [EnvironmentFactor, Print speed]
    relations:
      - [labelling head, HAS_PROPERTY, prints]
      - [prints, OPERATES_ON, barcodes]
    attributes:
      - [Print speed, value, 0.3]
  - id: ovdev-elbow
    text: |
      The elbow axis of the palletiser reaches 200 °/s. Its hollow forearm routes the vacuum hose.
    entities:
      - [Component, elbow axis]
      - [Resource, palletiser]
      - [Component, hollow forearm|forearm]
      - [Component, vacuum hose]
    attributes:
      - [elbow axis, max_speed_deg_s, 200.0]
  - id: ovdev-wash
    text: |
      The parts washer sprays alkaline detergent at 60 °C. Drain the sump weekly.
    entities:
      - [Resource, parts washer]
      - [Task, sprays]
      - [ObjectEntity, alkaline detergent|detergent]
      - [Task, Drain]
      - [Component, sump]
    relations:
      - [sprays, OPERATES_ON, alkaline detergent]
  # In the style of the term-list corpus (spec sheets, work instructions, maintenance
  # notes, battery disassembly), mostly with listed terms: what open vocabulary must not
  # spoil.
  - id: ovdev-style-irb
    text: |
      ABB IRB 1200 data sheet. The IRB 1200 is an industrial robot with six axes.
      Payload: 7 kg. Reach: 900 mm. Repeatability: ±0.02 mm. The robot weighs 54 kg.
    entities:
      - [Resource, ABB IRB 1200|IRB 1200]
      - [Resource, industrial robot|robot]
      - [Component, axes]
    relations:
      - [IRB 1200, HAS_COMPONENT, axes]
    attributes:
      - [IRB 1200, dof, 6]
      - [IRB 1200, payload_kg, 7.0]
      - [IRB 1200, reach_mm, 900.0]
      - [IRB 1200, repeatability_mm, 0.02]
      - [IRB 1200, weight_kg, 54.0]
  - id: ovdev-style-panda
    text: |
      The Franka Panda has seven joints and a payload of 3 kg. Its reach is 855 mm.
      Each joint has a brake and an encoder.
    entities:
      - [Resource, Franka Panda]
      - [Component, joints|joint]
      - [Component, brake]
      - [Component, encoder]
    relations:
      - [Franka Panda, HAS_COMPONENT, joints]
      - [joint, HAS_COMPONENT, brake]
      - [joint, HAS_COMPONENT, encoder]
    attributes:
      - [Franka Panda, dof, 7]
      - [Franka Panda, payload_kg, 3.0]
      - [Franka Panda, reach_mm, 855.0]
  - id: ovdev-style-pack
    text: |
      Battery pack disassembly, step 3: the robot removes the top cover after the screws are loosened.
      The operator checks the residual voltage before the robot lifts the battery modules.
    entities:
      - [ObjectEntity, Battery pack]
      - [TaskFunction, disassembly]
      - [Resource, robot]
      - [Task, removes]
      - [ObjectEntity, top cover]
      - [ObjectEntity, screws]
      - [Task, loosened]
      - [Task, checks]
      - [EnvironmentFactor, residual voltage]
      - [Task, lifts]
      - [ObjectEntity, battery modules]
    relations:
      - [removes, OPERATES_ON, top cover]
      - [loosened, OPERATES_ON, screws]
      - [lifts, OPERATES_ON, battery modules]
      - [checks, REQUIREMENT, residual voltage]
  - id: ovdev-style-maint
    text: |
      Maintenance of the CNC lathe: clean the spindle every week and inspect the coolant pump.
      Replace the drive motor when its noise level exceeds 70 dB.
    entities:
      - [TaskFunction, Maintenance]
      - [Resource, CNC lathe]
      - [Task, clean]
      - [Component, spindle]
      - [Task, inspect]
      - [Component, coolant pump]
      - [Task, Replace]
      - [Component, drive motor]
      - [EnvironmentFactor, noise level]
    relations:
      - [spindle, HAS_PROPERTY, clean]
      - [coolant pump, HAS_PROPERTY, inspect]
      - [drive motor, HAS_PROPERTY, Replace]
  - id: ovdev-style-cell
    text: |
      The assembly cell holds two UR10 robots and a conveyor. The vision system locates each part on the conveyor belt.
      Ambient temperature in the cell must stay below 35 °C.
    entities:
      - [TaskSpace, cell|assembly cell]
      - [Resource, UR10]
      - [Resource, conveyor|conveyor belt]
      - [Resource, vision system]
      - [Task, locates]
      - [ObjectEntity, part]
      - [EnvironmentFactor, Ambient temperature]
    relations:
      - [locates, OPERATES_ON, part]
    attributes:
      - [Ambient temperature, value_max, 308.15]
  - id: ovdev-style-cables
    text: |
      The cable cutter cuts the high-voltage cables. Then the gripper disconnects the connectors and places them in a sorting bin.
    entities:
      - [Component, cable cutter]
      - [Task, cuts]
      - [ObjectEntity, high-voltage cables]
      - [Component, gripper]
      - [Task, disconnects]
      - [ObjectEntity, connectors]
      - [Task, places]
      - [ObjectEntity, sorting bin]
    relations:
      - [cable cutter, HAS_PROPERTY, cuts]
      - [cuts, OPERATES_ON, high-voltage cables]
      - [gripper, HAS_PROPERTY, disconnects]
      - [disconnects, OPERATES_ON, connectors]
  - id: ovdev-style-fault
    text: |
      Fault note: the encoder of wrist 2 reported an error after 3000 hours. The technician calibrated the encoder and checked the cable.
    entities:
      - [Component, encoder]
      - [Component, wrist 2]
      - [Task, calibrated]
      - [Task, checked]
      - [ObjectEntity, cable]
    relations:
      - [wrist 2, HAS_COMPONENT, encoder]
      - [encoder, HAS_PROPERTY, calibrated]
      - [checked, OPERATES_ON, cable]
  - id: ovdev-style-kr
    text: |
      The KUKA KR 6 picks housings from a pallet and places them on the AGV. A light curtain guards the cell.
    entities:
      - [Resource, KUKA KR 6]
      - [Task, picks]
      - [ObjectEntity, housings]
      - [ObjectEntity, pallet]
      - [Task, places]
      - [Resource, AGV]
      - [EnvironmentFactor, light curtain]
      - [TaskSpace, cell]
    relations:
      - [picks, OPERATES_ON, housings]
  - id: ovdev-style-discharge
    text: |
      Discharge the battery modules to a voltage below 20 V before removal. Neutralise spilled electrolyte with an alkaline base.
    entities:
      - [Task, Discharge]
      - [ObjectEntity, battery modules]
      - [EnvironmentFactor, voltage]
      - [Task, removal]
      - [ObjectEntity, electrolyte]
      - [ObjectEntity, alkaline base]
    relations:
      - [Discharge, OPERATES_ON, battery modules]
      - [Discharge, REQUIREMENT, voltage]
      - [Discharge, PRECEDES, removal]
    attributes:
      - [voltage, value_max, 20.0]
  - id: ovdev-style-ur3
    text: |
      The UR3 is mounted on a table next to the 3D printer. It tightens the M6 screws with an electric screwdriver and a torque of 4 N·m.
    entities:
      - [Resource, UR3]
      - [Resource, 3D printer]
      - [Task, tightens]
      - [ObjectEntity, M6 screws]
      - [Component, electric screwdriver]
      - [EnvironmentFactor, torque]
    relations:
      - [tightens, OPERATES_ON, M6 screws]
      - [electric screwdriver, HAS_PROPERTY, tightens]
    attributes:
      - [torque, value, 4.0]
