"""MuJoCo reference tissue backend: the same anatomy and commanded path, simulated by a MuJoCo 3-D flex.

Model (built in code as an MJCF string, one model per :class:`MujocoTissueSim`):

- **Tissue**: one ``<flex dim="3">`` whose vertices and tetrahedra are exactly ``anatomy.nodes`` /
  ``anatomy.tets``. Every free node is a body with three world-axis slide joints (MuJoCo's fast path for flex
  stiffness under Newton) and the lumped mass of its tetrahedra (``density * volume / 4`` per corner, as our
  FEM); anchored (Dirichlet) nodes are vertices of the world body. Elasticity is MuJoCo's Saint Venant-Kirchhoff
  flex with **one** ``young`` per flex: the volume-weighted mean of ``anatomy.young_modulus_pa`` (our FEM has a
  per-tetrahedron modulus; the cervix gradient 22-40 kPa and the softer myometrium are therefore averaged, which
  is the main modelling difference of this backend). ``poisson`` is ``params.poisson_ratio``. Damping: the flex
  ``elasticity/damping`` *is* a stiffness-proportional Rayleigh coefficient (s), so it is set to
  ``params.rayleigh_stiffness_s`` (C = beta K for the elastic part, as in our FEM; no mass damping).
- **Supports**: nodes with ``support_stiffness_n_m > 0`` get that stiffness on their three slide joints (a
  zero-length spring to the rest position); MuJoCo refuses joint damping on flex vertex bodies, so the matching
  Rayleigh damping ``beta * k_s`` is put on one fixed tendon per slide joint instead.
- **Scope**: a capsule of radius ``scope.radius_m``, distal hemisphere centre at ``tip - r axis``, shaft
  ``shaft_length_m`` along ``-axis``. Its body origin is the hemisphere centre (the reference point of our
  FEM's :class:`~hysteroguide.physics.scope.RigidScope`), with three world-axis slide joints and a ball joint,
  mass ``mass_kg`` and isotropic inertia ``rotational_inertia_kg_m2`` about that point. The virtual coupling is
  joint stiffness and damping: the slide springs (``coupling_stiffness_n_m``, ``coupling_damping_ns_m``) pull
  towards the commanded centre by moving ``qpos_spring`` every step, the ball spring
  (``rotational_stiffness_nm_rad``, ``rotational_damping_nms_rad``) towards the commanded axis (its rest
  orientation is the current one turned by the shortest rotation onto the commanded axis, so roll is free as in
  our FEM). Damping acts on the velocity relative to the command: the commanded velocity times the damping is
  applied as ``qfrc_applied``. Under the ``discrete`` integrator joint and tendon springs and dampers are
  implicit, so the coupling is stable at 150 Hz like our implicit one.
- **Contact**: scope capsule against the flex (boundary tetrahedra, ``activelayers=1``), ``condim=3``,
  friction ``params.friction_coefficient``, no flex self-collision, ``margin=0``. Contact hardness is a
  modelling choice with a large effect, because the 5 mm scope must dilate a 4 mm internal os: with MuJoCo's
  default ``solimp="0.9 0.95"``/``solref="0.02 1"`` the capsule sank up to 0.7 mm into the boundary tetrahedra
  and the peak force of the scripted insertion was 11 % (default mesh) to 57 % (500-tet mesh) lower. Our FEM's
  contact is exact (no penetration), so the reference uses near-hard contact: ``solimp="0.99 0.999 0.001"`` and
  a ``solref`` time constant of 2 dt (critically damped). Gravity off (the rest shape is the loaded equilibrium,
  as in our FEM). MuJoCo appends its warnings to ``MUJOCO_LOG.TXT`` in the working directory.

Options (``timestep = dt``): ``integrator="discrete"`` (MuJoCo 4.0.1 refuses flex elasticity under ``implicit``
and ``implicitfast``; ``Euler`` diverged at 1/150 s within 1.2 s of the insertion), ``solver="Newton"``,
``cone="pyramidal"`` (elliptic cones, and CG with few iterations, let the scope sink into the wall in the
prototype, SPEC §2), ``jacobian="sparse"``, default iterations (100) and tolerance (1e-8). With these
iterations MuJoCo 4.0.1 reports ``mjWARN_INERTIA`` on most steps ("flex stiffness is too ill-conditioned for
the effective-metric block preconditioner ... qacc_smooth is under-converged"): that iterative M+K solve only
gives ``qacc_smooth``, which the Newton solution does not depend on (with 400 iterations the warning goes and
the insertion record is bit-identical, ~15-20 % slower), so the warning is marked as already reported on reset
to keep it off stderr and is not treated as instability.

Outputs follow :class:`~hysteroguide.physics.types.StepResult`: the force is the sum over the scope's contacts
of :func:`mujoco.mj_contactForce` (normal and friction) rotated to the world frame, signed as the force of the
tissue on the scope; ``max_penetration_m`` uses the collision surface mapped barycentrically onto the flex, the
same definition as our FEM. Non-finite state, MuJoCo's bad-qpos/qvel/qacc warnings (after which MuJoCo silently
resets the data) and runaway displacements raise :class:`~hysteroguide.physics.types.SimulationUnstable`.
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..anatomy import Anatomy
from ..anatomy.meshing import signed_volumes
from .types import PHYSICS_DT_S, ScopeParams, ScopePose, SimulationUnstable, StepResult

RUNAWAY_DISPLACEMENT_M = 0.05  # same threshold as our FEM: 5 cm of tissue displacement is not a cervix any more
RUNAWAY_COUPLING_M = 0.05  # the scope 5 cm away from its command: the coupling has lost it
CONTACT_TIMECONST_STEPS = 2.0  # contact solref time constant = 2 dt (MuJoCo's smallest well-resolved value)
CONTACT_SOLIMP = (0.99, 0.999, 0.001, 0.5, 2.0)  # near-hard contact; MuJoCo's default (0.9, 0.95) lets the scope sink

_UNSTABLE_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_CONTACTFULL,
    mujoco.mjtWarning.mjWARN_CNSTRFULL,
)
_Z = np.array([0.0, 0.0, 1.0])


def _fmt(values: object) -> str:
    return " ".join(repr(float(v)) for v in np.ravel(np.asarray(values, dtype=float)))


def _quat_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of the shortest rotation turning unit vector a onto unit vector b."""
    c = np.cross(a, b)
    s = float(np.linalg.norm(c))
    d = float(np.dot(a, b))
    if s < 1e-12:
        if d > 0:
            return np.array([1.0, 0.0, 0.0, 0.0])
        perp = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
        perp /= np.linalg.norm(perp)
        return np.array([0.0, *perp])
    half = 0.5 * np.arctan2(s, d)
    return np.array([np.cos(half), *(np.sin(half) * c / s)])


