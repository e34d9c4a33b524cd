"""A generated UMAT compiled by gfortran and called through ctypes, without Abaqus (1.48, 1.50).

Used by the tests and by :func:`morphosym.export._felupe.umat_material` (the UMAT as a felupe user
material, its Jaumann tangent converted to ∂P/∂F by :func:`piola_tangent`).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

_D = ctypes.POINTER(ctypes.c_double)
_I = ctypes.POINTER(ctypes.c_int)
_VI = (0, 1, 2, 0, 0, 1)
_VJ = (0, 1, 2, 1, 2, 2)


class CompilerMissing(RuntimeError):
    """gfortran is not installed (Debian: ``apt-get install gfortran``, or ``.ci/install-fe-codegen``)."""


#: appended to the UMAT when it is compiled here (not part of the generated source): the UMAT at many
#: points in one call (PROPS per point), for the felupe material; the other UMAT arguments are dummies
BATCH = """
subroutine MSG_BATCH(N, F, STATEV, PROPS, NPROPS, DTIME, STRESS, DDSDDE, PNEWDT)
  implicit none
  integer :: N, NPROPS
  real(8) :: F(3, 3, N), STATEV(9, N), PROPS(NPROPS, N), DTIME, STRESS(6, N), DDSDDE(6, 6, N), PNEWDT(N)
  real(8) :: SSE, SPD, SCD, RPL, DDSDDT(6), DRPLDE(6), DRPLDT, STRAN(6), DSTRAN(6), TIME(2), TEMP
  real(8) :: DTEMP, PREDEF(1), DPRED(1), COORDS(3), DROT(3, 3), CELENT, DFGRD0(3, 3)
  character(len=80) :: CMNAME
  integer :: P
  external :: UMAT
  CMNAME = 'MORPHOSYM'
  TIME = 0.0d0
  DROT = 0.0d0
  DFGRD0 = 0.0d0
  CELENT = 1.0d0
  do P = 1, N
    PNEWDT(P) = 1.0d0
    call UMAT(STRESS(:, P), STATEV(:, P), DDSDDE(:, :, P), SSE, SPD, SCD, RPL, DDSDDT, DRPLDE, DRPLDT, &
        STRAN, DSTRAN, TIME, DTIME, TEMP, DTEMP, PREDEF, DPRED, CMNAME, 3, 3, 6, 9, PROPS(:, P), NPROPS, &
        COORDS, DROT, PNEWDT(P), CELENT, DFGRD0, F(:, :, P), P, 1, 1, 1, 1, 1)
  end do
