"""Distances between a robot arm and workspace obstacles with coal, through pinocchio.

The robot's collision bodies sit in a pinocchio ``GeometryModel``:

* for a robot read from a URDF with ``<collision>`` elements, those (pinocchio's URDF
  geometry reader; meshes resolved relative to the file);
* otherwise **capsules** of radius ``link_radius`` around the kinematic chain: from each
  joint origin along the joint's z axis (the DH ``d``) and then across to the next joint
  origin (the DH ``a``), the same for the flange, and for the base up to joint 1.

Obstacles are coal shapes fixed to the world. :meth:`ArmChecker.distances` returns, for
each configuration, the signed distance of every robot body to its nearest obstacle.

**Motion bound** (for certified edges): along a straight C-space step ``Δq`` a point of
body *b* moves at most ``Σ_i |Δq_i| · R_bi``, where ``R_bi`` bounds the distance of the
points of *b* from the axis of joint *i* over every configuration (the chain's link
lengths from joint *i* to *b*'s frame, plus *b*'s bounding-sphere offset and radius, by
the triangle inequality; 1 for a prismatic joint *i*), and 0 for joints *b* does not ride
on. This is a Lipschitz bound of the body's position in q.

:class:`ArmChecker` implements :class:`motionstack.plan.Checker`: coal's distances are
exact (``distance_bound = "exact"``) and there is no compiled kernel (``kernel = None``:
coal has no batch query, one C++ call per configuration).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..errors import InvalidInput
from ..validation import FloatArray
from .checker import CompiledKernel, DistanceBound
from .cspace_checker import DISTANCE_CAP
from .obstacles import WBox, WCylinder, WMesh, WSphere

__all__ = ["ArmChecker"]


def _coal():
    import coal  # coal ships with pinocchio's wheels; imported here to keep C-space scenes light

    return coal


def _z_to(v: FloatArray) -> FloatArray:
    """A rotation taking the z axis to the direction of ``v``."""
    z = v / np.linalg.norm(v)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _obstacle_geometry(ob):  # noqa: ANN001, ANN202
    coal = _coal()
    if isinstance(ob, WBox):
        return coal.Box(*[float(s) for s in ob.size]), ob.pose
    if isinstance(ob, WSphere):
        return coal.Sphere(float(ob.radius)), ob.pose
    if isinstance(ob, WCylinder):
        return coal.Cylinder(float(ob.radius), float(ob.length)), ob.pose
    if isinstance(ob, WMesh):
        try:
            mesh = coal.MeshLoader().load(str(ob.file), np.asarray(ob.scale, dtype=float))
        except Exception as exc:  # coal raises a bare RuntimeError/ValueError for unreadable meshes
            raise InvalidInput(f"`mesh.file` {str(ob.file)!r} cannot be read by coal: {exc}") from exc
        return mesh, ob.pose
    raise InvalidInput(f"unsupported obstacle {type(ob).__name__}")


class ArmChecker:
    """Signed distances from the bodies of an arm to the obstacles of an arm scene (exact, coal)."""

    distance_bound: DistanceBound = "exact"
    kernel: CompiledKernel | None = None

    def __init__(self, scene) -> None:  # noqa: ANN001
        robot = scene.robot
        self.dof = robot.dof
        self.robot = robot
        bounds = np.asarray(scene.bounds)
        geom = None
        if scene.urdf is not None:
            model = pin.buildModelFromUrdf(str(scene.urdf))
            geom = pin.buildGeomFromUrdf(model, str(scene.urdf), pin.GeometryType.COLLISION,
                                         package_dirs=[str(scene.urdf.parent)])
            if geom.ngeoms == 0:
                geom = None
        if geom is None:
            model = robot.pinocchio_model.copy()
            geom = self._capsules(model, robot, scene.link_radius)
            self.source = "capsules"
        else:
            self.source = "urdf"
            T_base = np.asarray(robot.base)
            if not np.allclose(T_base, np.eye(4)):
                raise InvalidInput("a URDF scene robot must have its base at the world origin")
        self.model = model
        self._map_joints(model, robot)
        self.n_bodies = geom.ngeoms
        self.body_names = tuple(g.name for g in geom.geometryObjects)
        self.weights = self._weights(model, geom, bounds)
        n_obs = 0
        for k, ob in enumerate(scene.obstacles):
            shape, pose = _obstacle_geometry(ob)
            geom.addGeometryObject(pin.GeometryObject(f"obstacle{k + 1}", 0, pin.SE3(pose[:3, :3].copy(), pose[:3, 3].copy()), shape))
            n_obs += 1
        self.obstacle_count = n_obs
        for b in range(self.n_bodies):
            for k in range(n_obs):
                geom.addCollisionPair(pin.CollisionPair(b, self.n_bodies + k))
        self.geom = geom
        self.data = model.createData()
        self.gdata = geom.createData()
        self._pairs_per_body = n_obs

    # --- construction -------------------------------------------------------------------

    @staticmethod
    def _capsules(model: pin.Model, robot, radius: float) -> pin.GeometryModel:  # noqa: ANN001
        coal = _coal()
        geom = pin.GeometryModel()
        if radius <= 0.0:
            raise InvalidInput("`link_radius` must be > 0 m for a robot without URDF collision geometry")
        n = model.njoints - 1
        tcp = next(f for f in model.frames if f.name == "tcp").placement.translation
        segments: list[tuple[int, np.ndarray]] = []   # (parent joint, translation to next origin in its frame)
        base = np.asarray(robot.base)
        # the fixed base: from the base origin to joint 1, in the world frame
        p1 = model.jointPlacements[1].translation
        segments.append((0, np.stack([base[:3, 3], p1])))
        for j in range(1, n + 1):
            t = model.jointPlacements[j + 1].translation if j < n else tcp
            knee = np.array([0.0, 0.0, t[2]])
            segments.append((j, np.stack([np.zeros(3), knee])))
            segments.append((j, np.stack([knee, t])))
        count = 0
        for parent, (a, b) in segments:
            length = float(np.linalg.norm(b - a))
            if length < 1e-9:
                continue
            R = _z_to(b - a)
            count += 1
            geom.addGeometryObject(pin.GeometryObject(
                f"link{parent}_{count}", parent, pin.SE3(R, 0.5 * (a + b)), coal.Capsule(float(radius), length)))
        return geom

    def _map_joints(self, model: pin.Model, robot) -> None:  # noqa: ANN001
        """Where each of the robot's joints sits in the collision model's q vector."""
        if model.nq == robot.dof and model.njoints - 1 == robot.dof:
            self.q_index = np.arange(robot.dof)
            self.q_nq = np.ones(robot.dof, dtype=int)
            self.joint_ids = np.arange(1, robot.dof + 1)
            return
        idx, nqs, ids = [], [], []
        for k, name in enumerate(robot.joint_names):
            if not model.existJointName(name):
                raise InvalidInput(f"joint {k + 1} ({name!r}) of the robot is missing from the URDF collision model")
            jid = model.getJointId(name)
            ids.append(jid)
            idx.append(model.joints[jid].idx_q)
            nqs.append(model.joints[jid].nq)
        self.q_index = np.array(idx)
        self.q_nq = np.array(nqs)
        self.joint_ids = np.array(ids)

    def _weights(self, model: pin.Model, geom: pin.GeometryModel, bounds: np.ndarray) -> FloatArray:
        """``R_bi`` of the module docstring, shape (n_bodies, dof)."""
        col_of = {int(jid): k for k, jid in enumerate(self.joint_ids)}
        prismatic = {int(jid) for jid in self.joint_ids if "P" in model.joints[int(jid)].shortname()}
        reach = {int(jid): float(np.max(np.abs(bounds[col_of[int(jid)]]))) for jid in prismatic}
        W = np.zeros((geom.ngeoms, len(self.joint_ids)))
        for b, g in enumerate(geom.geometryObjects):
            shape = g.geometry
            if hasattr(shape, "halfLength") and hasattr(shape, "radius") and type(shape).__name__ == "Capsule":
                centre, rho = np.zeros(3), shape.halfLength + shape.radius
            else:
                shape.computeLocalAABB()
                centre, rho = np.asarray(shape.aabb_center, dtype=float), float(shape.aabb_radius)
            offset = float(np.linalg.norm(g.placement.act(centre))) + rho
            chain = []
            j = int(g.parentJoint)
            while j > 0:
                chain.append(j)
                j = int(model.parents[j])
            # chain: from the body's joint down to joint 1; accumulate outward from each joint
            tail = offset
            for j in chain:
                if j in col_of:
                    W[b, col_of[j]] = 1.0 if j in prismatic else tail
                tail += float(np.linalg.norm(model.jointPlacements[j].translation)) + reach.get(j, 0.0)
        return W

    # --- queries ------------------------------------------------------------------------

    def _pin_q(self, q: FloatArray) -> np.ndarray:
        if self.q_nq.max() == 1 and self.model.nq == self.dof:
            return np.ascontiguousarray(q, dtype=float)
        out = pin.neutral(self.model)
        one = self.q_nq == 1
        out[self.q_index[one]] = q[one]
        two = ~one
        out[self.q_index[two]] = np.cos(q[two])
        out[self.q_index[two] + 1] = np.sin(q[two])
        return out

    def distances(self, Q: FloatArray) -> FloatArray:
        """Signed distance of every body to its nearest obstacle, m, shape (N, n_bodies).

        One coal query per (body, obstacle) pair and configuration (pinocchio's
        ``computeDistances``); negative values are penetration depths.
        """
        N = Q.shape[0]
        if self.obstacle_count == 0:
            return np.full((N, self.n_bodies), DISTANCE_CAP)
        out = np.empty((N, self.n_bodies * self._pairs_per_body))
        model, data, geom, gdata = self.model, self.data, self.geom, self.gdata
        for n in range(N):      # coal has no batch query: one C++ call per configuration
            pin.computeDistances(model, data, geom, gdata, self._pin_q(Q[n]))
            out[n] = [r.min_distance for r in gdata.distanceResults]
        return np.minimum(out.reshape(N, self.n_bodies, self._pairs_per_body).min(axis=2), DISTANCE_CAP)

    def motion_bound(self, dQ: FloatArray) -> FloatArray:
        """Largest displacement of each body along steps ``dQ`` (N, dof), m: (N, n_bodies)."""
        return np.abs(dQ) @ self.weights.T

    def body_poses(self, q: FloatArray) -> list[tuple[str, np.ndarray, object]]:
        """(name, 4×4 world pose, coal geometry) of every robot body at ``q`` (for figures)."""
        pin.updateGeometryPlacements(self.model, self.data, self.geom, self.gdata, self._pin_q(q))
        return [(self.geom.geometryObjects[b].name, self.gdata.oMg[b].homogeneous.copy(),
                 self.geom.geometryObjects[b].geometry) for b in range(self.n_bodies)]
