"""One renderer per README table block; see ``bench/readme_tables.py``."""
