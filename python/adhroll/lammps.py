"""adhroll's LAMMPS styles in a LAMMPS instance made by LAMMPS's own Python module.

    import lammps, adhroll.lammps
    lmp = lammps.lammps()
    adhroll.lammps.register(lmp)      # adds pair_style adhroll, fix adhroll/wall and fix adhroll/roll
    lmp.file("in.pile")

The styles live in the shared library beside this file (built with the LAMMPS support, lammps/README.md),
linked against the same liblammps as Debian's python3-lammps.
"""
import ctypes
import os

__all__ = ["register", "library_path"]

_lib = None


def library_path():
    """The shared library that holds the styles."""
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "_lammps_styles.so")


def _library():
    global _lib
    if _lib is None:
        path = library_path()
        if not os.path.exists(path):
            raise ImportError(f"adhroll was built without its LAMMPS styles: {path} does not exist")
        lib = ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
        lib.adhroll_lammps_register.argtypes = [ctypes.c_void_p]
        lib.adhroll_lammps_register.restype = None
        _lib = lib
    return _lib


def register(lmp):
    """Adds adhroll's pair and fix styles to `lmp`, a lammps.lammps instance, before its input runs."""
    handle = getattr(lmp, "lmp", None)
    if not handle:
        raise TypeError(f"register(lmp) needs an open lammps.lammps instance, not {type(lmp).__name__}")
    _library().adhroll_lammps_register(handle)
