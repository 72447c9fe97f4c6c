"""The one table of built-in model names: what a case, a command or an API call flies when it
does not say. Nothing else in storesep names a model; every name here is a folder on the model
search path (storesep/models/library.py), and a user's folder of the same name comes first."""

from types import MappingProxyType

# The carrier and the store a scenario, a matrix case or an API call gets by default.
CARRIER = "f16"
STORE = "eglin_store"
# The station a case releases from by default: one of the carrier's geometry.toml [stations].
STATION = "7"
# The carrier of the published stability-and-control trims (storesep trim's twin of CARRIER).
SL_CARRIER = "f16_lofi"
# JSBSim's own F-16 (in the jsbsim package's aircraft folder): the trim table's peer.
JSBSIM_PEER = "f16"
# The wing/pylon geometry of the Eglin CFD benchmark (storesep validate eglin-method).
EGLIN_WING = "eglin_wing"
# Tacview's object names (ACMI "Name=") for the built-in carriers; others are written as named.
TACVIEW_NAMES = MappingProxyType({"f16": "F-16C"})
