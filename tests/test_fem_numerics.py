"""Numerics of the co-rotational FEM: patch test, Lamé's thick cylinder, rigid-rotation invariance."""

from __future__ import annotations

import gmsh
import numpy as np
import pytest
import scipy.sparse.linalg as spla
from scipy.spatial.transform import Rotation

from hysteroguide.physics.fem import assemble_stiffness, corotational_force, element_lame, element_matrices


def _gmsh_mesh(build, size: float) -> tuple[np.ndarray, np.ndarray]:
    gmsh.initialize(interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("Mesh.RandomSeed", 1)
        build(gmsh.model.occ)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMax", size)
        gmsh.option.setNumber("Mesh.MeshSizeMin", size)
        gmsh.model.mesh.generate(3)
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        index = np.zeros(int(tags.max()) + 1, dtype=np.int64)
        index[tags] = np.arange(len(tags))
        tets = index[np.asarray(gmsh.model.mesh.getElementsByType(4)[1], dtype=np.int64).reshape(-1, 4)]
        nodes = np.asarray(xyz).reshape(-1, 3)
    finally:
        gmsh.finalize()
    used, inv = np.unique(tets, return_inverse=True)
    nodes, tets = nodes[used], inv.reshape(-1, 4)
    x = nodes[tets]
    det = np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x[:, 3] - x[:, 0])
    tets[det < 0] = tets[det < 0][:, [0, 2, 1, 3]]
    return nodes, tets


@pytest.fixture(scope="module")
def cube():
    return _gmsh_mesh(lambda occ: occ.addBox(0, 0, 0, 1, 1, 1), 0.3)


def test_patch_test_reproduces_uniform_strain_exactly(cube):
    nodes, tets = cube
    K_e, _, _ = element_matrices(nodes, tets, 20e3, 0.45)
    K = assemble_stiffness(K_e, tets, len(nodes)).tocsr()
    H = np.array([[0.010, 0.002, -0.001], [0.003, -0.004, 0.002], [0.000, 0.001, 0.006]])
    exact = nodes @ H.T + np.array([0.1, -0.2, 0.05])
    boundary = np.any((nodes < 1e-9) | (nodes > 1 - 1e-9), axis=1)
    interior = np.flatnonzero(~boundary)
    assert len(interior) > 5
    bd = (3 * np.flatnonzero(boundary)[:, None] + np.arange(3)).ravel()
    idof = (3 * interior[:, None] + np.arange(3)).ravel()
    u = np.zeros(3 * len(nodes))
    u[bd] = exact.ravel()[bd]
    rhs = -K[idof][:, bd] @ u[bd]
    u[idof] = spla.spsolve(K[idof][:, idof].tocsc(), rhs)
    np.testing.assert_allclose(u.reshape(-1, 3)[interior], exact[interior], rtol=0, atol=1e-12)
    # the interior is in equilibrium under uniform strain: zero internal force
    f = (K @ exact.ravel()).reshape(-1, 3)
    assert np.abs(f[interior]).max() < 1e-9 * np.abs(K_e).max()


def test_rigid_rotation_produces_no_elastic_force(cube):
    nodes, tets = cube
    K_e, Dm_inv, vol = element_matrices(nodes, tets, 20e3, 0.45)
    lame = element_lame(20e3, 0.45, vol)
    R = Rotation.from_rotvec([0.4, -0.9, 0.7]).as_matrix()  # ~69 degrees
    x = nodes @ R.T + np.array([0.3, 0.1, -0.2])
    f = corotational_force(x, nodes, tets, Dm_inv, lame)
    scale = np.abs(K_e).max() * 1e-3  # force of a 1 mm-per-metre strain
    assert np.abs(f).max() < 1e-7 * scale
    # whereas the linear (un-rotated) model would report a large spurious force
    K = assemble_stiffness(K_e, tets, len(nodes))
    assert np.abs(K @ (x - nodes).ravel()).max() > 100 * scale


def test_corotational_force_is_rotation_equivariant(cube):
    nodes, tets = cube
    K_e, Dm_inv, vol = element_matrices(nodes, tets, 20e3, 0.45)
    lame = element_lame(20e3, 0.45, vol)
    rng = np.random.default_rng(3)
    x = nodes + rng.normal(scale=0.01, size=nodes.shape)
    R = Rotation.from_rotvec([1.1, 0.2, -0.5]).as_matrix()
    f = corotational_force(x, nodes, tets, Dm_inv, lame)
    f_rot = corotational_force(x @ R.T, nodes, tets, Dm_inv, lame)
    np.testing.assert_allclose(f_rot, f @ R.T, atol=1e-5 * np.abs(f).max())  # rotations converge to ~1e-7 rad
    # small deformation (~0.7 % strain): co-rotational force equals the linear one to first order
    K = assemble_stiffness(K_e, tets, len(nodes))
    x_small = nodes + rng.normal(scale=0.002, size=nodes.shape)
    f_small = corotational_force(x_small, nodes, tets, Dm_inv, lame)
    f_lin = -(K @ (x_small - nodes).ravel()).reshape(-1, 3)
    assert np.abs(f_small - f_lin).max() < 0.02 * np.abs(f_lin).max()


