# Bare-text queries for semantic search over the seed IKG (schema/seed), used by
# bench/bench_embedding_text_features.py. Each query names the node it should find among
# the nodes of its label. Written by hand before any run, never tuned on results.
#   kind "name":       a close variant of the node's name (inflection, word order, plural)
#   kind "paraphrase": the node's meaning in other words (few or no shared content words)
queries:
  # --- Task ---------------------------------------------------------------------------
  - {label: Task, id: task:avoid_collision, kind: name, text: avoiding collisions}
  - {label: Task, id: task:avoid_collision, kind: paraphrase, text: steer clear of the other arms}
  - {label: Task, id: task:cut_cables, kind: name, text: cutting a cable}
  - {label: Task, id: task:cut_cables, kind: paraphrase, text: snip the wiring between modules}
  - {label: Task, id: task:ev_battery_disassembly, kind: name, text: disassembling an EV battery}
  - {label: Task, id: task:ev_battery_disassembly, kind: paraphrase, text: take apart a used electric car traction pack}
  - {label: Task, id: task:hold, kind: name, text: holding}
  - {label: Task, id: task:hold, kind: paraphrase, text: keep a part steady for another robot}
  - {label: Task, id: task:lift, kind: name, text: lifting}
  - {label: Task, id: task:lift, kind: paraphrase, text: elevate the upper link}
  - {label: Task, id: task:locate_parts, kind: name, text: locating parts}
  - {label: Task, id: task:locate_parts, kind: paraphrase, text: detect where components are with the camera}
  - {label: Task, id: task:move, kind: name, text: moving}
  - {label: Task, id: task:move, kind: paraphrase, text: convey a held item to a new location}
  - {label: Task, id: task:multi_robot_reaching, kind: name, text: multi robot reach}
  - {label: Task, id: task:multi_robot_reaching, kind: paraphrase, text: several arms get to their goals without hitting each other}
  - {label: Task, id: task:pan, kind: name, text: panning}
  - {label: Task, id: task:pan, kind: paraphrase, text: turn the arm around its vertical axis}
  - {label: Task, id: task:pick, kind: name, text: picking up}
  - {label: Task, id: task:pick, kind: paraphrase, text: grab an object with the gripper}
  - {label: Task, id: task:pick_module, kind: name, text: picking battery modules}
  - {label: Task, id: task:pick_module, kind: paraphrase, text: take a block of cells out of the pack}
  - {label: Task, id: task:place, kind: name, text: placing}
  - {label: Task, id: task:place, kind: paraphrase, text: set an object down and let go of it}
  - {label: Task, id: task:place_module, kind: name, text: placing a battery module}
  - {label: Task, id: task:place_module, kind: paraphrase, text: drop the cell block into the sorting shelf}
  - {label: Task, id: task:reach, kind: name, text: reaching a target}
  - {label: Task, id: task:reach, kind: paraphrase, text: bring the tool tip to its goal position}
  - {label: Task, id: task:remove_cover, kind: name, text: removing the cover}
  - {label: Task, id: task:remove_cover, kind: paraphrase, text: take off the lid of the battery}
  - {label: Task, id: task:rotate, kind: name, text: rotating}
  - {label: Task, id: task:rotate, kind: paraphrase, text: twist the wrist to change how the tool points}
  - {label: Task, id: task:spray_painting, kind: name, text: spray paint}
  - {label: Task, id: task:spray_painting, kind: paraphrase, text: coat a car door with lacquer}
  - {label: Task, id: task:support, kind: name, text: supporting}
  - {label: Task, id: task:support, kind: paraphrase, text: bend the elbow so the hand gets near the goal}
  - {label: Task, id: task:unscrew, kind: name, text: unscrewing screws}
  - {label: Task, id: task:unscrew, kind: paraphrase, text: loosen the fasteners that hold the lid}
  - {label: Task, id: task:weld_with_held_part, kind: name, text: welding a held part}
  - {label: Task, id: task:weld_with_held_part, kind: paraphrase, text: join two pieces with a torch while another robot keeps them still}
  # --- ObjectEntity -------------------------------------------------------------------
  - {label: ObjectEntity, id: object:battery_module, kind: name, text: battery modules}
  - {label: ObjectEntity, id: object:battery_module, kind: paraphrase, text: a block of cells from the pack}
  - {label: ObjectEntity, id: object:battery_pack, kind: name, text: EV battery packs}
  - {label: ObjectEntity, id: object:battery_pack, kind: paraphrase, text: old electric car accumulator}
  - {label: ObjectEntity, id: object:car_panel, kind: name, text: car door panels}
  - {label: ObjectEntity, id: object:car_panel, kind: paraphrase, text: automobile door sheet to be coated}
  - {label: ObjectEntity, id: object:cover_screw, kind: name, text: cover screws}
  - {label: ObjectEntity, id: object:cover_screw, kind: paraphrase, text: fastener that holds the lid down}
  - {label: ObjectEntity, id: object:new_part, kind: name, text: a new part}
  - {label: ObjectEntity, id: object:new_part, kind: paraphrase, text: an item never handled before}
  - {label: ObjectEntity, id: object:pack_cover, kind: name, text: battery pack lid}
  - {label: ObjectEntity, id: object:pack_cover, kind: paraphrase, text: metal top plate of the accumulator}
  - {label: ObjectEntity, id: object:sense_cable, kind: name, text: sense cables}
  - {label: ObjectEntity, id: object:sense_cable, kind: paraphrase, text: voltage measuring wires}
  - {label: ObjectEntity, id: object:target_pose, kind: name, text: target poses}
  - {label: ObjectEntity, id: object:target_pose, kind: paraphrase, text: goal position for the robot's tool}
  - {label: ObjectEntity, id: object:weld_seam, kind: name, text: weld seams}
  - {label: ObjectEntity, id: object:weld_seam, kind: paraphrase, text: line where two pieces are fused}
  - {label: ObjectEntity, id: object:workpiece, kind: name, text: workpieces}
  - {label: ObjectEntity, id: object:workpiece, kind: paraphrase, text: small item to pick and put down}
  # --- Component ----------------------------------------------------------------------
  - {label: Component, id: component:tool:cable_cutter, kind: name, text: cable cutters}
  - {label: Component, id: component:tool:cable_cutter, kind: paraphrase, text: tool that snips wires}
  - {label: Component, id: component:tool:nutrunner, kind: name, text: nut runner}
  - {label: Component, id: component:tool:nutrunner, kind: paraphrase, text: powered bolt driver on the arm}
  - {label: Component, id: component:tool:vacuum_gripper, kind: name, text: vacuum grippers}
  - {label: Component, id: component:tool:vacuum_gripper, kind: paraphrase, text: suction tool for flat sheets}
  - {label: Component, id: component:ur5:gripper, kind: name, text: UR5 grippers}
  - {label: Component, id: component:ur5:gripper, kind: paraphrase, text: two-finger hand on the flange}
  - {label: Component, id: component:vision:camera, kind: name, text: overhead cameras}
  - {label: Component, id: component:vision:camera, kind: paraphrase, text: depth sensor looking down on the cell}
  - {label: Component, id: component:ur5:elbow, kind: name, text: elbow joints}
  - {label: Component, id: component:ur5:elbow, kind: paraphrase, text: joint that bends the forearm}
  - {label: Component, id: component:ur5:base, kind: name, text: base joints}
  - {label: Component, id: component:ur5:base, kind: paraphrase, text: swivel at the foot of the robot}
