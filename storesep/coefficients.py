"""The seed's six aerodynamic coefficient names, shared by the grid database's columns, the load
histories a replay reads and the store XML's inputs (store body axes about the store CG: CN up,
CY right, CAT aft; CLL, CLM, CLN right-wing-down, nose-up, nose-right; forces / (q S), moments /
(q S d)). Core module: no dependencies."""

COEFFICIENTS = ("CN", "CLM", "CY", "CLN", "CLL", "CAT")
MOMENTS = ("CLM", "CLN", "CLL")  # the ones that carry the reference length
