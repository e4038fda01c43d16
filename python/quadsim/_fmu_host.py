"""The FMU host of the Python package: ``python -m quadsim._fmu_host CHANNEL`` serves one FMU
that the master runs in a process of its own (the master starts it; it is not for users)."""

import sys

from quadsim import _quadsim

if __name__ == "__main__":
    _quadsim.serve_fmu(sys.argv[1])
