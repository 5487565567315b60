"""Every parameter study gives the same result serially, on a process pool and on a Dask cluster."""

from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

from gearlib import GearParameters
from gearlib.studies.cracked_tooth import crack_depth_sweep
from gearlib.studies.identification import identification_study
from gearlib.studies.parallel import map_points
from gearlib.studies.comparison import damping_study
from gearlib.studies.modal_studies import bearing_stiffness_scan
from gearlib.studies.sweep import speed_sweep, stability_map
from gearlib.studies.variants import friction_variant_study

P = GearParameters()


def _double(x):
    return 2 * x


def _fail(x):
    raise ArithmeticError(f"point {x} failed")


@pytest.fixture(scope="module")
def pool():
    with ProcessPoolExecutor(max_workers=2) as ex:
        yield ex


def _studies(executor):
    """Small versions of every study, as plain arrays to compare."""
    sweep = speed_sweep(P, [900.0, 1485.0, 2100.0], executor=executor)
    smap = stability_map(P, [1000.0, 1485.0], "zeta_mesh", [0.05, 0.1], executor=executor)
    scan = bearing_stiffness_scan(P, [2e7, 5e7], [6e7, 9e7], executor=executor)
    ident = identification_study(P, np.logspace(7, 9, 3), np.logspace(7, 9, 2), executor=executor)
    damping = damping_study(P, [0.05, 0.1], executor=executor)
    crack = crack_depth_sweep(P, [0.0, 1e-3], [0.0, 0.1], executor=executor)
    variants = friction_variant_study(P, ("derived", "printed-sign", "full-load"), executor=executor)
    return {
        "sweep y": sweep.amplitudes["y_p"], "sweep x": sweep.amplitudes["x_p"], "sweep rho": sweep.spectral_radius,
        "stability": smap.spectral_radius,
        "scan": scan.frequencies_hz(),
        "ident line": ident.line.frequencies_hz(), "ident top": ident.grid_highest_hz,
        "damping": np.array([damping.peaks(f) for f in damping.forms]),
        "crack fm4": crack.values("fm4"), "crack sidebands": crack.values("sideband_index"),
        "crack acceleration": np.array([[s.acceleration for s in row] for row in crack.states]),
        "variants": np.array([[r.with_["y"], r.with_["x"], r.without["y"]] for r in variants]),
    }


@pytest.fixture(scope="module")
def serial():
    return _studies(None)


def test_studies_on_a_process_pool_equal_the_serial_run(serial, pool):
    parallel = _studies(pool)
    assert parallel.keys() == serial.keys()
    for name in serial:
        np.testing.assert_array_equal(parallel[name], serial[name], err_msg=name)


def test_studies_on_a_dask_cluster_equal_the_serial_run(serial):
    import distributed  # the extra gearlib[dask], installed by the test extra on both stacks
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
        on_dask = _studies(client.get_executor())
    for name in serial:
        np.testing.assert_array_equal(on_dask[name], serial[name], err_msg=name)


def test_map_points_keeps_order_and_reports_a_failed_point():
    with ThreadPoolExecutor(2) as ex:
        assert map_points(_double, range(5), executor=ex) == [0, 2, 4, 6, 8]
        with pytest.raises(ArithmeticError, match="point 3 failed"):
            map_points(_fail, [3], executor=ex)
    assert map_points(_double, range(3)) == [0, 2, 4]


def test_an_object_that_is_not_an_executor_is_refused():
    with pytest.raises(TypeError, match="executor=.*concurrent.futures.Executor"):
        map_points(_double, [1], executor=object())