def _quat_mul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    out = np.empty(4)
    mujoco.mju_mulQuat(out, p, q)
    return out


def _rotvec_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    q = _quat_between(a, b)
    v = np.empty(3)
    mujoco.mju_quat2Vel(v, q, 1.0)
    return v


def capsule_signed_distance(points: np.ndarray, c0: np.ndarray, axis: np.ndarray, length: float,
                            radius: float) -> np.ndarray:
    """Signed distance of points to the capsule around segment [c0, c0 - length * axis] (negative inside)."""
    rel = points - c0
    t = np.clip(-(rel @ axis), 0.0, length)
    closest = c0 - t[:, None] * axis
    return np.linalg.norm(points - closest, axis=1) - radius


def mean_young_modulus(anatomy: Anatomy) -> float:
    """Volume-weighted mean of the per-tetrahedron Young's modulus (MuJoCo takes one per flex), Pa."""
    vol = signed_volumes(np.asarray(anatomy.nodes, dtype=float), np.asarray(anatomy.tets, dtype=np.int64))
    return float(np.sum(np.asarray(anatomy.young_modulus_pa) * vol) / np.sum(vol))


def build_mjcf(anatomy: Anatomy, scope: ScopeParams, dt: float) -> str:
    """The MJCF model of the tissue flex, its supports and the coupled scope."""
    p = anatomy.params
    nodes = np.asarray(anatomy.nodes, dtype=float)
    tets = np.asarray(anatomy.tets, dtype=np.int64)
    vol = signed_volumes(nodes, tets)
    if np.any(vol <= 0):
        raise ValueError("mechanical mesh has degenerate or inverted tetrahedra")
    mass = np.zeros(len(nodes))
    np.add.at(mass, tets.ravel(), np.repeat(p.density_kg_m3 * vol / 4.0, 4))
    young = mean_young_modulus(anatomy)
    beta = float(p.rayleigh_stiffness_s)
    mu = float(p.friction_coefficient)
    if p.friction_speed_exponent != 0.0:
        raise ValueError(f"friction_speed_exponent={p.friction_speed_exponent:g}: the speed-dependent friction is "
                         "implemented by the FEM backend only; the MuJoCo reference needs 0")
    anchored = np.asarray(anatomy.anchored, dtype=bool)
    support = np.asarray(anatomy.support_stiffness_n_m, dtype=float)

    bodies, vert_body, tendons = [], [], []
    for i in range(len(nodes)):
        if anchored[i]:
            vert_body.append("world")
            continue
        m = float(mass[i])
        if m <= 0:
            raise ValueError(f"node {i} belongs to no tetrahedron")
        inertia = m * 1e-6  # point mass; slide joints only, the rotational inertia never enters
        k = float(support[i])
        joints = "".join(
            f'<joint name="n{i}{ax}" type="slide" axis="{vec}" stiffness="{k!r}"/>'
            for ax, vec in (("x", "1 0 0"), ("y", "0 1 0"), ("z", "0 0 1"))
        )
        bodies.append(
            f'<body name="n{i}" pos="{_fmt(nodes[i])}">'
            f'<inertial pos="0 0 0" mass="{m!r}" diaginertia="{inertia!r} {inertia!r} {inertia!r}"/>{joints}</body>'
        )
        vert_body.append(f"n{i}")
        if k > 0 and beta > 0:
            tendons += [f'<fixed damping="{beta * k!r}"><joint joint="n{i}{ax}" coef="1"/></fixed>' for ax in "xyz"]
    vertex = np.where(anchored[:, None], nodes, 0.0)  # world-body vertices at rest, the others at their body

    r, length = scope.radius_m, scope.shaft_length_m
    k, c = scope.coupling_stiffness_n_m, scope.coupling_damping_ns_m
    kr, cr = scope.rotational_stiffness_nm_rad, scope.rotational_damping_nms_rad
    inertia = scope.rotational_inertia_kg_m2
    solref, solimp = _fmt((CONTACT_TIMECONST_STEPS * dt, 1.0)), _fmt(CONTACT_SOLIMP)
    slide = "".join(
        f'<joint name="scope_{ax}" type="slide" axis="{vec}" stiffness="{k!r}" damping="{c!r}"/>'
        for ax, vec in (("x", "1 0 0"), ("y", "0 1 0"), ("z", "0 0 1"))
    )
    tendon_xml = f"<tendon>{''.join(tendons)}</tendon>" if tendons else ""
    return f"""<mujoco model="hysteroguide-tissue">
  <compiler angle="radian"/>
  <option timestep="{dt!r}" gravity="0 0 0" integrator="discrete" solver="Newton" cone="pyramidal"
          jacobian="sparse"/>
  <worldbody>
    {''.join(bodies)}
    <body name="scope">
      {slide}
      <joint name="scope_rot" type="ball" stiffness="{kr!r}" damping="{cr!r}"/>
      <inertial pos="0 0 0" mass="{scope.mass_kg!r}" diaginertia="{inertia!r} {inertia!r} {inertia!r}"/>
      <geom name="scope" type="capsule" fromto="0 0 0 0 0 {-length!r}" size="{r!r}" condim="3"
            friction="{mu!r} 0 0" margin="0" solref="{solref}" solimp="{solimp}"/>
    </body>
  </worldbody>
  <deformable>
    <flex name="tissue" dim="3" radius="0" body="{' '.join(vert_body)}" vertex="{_fmt(vertex)}"
          element="{' '.join(map(str, tets.ravel()))}">
      <contact condim="3" friction="{mu!r} 0 0" selfcollide="none" activelayers="1" margin="0"
               solref="{solref}" solimp="{solimp}"/>
      <elasticity young="{young!r}" poisson="{float(p.poisson_ratio)!r}" damping="{beta!r}"/>
    </flex>
  </deformable>
  {tendon_xml}
</mujoco>
"""


