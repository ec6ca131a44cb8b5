"""Multi-point joint trajectories: one entry point for every interpolation method.

:func:`interpolate` takes knots ``(t_k, q_k)`` and a method name and returns an
:class:`~motionstack.joint.interpolated.InterpolatedTrajectory` (a
:class:`~motionstack.Trajectory` backed by a
:class:`~motionstack.timing.PiecewisePolynomial`). [Rocco, pp. 63–82], [Niku, §5.4–5.5].

========== ====================================================== ===================
method     what                                                   through the points
========== ====================================================== ===================
polynomial one polynomial of degree n − 1 (Vandermonde)           yes
cubic      piecewise cubics, given or sign-rule knot velocities   yes
spline     cubic spline: clamped, natural or periodic ends        yes
lspb       linear segments with parabolic blends                  near (``exact_via``: yes)
tvp        overlapping trapezoidal velocity profiles              near
353, 434   three segments: lift-off, travel, set-down             yes
========== ====================================================== ===================
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..limits import JointLimits
from ..timing import verify_limits
from ..validation import FloatArray, as_positive_scalar, as_positive_vector, check_choice
from .blends import default_blend_acceleration, lspb
from .cubic import as_knot_velocities, piecewise_cubic
from .interpolated import InterpolatedTrajectory
from .interpolation_methods import METHODS, Method
from .knots import Knots, as_knot_times, as_knot_vector, as_limits, as_points
from .overlap import tvp_from_limits, tvp_given_times
from .polynomial_fit import vandermonde_polynomial, warn_if_ill_conditioned
from .segment_timing import fastest_uniform, rest_to_rest_durations
from .spline import SPLINE_ENDS, check_periodic, cubic_spline
from .three_segment import THREE_SEGMENT_DEGREES, three_segment

__all__ = ["METHOD_OPTIONS", "interpolate"]


#: Keyword options each method accepts (besides ``limits``).
METHOD_OPTIONS: dict[str, tuple[str, ...]] = {
    "polynomial": (),
    "cubic": ("velocities",),
    "spline": ("bc", "v0", "v1"),
    "lspb": ("acceleration", "exact_via"),
    "tvp": ("accel_time", "acceleration"),
    "353": ("v0", "v1", "a0", "a1"),
    "434": ("v0", "v1", "a0", "a1"),
}


def interpolate(
    points: ArrayLike,
    *,
    method: Method = "spline",
    times: ArrayLike | None = None,
    limits: JointLimits | None = None,
    **options: Any,
) -> InterpolatedTrajectory:
    """A joint trajectory through (or near) the points ``q_k`` at the times ``t_k``.

    The argument order is the one of :func:`~motionstack.joint.min_time_spline`: the
    points first, then keyword options (``method``, the knot times ``times``, ``limits``).

    Parameters
    ----------
    points : array_like, shape (n, dof) or (n,)
        Knot positions, rad (one row per knot; a 1-D array is one joint), ``n ≥ 2``.
    method : {"polynomial", "cubic", "spline", "lspb", "tvp", "353", "434"}
        The interpolation method (see the module table).
    times : array_like, shape (n,), optional
        Knot times, s, strictly increasing. The trajectory's time 0 is ``times[0]``.
        Omit them when ``limits`` give velocity and acceleration: each segment then first
        gets the duration of the fastest synchronised rest-to-rest move, and the timing is
        scaled uniformly to the fastest that meets every limit (``tvp`` times its moves
        directly from the limits).
    limits : JointLimits, optional
        Position, velocity, acceleration and jerk limits. The result is verified
        against them at every instant (exact per-piece peaks).
    **options
        Method options (an unknown one raises):

        * ``cubic``: ``velocities`` (n, dof) rad/s — knot velocities; default the sign
          rule of [Rocco, p. 69].
        * ``spline``: ``bc`` ∈ {"clamped", "natural", "periodic"} (default clamped);
          ``v0``, ``v1`` (dof,) rad/s for clamped ends (default 0).
        * ``lspb``: ``acceleration`` (dof,) rad/s² — blend acceleration per joint
          (default ``limits.acceleration``, else twice the smallest that fits);
          ``exact_via`` (bool) — pass through the via points ([Niku, Fig. 5.9]).
        * ``tvp``: ``accel_time`` s — common ramp time (times given only);
          ``acceleration`` (dof,) rad/s² — bound that sets the ramp time (default
          ``limits.acceleration``).
        * ``353``, ``434``: ``v0``, ``v1`` rad/s, ``a0``, ``a1`` rad/s²
          (default 0); exactly 4 knots.

    Returns
    -------
    InterpolatedTrajectory
        Samples of shape (N, dof); knot states, ``passes_through_points``, resolved
        ``parameters``.

    Raises
    ------
    InvalidInput
        Bad shapes, NaN, fewer than 2 points, non-increasing times (naming the knot),
        unknown method or option, periodic ends with first ≠ last point, points outside
        the position range, or limits no timing can meet (an assigned velocity above the
        velocity limit, ...).
    LimitViolation
        The given times make the motion exceed a limit (naming joint, time and segment).

    Warns
    -----
    IllConditioned
        ``polynomial`` with a Vandermonde condition number above ``COND_WARN``.
    LimitWarning
        A jerk limit with a method whose acceleration steps at the knots.

    Notes
    -----
    Continuity: ``polynomial`` all derivatives; ``spline``, ``353``, ``434`` position,
    velocity and acceleration; ``cubic``, ``lspb``, ``tvp`` position and velocity.

    Examples
    --------
    The worked example of [Rocco, pp. 65–79], in degrees:

    >>> import numpy as np
    >>> traj = interpolate(np.radians([10, 20, 0, 30, 40]), method="spline", times=[0, 2, 4, 8, 10])
    >>> traj.duration, traj.sample(np.linspace(0, 10, 11)).q.shape
    (10.0, (11, 1))
    >>> np.round(np.degrees(traj.knot_velocities.ravel()), 4)
    array([ 0.    , -1.9336, -7.2656,  9.9609,  0.    ])
    """
    if isinstance(method, int) and not isinstance(method, bool):
        method = str(method)
    if not isinstance(method, str) and method is not None:
        raise InvalidInput(
            "`method` must be one of: " + ", ".join(METHODS) + f", got {type(method).__name__} — hint: the "
            "signature is interpolate(points, *, method=..., times=...); the knot times are the keyword `times`"
        )
    method = check_choice("method", method, METHODS)
    allowed = METHOD_OPTIONS[method]
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        takes = ", ".join(f"`{o}`" for o in allowed) or "none"
        raise InvalidInput(
            f"method {method!r} takes no option {', '.join(f'`{u}`' for u in unknown)}; its "
            f"options are: {takes} (and `limits`)"
        )
    q = as_points(points)
    n, dof = q.shape
    lim = as_limits(limits, dof)
    spec = _resolve_options(method, options, n, dof)
    if method == "spline" and spec["bc"] == "periodic":
        q = check_periodic(q)
    _check_points_in_range(q, lim)
    if lim is not None:
        _check_meetable(method, spec, lim)
    if times is None:
        traj = _from_limits(method, q, spec, lim)
    else:
        t, t0 = as_knot_times(times, n)
        traj = _build(method, Knots(t, q, t0), spec, lim)
    if traj.condition_number is not None:
        warn_if_ill_conditioned(traj.condition_number, n, stacklevel=2)
    hint = ("give longer knot times, or omit `times` to let the limits set them" if times is not None else
            "the limits set these knot times, so this is a motionstack defect (please report it); "
            "as a workaround give `times` or use method 'spline'")
    verify_limits(traj.piecewise, lim, what=method, knot_times=traj.knot_times, hint=hint)
    return traj


# -- options --------------------------------------------------------------------------
def _resolve_options(method: str, options: dict[str, Any], n: int, dof: int) -> dict[str, Any]:
    """Validate the options of ``method`` and fill in the defaults."""
    spec: dict[str, Any] = {}
    if method == "cubic":
        v = options.get("velocities")
        spec["velocities"] = None if v is None else as_knot_velocities(v, n, dof)
    elif method == "spline":
        bc = check_choice("bc", options.get("bc", "clamped"), SPLINE_ENDS)
        if bc != "clamped":
            given = [k for k in ("v0", "v1") if options.get(k) is not None]
            if given:
                raise InvalidInput(
                    f"spline: {', '.join(f'`{g}`' for g in given)} only apply to bc='clamped', "
                    f"not bc={bc!r} — hint: drop them, or use bc='clamped'"
                )
        spec["bc"] = bc
        for key in ("v0", "v1"):
            value = options.get(key)
            spec[key] = as_knot_vector(key, 0.0 if value is None else value, dof)
    elif method == "lspb":
        acc = options.get("acceleration")
        spec["acceleration"] = None if acc is None else as_positive_vector("acceleration", acc, size=dof)
        exact = options.get("exact_via", False)
        if not isinstance(exact, (bool, np.bool_)):
            raise InvalidInput(f"`exact_via` must be True or False, got {exact!r}")
        spec["exact_via"] = bool(exact)
    elif method == "tvp":
        tau = options.get("accel_time")
        spec["accel_time"] = None if tau is None else as_positive_scalar("accel_time", tau)
        acc = options.get("acceleration")
        spec["acceleration"] = None if acc is None else as_positive_vector("acceleration", acc, size=dof)
        if spec["accel_time"] is not None and spec["acceleration"] is not None:
            raise InvalidInput("tvp: give `accel_time` or `acceleration`, not both — `accel_time` fixes the ramp, `acceleration` derives it")
    elif method in THREE_SEGMENT_DEGREES:
        if n != 4:
            raise InvalidInput(
                f"method {method!r} needs exactly 4 knots (start, lift-off, set-down, goal), "
                f"got {n} — hint: use method 'spline' for any number of knots"
            )
        for key in ("v0", "v1", "a0", "a1"):
            value = options.get(key)
            spec[key] = as_knot_vector(key, 0.0 if value is None else value, dof)
    return spec


def _check_points_in_range(q: FloatArray, lim: JointLimits | None) -> None:
    if lim is None:
        return
    for bound, name, sign in ((lim.position_max, "position_max", 1.0), (lim.position_min, "position_min", -1.0)):
        if bound is None:
            continue
        bad = np.argwhere(sign * (q - bound) > 0.0)
        if bad.size:
            k, j = (int(x) for x in bad[0])
            word = "above" if sign > 0 else "below"
            raise InvalidInput(
                f"`points[{k}, {j}]` = {float(q[k, j])!r} (knot {k}, joint {j + 1}) is {word} "
                f"`limits.{name}[{j}]` = {float(bound[j])!r}; no timing can reach it — hint: move "
                "the knot inside the joint range"
            )


def _check_meetable(method: str, spec: dict[str, Any], lim: JointLimits) -> None:
    """Reject assigned values that break a limit whatever the timing."""
    checks: list[tuple[str, FloatArray, FloatArray | None, str]] = []
    if method == "cubic" and spec["velocities"] is not None:
        checks.append(("velocities", spec["velocities"], lim.velocity, "velocity"))
    if method == "spline" and spec["bc"] == "clamped":
        checks += [("v0", spec["v0"], lim.velocity, "velocity"), ("v1", spec["v1"], lim.velocity, "velocity")]
    if method in THREE_SEGMENT_DEGREES:
        checks += [
            ("v0", spec["v0"], lim.velocity, "velocity"),
            ("v1", spec["v1"], lim.velocity, "velocity"),
            ("a0", spec["a0"], lim.acceleration, "acceleration"),
            ("a1", spec["a1"], lim.acceleration, "acceleration"),
        ]
    if method in ("lspb", "tvp") and spec["acceleration"] is not None:
        checks.append(("acceleration", spec["acceleration"], lim.acceleration, "acceleration"))
    for name, value, bound, quantity in checks:
        if bound is None:
            continue
        over = np.argwhere(np.abs(value) > bound * (1.0 + 1e-12))
        if over.size:
            idx = tuple(int(x) for x in over[0])
            j = idx[-1]
            where = f"[{', '.join(map(str, idx))}]"
            knot = f" (knot {idx[0]}, joint {j + 1})" if len(idx) == 2 else f" (joint {j + 1})"
            raise InvalidInput(
                f"`{name}{where}` = {float(value[idx])!r}{knot} exceeds the {quantity} limit "
                f"{float(bound[j])!r}, so no timing can meet the limits — hint: lower it or "
                f"raise `limits.{quantity}[{j}]`"
            )


# -- building -------------------------------------------------------------------------
def _build(method: str, knots: Knots, spec: dict[str, Any], lim: JointLimits | None) -> InterpolatedTrajectory:
    """The trajectory of ``method`` at the given knot times (no limit check)."""
    if method == "polynomial":
        pp, cond = vandermonde_polynomial(knots)
        return InterpolatedTrajectory(method, pp, knots, condition_number=cond)
    if method == "cubic":
        pp, v = piecewise_cubic(knots, velocities=spec["velocities"])
        rule = "given" if spec["velocities"] is not None else "sign rule ([Rocco, p. 69])"
        return InterpolatedTrajectory(method, pp, knots, parameters={"velocities": v, "velocity_rule": rule})
    if method == "spline":
        pp, _ = cubic_spline(knots, bc=spec["bc"], v0=spec["v0"], v1=spec["v1"])
        params = {"bc": spec["bc"]}
        if spec["bc"] == "clamped":
            params.update(v0=spec["v0"], v1=spec["v1"])
        return InterpolatedTrajectory(method, pp, knots, parameters=params)
    if method == "lspb":
        acc = spec["acceleration"]
        if acc is None:
            acc = lim.acceleration if lim is not None and lim.acceleration is not None else None
        if acc is None:
            acc = default_blend_acceleration(knots, exact_via=spec["exact_via"])
        pp, info = lspb(knots, acc, exact_via=spec["exact_via"])
        return InterpolatedTrajectory(
            method, pp, knots, parameters={"acceleration": acc, "exact_via": spec["exact_via"], **info}
        )
    if method == "tvp":
        acc = spec["acceleration"]
        if acc is None and spec["accel_time"] is None and lim is not None:
            acc = lim.acceleration
        pp, info = tvp_given_times(knots, accel_time=spec["accel_time"], acceleration=acc)
        return InterpolatedTrajectory(method, pp, knots, parameters=info)
    degrees = THREE_SEGMENT_DEGREES[method]
    pp = three_segment(
        knots, degrees, v0=spec["v0"], v1=spec["v1"], a0=spec["a0"], a1=spec["a1"]
    )
    return InterpolatedTrajectory(method, pp, knots, parameters={"degrees": degrees, **{k: spec[k] for k in ("v0", "v1", "a0", "a1")}})


def _from_limits(method: str, q: FloatArray, spec: dict[str, Any], lim: JointLimits | None) -> InterpolatedTrajectory:
    """Times omitted: durations from the limits (joints synchronised)."""
    if lim is None or lim.velocity is None or lim.acceleration is None:
        raise InvalidInput(
            "`times` may be omitted only when `limits` give `velocity` and `acceleration` — "
            "hint: pass times=[...] or limits=JointLimits(velocity=..., acceleration=...)"
        )
    if method == "tvp":
        if spec["accel_time"] is not None:
            raise InvalidInput("tvp: `accel_time` needs `times`; with times from the limits the ramps are the limits' own")
        use = lim if spec["acceleration"] is None else JointLimits(velocity=lim.velocity, acceleration=spec["acceleration"])
        pp, t, info = tvp_from_limits(q, use)
        return InterpolatedTrajectory(method, pp, Knots(t, q), parameters={**info, "timing": "limits"})
    durations = rest_to_rest_durations(q, lim)

    def build(d: FloatArray) -> InterpolatedTrajectory:
        return _build(method, Knots(np.concatenate([[0.0], np.cumsum(d)]), q), spec, lim)

    traj, time_scale = fastest_uniform(build, durations, lim, what=method)
    traj.parameters = MappingProxyType({**traj.parameters, "timing": "limits", "time_scale": time_scale})
    return traj
