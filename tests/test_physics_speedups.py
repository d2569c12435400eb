"""Issue 16's speed-ups: the block Cholesky solve of the implicit matrix, the vectorised rotation pass, and the
scripted passage unchanged by them."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.spatial.transform import Rotation

from hysteroguide.anatomy import AnatomyParams, build_anatomy
from hysteroguide.physics import _fem_kernels as kern
from hysteroguide.physics import run_insertion
from hysteroguide.physics._cholesky import BlockCholesky
from hysteroguide.physics.fem import CorotationalFEM
from hysteroguide.physics.fem_sim import FemTissueSim


def _block_spd(n: int, seed: int, density: float = 0.08) -> sp.csr_matrix:
    """A random symmetric positive definite matrix of 3 x 3 blocks on a random node graph."""
    rng = np.random.default_rng(seed)
    graph = sp.random(n, n, density=density, random_state=seed, format="coo")
    pairs = {(min(i, j), max(i, j)) for i, j in zip(graph.row, graph.col, strict=True) if i != j}
    rows, cols, vals = [], [], []
    for i, j in sorted(pairs):
        block = rng.normal(size=(3, 3))
        for r in range(3):
            for c in range(3):
                rows += [3 * i + r, 3 * j + c]
                cols += [3 * j + c, 3 * i + r]
                vals += [block[r, c], block[r, c]]
    off = sp.csr_matrix((vals, (rows, cols)), shape=(3 * n, 3 * n))
    dominance = np.abs(off).sum(axis=1).A1 + 1.0  # strictly diagonally dominant with a positive diagonal: SPD
    return (off + sp.diags(dominance * rng.uniform(1.0, 2.0, 3 * n))).tocsr()


@pytest.mark.parametrize("n, seed", [(1, 0), (7, 1), (60, 2)])
def test_block_cholesky_solves_like_a_dense_solve(n, seed):
    A = _block_spd(n, seed)
    ch = BlockCholesky(A)
    rng = np.random.default_rng(seed)
    b = rng.normal(size=3 * n)
    B = rng.normal(size=(3 * n, 5))
    dense = A.toarray()
    np.testing.assert_allclose(ch.solve(b), np.linalg.solve(dense, b), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(ch.solve(B), np.linalg.solve(dense, B), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(ch.solve(b[:, None])[:, 0], ch.solve(b), rtol=0, atol=1e-15)
    # the factor itself: L L^T == A in the factor's node order (diagonal blocks: the inverses of their factors)
    L = np.zeros((3 * n, 3 * n))
    for j in range(n):
        L[3 * j:3 * j + 3, 3 * j:3 * j + 3] = np.linalg.inv(ch.d_inv[j])
        for p in range(ch.col_ptr[j], ch.col_ptr[j + 1]):
            i = ch.rows[p]
            L[3 * i:3 * i + 3, 3 * j:3 * j + 3] = ch.L[p]
    dofs = (3 * ch.order[:, None] + np.arange(3)).ravel()
    np.testing.assert_allclose(L @ L.T, dense[np.ix_(dofs, dofs)], rtol=0, atol=1e-12 * np.abs(dense).max())


def test_a_reused_pattern_gives_the_same_factor_and_another_pattern_is_analysed_afresh():
    A = _block_spd(40, 3)
    first = BlockCholesky(A)
    scaled = BlockCholesky(2.0 * A, like=first)  # the same blocks, other values: the symbolic factor is shared
    assert scaled.rows is first.rows
    b = np.arange(120.0)
    np.testing.assert_allclose(scaled.solve(b), 0.5 * first.solve(b), rtol=1e-13)
    other = _block_spd(40, 4)  # another graph: its own order and pattern, still exact
    again = BlockCholesky(other, like=first)
    np.testing.assert_allclose(again.solve(b), np.linalg.solve(other.toarray(), b), rtol=1e-12)


def test_a_matrix_that_is_not_positive_definite_is_refused():
    A = _block_spd(10, 5) - sp.identity(30) * 1e6
    with pytest.raises(np.linalg.LinAlgError, match="not positive definite"):
        BlockCholesky(A)
    with pytest.raises(ValueError, match="3 x 3 node blocks"):
        BlockCholesky(sp.identity(4, format="csr"))


def test_the_tissue_matrix_solve_matches_superlu_and_keeps_the_fill():
    """On the default anatomy's implicit matrix: the same solution as SuperLU's (the solver before), in a
    factor with no more blocks than SuperLU's fill divided into 3 x 3 blocks."""
    fem = CorotationalFEM(build_anatomy(AnatomyParams()), 1 / 150)
    n3 = 3 * len(fem.rest)
    A = fem._matrix_diag + fem._matrix_scale * fem.K0
    lu = spla.splu(sp.csc_matrix(A), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                   options={"SymmetricMode": True})
    b = np.random.default_rng(0).normal(size=n3)
    x = fem._lu.solve(b)
    np.testing.assert_allclose(x, lu.solve(b), rtol=0, atol=1e-13 * np.abs(x).max())
    assert np.abs(A @ x - b).max() < 1e-10 * np.abs(b).max()
    assert 9 * fem._lu.nnz_blocks < 1.1 * (lu.L.nnz - n3)


