"""Classical motion planning for the multi-UR5 cell: the OMPL reference and its parts."""
