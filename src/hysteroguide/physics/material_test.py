"""Virtual material tests of the FEM tissue on a block specimen (issue 12's validation): stress relaxation after
a ramp, and a dynamic mechanical analysis (sinusoidal strain) giving E' and tan(delta).

The specimen is a block meshed with cubes split into six tetrahedra (Kuhn), strained uniaxially along x by
prescribing every node's position (a homogeneous deformation: no dynamics, no contact), so the reaction force
on the +x face is the constitutive response times the face area: it is compared with the closed forms of the
Prony series (:class:`~.tissue.PronySeries`).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..anatomy import Anatomy
from ..anatomy.model import SurfaceMesh
from .fem import CorotationalFEM
from .tissue import TissueModel

MM = 1e-3
_KUHN = [(0, 1, 3, 7), (0, 1, 5, 7), (0, 2, 3, 7), (0, 2, 6, 7), (0, 4, 5, 7), (0, 4, 6, 7)]


def block_specimen(base: Anatomy, *, size_mm: tuple[float, float, float] = (10.0, 12.0, 12.0), h_mm: float = 3.0,
                   young_pa: float = 30e3, clamp_back: bool = False) -> Anatomy:
    """A block x in [0, size_x], y and z centred, of ``young_pa`` tissue, as an :class:`Anatomy` (the base
    anatomy's other fields); ``clamp_back`` anchors the x = size_x face. Its boundary is the collision surface."""
    n = tuple(max(1, int(round(s / h_mm))) for s in size_mm)
    spans = ((0.0, size_mm[0]), (-size_mm[1] / 2, size_mm[1] / 2), (-size_mm[2] / 2, size_mm[2] / 2))
    axes = [np.linspace(lo, hi, k + 1) * MM for (lo, hi), k in zip(spans, n, strict=True)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    idx = np.arange(len(grid)).reshape(n[0] + 1, n[1] + 1, n[2] + 1)
    tets = []
    for i in range(n[0]):
        for j in range(n[1]):
            for k in range(n[2]):
                c = [idx[i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1)] for b in range(8)]
                tets += [[c[a] for a in t] for t in _KUHN]
    tets = np.array(tets, dtype=np.int64)
    x = grid[tets]
    vol = np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x[:, 3] - x[:, 0])
    tets[vol < 0] = tets[vol < 0][:, [0, 2, 1, 3]]
    faces = np.sort(np.concatenate([tets[:, [0, 1, 2]], tets[:, [0, 1, 3]], tets[:, [0, 2, 3]], tets[:, [1, 2, 3]]]),
                    axis=1)
    uniq, count = np.unique(faces, axis=0, return_counts=True)
    empty = SurfaceMesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64),
                        np.zeros((0, 4)))
    anchored = np.isclose(grid[:, 0], size_mm[0] * MM) if clamp_back else np.zeros(len(grid), dtype=bool)
    return dataclasses.replace(
        base, nodes=grid, tets=tets, young_modulus_pa=np.full(len(tets), float(young_pa)), anchored=anchored,
        support_stiffness_n_m=np.zeros(len(grid)), inner_faces=np.zeros((0, 3), dtype=np.int64),
        outer_faces=uniq[count == 1], collision=empty)


class UniaxialTest:
    """Prescribed homogeneous uniaxial strain eps(t) along x of a block; the reaction force on the +x face."""

    def __init__(self, block: Anatomy, tissue: TissueModel, dt: float) -> None:
        self.block, self.dt = block, dt
        self.fem = CorotationalFEM(block, dt, tissue=tissue)
        self.rest = block.nodes
        self.length = float(self.rest[:, 0].max() - self.rest[:, 0].min())
        self.face = np.isclose(self.rest[:, 0], self.rest[:, 0].max())

    def positions(self, eps: float, rotation: np.ndarray | None = None) -> np.ndarray:
        x = self.rest.copy()
        x[:, 0] = self.rest[:, 0] * (1.0 + eps)
        return x if rotation is None else x @ rotation.T

    def force(self, eps: float, rotation: np.ndarray | None = None) -> np.ndarray:
        """The +x face's reaction force vector (N) at the next time level with strain ``eps`` (and the block
        rigidly rotated by ``rotation``)."""
        f = self.fem.material_level(self.positions(eps, rotation))
        return -f[self.face].sum(axis=0)

    def run(self, strain: np.ndarray) -> np.ndarray:
        """Axial reaction force (N) at each level of the strain history ``strain`` (level k at t = (k+1) dt)."""
        return np.array([self.force(float(e))[0] for e in strain])


def elastic_reference_force(block: Anatomy, eps: float, young_scale: float = 1.0) -> float:
    """The +x face's axial force of the *elastic* model at strain ``eps`` with the block's moduli times
    ``young_scale`` (the E0 of a viscoelastic test is ``series.instantaneous_over_anchor()`` times the block's)."""
    test = UniaxialTest(block, TissueModel("elastic"), 1.0)
    return float(test.force(eps)[0]) * young_scale


def dma(block: Anatomy, tissue: TissueModel, freq_hz: float, *, dt: float, strain: float = 0.02,
        cycles: int = 6, settle_cycles: int = 3) -> tuple[float, float]:
    """Virtual DMA: strain ``strain`` sin(2 pi f t); after ``settle_cycles`` (long relaxation times keep a slowly
    decaying mean, removed by fitting a linear trend as well) the force is fitted to a sin + b cos: returns
    (E'/E0, E''/E0) from the in-phase and quadrature parts."""
    test = UniaxialTest(block, tissue, dt)
    e0 = elastic_reference_force(block, strain, tissue.series.instantaneous_over_anchor())
    n = int(round(cycles / (freq_hz * dt)))
    t = dt * np.arange(1, n + 1)
    f = test.run(strain * np.sin(2 * np.pi * freq_hz * t)) / e0
    keep = t >= settle_cycles / freq_hz
    w = 2 * np.pi * freq_hz
    basis = np.stack([np.sin(w * t[keep]), np.cos(w * t[keep]), np.ones(keep.sum()), t[keep]], axis=1)
    a, b, _, _ = np.linalg.lstsq(basis, f[keep], rcond=None)[0]
    return float(a), float(b)