def _scalar_rotations(H: np.ndarray, quats: np.ndarray, max_iter: int) -> np.ndarray:
    """The rotation iterations one element at a time (the scalar kernel), for comparison."""
    Q = np.ascontiguousarray(quats.T)
    for e in range(H.shape[1]):
        h = H[:, e]
        kern._polar_rotation(Q, e, 1 + h[0], h[1], h[2], h[3], 1 + h[4], h[5], h[6], h[7], 1 + h[8], max_iter)
    return Q.T


@pytest.mark.parametrize("max_iter", [1, 3, 60])
def test_vectorised_rotations_equal_the_element_at_a_time_iteration(max_iter):
    """Elements from rest, strained, turned by small and by large angles since their warm start (the large ones
    take the sin / cos path alone): the structure-of-arrays pass gives every element the same rotation."""
    rng = np.random.default_rng(max_iter)
    m = 400
    rest = rng.normal(size=(4 * m, 3))
    tets = np.arange(4 * m).reshape(m, 4)
    angles = np.concatenate([np.zeros(100), rng.uniform(0, 0.05, 150), rng.uniform(0.3, 3.0, 150)])
    turn = Rotation.from_rotvec(rng.normal(size=(m, 3)) * (angles / np.linalg.norm(rng.normal(size=(m, 3)),
                                                                                     axis=1))[:, None])
    strain = np.eye(3) + rng.normal(scale=0.05, size=(m, 3, 3))
    strain[:100] = np.eye(3)
    x = np.empty_like(rest)
    for e in range(m):
        F = turn[e].as_matrix() @ strain[e]
        x[4 * e:4 * e + 4] = rest[4 * e:4 * e + 4] @ F.T
    Dm = np.stack([(rest[tets[:, c]] - rest[tets[:, 0]]) for c in (1, 2, 3)], axis=2)
    Dm_inv = np.ascontiguousarray(np.linalg.inv(Dm))
    warm = Rotation.from_rotvec(rng.normal(scale=0.01, size=(m, 3))).as_quat()[:, [3, 0, 1, 2]]
    quats = np.ascontiguousarray(warm)
    H, Q, left = np.empty((9, m)), np.empty((4, m)), np.empty(m, dtype=np.int64)
    kern._element_rotations(x, rest, tets, Dm_inv, quats, max_iter, H, Q, left)
    expected = _scalar_rotations(H, warm, max_iter)
    # the same rotations: to rounding (fastmath, vector vs scalar) while iterating; once converged, to the
    # stopping rule's 1e-7 rad (an element may stop one iteration apart; q and -q are one rotation)
    as_matrix = Rotation.from_quat
    got = as_matrix(quats[:, [1, 2, 3, 0]]).as_matrix()
    want = as_matrix(expected[:, [1, 2, 3, 0]]).as_matrix()
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 if max_iter < 60 else 1e-6)
    if max_iter < 60:
        np.testing.assert_allclose(quats, expected, rtol=0, atol=1e-12)
    assert left[250:].max() > 0  # the large turns did take the scalar path
    if max_iter == 60:  # converged: the polar rotation of F (up to the quaternion's sign)
        R = Rotation.from_quat(quats[:, [1, 2, 3, 0]]).as_matrix()
        for e in range(m):
            F = turn[e].as_matrix() @ strain[e]
            U, _, Vt = np.linalg.svd(F)
            np.testing.assert_allclose(R[e], U @ Vt, atol=1e-6)


