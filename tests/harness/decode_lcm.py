"""Decodes seatfe LCM messages written by the C++ test with the Python types lcm-gen made.

usage: decode_lcm.py PYTHON_TYPES_DIR MESSAGE_DIR; prints one line per field group.
"""
import sys

sys.path.insert(0, sys.argv[1])
from seatfe_lcm.force_frame import force_frame  # noqa: E402
from seatfe_lcm.metrics_frame import metrics_frame  # noqa: E402
from seatfe_lcm.solver_status import solver_status  # noqa: E402


def read(name):
    with open(sys.argv[2] + "/" + name, "rb") as f:
        return f.read()


f = force_frame.decode(read("force.bin"))
print(f.header.source, f.header.configuration, f.header.trial_id, f.header.sequence, repr(f.header.time))
print(f.n, " ".join(f.support))
print(" ".join(repr(v) for v in list(f.fx_global_n) + list(f.fz_global_n) + list(f.fx_local_n)
               + list(f.fz_local_n) + list(f.tilt_deg)))
print(repr(f.sum_fx_n), repr(f.sum_fz_n), repr(f.body_weight_n))
s = solver_status.decode(read("status.bin"))
print(s.phase.replace(" ", "_"), s.iteration, repr(s.residual), repr(s.kinetic_energy), repr(s.progress))
m = metrics_frame.decode(read("metrics.bin"))
print(m.n, " ".join(m.name), " ".join(repr(v) for v in m.value))