class MujocoTissueSim:
    """:class:`~hysteroguide.physics.types.TissueSim` backed by a MuJoCo 3-D flex (reference backend)."""

    def __init__(
        self, anatomy: Anatomy, scope: ScopeParams = ScopeParams(), dt: float = PHYSICS_DT_S  # noqa: B008 (frozen)
    ) -> None:
        if not (np.isfinite(dt) and dt > 0):
            raise ValueError(f"dt={dt!r} must be a positive number")
        self.anatomy = anatomy
        self.scope = scope
        self.dt = float(dt)
        self.xml = build_mjcf(anatomy, scope, self.dt)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.young_pa = mean_young_modulus(anatomy)

        def qadr(name: str) -> int:
            return int(m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)])

        def dadr(name: str) -> int:
            return int(m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)])

        self._pos_q = qadr("scope_x")
        self._pos_d = dadr("scope_x")
        self._rot_q = qadr("scope_rot")
        self._rot_d = dadr("scope_rot")
        for i, ax in enumerate("yz", start=1):  # the three slides are consecutive
            assert qadr(f"scope_{ax}") == self._pos_q + i and dadr(f"scope_{ax}") == self._pos_d + i
        self._geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "scope")
        self._rest = np.asarray(anatomy.nodes, dtype=float).copy()
        free = np.flatnonzero(~np.asarray(anatomy.anchored, dtype=bool))
        self._free = free
        self._free_q = np.array([[qadr(f"n{i}{ax}") for ax in "xyz"] for i in free], dtype=np.int64).reshape(-1, 3)
        col = anatomy.collision
        self._col_nodes = np.asarray(anatomy.tets)[np.asarray(col.tet_index)]  # (n, 4)
        self._col_w = np.asarray(col.weights, dtype=float)
        self._force6 = np.zeros(6)
        self.reset(ScopePose.make(np.array([0.0, 0.0, -0.1]), np.array([1.0, 0.0, 0.0])))

    # --- protocol -----------------------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return float(self.data.time)

    def reset(self, pose: ScopePose) -> None:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        centre = pose.tip_position - self.scope.radius_m * pose.axis
        quat = _quat_between(_Z, pose.axis)
        d.qpos[self._pos_q:self._pos_q + 3] = centre
        d.qpos[self._rot_q:self._rot_q + 4] = quat
        self._set_spring(centre, quat)
        self._prev_cmd = ScopePose(pose.tip_position.copy(), pose.axis.copy())
        # harmless here (see the module docstring); MuJoCo prints a warning only the first time it is counted
        d.warning[mujoco.mjtWarning.mjWARN_INERTIA].number = 1
        mujoco.mj_forward(m, d)

    def step(self, command: ScopePose) -> StepResult:
        m, d, sp = self.model, self.data, self.scope
        r = sp.radius_m
        _, axis = self._scope_state()
        c_cmd = command.tip_position - r * command.axis
        c_prev = self._prev_cmd.tip_position - r * self._prev_cmd.axis
        v_cmd = (c_cmd - c_prev) / self.dt
        w_cmd = _rotvec_between(self._prev_cmd.axis, command.axis) / self.dt
        self._prev_cmd = ScopePose(np.array(command.tip_position, dtype=float), np.array(command.axis, dtype=float))
        quat = d.qpos[self._rot_q:self._rot_q + 4].copy()
        self._set_spring(c_cmd, _quat_mul(_quat_between(axis, command.axis), quat))
        # damping on the velocity relative to the command: joint damping gives -c v, add +c v_cmd
        d.qfrc_applied[:] = 0.0
        d.qfrc_applied[self._pos_d:self._pos_d + 3] = sp.coupling_damping_ns_m * v_cmd
        w_local, quat_inv = np.empty(3), np.empty(4)
        mujoco.mju_negQuat(quat_inv, quat)
        mujoco.mju_rotVecQuat(w_local, w_cmd, quat_inv)  # ball dofs are angular velocity in the body frame
        d.qfrc_applied[self._rot_d:self._rot_d + 3] = sp.rotational_damping_nms_rad * w_local

        before = [int(d.warning[w].number) for w in _UNSTABLE_WARNINGS]
        mujoco.mj_step(m, d)
        self._check(before)

        force, n_contacts = self._contact_force()
        centre, axis = self._scope_state()
        return StepResult(
            time_s=float(d.time),
            force_n=force,
            tip_position=centre + r * axis,
            axis=axis,
            max_penetration_m=self._max_penetration(centre, axis),
            n_contacts=n_contacts,
        )

    def scope_pose(self) -> ScopePose:
        centre, axis = self._scope_state()
        return ScopePose(centre + self.scope.radius_m * axis, axis)

    def node_positions(self) -> np.ndarray:
        x = self._rest.copy()
        x[self._free] += self.data.qpos[self._free_q]
        return x

    # --- internals ------------------------------------------------------------------------------------------
    def _set_spring(self, centre: np.ndarray, quat: np.ndarray) -> None:
        qs = self.model.qpos_spring
        qs[self._pos_q:self._pos_q + 3] = centre
        qs[self._rot_q:self._rot_q + 4] = quat / np.linalg.norm(quat)

    def _scope_state(self) -> tuple[np.ndarray, np.ndarray]:
        q = self.data.qpos
        centre = q[self._pos_q:self._pos_q + 3].copy()
        quat = q[self._rot_q:self._rot_q + 4].copy()
        quat /= np.linalg.norm(quat)
        axis = np.empty(3)
        mujoco.mju_rotVecQuat(axis, _Z, quat)
        return centre, axis

    def _check(self, warnings_before: list[int]) -> None:
        d = self.data
        for w, n0 in zip(_UNSTABLE_WARNINGS, warnings_before, strict=True):
            if int(d.warning[w].number) > n0:
                raise SimulationUnstable(f"MuJoCo warning {w.name} at t={self.data.time:.4f} s")
        if not (np.isfinite(d.qpos).all() and np.isfinite(d.qvel).all()):
            raise SimulationUnstable(f"non-finite MuJoCo state at t={self.data.time:.4f} s")
        disp = float(np.abs(d.qpos[self._free_q]).max()) if len(self._free) else 0.0
        if disp > RUNAWAY_DISPLACEMENT_M:
            raise SimulationUnstable(
                f"tissue displacement {disp * 1e3:.1f} mm exceeds {RUNAWAY_DISPLACEMENT_M * 1e3:.0f} mm"
            )
        centre, _ = self._scope_state()
        lag = float(np.linalg.norm(centre - self.model.qpos_spring[self._pos_q:self._pos_q + 3]))
        if lag > RUNAWAY_COUPLING_M:
            raise SimulationUnstable(f"scope {lag * 1e3:.1f} mm away from its command")

    def _contact_force(self) -> tuple[np.ndarray, int]:
        """Total contact force of the tissue on the scope (world frame, N) and the number of active contacts."""
        m, d = self.model, self.data
        total = np.zeros(3)
        n = 0
        for i in range(d.ncon):
            con = d.contact[i]
            if con.efc_address < 0:
                continue
            if con.geom[0] == self._geom:
                sign = -1.0  # the contact force acts on the second object along the normal; the scope is first
            elif con.geom[1] == self._geom:
                sign = 1.0
            else:
                continue
            mujoco.mj_contactForce(m, d, i, self._force6)
            frame = con.frame.reshape(3, 3)  # rows: normal, tangent 1, tangent 2 (world)
            total += sign * (frame.T @ self._force6[:3])
            n += 1
        if not np.isfinite(total).all():
            raise SimulationUnstable(f"non-finite contact force at t={self.data.time:.4f} s")
        return total, n

    def _max_penetration(self, centre: np.ndarray, axis: np.ndarray) -> float:
        x = self.node_positions()
        pts = np.einsum("nk,nkj->nj", self._col_w, x[self._col_nodes])
        dist = capsule_signed_distance(pts, centre, axis, self.scope.shaft_length_m, self.scope.radius_m)
        return float(max(0.0, -dist.min()))
