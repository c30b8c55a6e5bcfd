#!/usr/bin/env python3
"""Runs a keyword deck through seatfe's C API (libseatfe_c) with ctypes and prints the forces.

    python3 examples/python/ctypes_forces.py --lib build/libseatfe/libseatfe_c.so \
        data/examples/sphere_on_foam.k

Nothing but the standard library: the C API (include/seatfe/seatfe.h, docs/c-api.md) is plain C.
Exits 1 if the run fails or the deck is not in equilibrium (the contact forces on the rigid
walls must be carried by the supports: sum of wall forces = sum of reactions within 0.1 %).
"""
import argparse
import ctypes as C
import sys

OK = 0


class Progress(C.Structure):
    _fields_ = [("phase", C.c_char_p), ("time", C.c_double), ("end_time", C.c_double),
                ("cycle", C.c_long), ("dt", C.c_double), ("kinetic_energy", C.c_double),
                ("internal_energy", C.c_double), ("external_work", C.c_double),
                ("ratio", C.c_double)]


PROGRESS_FN = C.CFUNCTYPE(C.c_int, C.POINTER(Progress), C.c_void_p)


def load(path):
    lib = C.CDLL(path)
    model_p = C.c_void_p
    sigs = {
        "seatfe_version_string": ([], C.c_char_p),
        "seatfe_last_error": ([], C.c_char_p),
        "seatfe_status_name": ([C.c_int], C.c_char_p),
        "seatfe_load_deck": ([C.c_char_p, C.POINTER(model_p)], C.c_int),
        "seatfe_free": ([model_p], C.c_int),
        "seatfe_node_count": ([model_p, C.POINTER(C.c_size_t)], C.c_int),
        "seatfe_run": ([model_p, PROGRESS_FN, C.c_void_p], C.c_int),
        "seatfe_run_time": ([model_p, C.POINTER(C.c_double), C.POINTER(C.c_long),
                             C.POINTER(C.c_int)], C.c_int),
        "seatfe_displacements": ([model_p, C.POINTER(C.c_double), C.c_size_t,
                                  C.POINTER(C.c_size_t)], C.c_int),
        "seatfe_interface_count": ([model_p, C.POINTER(C.c_size_t)], C.c_int),
        "seatfe_interface_force": ([model_p, C.c_size_t, C.POINTER(C.c_longlong),
                                    C.POINTER(C.c_int), C.c_double * 3, C.POINTER(C.c_int)],
                                   C.c_int),
        "seatfe_reaction_count": ([model_p, C.POINTER(C.c_size_t)], C.c_int),
        "seatfe_reaction": ([model_p, C.c_size_t, C.POINTER(C.c_longlong), C.c_double * 3],
                            C.c_int),
    }
    for name, (args, res) in sigs.items():
        fn = getattr(lib, name)
        fn.argtypes, fn.restype = args, res
    return lib


def check(lib, status, what):
    if status != OK:
        raise RuntimeError("%s: %s: %s" % (what, lib.seatfe_status_name(status).decode(),
                                           lib.seatfe_last_error().decode()))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", required=True, help="path to libseatfe_c.so")
    ap.add_argument("deck")
    a = ap.parse_args()
    lib = load(a.lib)
    print("seatfe %s via ctypes" % lib.seatfe_version_string().decode())
    model = C.c_void_p()
    check(lib, lib.seatfe_load_deck(a.deck.encode(), C.byref(model)), "load")
    try:
        n = C.c_size_t()
        check(lib, lib.seatfe_node_count(model, C.byref(n)), "nodes")
        calls = []

        @PROGRESS_FN
        def progress(p, _user):
            calls.append(p.contents.time)
            return 0  # non-zero would cancel the run

        check(lib, lib.seatfe_run(model, progress, None), "run")
        t, cycles, ok = C.c_double(), C.c_long(), C.c_int()
        check(lib, lib.seatfe_run_time(model, C.byref(t), C.byref(cycles), C.byref(ok)), "time")
        print("%d nodes; reached t = %g in %d cycles/steps (%d progress reports)"
              % (n.value, t.value, cycles.value, len(calls)))
        needed = C.c_size_t()
        check(lib, lib.seatfe_displacements(model, None, 0, C.byref(needed)), "size")
        u = (C.c_double * needed.value)()
        check(lib, lib.seatfe_displacements(model, u, needed.value, C.byref(needed)), "u")
        print("largest |u_z| = %.4f mm" % max(abs(u[i]) for i in range(2, needed.value, 3)))
        walls = [0.0, 0.0, 0.0]
        ni = C.c_size_t()
        check(lib, lib.seatfe_interface_count(model, C.byref(ni)), "interfaces")
        for i in range(ni.value):
            f, iid, wall, active = (C.c_double * 3)(), C.c_longlong(), C.c_int(), C.c_int()
            check(lib, lib.seatfe_interface_force(model, i, C.byref(iid), C.byref(wall), f,
                                                  C.byref(active)), "interface")
            print("%s %d: force (%.4f, %.4f, %.4f) N, %d nodes in contact"
                  % ("rigid wall" if wall.value else "contact", iid.value, f[0], f[1], f[2],
                     active.value))
            if wall.value:
                walls = [w + f[k] for k, w in enumerate(walls)]
        react = [0.0, 0.0, 0.0]
        nr = C.c_size_t()
        check(lib, lib.seatfe_reaction_count(model, C.byref(nr)), "reactions")
        for i in range(nr.value):
            f, sid = (C.c_double * 3)(), C.c_longlong()
            check(lib, lib.seatfe_reaction(model, i, C.byref(sid), f), "reaction")
            print("support set %d: reaction (%.4f, %.4f, %.4f) N" % (sid.value, f[0], f[1], f[2]))
            react = [r + f[k] for k, r in enumerate(react)]
    finally:
        check(lib, lib.seatfe_free(model), "free")
    if ok.value != 1:
        print("the run did not reach its end time", file=sys.stderr)
        return 1
    if ni.value and abs(walls[2] - react[2]) > 1e-3 * max(abs(react[2]), 1.0):
        print("not in equilibrium: walls %.6g N, supports %.6g N" % (walls[2], react[2]),
              file=sys.stderr)
        return 1
    print("equilibrium: walls push %.4f N, the supports carry %.4f N" % (walls[2], react[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
