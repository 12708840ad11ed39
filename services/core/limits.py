"""Fixed bounds on what a client may send, checked while a request is parsed.

They are part of the API contract (they appear in the OpenAPI schema), so they are
constants rather than settings; the size of a whole request is ``IKG_MAX_BODY_BYTES``.
"""

from __future__ import annotations

MAX_STRING_CHARS = 65_536
"""Longest string property value, CSV cell or rule-query string value."""
MAX_LIST_ITEMS = 4_096
"""Most items in a list property value."""
MAX_NAME_CHARS = 100
"""Longest label, relationship type or property name."""
MAX_QUERY_LIST_ITEMS = 1_000
"""Most items in the value of an ``in`` condition of a rule query."""
MAX_PROPERTIES = 64
"""Most properties on one node or edge."""
