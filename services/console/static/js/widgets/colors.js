// One colour per ontology label, the same in every view: fixed for the labels of the
// ontology (schema/ontology.yaml), a hash of the name for any label added later.

const FIXED = {
  Task: "#c05621",
  ObjectEntity: "#2c7a7b",
  EnvironmentFactor: "#276749",
  ObjectTemplate: "#b83280",
  TaskFunction: "#b7791f",
  TaskSpace: "#744210",
  Resource: "#2b6cb0",
  Component: "#553c9a",
  Configuration: "#2f855a",
  Constraint: "#c53030",
  Case: "#4a5568",
  Policy: "#00838f",
  Job: "#718096",
  EmbeddingModel: "#1a365d",
};
const PALETTE = ["#6b46c1", "#9c4221", "#285e61", "#97266d", "#22543d", "#2a4365"];

export function labelColor(label) {
  if (FIXED[label]) return FIXED[label];
  let hash = 0;
  for (const ch of String(label || "")) hash = (hash * 31 + ch.codePointAt(0)) >>> 0;
  return PALETTE[hash % PALETTE.length];
}
