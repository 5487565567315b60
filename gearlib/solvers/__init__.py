"""The solvers: each takes the model (:class:`~gearlib.model.system.GearSystem`, or parameters) and
returns a result that follows :class:`~gearlib.solvers.response.Response`.

``modal`` (the mean system's modes and frequency response), ``periodic`` (the exact steady state
over a mesh period), ``revolution`` (over a pinion revolution), ``simulation`` (time integration),
``spectra`` (FFT), ``indicators`` (condition indicators of a revolution's signal), ``response``
(the protocol and the accessors by DOF name).
"""
