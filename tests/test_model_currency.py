"""The built model is what every solver and study takes (parameters as a convenience), and every
result carries its time base and the same accessors by DOF name."""

import numpy as np
import pytest

import gearlib as gl

P = gl.GearParameters()
SYSTEM = gl.gear_system(P)
T = SYSTEM.mesh_period

# (name, call on a model); each must give the same answer for the system and for its parameters.
CALLS = {
    "modal_analysis": lambda m: gl.modal_analysis(m).frequencies_hz(),
    "frequency_response": lambda m: gl.frequency_response(m, [500.0, 1500.0]).acceleration,
    "periodic_steady_state": lambda m: gl.periodic_steady_state(m).harmonics,
    "floquet_multipliers": lambda m: gl.floquet_multipliers(m),
    "revolution_steady_state": lambda m: gl.revolution_steady_state(m, samples_per_period=8,
                                                                    n_orders=2 * P.z_p).shaft_harmonics,
    "simulate": lambda m: gl.simulate(m, t_end=3 * T, method="LSODA", rtol=1e-6, samples_per_period=16).acceleration,
    "static_equilibrium": lambda m: gl.static_equilibrium(m),
    "friction_comparison": lambda m: np.array(gl.friction_comparison(m).peak("y_p")),
    "damping_study": lambda m: gl.damping_study(m, [0.05], forms=("equivalent-mass",)).peaks("equivalent-mass")[1],
    "mean_system_response": lambda m: gl.mean_system_response(m, [700.0]).response.acceleration,
    "bearing_stiffness_scan": lambda m: gl.bearing_stiffness_scan(m, [1e8]).frequencies_hz(),
    "speed_sweep": lambda m: gl.speed_sweep(m, [1485.0]).amplitudes["y_p"],
    "resonance_speeds": lambda m: gl.resonance_speeds(m)[1],
    "stability_map": lambda m: gl.stability_map(m, [1485.0], "mu0", [0.1]).spectral_radius,
    "cracked_mesh": lambda m: gl.cracked_mesh(m, 5e-4).mesh.coefficients(np.array([0.3 * T])).K_m,
}


@pytest.mark.parametrize("name", sorted(CALLS))
def test_a_solver_or_study_takes_the_built_model_or_its_parameters_alike(name):
    np.testing.assert_array_equal(CALLS[name](SYSTEM), CALLS[name](P))


@pytest.mark.parametrize("solver", [gl.periodic_steady_state, gl.simulate, gl.modal_analysis,
                                    gl.revolution_steady_state, gl.friction_comparison])
def test_anything_else_is_a_type_error_that_says_what_is_accepted(solver):
    with pytest.raises(TypeError, match="GearSystem.*GearParameters"):
        solver({"mu0": 0.1})


def test_every_response_carries_its_time_base_and_accessors_by_dof_name():
    q = P.replace(n_p_rpm=1000.0)
    responses = [gl.periodic_steady_state(q),
                 gl.simulate(q, t_end=3 * gl.gear_system(q).mesh_period, method="LSODA", samples_per_period=16),
                 gl.revolution_steady_state(q, samples_per_period=8, n_orders=q.z_p)]
    for r in responses:
        assert isinstance(r, gl.Response)
        tb = r.time_base
        assert tb.gmf_hz == pytest.approx(q.z_p * 1000.0 / 60.0, rel=1e-15)
        assert tb.mesh_period * tb.gmf_hz == pytest.approx(1.0, rel=1e-15)
        assert tb.revolution_period == pytest.approx(q.z_p * tb.mesh_period, rel=1e-15)
        # the model turns the gear at r_p / r_g (base circles roll): the printed radii, not z_p / z_g
        assert tb.gear_shaft_hz == pytest.approx(tb.pinion_shaft_hz * q.r_p / q.r_g, rel=1e-12)
        i = gl.DOF_NAMES.index("x_p")
        assert r.dof("x_p") == i
        np.testing.assert_array_equal(r.acceleration_of("x_p"), r.acceleration[i])
        with pytest.raises(ValueError, match="dof='z_p'.*theta_p, theta_g, y_p, y_g, x_p, x_g"):
            r.peak_of("z_p")
    assert gl.mean_system_response(q, [700.0]).time_base == gl.gear_system(q).time_base
    assert gl.cracked_mesh(q, 0.0).mesh.time_base == gl.gear_system(q).time_base


def test_from_the_scorecard_to_the_mesh_force_in_four_modules_and_five_returns():
    """The call chain the issue set as target: following the parameters from ``scorecard(p)`` to where
    the mesh force is formed (``GearSystem.mesh_force_rows``), at most 4 modules and at most 5 returns
    up to the scorecard, with the model built afresh (no cache hides a step)."""
    import sys

    from gearlib.model.geometry import gear_geometry
    from gearlib.model.system import gear_system
    from gearlib.studies.scorecard import scorecard

    gear_system.__wrapped__.cache_clear()
    gear_geometry.__wrapped__.cache_clear()
    stacks = []

    def tracer(frame, event, arg):
        if event == "call" and frame.f_code.co_name == "mesh_force_rows" and not stacks:
            f, stack = frame, []
            while f is not None:
                if f.f_globals.get("__name__", "").startswith("gearlib"):
                    stack.append((f.f_globals["__name__"], f.f_code.co_name))
                f = f.f_back
            stacks.append(stack[::-1])

    sys.settrace(tracer)
    try:
        scorecard(gl.GearParameters(zeta_mesh=0.0999))  # a parameter set no other test has built
    finally:
        sys.settrace(None)
    stack = stacks[0]
    chain = stack[[name for _, name in stack].index("scorecard"):]
    assert chain[-1] == ("gearlib.model.system", "mesh_force_rows")
    assert len({module for module, _ in chain}) <= 4, chain
    assert len(chain) - 1 <= 5, chain
