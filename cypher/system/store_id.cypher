// The id of the current store: it changes when the database is replaced, so the schema is re-applied.
CALL db.info() YIELD id
RETURN id
