"""Built-in robot models: ``puma560``, ``ur5``, ``planar2r``, ``planar3r``, ``scara``, ``arm7``.

Each model has a documented home (ready) configuration inside its limits, away from
singularities (:attr:`Robot.home`).

Every number carries its source in a comment. Where no published value exists the
number is marked **assumed** — a plausible nominal value, to be replaced by the
integrator's data before it is relied on. Models are built on demand by
:func:`~motionstack.robot.load_robot` (nothing is computed at import).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..limits import JointLimits
from .closed_form import PlanarThreeLink, PlanarTwoLink, Puma, Scara, UniversalRobot
from .dh import DHRow
from .inertia import LinkInertia
from .robot import Robot
from .urdf import bundled_urdf

__all__: list[str] = []

_DEG = np.pi / 180.0


def _puma560() -> Robot:
    """Unimation PUMA 560, standard DH.

    Kinematics, inertial parameters, gear ratios and motor inertias: P. Corke and
    B. Armstrong-Hélouvry, "A search for consensus among model parameters reported for
    the PUMA 560 robot", ICRA 1994 — the consensus values built on Armstrong, Khatib &
    Burdick (1986), as transcribed in Robotics Toolbox for Python ``models/DH/Puma560.py``
    (d3 = 0.15005 m). The base height d1, mounting surface to shoulder axis, is 26.45 in =
    0.67183 m in that file; this model uses 0.672 m, the same length rounded to the
    millimetre (0.17 mm longer), kept because the reference poses in the tests and
    documentation were computed with it.
    Joint ranges: Wang & Chen, IEEE Trans. RA 7(4) 1991 (same transcription).
    """
    h = np.pi / 2
    rows = [
        DHRow(d=0.672, a=0.0, alpha=h, name="waist"),          # 26.45 in = 0.67183 m (RTB), to 1 mm
        DHRow(d=0.0, a=0.4318, alpha=0.0, name="shoulder"),    # a2 = 17 in
        DHRow(d=0.15005, a=0.0203, alpha=-h, name="elbow"),    # d3, a3
        DHRow(d=0.4318, a=0.0, alpha=h, name="wrist1"),        # d4 = 17 in
        DHRow(d=0.0, a=0.0, alpha=-h, name="wrist2"),
        DHRow(d=0.0, a=0.0, alpha=0.0, name="wrist3"),
    ]
    # Inertia about the COM in the DH link frame, (Ixx, Iyy, Izz, Ixy, Iyz, Ixz), kg·m²;
    # COM in the link frame, m; masses, kg. Corke & Armstrong-Hélouvry 1994 (AKB86).
    # Link 1: the source gives m = 0 and only Iyy = 0.35 (link 1 rotates about z0 = y1).
    # Identified values: links 1 and 3 violate the triangle inequality of principal
    # moments; kept as published.
    inertias = [
        LinkInertia(mass=0.0, com=[0, 0, 0], inertia=[0, 0.35, 0, 0, 0, 0]),
        LinkInertia(mass=17.4, com=[-0.3638, 0.006, 0.2275], inertia=[0.13, 0.524, 0.539, 0, 0, 0]),
        LinkInertia(mass=4.8, com=[-0.0203, -0.0141, 0.070], inertia=[0.066, 0.086, 0.0125, 0, 0, 0]),
        LinkInertia(mass=0.82, com=[0, 0.019, 0], inertia=[1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0]),
        LinkInertia(mass=0.34, com=[0, 0, 0], inertia=[0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0]),
        LinkInertia(mass=0.09, com=[0, 0, 0.032], inertia=[0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]),
    ]
    # Reflected motor inertia G²·Jm, same source: Jm = 200e-6 (j1–3), 33e-6 (j4–6) kg·m²;
    # G = −62.6111, 107.815, −53.7063, 76.0364, 71.923, 76.686.
    G = np.array([-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686])
    Jm = np.array([200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6])
    limits = JointLimits(
        # Wang & Chen 1991, as in the Robotics Toolbox model, deg.
        position_min=np.array([-160, -45, -225, -110, -100, -266]) * _DEG,
        position_max=np.array([160, 225, 45, 170, 100, 266]) * _DEG,
        # assumed: no joint-rate table in the sources above; nominal values of the
        # order of the PUMA's quoted 1 m/s tool speed.
        velocity=[2.0, 2.0, 2.0, 4.0, 4.0, 4.0],
        acceleration=[5.0, 5.0, 5.0, 10.0, 10.0, 10.0],   # assumed
        # Maximum joint torques widely quoted for the PUMA 560 in time-optimal planning
        # studies (from Unimation drive data); nominal, N·m.
        torque=[97.6, 186.4, 89.4, 24.2, 20.1, 21.3],
    )
    # Home: Robotics Toolbox's "nominal" pose qn = (0, 45°, 180°, 0, 45°, 0) with q3 taken
    # as −180° (the same angle inside the range [−225°, 45°]): arm forward, elbow up, wrist
    # bent 45° — condition index 0.13, clear of the wrist (q5 = 0), elbow and shoulder
    # singularities.
    home = [0.0, np.pi / 4, -np.pi, 0.0, np.pi / 4, 0.0]
    return Robot.from_dh(rows, limits=limits, inertias=inertias, armature=G**2 * Jm,
                         name="puma560", closed_form=Puma, home=home,
                         description="Unimation PUMA 560 (Corke & Armstrong-Hélouvry 1994)")


def _ur5() -> Robot:
    """Universal Robots UR5 (CB3), standard DH as published by the manufacturer.

    Universal Robots, "Parameters for calculations of kinematics and dynamics" (support
    article): DH lengths, link masses and centres of mass. d1 = 0.089159 m as in that
    article and ROS ``ur_description`` (Robotics Toolbox's UR5.py has 0.089459).
    """
    h = np.pi / 2
    rows = [
        DHRow(d=0.089159, a=0.0, alpha=h, name="shoulder_pan"),
        DHRow(d=0.0, a=-0.425, alpha=0.0, name="shoulder_lift"),
        DHRow(d=0.0, a=-0.39225, alpha=0.0, name="elbow"),
        DHRow(d=0.10915, a=0.0, alpha=h, name="wrist_1"),
        DHRow(d=0.09465, a=0.0, alpha=-h, name="wrist_2"),
        DHRow(d=0.0823, a=0.0, alpha=0.0, name="wrist_3"),
    ]
    # Masses (kg) and centres of mass (m, DH link frame): UR article, as transcribed in
    # Robotics Toolbox UR5.py. Inertia tensors are not published by UR — **assumed**:
    # each link a uniform solid sphere about its COM, I = (2/5)·m·r², with r = 0.06 m
    # (the link radius ROS ur_description uses for its cylinder approximations).
    masses = [3.7, 8.393, 2.33, 1.219, 1.219, 0.1879]
    coms = [[0, -0.02561, 0.00193], [0.2125, 0, 0.11336], [0.15, 0, 0.0265],
            [0, -0.0018, 0.01634], [0, 0.0018, 0.01634], [0, 0, -0.001159]]
    inertias = [LinkInertia(mass=m, com=c, inertia=np.eye(3) * 0.4 * m * 0.06**2)
                for m, c in zip(masses, coms, strict=True)]
    limits = JointLimits(
        position_min=np.full(6, -2 * np.pi),   # UR5 technical specification: ±360° all joints
        position_max=np.full(6, 2 * np.pi),
        velocity=np.full(6, np.pi),            # UR5 technical specification: 180 °/s all joints
        acceleration=np.full(6, 15.0),         # assumed (not published)
        torque=[150, 150, 150, 28, 28, 28],    # ROS ur_description joint limits (effort), N·m
    )
    # Home: the usual UR "up" working pose (0, −90°, 90°, −90°, −90°, 0) — upper arm vertical,
    # forearm horizontal, tool pointing down; condition index 0.12 (no wrist singularity:
    # q5 = −90°; wrist centre off the base axis).
    home = [0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0]
    return Robot.from_dh(rows, limits=limits, inertias=inertias, name="ur5",
                         closed_form=UniversalRobot, home=home,
                         description="Universal Robots UR5 (manufacturer DH, masses, COMs)")


def _planar(n: int) -> Robot:
    """Planar nR arm in the base x–y plane (joint axes along base z), standard DH."""
    if n == 2:
        # Lengths 0.4 m as the first two links of the planar arm of [ZhaChen, §5.2]; uniform slender
        # rods of 1 kg (textbook idealisation, e.g. Spong, Hutchinson & Vidyasagar 2006
        # §7.3) — both **assumed**.
        lengths, masses = [0.4, 0.4], [1.0, 1.0]
        solver: type = PlanarTwoLink
        axes: tuple[str, ...] = ("x", "y")
    else:
        # [ZhaChen, §5.2] (Zha 2002): l1 = l2 = 0.400 m, l3 = 0.200 m. Masses **assumed**
        # (uniform rods, 1, 1 and 0.5 kg).
        lengths, masses = [0.4, 0.4, 0.2], [1.0, 1.0, 0.5]
        solver = PlanarThreeLink
        axes = ("x", "y", "rz")
    rows = [DHRow(a=L, name=f"joint{i + 1}") for i, L in enumerate(lengths)]
    inertias = [LinkInertia.rod(mass=m, length=L) for m, L in zip(masses, lengths, strict=True)]
    limits = JointLimits(
        position_min=np.full(n, -np.pi), position_max=np.full(n, np.pi),  # assumed: full turn
        velocity=np.full(n, 3.0), acceleration=np.full(n, 10.0),           # assumed
        torque=np.full(n, 20.0),                                           # assumed
    )
    # Home: elbow bent 90° (and, 3R, the last link back parallel to the first): condition
    # index 0.38 (2R) / 0.12 (3R), far from the stretched and folded singularities.
    home = [0.0, np.pi / 2] if n == 2 else [0.0, np.pi / 2, -np.pi / 2]
    return Robot.from_dh(rows, limits=limits, inertias=inertias, name=f"planar{n}r",
                         task_axes=axes, closed_form=solver, home=home,
                         description=f"planar {n}R arm, links {lengths} m")


def _scara() -> Robot:
    """SCARA (RRPR) with the geometry of the Adept Cobra 600.

    DH: Robotics Toolbox for Python ``models/DH/Cobra600.py`` (d1 = 0.387 m, a1 = 0.325 m,
    a2 = 0.275 m, α2 = π, quill stroke 0.210 m). No link inertias are published, so this
    model has no dynamics.
    """
    rows = [
        DHRow(d=0.387, a=0.325, alpha=0.0, name="j1"),
        DHRow(d=0.0, a=0.275, alpha=np.pi, name="j2"),
        DHRow(joint="prismatic", name="j3"),
        DHRow(name="j4"),
    ]
    limits = JointLimits(
        # Adept Cobra s600 specification: J1 ±105°, J2 ±157.5°, J3 0–210 mm, J4 ±360°.
        position_min=[-105 * _DEG, -157.5 * _DEG, 0.0, -2 * np.pi],
        position_max=[105 * _DEG, 157.5 * _DEG, 0.210, 2 * np.pi],
        # Adept Cobra s600 specification: 386 °/s, 720 °/s, 1100 mm/s, 1200 °/s.
        velocity=[386 * _DEG, 720 * _DEG, 1.1, 1200 * _DEG],
        acceleration=[20.0, 40.0, 10.0, 60.0],    # assumed
    )
    # Home: elbow bent 90°, quill 100 mm down (mid-stroke), j4 = 0: condition index 0.10,
    # away from the stretched-arm singularity (q2 = 0) and the stroke ends.
    home = [0.0, np.pi / 2, 0.1, 0.0]
    return Robot.from_dh(rows, limits=limits, name="scara", task_axes=("x", "y", "z", "rz"),
                         closed_form=Scara, home=home, description="SCARA, Adept Cobra 600 geometry")


def _arm7() -> Robot:
    """The 7-DOF URDF test arm shipped in ``motionstack/robot/data/arm7.urdf``."""
    # Home: shoulder 30° forward, elbow −90°, wrist 60° (its zero pose is stretched
    # straight up, a singularity): condition index of the pose Jacobian 0.12.
    return Robot.from_urdf(bundled_urdf("arm7.urdf"), name="arm7",
                           home=[0.0, np.pi / 6, 0.0, -np.pi / 2, 0.0, np.pi / 3, 0.0])


_BUILDERS: dict[str, Callable[[], Robot]] = {
    "puma560": _puma560,
    "ur5": _ur5,
    "planar2r": lambda: _planar(2),
    "planar3r": lambda: _planar(3),
    "scara": _scara,
    "arm7": _arm7,
}



def _build_builtin(name: str) -> Robot:
    """A new built-in model (nothing is cached); ``name`` is one of :data:`ROBOT_NAMES`."""
    return _BUILDERS[name]()
