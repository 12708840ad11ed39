// The vector indexes that exist, with their dimension (to drop ones of another size).
SHOW VECTOR INDEXES YIELD name, labelsOrTypes, properties, options, state
RETURN name, labelsOrTypes AS labels, properties, options.indexConfig['vector.dimensions'] AS dim, state
