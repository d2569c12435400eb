"""Sparse Cholesky factorisation A = L L^T of the tissue's implicit matrix in 3 x 3 node blocks (issue 16).

The matrix of :mod:`.fem` is symmetric positive definite with a 3 x 3 block per pair of nodes that share an
element. SuperLU (scipy) factorised it as L U with scalar indices and both triangles (2 x 265 k entries at
2 903 tetrahedra): its back-substitution was the largest single cost of a physics step. Here the factor is one
triangle of dense 3 x 3 blocks (30 k blocks, one index each) in a minimum-degree order of the node graph, so a
solve reads half the values and a ninth of the indices, and its inner product is a 3 x 3 block.

Ordering: multiple minimum degree on the node graph (SuperLU's MMD on A + A^T, applied to the node adjacency;
George & Liu 1989), the order that gave SuperLU its fill. Symbolic factorisation by the elimination tree
(Davis 2006, Direct Methods for Sparse Linear Systems, ch. 4); numeric factorisation left-looking by block
columns.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numba import njit

_CACHE = True  # no fastmath: the same bits whether _solve runs alone or inlined in _solve_columns (a cached
# callee and a freshly compiled one must agree: see _fem_kernels._element_rotations)


def node_order(pattern: sp.spmatrix) -> np.ndarray:
    """A fill-reducing elimination order of the nodes (order[k] = the node eliminated k-th) from the node graph's
    pattern (n x n, symmetric)."""
    n = pattern.shape[0]
    graph = sp.csc_matrix(pattern, dtype=np.float64)
    graph.data[:] = 1.0
    probe = (graph + sp.identity(n, format="csc") * (n + 1.0)).tocsc()  # diagonally dominant: no pivoting matters
    lu = spla.splu(probe, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    return np.argsort(lu.perm_c)  # perm_c[i] is the new position of node i


def symbolic(lower: sp.csc_matrix) -> tuple[np.ndarray, np.ndarray]:
    """The block pattern of L (strictly below the diagonal) from the strictly lower node pattern of the
    permuted matrix: (col_ptr (n + 1), rows (nnz), each column's rows ascending). Column j's pattern is its own
    rows in A and those of its children in the elimination tree, less j (Davis 2006, §4.1)."""
    n = lower.shape[0]
    lower = sp.csc_matrix(lower)
    children: list[list[int]] = [[] for _ in range(n)]
    patterns: list[np.ndarray] = []
    for j in range(n):
        parts = [lower.indices[lower.indptr[j]:lower.indptr[j + 1]]]
        parts += [patterns[c][patterns[c] > j] for c in children[j]]
        rows = np.unique(np.concatenate(parts)) if parts else np.zeros(0, dtype=np.int64)
        patterns.append(rows)
        if len(rows):
            children[int(rows[0])].append(j)
    col_ptr = np.zeros(n + 1, dtype=np.int64)
    col_ptr[1:] = np.cumsum([len(p) for p in patterns])
    rows = np.concatenate(patterns).astype(np.int64) if col_ptr[-1] else np.zeros(0, dtype=np.int64)
    return col_ptr, rows


@njit(cache=_CACHE)
def _factor(col_ptr, rows, entry_col, row_ptr, row_pos, a_blocks, a_diag, L, d_inv):
    """Left-looking block Cholesky: L (nnz, 3, 3) the blocks below the diagonal (L_ij, i > j), d_inv (n, 3, 3) the
    inverses of the diagonal blocks' lower Cholesky factors. ``a_blocks`` are A's blocks on L's pattern (zero on
    fill), ``a_diag`` A's diagonal blocks; ``entry_col[p]`` the column of block p; (row_ptr, row_pos): for row j,
    the positions p of the blocks L_jk (rows[p] = j) in the columns k < j. Returns False when a pivot is not
    positive (A not positive definite)."""
    n = col_ptr.shape[0] - 1
    w = np.zeros((n, 3, 3))
    d = np.empty((3, 3))
    for j in range(n):
        for r in range(3):
            for c in range(3):
                d[r, c] = a_diag[j, r, c]
        for p in range(col_ptr[j], col_ptr[j + 1]):
            w[rows[p]] = a_blocks[p]
        for t in range(row_ptr[j], row_ptr[j + 1]):
            pos = row_pos[t]
            # column k's blocks from row j down: L_jk updates the diagonal, the rows below update w
            for r in range(3):
                for c in range(3):
                    d[r, c] -= L[pos, r, 0] * L[pos, c, 0] + L[pos, r, 1] * L[pos, c, 1] + L[pos, r, 2] * L[pos, c, 2]
            end = col_ptr[entry_col[pos] + 1]
            for p in range(pos + 1, end):
                i = rows[p]
                for r in range(3):
                    for c in range(3):
                        w[i, r, c] -= (L[p, r, 0] * L[pos, c, 0] + L[p, r, 1] * L[pos, c, 1]
                                       + L[p, r, 2] * L[pos, c, 2])
        # 3 x 3 Cholesky of d and the inverse of its factor (lower triangular)
        if d[0, 0] <= 0.0:
            return False
        l00 = np.sqrt(d[0, 0])
        l10 = d[1, 0] / l00
        l20 = d[2, 0] / l00
        s11 = d[1, 1] - l10 * l10
        if s11 <= 0.0:
            return False
        l11 = np.sqrt(s11)
        l21 = (d[2, 1] - l20 * l10) / l11
        s22 = d[2, 2] - l20 * l20 - l21 * l21
        if s22 <= 0.0:
            return False
        l22 = np.sqrt(s22)
        i00, i11, i22 = 1.0 / l00, 1.0 / l11, 1.0 / l22
        i10 = -l10 * i00 * i11
        i21 = -l21 * i11 * i22
        i20 = -(l20 * i00 + l21 * i10) * i22
        d_inv[j, 0, 0], d_inv[j, 0, 1], d_inv[j, 0, 2] = i00, 0.0, 0.0
        d_inv[j, 1, 0], d_inv[j, 1, 1], d_inv[j, 1, 2] = i10, i11, 0.0
        d_inv[j, 2, 0], d_inv[j, 2, 1], d_inv[j, 2, 2] = i20, i21, i22
        for p in range(col_ptr[j], col_ptr[j + 1]):  # L_ij = W_ij L_jj^-T
            i = rows[p]
            for r in range(3):
                w0, w1, w2 = w[i, r, 0], w[i, r, 1], w[i, r, 2]
                L[p, r, 0] = w0 * i00
                L[p, r, 1] = w0 * i10 + w1 * i11
                L[p, r, 2] = w0 * i20 + w1 * i21 + w2 * i22
    return True


@njit(cache=_CACHE)
def _solve(col_ptr, rows, L, d_inv, order, rhs, y, out):
    """out = A^-1 rhs, rhs and out (n, 3) in node order, y a workspace of their shape: y = rhs in the factor's
    order, forward L z = y by columns, backward L^T x = z, out = x in node order."""
    n = col_ptr.shape[0] - 1
    for j in range(n):
        o = order[j]
        y[j, 0], y[j, 1], y[j, 2] = rhs[o, 0], rhs[o, 1], rhs[o, 2]
    for j in range(n):
        b0, b1, b2 = y[j, 0], y[j, 1], y[j, 2]
        z0 = d_inv[j, 0, 0] * b0
        z1 = d_inv[j, 1, 0] * b0 + d_inv[j, 1, 1] * b1
        z2 = d_inv[j, 2, 0] * b0 + d_inv[j, 2, 1] * b1 + d_inv[j, 2, 2] * b2
        y[j, 0], y[j, 1], y[j, 2] = z0, z1, z2
        for p in range(col_ptr[j], col_ptr[j + 1]):
            i = rows[p]
            y[i, 0] -= L[p, 0, 0] * z0 + L[p, 0, 1] * z1 + L[p, 0, 2] * z2
            y[i, 1] -= L[p, 1, 0] * z0 + L[p, 1, 1] * z1 + L[p, 1, 2] * z2
            y[i, 2] -= L[p, 2, 0] * z0 + L[p, 2, 1] * z1 + L[p, 2, 2] * z2
    for j in range(n - 1, -1, -1):
        s0, s1, s2 = y[j, 0], y[j, 1], y[j, 2]
        for p in range(col_ptr[j], col_ptr[j + 1]):
            i = rows[p]
            x0, x1, x2 = y[i, 0], y[i, 1], y[i, 2]
            s0 -= L[p, 0, 0] * x0 + L[p, 1, 0] * x1 + L[p, 2, 0] * x2
            s1 -= L[p, 0, 1] * x0 + L[p, 1, 1] * x1 + L[p, 2, 1] * x2
            s2 -= L[p, 0, 2] * x0 + L[p, 1, 2] * x1 + L[p, 2, 2] * x2
        y[j, 0] = d_inv[j, 0, 0] * s0 + d_inv[j, 1, 0] * s1 + d_inv[j, 2, 0] * s2
        y[j, 1] = d_inv[j, 1, 1] * s1 + d_inv[j, 2, 1] * s2
        y[j, 2] = d_inv[j, 2, 2] * s2
    for j in range(n):
        o = order[j]
        out[o, 0], out[o, 1], out[o, 2] = y[j, 0], y[j, 1], y[j, 2]


@njit(cache=_CACHE)
def _solve_columns(col_ptr, rows, L, d_inv, order, rhs, out):
    """:func:`_solve` for each of k right-hand sides, rhs and out (k, n, 3)."""
    y = np.empty(rhs.shape[1:])
    for c in range(rhs.shape[0]):
        _solve(col_ptr, rows, L, d_inv, order, rhs[c], y, out[c])


class BlockCholesky:
    """A = L L^T for a symmetric positive definite (3n x 3n) matrix with node-major DOFs; ``solve`` as
    scipy's ``SuperLU.solve`` (a vector (3n,) or a matrix (3n, k)). The pattern (order and symbolic factor) of
    an earlier factorisation of the same sparsity can be reused (``like``): the warped matrix has the rest
    matrix's pattern."""

    def __init__(self, A: sp.spmatrix, like: BlockCholesky | None = None) -> None:
        A = sp.csr_matrix(A)
        if A.shape[0] != A.shape[1] or A.shape[0] % 3:
            raise ValueError(f"BlockCholesky needs a square matrix of 3 x 3 node blocks, got {A.shape}")
        n = A.shape[0] // 3
        self.n = n
        bsr = sp.bsr_matrix(A, blocksize=(3, 3))
        bsr.sort_indices()
        brow = np.repeat(np.arange(n), np.diff(bsr.indptr))
        bcol = bsr.indices
        pos = None
        if like is not None and like.n == n:
            for name in ("order", "position", "col_ptr", "rows", "entry_col", "row_ptr", "row_pos"):
                setattr(self, name, getattr(like, name))
            pos = self._positions(brow, bcol)  # None: another sparsity, analysed afresh below
        if pos is None:
            self._analyse(brow, bcol)
            pos = self._positions(brow, bcol)
        pi, pj = self.position[brow], self.position[bcol]
        a_diag = np.zeros((n, 3, 3))
        on_diag = pi == pj
        a_diag[pi[on_diag]] = bsr.data[on_diag]
        a_blocks = np.zeros((len(self.rows), 3, 3))
        a_blocks[pos] = bsr.data[pi > pj]
        self.L = np.zeros((len(self.rows), 3, 3))
        self.d_inv = np.zeros((n, 3, 3))
        if not _factor(self.col_ptr, self.rows, self.entry_col, self.row_ptr, self.row_pos, a_blocks, a_diag,
                       self.L, self.d_inv):
            raise np.linalg.LinAlgError("BlockCholesky: the matrix is not positive definite")
        self.shape = A.shape
        self._work = np.empty((n, 3))

    def _analyse(self, brow: np.ndarray, bcol: np.ndarray) -> None:
        """Order and symbolic factor from the matrix's block pattern (block (brow[t], bcol[t]))."""
        n = self.n
        pattern = sp.csr_matrix((np.ones(len(bcol)), (brow, bcol)), shape=(n, n))
        self.order = node_order(pattern)
        self.position = np.empty(n, dtype=np.int64)
        self.position[self.order] = np.arange(n)
        pi, pj = self.position[brow], self.position[bcol]
        low = pi > pj
        lower = sp.csc_matrix((np.ones(int(low.sum())), (pi[low], pj[low])), shape=(n, n))
        self.col_ptr, self.rows = symbolic(lower)
        self.entry_col = np.repeat(np.arange(n, dtype=np.int64), np.diff(self.col_ptr))  # each block's column
        self.row_ptr = np.zeros(n + 1, dtype=np.int64)
        self.row_ptr[1:] = np.cumsum(np.bincount(self.rows, minlength=n))
        self.row_pos = np.lexsort((self.entry_col, self.rows)).astype(np.int64)  # by row, columns ascending

    def _positions(self, brow: np.ndarray, bcol: np.ndarray) -> np.ndarray | None:
        """Where each block below the diagonal lies in L's pattern (None when one is not in it)."""
        pi, pj = self.position[brow], self.position[bcol]
        low = pi > pj
        cols, rws = pj[low], pi[low]
        # rows are ascending within a column, so (column, row) keys are ascending over the whole pattern
        keys = self.entry_col * self.n + self.rows
        want = cols * self.n + rws
        pos = np.searchsorted(keys, want)
        if np.any(pos >= len(keys)) or np.any(keys[np.minimum(pos, len(keys) - 1)] != want):
            return None
        return pos

    @property
    def nnz_blocks(self) -> int:
        """Blocks of L below the diagonal (the diagonal's n blocks are extra)."""
        return len(self.rows)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        rhs = np.asarray(rhs, dtype=np.float64)
        if rhs.ndim == 1 or rhs.shape[1] == 1:
            out = np.empty((self.n, 3))
            _solve(self.col_ptr, self.rows, self.L, self.d_inv, self.order,
                   np.ascontiguousarray(rhs).reshape(self.n, 3), self._work, out)
            return out.reshape(rhs.shape)
        columns = np.ascontiguousarray(rhs.T).reshape(rhs.shape[1], self.n, 3)
        out = np.empty_like(columns)
        _solve_columns(self.col_ptr, self.rows, self.L, self.d_inv, self.order, columns, out)
        return out.reshape(rhs.shape[1], -1).T