end subroutine MSG_BATCH
"""


def compile_umat(
    source: str, folder: str | os.PathLike[str] | None = None, optimization: str = "-O2"
) -> Path:
    """Compile a UMAT's source with gfortran into a shared library, cached by the source's hash (1.50).

    Parameters
    ----------
    source : str
        Fortran 90 source, e.g. from :func:`morphosym.export.umat`.
    folder : path, optional
        Where the library is written (default: a folder in the system's temporary directory).
    optimization : {"-O0", "-O1", "-O2", "-O3"}
        gfortran's optimization (the tests use -O0: a fifth of the compile time).

    Returns
    -------
    Path
        The shared library.
    """
    compiler = shutil.which("gfortran")
    if compiler is None:
        raise CompilerMissing("compiling a UMAT needs gfortran: apt-get install gfortran")
    if optimization not in ("-O0", "-O1", "-O2", "-O3"):
        raise ValueError(f"parameter 'optimization' must be -O0, -O1, -O2 or -O3; got {optimization!r}")
    digest = hashlib.sha256((source + BATCH + optimization).encode()).hexdigest()[:20]
    where = Path(folder) if folder is not None else Path(tempfile.gettempdir()) / "morphosym-umat"
    where.mkdir(parents=True, exist_ok=True)
    library = where / f"umat-{digest}.so"
    if library.exists():
        return library
    code = where / f"umat-{digest}.f90"
    code.write_text(source + BATCH)
    partial = where / f"umat-{digest}.{os.getpid()}.so"
    subprocess.run(
        [compiler, optimization, "-fPIC", "-shared", "-o", str(partial), str(code)],
        check=True,
        capture_output=True,
        text=True,
    )
    partial.replace(library)  # atomic: parallel test workers never see half a library
    return library


class Umat:
    """One compiled UMAT, called at one material point at a time (1.48, 1.50).

    Parameters
    ----------
    library : path
        The shared library of :func:`compile_umat`.
    props : sequence of float
        PROPS, in the order of :func:`morphosym.export.props`.
    """

    def __init__(self, library: str | os.PathLike[str], props: Any) -> None:
        self._lib = ctypes.CDLL(str(library))
        self._f = self._lib.umat_
        self._f.restype = None
        self.props = np.ascontiguousarray(props, dtype=float)

    def __call__(
        self, F: Any, G: Any, dtime: float = 0.0, statev: Any = None, *, ntens: int = 6, ndi: int = 3
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
        """Call the UMAT once at DFGRD1 = F with STATEV(1:9) = G row-major.

        ``ntens`` and ``ndi`` are Abaqus' NTENS and NDI (NSHR = NTENS − NDI): 6 and 3 for 3D
        elements, 4 and 3 for plane strain and axisymmetric ones (F then has F13 = F23 = F31 = F32
        = 0); the UMAT refuses the others (PNEWDT = 0.5, STRESS and DDSDDE left at zero).

        Returns
        -------
        (ndarray, ndarray, ndarray, float, float)
            The Cauchy stress (3×3, from STRESS's NDI direct components and then its shear ones in
            the order 12 13 23; those STRESS does not carry are zero), DDSDDE (NTENS×NTENS, rows and
            columns in Voigt order 11 22 33 12 13 23, or 11 22 33 12 for NTENS = 4), the new G (3×3),
            SSE and PNEWDT.
        """
        stress = np.zeros(ntens)
        nstatv = 9 if statev is None else len(statev)
        state = np.zeros(nstatv) if statev is None else np.array(statev, dtype=float)
        state[:9] = np.asarray(G, dtype=float).reshape(9)
        ddsdde = np.zeros((ntens, ntens), order="F")
        dfgrd1 = np.asfortranarray(np.asarray(F, dtype=float))
        dfgrd0 = np.asfortranarray(np.eye(3))
        names = ("sse", "spd", "scd", "rpl", "drpldt", "temp", "dtemp")
        scalars = {name: ctypes.c_double(0.0) for name in names}
        dt = ctypes.c_double(dtime)
        pnewdt = ctypes.c_double(1.0)
        celent = ctypes.c_double(1.0)
        ints = {
            name: ctypes.c_int(value)
            for name, value in {
                "ndi": ndi,
                "nshr": ntens - ndi,
                "ntens": ntens,
                "nstatv": nstatv,
                "nprops": len(self.props),
                "noel": 1,
                "npt": 1,
                "layer": 1,
                "kspt": 1,
                "kstep": 1,
                "kinc": 1,
            }.items()
        }
        zeros6 = [np.zeros(ntens) for _ in range(5)]
        time = np.zeros(2)
        predef, dpred, coords = np.zeros(1), np.zeros(1), np.zeros(3)
        drot = np.asfortranarray(np.eye(3))
        name = ctypes.create_string_buffer(b"MORPHOSYM".ljust(80), 80)

        def p(array: np.ndarray) -> Any:
            return array.ctypes.data_as(_D)

        self._f(
            p(stress),
            p(state),
            p(ddsdde),
            ctypes.byref(scalars["sse"]),
            ctypes.byref(scalars["spd"]),
            ctypes.byref(scalars["scd"]),
            ctypes.byref(scalars["rpl"]),
            p(zeros6[0]),
            p(zeros6[1]),
            ctypes.byref(scalars["drpldt"]),
            p(zeros6[2]),
            p(zeros6[3]),
            p(time),
            ctypes.byref(dt),
            ctypes.byref(scalars["temp"]),
            ctypes.byref(scalars["dtemp"]),
            p(predef),
            p(dpred),
            name,
            ctypes.byref(ints["ndi"]),
            ctypes.byref(ints["nshr"]),
            ctypes.byref(ints["ntens"]),
            ctypes.byref(ints["nstatv"]),
            p(self.props),
            ctypes.byref(ints["nprops"]),
            p(coords),
            p(drot),
            ctypes.byref(pnewdt),
            ctypes.byref(celent),
            p(dfgrd0),
            p(dfgrd1),
            ctypes.byref(ints["noel"]),
            ctypes.byref(ints["npt"]),
            ctypes.byref(ints["layer"]),
            ctypes.byref(ints["kspt"]),
            ctypes.byref(ints["kstep"]),
            ctypes.byref(ints["kinc"]),
            ctypes.c_size_t(80),
        )
        T = np.zeros((3, 3))
        # Abaqus' order: the NDI direct components, then the NSHR shear ones 12, 13, 23
        slots = [(i, i) for i in range(ndi)] + [(0, 1), (0, 2), (1, 2)][: ntens - ndi]
        for a, (i, j) in enumerate(slots):
            T[i, j] = T[j, i] = stress[a]
        return T, np.array(ddsdde), state[:9].reshape(3, 3), scalars["sse"].value, pnewdt.value


def uniaxial_point(
    material: Umat,
    control: str,
    value: float,
    *,
    dtime: float,
    steps: int,
    g0: float = 1.0,
    tolerance: float = 1e-11,
) -> tuple[np.ndarray, list[list[float]]]:
    """The material point of (1.50a)/(1.50c) driven through the UMAT: F = diag(λ1, λ2, λ3), free
    lateral faces (T22 = T33 = 0), and λ1 = ``value`` (displacement) or T11 = ``value`` (load).

    The free stretches solve the traction conditions by Newton's method with the UMAT's own tangent
    (dT = C : D − T tr D for dF = D F), as an FE code would, at every increment of ``dtime``.

    Returns
    -------
    (ndarray, list of list of float)
        G11 after each increment, and the residual norms of every increment's Newton iterations.
    """
    if control not in ("displacement", "load"):
        raise ValueError(f"parameter 'control' must be 'displacement' or 'load'; got {control!r}")
    free = [1, 2] if control == "displacement" else [0, 1, 2]
    target = np.zeros(3)
    if control == "load":
        target[0] = value
    stretches = np.ones(3)
    if control == "displacement":
        stretches[0] = value
    G = np.diag([g0, 1.0, 1.0])
    stretches[1:] = (stretches[0] / g0) ** -0.5  # the incompressible guess
    history, norms = [], []
    # an elastic increment (DTIME = 0) first, so that the growth steps start from equilibrium
    for increment in range(steps + 1):
        step = dtime if increment else 0.0
        iterations = []
        for _ in range(30):
            F = np.diag(stretches)
            T, ddsdde, G_new, _, pnewdt = material(F, G, step)
            if pnewdt < 1:
                raise RuntimeError("the UMAT asked for a smaller increment (PNEWDT < 1)")
            residual = np.diag(T)[free] - target[free]
            iterations.append(float(np.linalg.norm(residual)))
            if iterations[-1] <= tolerance * max(1.0, abs(value)):
                break
            # the rounding floor of a stiff bulk modulus: the residual stops falling, at a small value
            if len(iterations) > 2 and iterations[-1] > 0.5 * iterations[-2] and iterations[-1] < 1e-6:
                break
            jacobian = (ddsdde[:3, :3] - np.outer(np.diag(T), np.ones(3))) / stretches
            stretches[free] -= np.linalg.solve(jacobian[np.ix_(free, free)], residual)
        else:
            raise RuntimeError(f"the material point's Newton iterations did not converge: {iterations}")
        G = G_new
        if increment:
            history.append(G[0, 0])
            norms.append(iterations)
    return np.array(history), norms


def batch(
    material: Umat, F: np.ndarray, G: np.ndarray, dtime: float, props: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The UMAT at every point of F, G (3×3×… each) in one Fortran loop, with the material's PROPS
    or ``props`` per point (NPROPS×…, broadcast).

    Returns
    -------
    (ndarray, ndarray, ndarray, ndarray)
        The Cauchy stress (3×3×…), DDSDDE (6×6×…), the new G (3×3×…) and PNEWDT (…).
    """
    shape = F.shape[2:]
    n = int(np.prod(shape))
    # Fortran's F(i, j, p) is C's [p, j, i]: pass the transposes
    f = np.ascontiguousarray(np.moveaxis(F.reshape(3, 3, n), -1, 0).transpose(0, 2, 1))
    # a copy: the UMAT writes the new state into it, and G may be a view of the caller's state
    state = np.array(np.moveaxis(G.reshape(3, 3, n), -1, 0).reshape(n, 9), dtype=float, order="C", copy=True)
    stress = np.zeros((n, 6))
    ddsdde = np.zeros((n, 6, 6))
    pnewdt = np.ones(n)
    dt = ctypes.c_double(dtime)
    values = material.props.reshape(-1, *([1] * len(shape))) if props is None else np.asarray(props, float)
    count = values.shape[0]
    spread = np.broadcast_to(values, (count, *shape)).reshape(count, n)
    per_point = np.ascontiguousarray(spread.T)  # Fortran's PROPS(NPROPS, N)

    def p(array: np.ndarray) -> Any:
        return array.ctypes.data_as(_D)

    function = material._lib.msg_batch_
    function.restype = None
    function(
        ctypes.byref(ctypes.c_int(n)),
        p(f),
        p(state),
        p(per_point),
        ctypes.byref(ctypes.c_int(count)),
        ctypes.byref(dt),
        p(stress),
        p(ddsdde),
        p(pnewdt),
    )
    T = np.empty((3, 3, n))
    for a in range(6):
        T[_VI[a], _VJ[a]] = T[_VJ[a], _VI[a]] = stress[:, a]
    D = np.moveaxis(ddsdde.transpose(0, 2, 1), 0, -1).reshape(6, 6, *shape)
    return (
        T.reshape(3, 3, *shape),
        D,
        np.moveaxis(state.reshape(n, 3, 3), 0, -1).reshape(3, 3, *shape),
        (pnewdt.reshape(shape)),
    )


def piola_tangent(F: np.ndarray, T: np.ndarray, ddsdde: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """P and ∂P/∂F (3×3×3×3×…) from the Cauchy stress and the Jaumann tangent DDSDDE (6×6×…).

    With τ = J T and J C the Jaumann tangent: dτ = J C : D + W τ − τ W for dF = L F (D, W the
    symmetric and skew parts of L), and P = τ F⁻ᵀ, so dP = dτ F⁻ᵀ − τ F⁻ᵀ dFᵀ F⁻ᵀ.
    """
    shape = F.shape[2:]
    Fm = np.moveaxis(F, (0, 1), (-2, -1))
    J = np.linalg.det(Fm)
    Fi = np.linalg.inv(Fm)
    tau = J[..., None, None] * np.moveaxis(T, (0, 1), (-2, -1))
    C = np.zeros((*shape, 3, 3, 3, 3))
    for a in range(6):
        for b in range(6):
            for i, j in {(_VI[a], _VJ[a]), (_VJ[a], _VI[a])}:
                for k, m in {(_VI[b], _VJ[b]), (_VJ[b], _VI[b])}:
                    C[..., i, j, k, m] = ddsdde[a, b]
    FiT = np.swapaxes(Fi, -1, -2)
    P = tau @ FiT
    A = np.zeros((*shape, 3, 3, 3, 3))
    for k in range(3):
        for m in range(3):
            dF = np.zeros((3, 3))
            dF[k, m] = 1.0
            L = dF @ Fi
            D, W = (L + np.swapaxes(L, -1, -2)) / 2, (L - np.swapaxes(L, -1, -2)) / 2
            dtau = J[..., None, None] * np.einsum("...ijkl,...kl->...ij", C, D) + W @ tau - tau @ W
            A[..., k, m] = dtau @ FiT - tau @ FiT @ dF.T @ FiT
    return np.moveaxis(P, (-2, -1), (0, 1)), np.moveaxis(A, (-4, -3, -2, -1), (0, 1, 2, 3))
