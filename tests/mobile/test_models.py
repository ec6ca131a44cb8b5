"""Vehicle models: G(q) spans the null space of the Pfaffian constraints; angles on the circle."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from motionstack import InvalidInput, MotionError
from motionstack.mobile import (
    CarLike,
    DifferentialDrive,
    RhombicLike,
    Unicycle,
    angle_difference,
    make_model,
    se2_integrate,
    unwrap_from,
    wrap_angle,
)

MODELS = [Unicycle(), DifferentialDrive(wheel_radius=0.1, track=0.4), CarLike(wheelbase=0.8),
          CarLike(wheelbase=0.8, drive="front"), RhombicLike(half_length=0.6)]
IDS = ["unicycle", "diffdrive", "car", "car-fd", "rhombic"]
ATOL = 1e-12


@pytest.mark.parametrize("model", MODELS, ids=IDS)
def test_G_spans_the_constraint_null_space(model):
    """REFERENCE §9: A(q)ᵀq̇ = 0 and q̇ = G(q)u — A·G = 0 and rank G = m = n − k."""
    q = np.random.default_rng(1).uniform(-1.2, 1.2, (50, model.n))
    A, G = model.constraints(q), model.G(q)
    assert A.shape == (50, model.n - model.m, model.n)
    np.testing.assert_allclose(A @ G, 0.0, atol=ATOL)
    assert np.all(np.linalg.matrix_rank(G) == model.m)
    assert np.all(np.linalg.matrix_rank(A) == model.n - model.m)


@pytest.mark.parametrize("model", MODELS, ids=IDS)
def test_symbolic_fields_equal_numeric_G(model):
    import sympy as sp

    syms, fields = model.symbolic_fields()
    q = np.array([0.3, -0.2, 0.7, 0.25][: model.n])
    subs = dict(zip(syms, q, strict=True))
    Gs = np.array([[float(sp.N(c.subs(subs))) for c in g] for g in fields]).T
    np.testing.assert_allclose(Gs, model.G(q), atol=1e-12)


def test_unicycle_constraint_is_the_reference_one():
    """REFERENCE §9: ẋ sin θ − ẏ cos θ = 0."""
    th = 0.4
    np.testing.assert_allclose(Unicycle().constraints([0, 0, th])[0], [np.sin(th), -np.cos(th), 0.0])


def test_differential_drive_wheel_speeds_round_trip():
    dd = DifferentialDrive(wheel_radius=0.05, track=0.3)
    wr, wl = dd.wheel_speeds(0.5, 1.2)
    assert wr == pytest.approx((0.5 + 0.15 * 1.2) / 0.05, rel=1e-12)
    v, w = dd.body_velocity(wr, wl)
    assert (v, w) == pytest.approx((0.5, 1.2), rel=1e-12)
    np.testing.assert_allclose(dd.velocity([0, 0, 0.0], [wr, wl]), [0.5, 0.0, 1.2], atol=1e-12)


def test_rhombic_steering_is_coordinated():
    """tan φ_f = a ω / v, φ_r = −φ_f; each steered wheel then rolls without slipping."""
    r = RhombicLike(half_length=0.5)
    v, w = 1.0, 0.8
    pf, pr, speed = r.steering_angles(v, w)
    assert float(pf) == pytest.approx(np.arctan(0.4)) and float(pr) == pytest.approx(-np.arctan(0.4))
    # velocity of the front wheel point (body frame) is (v, a ω): along the wheel at angle φ_f
    assert np.arctan2(0.5 * w, v) == pytest.approx(float(pf))
    assert float(speed) == pytest.approx(np.hypot(v, 0.5 * w))


def test_angles_on_the_circle():
    assert float(angle_difference(np.radians(-179), np.radians(179))) == pytest.approx(np.radians(2), abs=1e-12)
    # canonical (−π, π]: −π and +π are one point, reported as +π, and so is an angle a
    # rounding error away from −π (its sign must not depend on the CPU's last bits)
    assert float(wrap_angle(np.pi)) == np.pi
    assert float(wrap_angle(-np.pi)) == np.pi
    assert float(wrap_angle(-np.pi + 8e-15)) == np.pi
    assert float(wrap_angle(-np.pi - 5e-16)) == pytest.approx(np.pi, abs=1e-15)
    assert float(wrap_angle(-np.pi + 1e-6)) == pytest.approx(-np.pi + 1e-6, abs=1e-15)
    raw = wrap_angle(np.linspace(0, 6 * np.pi, 200))
    np.testing.assert_allclose(unwrap_from(0.0, raw), np.linspace(0, 6 * np.pi, 200), atol=1e-12)
    q = Unicycle().integrate([0, 0, 3.1], [0, 0, 0.1])
    assert q[2] == pytest.approx(3.2 - 2 * np.pi)
    assert Unicycle().difference([0, 0, -3.1], [0, 0, 3.1])[2] == pytest.approx(2 * np.pi - 6.2)


@pytest.mark.parametrize("twist", [(1.0, 0.7), (0.5, 0.0), (-0.8, 2.0), (0.3, 1e-7)])
def test_se2_integrate_is_exact(twist):
    pose = np.array([0.5, -1.0, 3.0])
    dt = 1.7
    sol = solve_ivp(lambda t, q: [twist[0] * np.cos(q[2]), twist[0] * np.sin(q[2]), twist[1]], (0, dt), pose,
                    rtol=1e-12, atol=1e-12)
    end = sol.y[:, -1]
    got = se2_integrate(pose, twist, period=dt)
    np.testing.assert_allclose(got[:2], end[:2], atol=1e-9)
    assert float(angle_difference(got[2], end[2])) == pytest.approx(0.0, abs=1e-9)
    assert -np.pi < got[2] <= np.pi


@pytest.mark.parametrize("make, fragment", [
    (lambda: CarLike(wheelbase=-1.0), "`wheelbase` must be finite and > 0"),
    (lambda: CarLike(wheelbase=0.0), "`wheelbase`"),
    (lambda: CarLike(drive="sideways"), "unknown `drive`"),
    (lambda: CarLike(steering_max=2.0), "`steering_max` must be < π/2"),
    (lambda: DifferentialDrive(track=-0.2), "`track`"),
    (lambda: DifferentialDrive(wheel_radius=float("nan")), "`wheel_radius` must be finite"),
    (lambda: RhombicLike(half_length=0), "`half_length`"),
    (lambda: make_model("tank"), "unknown `model` 'tank'"),
    (lambda: make_model("car", track=1.0), "bad parameter for model 'car'"),
    (lambda: Unicycle().G([0.0, 1.0]), "expected 3 values"),
    (lambda: CarLike().velocity([0, 0, 0, 0], [1.0]), "expected 2 values"),
])
def test_bad_model_inputs(make, fragment):
    with pytest.raises(MotionError) as exc:
        make()
    assert isinstance(exc.value, InvalidInput)
    assert fragment in str(exc.value) and "\n" not in str(exc.value)
