"""Fixed-duration profiles (fixed_duration_profile): the cruise family and the reduced-limit family.

Each profile either returns must last the asked duration, reach the target state and hold
the real limits (asymmetric ones too); the compiled kernels equal their Python form; and
the reduced-limit family must time the axes the cruise family cannot, including the
durations just below a blocked interval that only a slower branch of extremal profiles
reaches.
"""

from __future__ import annotations

import numpy as np
import pytest

from motionstack import JointLimits
from motionstack.joint import point_to_point, point_to_point_durations
from motionstack.timing.cruise_kernel import cruise_profile_kernel
from motionstack.timing.fixed_duration_profile import cruise_profile, scaled_limit_profile
from motionstack.timing.state_motion import plan_state_to_state


def _run(seg_t, seg_j, v0, a0):
    """End position, velocity, acceleration and the extreme |v|, |a| over the segments (exact)."""
    p, v, a = 0.0, v0, a0
    v_ext, a_ext = abs(v0), abs(a0)
    for t, jk in zip(seg_t, seg_j, strict=True):
        assert t >= 0.0
        if jk != 0.0 and 0.0 < -a / jk < t:  # velocity extremum inside the segment
            ts = -a / jk
            v_ext = max(v_ext, abs(v + ts * (a + 0.5 * jk * ts)))
        p += t * (v + t * (0.5 * a + t * jk / 6.0))
        v += t * (a + 0.5 * t * jk)
        a += t * jk
        v_ext, a_ext = max(v_ext, abs(v)), max(a_ext, abs(a))
    return p, v, a, v_ext, a_ext


def _run_signed(seg_t, seg_j, v0, a0):
    """Like :func:`_run`, with the signed extremes (v_lo, v_hi, a_lo, a_hi)."""
    p, v, a = 0.0, v0, a0
    ext = [v0, v0, a0, a0]
    for t, jk in zip(seg_t, seg_j, strict=True):
        if jk != 0.0 and 0.0 < -a / jk < t:
            ts = -a / jk
            vs = v + ts * (a + 0.5 * jk * ts)
            ext[0], ext[1] = min(ext[0], vs), max(ext[1], vs)
        p += t * (v + t * (0.5 * a + t * jk / 6.0))
        v += t * (a + 0.5 * t * jk)
        a += t * jk
        ext = [min(ext[0], v), max(ext[1], v), min(ext[2], a), max(ext[3], a)]
    return p, v, a, ext


def _check(args, result):
    pd, v0, a0, vf, af, duration, v_max, v_min, a_max, a_min, j = args
    seg_t, seg_j = result
    assert np.all(seg_t >= 0.0)
    assert seg_t.sum() == pytest.approx(duration, abs=1e-9)
    assert np.all(np.abs(seg_j) <= j * (1 + 1e-12))
    p, v, a, (v_lo, v_hi, a_lo, a_hi) = _run_signed(seg_t, seg_j, v0, a0)
    assert (p, v, a) == pytest.approx((pd, vf, af), abs=1e-8)
    tol = 1e-9
    assert v_min - tol <= v_lo and v_hi <= v_max + tol and a_min - tol <= a_lo and a_hi <= a_max + tol


def _problems(n: int, seed: int):
    """Start states to target states, asked to last a little longer than their own minimum
    (where the cruise family often has no member and the reduced limits are tried)."""
    rng = np.random.default_rng(seed)
    v_max, a_max, j = 2.0, 5.0, 50.0
    for _ in range(n):
        v0, vf = rng.uniform(-0.9, 0.9) * v_max, rng.uniform(-0.5, 0.5) * v_max
        a0, af = rng.uniform(-0.8, 0.8) * a_max, rng.uniform(-0.3, 0.3) * a_max
        pd = rng.uniform(-1.0, 1.0)
        one = [np.array([x]) for x in (pd, v0, a0, vf, af, v_max, -v_max, a_max, -a_max, j)]
        try:
            plan = plan_state_to_state(*one)
        except Exception:  # noqa: BLE001 — a target no profile reaches: not a problem for this test
            continue
        if plan.brake_time[0] > 0.0:
            continue
        duration = plan.duration * rng.uniform(1.001, 1.5)
        yield pd, v0, a0, vf, af, duration, v_max, -v_max, a_max, -a_max, j