def test_stress_form_of_the_force_equals_the_element_stiffness_product(cube):
    """The force pass computes -R V sigma(eps) g_a from each element's corotated strain (issue 16); it must be
    the co-rotational -R_e K_e (R_e^T x_e - X_e) with the assembled K_e, for large rotations and strains."""
    nodes, tets = cube
    young = np.random.default_rng(5).uniform(15e3, 40e3, len(tets))
    K_e, Dm_inv, vol = element_matrices(nodes, tets, young, 0.45)
    lame = element_lame(young, 0.45, vol)
    rng = np.random.default_rng(7)
    R0 = Rotation.from_rotvec([0.3, 1.2, -0.4]).as_matrix()
    x = (nodes + rng.normal(scale=0.03, size=nodes.shape)) @ R0.T  # ~10 % strain, a 75 degree rotation
    quats = np.zeros((len(tets), 4))
    quats[:, 0] = 1.0
    f = corotational_force(x, nodes, tets, Dm_inv, lame, quats)
    R = Rotation.from_quat(quats[:, [1, 2, 3, 0]]).as_matrix()  # the rotations the pass converged to
    loc = np.einsum("eji,eaj->eai", R, x[tets]) - nodes[tets]  # R_e^T x_a - X_a
    fl = np.einsum("eij,ej->ei", K_e, loc.reshape(-1, 12)).reshape(-1, 4, 3)
    ref = np.zeros_like(x)
    np.add.at(ref, tets.ravel(), -np.einsum("eij,eaj->eai", R, fl).reshape(-1, 3))
    np.testing.assert_allclose(f, ref, rtol=0, atol=1e-10 * np.abs(ref).max())


def _lame_radial_displacement(r, a, b, p, E, nu):
    """Plane-strain Lamé solution of a thick cylinder under internal pressure p."""
    return (1 + nu) * p * a * a / (E * (b * b - a * a)) * ((1 - 2 * nu) * r + b * b / r)


@pytest.mark.parametrize(("size", "tol"), [(0.45, 0.12), (0.22, 0.05)])
def test_thick_cylinder_matches_lame(size, tol):
    a, b, h = 1.0, 2.0, 0.6
    E, nu, p = 30e3, 0.3, 500.0

    def build(occ):
        outer = occ.addCylinder(0, 0, 0, 0, 0, h, b, angle=np.pi / 2)
        inner = occ.addCylinder(0, 0, -0.1, 0, 0, h + 0.2, a, angle=np.pi / 2)
        occ.cut([(3, outer)], [(3, inner)])

    nodes, tets = _gmsh_mesh(build, size)
    K_e, _, _ = element_matrices(nodes, tets, E, nu)
    K = assemble_stiffness(K_e, tets, len(nodes)).tocsr()
    r = np.hypot(nodes[:, 0], nodes[:, 1])
    # consistent pressure load on the inner-surface triangles (faces of tets with 3 nodes at r = a)
    f = np.zeros((len(nodes), 3))
    on_inner = np.abs(r - a) < 1e-6
    for tet in tets:
        sel = tet[on_inner[tet]]
        if len(sel) == 3:
            x = nodes[sel]
            n = np.cross(x[1] - x[0], x[2] - x[0]) / 2
            c = x.mean(0)
            outward = np.array([c[0], c[1], 0.0])
            if n @ outward < 0:
                n = -n
            f[sel] += p * n / 3  # pressure pushes the wall outwards
    # symmetry planes and frictionless ends: plane strain
    fixed = np.zeros((len(nodes), 3), dtype=bool)
    fixed[np.abs(nodes[:, 0]) < 1e-9, 0] = True
    fixed[np.abs(nodes[:, 1]) < 1e-9, 1] = True
    fixed[(nodes[:, 2] < 1e-9) | (nodes[:, 2] > h - 1e-9), 2] = True
    free = np.flatnonzero(~fixed.ravel())
    u = np.zeros(3 * len(nodes))
    u[free] = spla.spsolve(K[free][:, free].tocsc(), f.ravel()[free])
    u = u.reshape(-1, 3)
    ur = (u[:, 0] * nodes[:, 0] + u[:, 1] * nodes[:, 1]) / r
    for radius, sel in (("inner", on_inner), ("outer", np.abs(r - b) < 1e-6)):
        exact = _lame_radial_displacement(r[sel], a, b, p, E, nu)
        err = np.abs(ur[sel].mean() - exact.mean()) / exact.mean()
        assert err < tol, f"{radius} radius: {err:.3%} off Lamé at mesh size {size}"
