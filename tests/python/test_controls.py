"""Controls from Python: a reimplementation of the built-in `plain` defenders
(controllers/src/plain.cpp, HoldDefenders) gives the C++ controller's trajectories bit for bit."""
import math

import numpy as np
import pytest

import stringnet


def saturate(gx, gy, u_bar):
    """Ω_ū(g) = min(‖g‖, ū)·g/‖g‖ [T-RO 2021 eq. 6], in the order of vec2.hpp's saturate."""
    n = math.sqrt(gx * gx + gy * gy)
    if n > u_bar:
        k = u_bar / n
        return gx * k, gy * k
    return gx, gy


def hold_defenders(state, station, na, u_max, drag):
    """u = −(r − r_station) − 2v + C_D‖v‖v, saturated at ū_d (HoldDefenders::act)."""
    u = np.empty((len(station), 2))
    for j, (sx, sy) in enumerate(station):
        rx, ry = state["positions"][na + j]
        vx, vy = state["velocities"][na + j]
        k = drag * math.sqrt(vx * vx + vy * vy)
        gx = -1.0 * (rx - sx) - 2.0 * vx + k * vx
        gy = -1.0 * (ry - sy) - 2.0 * vy + k * vy
        u[j] = saturate(gx, gy, u_max)
    return u


def test_python_plain_defenders_equal_cpp(paper):
    sc = stringnet.load_scenario(paper, overrides={"time.t_max": 30})
    cpp = stringnet.Simulation(sc, defenders="plain")
    py = stringnet.Simulation(sc, defenders="plain")  # its own act() is replaced every tick
    na = sc.n_attackers
    station = [tuple(p) for p in sc.defender_positions]  # HoldDefenders' stations
    while not cpp.finished:
        py.set_controls("defenders",
                        hold_defenders(py.state(), station, na, sc.u_max_defenders, sc.drag))
        py.step()
        cpp.step()
        a, b = cpp.state(), py.state()
        assert np.array_equal(a["positions"], b["positions"]), f"t = {a['t']}"
        assert np.array_equal(a["velocities"], b["velocities"])
    assert py.finished and py.outcome == cpp.outcome
    assert cpp.time == pytest.approx(30.0)


def test_controls_are_clamped_to_u_max(paper):
    sc = stringnet.load_scenario(paper)
    sim = stringnet.Simulation(sc)
    u = np.zeros((sc.n_attackers, 2))
    u[:, 0] = 100 * sc.u_max_attackers
    sim.set_controls("attackers", u)
    sim.step()
    applied = sim.state()["controls"][: sc.n_attackers]
    assert np.allclose(np.linalg.norm(applied, axis=1), sc.u_max_attackers, rtol=1e-12)


def test_wrong_control_shape_raises_value_error(paper):
    sc = stringnet.load_scenario(paper)
    sim = stringnet.Simulation(sc)
    with pytest.raises(ValueError, match=r"shape \(18, 2\)"):
        sim.set_controls("defenders", np.zeros((17, 2)))
    with pytest.raises(ValueError):
        sim.set_controls("defenders", np.zeros((18, 3)))
    with pytest.raises(ValueError):
        sim.set_controls("defenders", np.full((18, 2), np.nan))
    with pytest.raises(ValueError):
        sim.set_controls("referees", np.zeros((18, 2)))
