"""Knowledge extraction from manufacturing text and tables (section 3.1.1, Figure 3):
term-corpus NER, relation and attribute extraction, entity resolution and
disambiguation, spec-sheet tables, and the evaluation on an annotated corpus."""
