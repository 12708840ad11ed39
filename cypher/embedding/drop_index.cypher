// Drop an index by name (a vector index whose dimension no longer matches the model).
DROP INDEX $name IF EXISTS
