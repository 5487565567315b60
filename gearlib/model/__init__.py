"""The model: parameters -> geometry -> mesh -> friction -> equations (SymPy) -> the built system.

Modules, in the order the data flows (see :mod:`gearlib` for the front door):
``parameters``, ``involute``, ``geometry``, ``mesh``, ``tooth_stiffness``, ``iso6336``,
``friction``, ``equations`` (the derivation), ``codegen`` and ``_derived`` (its generated numeric
form), ``system`` (the built model every solver takes), ``revolution_mesh`` (a mesh that differs
from period to period). No plotting, no widgets, no printing.
"""
