"""Rigid-body inertial parameters of one link."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..errors import InvalidInput
from ..validation import FloatArray, as_float_array, as_scalar, as_vector

__all__ = ["LinkInertia"]

_SYM_ATOL = 1e-12  # kg·m², tolerance on the symmetry / positivity of an inertia tensor


@dataclass(frozen=True, slots=True, eq=False)
class LinkInertia:
    """Mass, centre of mass and inertia tensor of a link, in the link's own frame.

    Parameters
    ----------
    mass : float
        kg, ≥ 0.
    com : array_like, shape (3,)
        Centre of mass in the link frame (the DH frame i, or the URDF link frame), m.
    inertia : array_like, shape (3, 3) or (6,)
        Inertia tensor about the centre of mass, in link-frame axes, kg·m². Six values
        are ``(Ixx, Iyy, Izz, Ixy, Iyz, Ixz)``. Must be symmetric positive semi-definite.
        The triangle inequality of principal moments is *not* enforced: published
        identified parameters (the PUMA 560's among them) often violate it.

    Examples
    --------
    >>> rod = LinkInertia.rod(mass=1.0, length=0.4)   # slender rod along −x, frame at its tip
    >>> float(rod.inertia[2, 2])
    0.013333333333333336
    """

    mass: float
    com: FloatArray
    inertia: FloatArray

    def __post_init__(self) -> None:
        m = as_scalar("mass", self.mass)
        if m < 0:
            raise InvalidInput(f"`mass` must be ≥ 0 kg, got {m!r}")
        c = as_vector("com", self.com, size=3)
        Ic = as_float_array("inertia", self.inertia)
        if Ic.shape == (6,):
            xx, yy, zz, xy, yz, xz = Ic
            Ic = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        if Ic.shape != (3, 3):
            raise InvalidInput(
                f"wrong argument size: `inertia` expected shape (3, 3) or 6 values "
                f"(Ixx, Iyy, Izz, Ixy, Iyz, Ixz), got shape {Ic.shape}"
            )
        if np.max(np.abs(Ic - Ic.T)) > _SYM_ATOL:
            raise InvalidInput(f"`inertia` must be symmetric, got {Ic.tolist()!r}")
        ev = np.linalg.eigvalsh(Ic)
        if ev[0] < -_SYM_ATOL:
            raise InvalidInput(f"`inertia` must be positive semi-definite, got eigenvalues {ev.tolist()!r}")
        for name, arr in (("com", c), ("inertia", Ic)):
            arr = np.array(arr, dtype=float)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        object.__setattr__(self, "mass", m)

    @classmethod
    def point(cls, mass: float, com: ArrayLike) -> LinkInertia:
        """A point mass at ``com`` (m)."""
        return cls(mass=mass, com=com, inertia=np.zeros((3, 3)))

    @classmethod
    def rod(cls, mass: float, length: float) -> LinkInertia:
        """A slender uniform rod lying along −x of a frame placed at its far end.

        That is where a standard-DH link frame sits (frame i is at the tip of link i, its
        x axis along the link), so the centre of mass is at ``(−length/2, 0, 0)`` and the
        inertia about it is ``m·l²/12`` about y and z.
        """
        m, L = as_scalar("mass", mass), as_scalar("length", length)
        Iyy = m * L**2 / 12.0
        return cls(mass=m, com=[-L / 2.0, 0.0, 0.0], inertia=np.diag([0.0, Iyy, Iyy]))

    def moved(self, T: ArrayLike) -> LinkInertia:
        """The same body expressed in another frame, where this body's frame has pose ``T`` (4×4, m).

        Examples
        --------
        >>> import numpy as np
        >>> T = np.eye(4); T[:3, 3] = [0.0, 0.0, 0.1]
        >>> LinkInertia.point(2.0, [0.0, 0.0, 0.05]).moved(T).com.tolist()
        [0.0, 0.0, 0.15000000000000002]
        """
        T = as_float_array("T", T)
        R, p = T[:3, :3], T[:3, 3]
        return LinkInertia(mass=self.mass, com=R @ self.com + p, inertia=R @ self.inertia @ R.T)

    def combined(self, other: LinkInertia) -> LinkInertia:
        """The two bodies (both in this frame) as one rigid body: summed mass, common centre, parallel axes.

        Examples
        --------
        >>> a, b = LinkInertia.point(1.0, [0.0, 0.0, 0.0]), LinkInertia.point(1.0, [0.2, 0.0, 0.0])
        >>> c = a.combined(b)
        >>> c.mass, c.com.tolist(), float(c.inertia[2, 2])
        (2.0, [0.1, 0.0, 0.0], 0.020000000000000004)
        """
        M = self.mass + other.mass
        if M <= 0.0:
            return LinkInertia(mass=0.0, com=np.zeros(3), inertia=self.inertia + other.inertia)
        com = (self.mass * self.com + other.mass * other.com) / M

        def about(body: LinkInertia) -> FloatArray:   # the body's inertia about ``com`` (Steiner)
            d = body.com - com
            return body.inertia + body.mass * (d @ d * np.eye(3) - np.outer(d, d))

        total = about(self) + about(other)
        return LinkInertia(mass=M, com=com, inertia=(total + total.T) / 2.0)

    def __repr__(self) -> str:
        return (f"LinkInertia(mass={self.mass!r}, com={self.com.tolist()!r}, "
                f"inertia={self.inertia.tolist()!r})")