# Axes of bench/online.py's moving-target run (a joint not setting the duration) that the
# cruise family cannot time: (pd, v0, a0, vf, af, duration, v_max, v_min, a_max, a_min, j).
BEYOND_CRUISE = [
    (0.1990163630149155, 1.2191365619450594, -0.3118725657696265, 0.4127601957199566, -1.309587896591222,
     0.23590800225110525, 2.0, -2.0, 5.0, -5.0, 50.0),
    (0.17945720860039638, 1.2011699334231827, -1.1754937255095732, 0.38094073925620986, -1.3416056666688487,
     0.22553121859281078, 2.0, -2.0, 5.0, -5.0, 50.0),
    (0.21647251574996262, 1.2227574659094849, -0.5050241662592998, 0.44122762953687833, -1.2780097879442311,
     0.24534343541670844, 2.0, -2.0, 5.0, -5.0, 50.0),
    # below the blocked interval (0.477, 0.969) s, minimum 0.374 s: only the slower extremal
    # branch under a reduced jerk lasts 0.441 s (found by the waypoint search)
    (-0.2470493964740057, 0.0, -4.560609902595415, -1.0129389864502023, -2.2803049512977074,
     0.4411443846952137, 2.991058640634777, -2.991058640634777, 9.121219814312049, -9.121219814312049,
     21.0345570728102),
]


def _cruise_problems(n: int, seed: int, *, asymmetric: bool = False):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        v_max, a_max, j = rng.uniform(0.5, 3.0), rng.uniform(1.0, 10.0), rng.uniform(10.0, 100.0)
        v_min, a_min = (-v_max * rng.uniform(0.3, 1.5), -a_max * rng.uniform(0.3, 1.5)) if asymmetric else (-v_max, -a_max)
        v0 = rng.uniform(0.9 * v_min, 0.9 * v_max)
        room = min(v_max - v0, v0 - v_min)
        a0 = rng.uniform(-0.9, 0.9) * min(a_max, -a_min, np.sqrt(2 * j * room))
        vf = rng.choice([0.0, rng.uniform(0.8 * v_min, 0.8 * v_max)])
        room = min(v_max - vf, vf - v_min)
        af = rng.choice([0.0, rng.uniform(-0.5, 0.5) * min(a_max, -a_min, np.sqrt(2 * j * room))])
        pd = rng.uniform(-2.0, 2.0)
        duration = rng.uniform(0.2, 4.0)
        yield pd, v0, a0, vf, af, duration, v_max, v_min, a_max, a_min, j


@pytest.mark.parametrize("asymmetric", [False, True])
def test_cruise_profiles_last_the_duration_within_the_limits(asymmetric):
    found = 0
    for args in _cruise_problems(80, 3, asymmetric=asymmetric):
        result = cruise_profile(*args)
        if result is not None:
            found += 1
            _check(args, result)
    assert found >= 15  # the set holds solvable problems, not only refusals


def test_cruise_kernel_equals_its_python_form():
    for args in _cruise_problems(15, 4, asymmetric=True):
        outs = []
        for fn in (cruise_profile_kernel, cruise_profile_kernel.py_func):
            t, jk = np.empty(7), np.empty(7)
            outs.append((fn(*args, t, jk), t, jk))
        assert outs[0][0] == outs[1][0]
        if outs[0][0]:
            np.testing.assert_allclose(outs[0][1], outs[1][1], rtol=0, atol=1e-12)
            np.testing.assert_array_equal(outs[0][2], outs[1][2])


@pytest.mark.parametrize("args", BEYOND_CRUISE)
def test_times_what_the_cruise_family_cannot(args):
    assert cruise_profile(*args) is None
    result = scaled_limit_profile(*args)
    assert result is not None
    _check(args, result)


@pytest.mark.parametrize("seed", [0, 1])
def test_every_profile_lasts_the_duration_within_the_limits(seed):
    found = 0
    for args in _problems(40, seed):
        result = scaled_limit_profile(*args)
        if result is not None:
            found += 1
            _check(args, result)
    assert found >= 10  # the set holds solvable problems, not only refusals