REFERENCE = Path(__file__).parent / "data" / "scripted_passage_2dee5fd.npz"


def test_the_scripted_passage_is_the_one_of_the_solver_before_the_speed_ups():
    """Issue 16: the faster step gives the same trajectory as the old one. The reference is the scripted passage
    on the default anatomy recorded with commit 2dee5fd (SuperLU, scalar rotations): every step's force on the
    scope and tip position, and the tissue's final node positions."""
    ref = np.load(REFERENCE)
    anatomy = build_anatomy(AnatomyParams())
    digest = hashlib.sha256(np.ascontiguousarray(np.round(anatomy.nodes, 9)).tobytes()
                            + np.ascontiguousarray(anatomy.tets, dtype=np.int64).tobytes()).hexdigest()
    if digest != str(ref["mesh_sha256"]):
        pytest.skip("the default anatomy's mesh differs from the reference's (another gmsh build): "
                    "the comparison needs the same mesh")
    sim = FemTissueSim(anatomy)
    rec = run_insertion(sim)
    assert rec.steps == int(ref["steps"])
    np.testing.assert_allclose(rec.force_n, ref["force_n"], rtol=0, atol=1e-9)  # N (peak ~1.9 N)
    np.testing.assert_allclose(rec.tip_m, ref["tip_m"], rtol=0, atol=1e-12)  # m
    np.testing.assert_allclose(sim.fem.x, ref["final_nodes_m"], rtol=0, atol=1e-12)  # m


