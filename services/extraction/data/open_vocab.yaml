# Closed-class English words for the open-vocabulary candidate spans of the knowledge
# extraction (services/extraction/open_vocab.py): none of these is ever part of a noun
# phrase, so each one ends a candidate. They are grammar, not domain vocabulary.
determiners: [the, a, an, each, every, its, their, his, her, our, your, this, these, that, those, both, all, any, some, "no", one, another, either, neither]
pronouns: [it, they, them, he, she, we, you, i, which, who, what, itself, themselves]
prepositions: [of, to, in, "on", onto, into, at, by, for, from, with, without, within, over, under, below, above, between, through, along, against, around, about, after, before, during, per, via, up, down, "off", out, across, beside, behind, towards, toward, until, than, like, near, inside, outside]
conjunctions: [and, or, but, nor, so, while, when, whereas, if, then, because, once, where, as]
auxiliaries: [is, are, was, were, be, been, being, am, has, have, had, having, do, does, did, must, should, can, could, will, would, may, might, shall, need, needs]
adverbs: [not, also, only, then, first, afterwards, automatically, weekly, monthly, daily, always, never, up, at, most, least, every, too, very, still, again, just, here, there, now, approximately, about, max, min]
# Verbs that state a property or structure ("has a payload", "carries a clamp"), never an operation.
structural_verbs: [share, shares, requires, require, required, needs, need, has, have, offers, offer, carries, carry, contains, contain, includes, include, consists, comprises, accepts, accept, takes, take, sits, sit, stays, stay, remain, remains, keeps, keep, works, work, runs, run, weighs, delivers, handles, connect, connects, lies, lie, uses, use, holds, arrive, arrives, comes, come, cool, rated, mounted, fitted, equipped, protected, limited, cast, made, based, located, designed, intended, switched]
# Pre-modifiers that describe rather than name: "a worn cable" is a cable.
describing_adjectives: [compact, hollow, worn, new, old, spare, full, empty, second, third, first, last, next, other, same, small, large, big, heavy, light, single, double, whole, entire, main, own, custom, standard, typical, current, clean, dirty]
# Irregular past participles ("the screw is driven").
irregular_participles: [set, driven, held, cut, put, hung, laid, ground, bent, fed, built, shut, run, worn]
# Category nouns of each label, from the annotation guideline (tests/data/extraction/
# README.md): examples the MiniLM typer compares a candidate's head noun with, next to
# the term corpus's surfaces and the label's description. General words of each class,
# not terms of any annotated text.
label_examples:
  Component: [part of a machine, tool, end effector, joint, axis, link, actuator, sensor, fixture, attachment, tool head, drive unit]
  ObjectEntity: [workpiece, material, consumable, chemical, product, raw material, blank, component being processed, metal sheet, liquid]
  Resource: [machine, system, station, robot, device, equipment, machine tool, plant, vehicle]
  EnvironmentFactor: [condition, process parameter, pressure, speed, flow rate, force, power, level, concentration]
  TaskSpace: [working area, zone, radius, envelope]
  ObjectTemplate: [dimension, diameter, thickness, length, contour]
  TaskFunction: [manufacturing process, operation type, production step]
  Constraint: [limit, restriction, tolerance, maximum allowed value]
# Nouns of text about work that name no entity of the ontology (time, order, people,
# positions, faults): the typer's not-an-entity examples; a candidate closer to them than
# to any label is only proposed.
non_entities: [step, hour, hours, minute, time, day, week, month, shift, cycle, task, job, work, operator, worker, technician, engineer, person, people, fault, error, problem, failure, side, end, top, bottom, front, back, middle, centre, position, place, way, case, result, amount, number, order, state, mode, rest, reason, note, instruction, specification, procedure]