def test_every_problem_the_kernel_times_is_planned():
    """Random per-joint limits and states: point_to_point plans every problem whose
    duration the batch kernel gives (the same duration), none refused."""
    rng = np.random.default_rng(5)
    planned = 0
    for _ in range(300):
        dof = 4
        v, a, j = rng.uniform(0.5, 3, dof), rng.uniform(1, 10, dof), rng.uniform(5, 100, dof)
        lim = JointLimits(velocity=v, acceleration=a, jerk=j)
        h = rng.uniform(-1, 1, dof) * rng.choice([0.05, 0.3, 2.0])
        v0, vf = (rng.uniform(-0.9, 0.9, dof) * v for _ in range(2))
        a0 = rng.uniform(-0.9, 0.9, dof) * np.minimum(a, np.sqrt(2 * j * (v - np.abs(v0))))
        af = rng.uniform(-0.9, 0.9, dof) * np.minimum(a, np.sqrt(2 * j * (v - np.abs(vf))))
        t = point_to_point_durations(np.zeros((1, dof)), h[None], limits=lim, v0=v0[None], a0=a0[None],
                                     v1=vf[None], a1=af[None])[0]
        m = point_to_point(np.zeros(dof), h, limits=lim, v0=v0, a0=a0, v1=vf, a1=af)
        assert m.duration == pytest.approx(t, abs=1e-12)
        planned += 1
    assert planned == 300


# 7-joint problems the fixed-duration construction refused before the slower extremal branches
# were followed (joint 5 could not last the common duration): (h, v0, a0, v1, a1, v, a, j)
REFUSED_BEFORE = [
    ([0.03309327610129788, 0.037760537744204126, 0.02643247044590652, 0.008078890970583119, -0.02263482341315223, 0.007949821896019105, -0.03789080344593257], [1.1887574296873138, -0.6739485367033689, 1.11392721231053, 1.506488041938675, -0.8301938587488686, -0.11249524673633317, 1.2749996097485177], [0.6560046579259057, -1.2151306219540083, -5.825247180163478, -0.12851592595551478, -3.2498014444175984, -0.9487368392063512, 1.1389117066071521], [-0.8733089750817818, 0.7995574264393033, 0.7185212320355409, -0.9590762205053946, 0.5782553667022777, -0.17259620091073408, 1.4430688297627237], [2.541320537956515, -1.0417237779504491, -3.777088383538109, -1.0219527775237667, -4.135438529188663, 0.3393252126774726, 1.7776362486666821], [1.5761888127275272, 1.664431445840821, 1.6933829040093815, 2.3066587160870156, 1.730264915963991, 1.0214675212785167, 2.46419365809904], [7.094835003266503, 2.809726307067959, 9.431964602102456, 4.013737559517203, 5.386723025951045, 1.1080542593509863, 2.6242652382404437], [97.05715491355389, 78.9956109828122, 40.64566729317597, 96.30970531990808, 9.264800973995051, 22.25370887635191, 26.16131672189238]),
    ([0.07617262512449992, -0.13932681083421805, -0.1883748211775353, -0.20809329806966842, -0.22333634648778802, -0.17868739246321133, -0.18796134322386907], [-1.416488618523979, 0.7517620674642279, 0.016196053062129477, -0.9543185619024169, 0.17247015390156947, 1.1049006318745092, 0.7121617980542764], [6.9470894223641295, -3.9719841215246894, -0.9790775687869349, 2.675238932114958, 2.246807849955994, 3.1719717375506837, -1.5651718707926046], [1.0829220247179787, 0.8710896108123185, 0.6346120847431775, 0.6620435860567483, -0.4886801885171695, 1.4515162988813526, -0.1445738962453612], [-1.887508747108367, -1.9823828342528762, -0.07053678367906469, -0.8340416775395495, 2.3947844709436934, -3.7705561482499816, 0.6393395336340912], [2.7848161543304295, 2.751986001065856, 1.4529857468022813, 1.5356169326559597, 0.9034044549903926, 2.5782237886586237, 0.8234466627260193], [9.114605551675478, 4.947819192749985, 1.3889624128115867, 4.043457981383787, 2.9032114754511644, 5.890850873380922, 2.9034188527872367], [68.59755192192495, 31.066554668791422, 93.36422390241607, 58.89166569619998, 8.678597486086813, 44.39116045014071, 31.073854834835966]),
]


@pytest.mark.parametrize("case", REFUSED_BEFORE)
def test_seven_joint_problems_once_refused_are_planned(case):
    h, v0, a0, vf, af, v, a, j = (np.array(x) for x in case)
    lim = JointLimits(velocity=v, acceleration=a, jerk=j)
    t = point_to_point_durations(np.zeros((1, 7)), h[None], limits=lim, v0=v0[None], a0=a0[None], v1=vf[None],
                                 a1=af[None])[0]
    m = point_to_point(np.zeros(7), h, limits=lim, v0=v0, a0=a0, v1=vf, a1=af)
    assert m.duration == pytest.approx(t, abs=1e-12)
    end = m.sample(m.duration)
    np.testing.assert_allclose(end.q[0], h, atol=1e-9)
    np.testing.assert_allclose(end.qd[0], vf, atol=1e-8)