def _dense_block_gauss_seidel(W, b, mu, lam, max_sweeps, tol):
    """The frictional projected block Gauss-Seidel on an assembled W (the kernel before the factored solve)."""
    u = W @ lam + b
    for sweep in range(1, max_sweeps + 1):
        change, scale = 0.0, 1e-12
        for i in range(len(b) // 3):
            r = slice(3 * i, 3 * i + 3)
            old = lam[r].copy()
            n_new = max(old[0] - u[3 * i] / W[3 * i, 3 * i], 0.0)
            g = u[3 * i + 1:3 * i + 3] + (n_new - old[0]) * W[3 * i + 1:3 * i + 3, 3 * i]
            t = old[1:] - np.linalg.solve(W[3 * i + 1:3 * i + 3, 3 * i + 1:3 * i + 3], g)
            mag = float(np.hypot(*t))
            if mag > mu * n_new:
                t = t * (mu * n_new / mag) if mag > 0.0 else np.zeros(2)
            d = np.array([n_new, *t]) - old
            if d.any():
                u += W[:, r] @ d
                lam[r] = old + d
            change, scale = max(change, float(np.abs(d).max())), max(scale, n_new)
        if change <= tol * scale:
            return sweep
    return max_sweeps


def test_the_factored_contact_solve_is_block_gauss_seidel_on_the_assembled_operator(small_anatomy, monkeypatch):
    """The contact solve never forms the Delassus operator W = dt G A^-1 G^T + (scope term) and evaluates only
    the normal row of a free, separating candidate. Its multipliers and sweep counts are those of the block
    Gauss-Seidel on W assembled here from the rows' nodes, weights, frames and levers and the A^-1 rows, with
    the same warm starts and right-hand sides, at contact steps of a scripted passage (all with friction: the
    frictionless projection pass does not fire in it)."""
    from hysteroguide.physics import ScriptedInsertion
    from hysteroguide.physics import _contact_kernels as ck

    sim = FemTissueSim(small_anatomy)
    contact = sim.contact
    calls: list[dict] = []
    real_rows, real_pgs = ck.contact_rows, ck.pgs_friction

    def rows(cnodes, cw, *args):
        out = real_rows(cnodes, cw, *args)
        calls.append({"nodes": cnodes.copy(), "weights": cw.copy(), "frames": out[0].copy(), "levers": out[1].copy(),
                      "inv_mass": args[-4], "inv_inertia": args[-3], "dt": args[-2]})
        return out

    def pgs(C, local, nodes, js, gidx, gcoef, cnt, b, dt, mu, lam, max_sweeps, tol):
        calls[-1].update(b=b.copy(), mu=mu, lam0=lam.copy(), max_sweeps=max_sweeps, tol=tol,
                         factored=(nodes, js, gidx, gcoef, cnt))
        sweeps = real_pgs(C, local, nodes, js, gidx, gcoef, cnt, b, dt, mu, lam, max_sweeps, tol)
        calls[-1].update(lam=lam.copy(), sweeps=sweeps)
        return sweeps

    monkeypatch.setattr(ck, "contact_rows", rows)
    monkeypatch.setattr(ck, "pgs_friction", pgs)
    script = ScriptedInsertion(small_anatomy, speed_m_s=8e-3)
    sim.reset(script.initial_pose())
    while sim.time_s < 2.5:
        sim.step(script.pose(sim.time_s))
    solved = [c for c in calls if (c["lam"][0::3] > 0).any()]
    assert len(solved) > 50
    n3 = 3 * len(sim.fem.rest)
    checked = woken = 0
    for c in solved[:: max(1, len(solved) // 30)]:
        k = len(c["b"])
        g = np.zeros((k, n3))  # G: row (i, a) = frames[i, a] at each of the row's nodes, times its weight
        for i in range(k // 3):
            for node, w in zip(c["nodes"][i], c["weights"][i], strict=True):
                if w != 0.0:
                    g[3 * i:3 * i + 3, 3 * node:3 * node + 3] += w * c["frames"][i]
        used = np.flatnonzero(np.abs(g).sum(axis=0))
        rows_of = 3 * contact._local[used // 3] + used % 3  # those DOFs' rows of the precomputed A^-1
        a_inv = contact.compliance[np.ix_(rows_of, used)]
        e = c["frames"].reshape(k, 3)
        q = np.cross(np.repeat(c["levers"], 3, axis=0), e)
        W = c["dt"] * (g[:, used] @ a_inv @ g[:, used].T + c["inv_mass"] * e @ e.T + c["inv_inertia"] * q @ q.T)
        lam = c["lam0"].copy()
        sweeps = _dense_block_gauss_seidel(W, c["b"], c["mu"], lam, c["max_sweeps"], c["tol"])
        np.testing.assert_allclose(c["lam"], lam, rtol=0, atol=1e-9 * np.abs(lam).max())
        assert c["sweeps"] == sweeps
        checked += 1
        # a harder right-hand side for the skipping of free candidates: every normal row separating a little but
        # the last one, driven in hard; its impulse moves the scope (and the tissue) onto candidates that had
        # separated when they were visited, so they must be evaluated again
        b = c["b"].copy()
        b[0::3] = 1e-4
        b[-3] = -50 * np.abs(c["b"][0::3]).max()
        lam = np.zeros(k)
        sweeps = _dense_block_gauss_seidel(W, b, c["mu"], lam, c["max_sweeps"], c["tol"])
        mine = np.zeros(k)
        assert real_pgs(contact.compliance, contact._local, *c["factored"], b, c["dt"], c["mu"], mine,
                        c["max_sweeps"], c["tol"]) == sweeps
        np.testing.assert_allclose(mine, lam, rtol=0, atol=1e-9 * np.abs(lam).max())
        woken += int((lam[0:-3:3] > 0).sum())
    assert checked >= 10
    assert woken > 0  # some candidates were free and separating first, and in contact at the end
