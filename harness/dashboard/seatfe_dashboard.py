#!/usr/bin/env python3
"""seatfe dashboard: simulated and measured pressure maps side by side, force bars per
support, and the solver's convergence, live over LCM or from a recorded log.

    .venv/bin/python3 harness/dashboard/seatfe_dashboard.py --lcm tcpq://127.0.0.1:7700
    .venv/bin/python3 harness/dashboard/seatfe_dashboard.py --log run.lcmlog --png run.png

Channels (lcmtypes/README.md): SEATFE_PRESSURE_SIM/_EXP (pressure_frame), SEATFE_FORCES_SIM/_EXP
(force_frame), SEATFE_METRICS_SIM/_EXP (metrics_frame), SEATFE_STATUS (solver_status),
SEATFE_COMPARISON (comparison_result). Malformed messages (wrong type, truncated), duplicates,
out-of-order ones and gaps in the sequence numbers are counted per stream, never fatal; the
counts are printed as one JSON line at the end (and drawn in the figure).

Simulated and measured frames are paired by configuration: the figure shows the configuration
of the latest simulated frame (or of the latest frame, before any simulated one) and the
measurements of that configuration only. Maps carry a mm scale and the seat's rear and front
(row 0 is the seat pan's rear edge, the backrest's bottom edge). Live, every waiting message is
handled before each redraw, and the redraws are spaced by their own cost, so the dashboard never
falls behind the stream; the summary says how many redraws it made.

Loopback transports only (memq://, file://, tcpq://127.0.0.1): never LCM's multicast default.
Needs the lcm, numpy and matplotlib packages (scripts/setup.sh puts them into .venv) and the
Python types lcm-gen wrote at build time (--types, default build/lcmtypes/python).
"""
import argparse
import json
import math
import os
import socket
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_TYPES = os.path.join(HERE, "..", "..", "build", "lcmtypes", "python")
SUPPORTS = ("SB", "SP", "FS")


def loopback_problem(url):
    """Why the URL is not a loopback transport ("" when it is one)."""
    if url.startswith("memq://") or url.startswith("file://"):
        return ""
    if url.startswith("tcpq://"):
        host = url[7:].split(":")[0].split("/")[0].split("?")[0]
        if host in ("127.0.0.1", "localhost"):
            return ""
        return "tcpq:// must connect to 127.0.0.1 (loopback only), not '%s'" % host
    return ("'%s' is not a loopback transport (memq://, file://LOG, tcpq://127.0.0.1:PORT; "
            "seatfe never uses the multicast default)" % url)


def unreachable(url):
    """For tcpq:// URLs, why no hub can be reached there ("" when one listens)."""
    if not url.startswith("tcpq://"):
        return ""
    rest = url[7:].split("/")[0].split("?")[0]
    port = 7700
    if ":" in rest:
        try:
            port = int(rest.split(":")[1])
        except ValueError:
            return "'%s': the port is not a number" % url
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=2.0):
            return ""
    except OSError as e:
        return "cannot reach %s (%s; is `seatfe hub --port %d` running?)" % (url, e.strerror or e,
                                                                             port)


class Stream:
    """Sequence bookkeeping of one (channel, source, trial, run) stream."""

    def __init__(self):
        self.next = None
        self.seen = set()

    def take(self, seq, counts):
        """Counts the message; False for a duplicate (nothing to draw)."""
        if seq in self.seen:
            counts["duplicated"] += 1
            return False
        self.seen.add(seq)
        if self.next is not None:
            if seq < self.next:
                counts["out_of_order"] += 1
                counts["missing"] = max(0, counts["missing"] - 1)  # a gap filled late
            elif seq > self.next:
                counts["missing"] += seq - self.next
        self.next = max(self.next or 0, seq + 1)
        return True


class State:
    """What the dashboard draws: the latest of each kind, the status history, the counts."""

    def __init__(self, types):
        self.T = types
        self.maps = {}        # (source, configuration, support) -> pressure_frame
        self.forces = {}      # (source, configuration) -> force_frame
        self.metrics = {}     # (source, configuration) -> {name: value}
        self.focus = None     # the configuration drawn: the latest simulated one
        self.redraws = 0
        self.status = []      # (iteration, residual, kinetic, progress)
        self.comparison = None
        self.streams = {}
        self.counts = {"received": 0, "malformed": 0, "duplicated": 0, "out_of_order": 0,
                       "missing": 0, "unknown_channel": 0}
        self.kinds = {"SEATFE_PRESSURE": types.pressure_frame, "SEATFE_FORCES": types.force_frame,
                      "SEATFE_METRICS": types.metrics_frame, "SEATFE_STATUS": types.solver_status,
                      "SEATFE_COMPARISON": types.comparison_result}

    def on_message(self, channel, data):
        self.counts["received"] += 1
        base = channel[:-4] if channel.endswith(("_SIM", "_EXP")) else channel
        kind = self.kinds.get(base)
        if kind is None:
            self.counts["unknown_channel"] += 1
            return
        try:
            msg = kind.decode(data)
        except Exception:  # wrong fingerprint, truncated: counted, never fatal
            self.counts["malformed"] += 1
            return
        h = msg.header
        # a stream per publishing run and channel, as the header numbers them (frame_header.lcm:
        # per publisher and channel, whatever the configuration: a replay of both measured
        # configurations numbers them 0, 1, 2, ... on one channel); a publisher started again
        # is a new stream, not a duplicate
        key = (channel, h.source, h.trial_id, h.run_id)
        if not self.streams.setdefault(key, Stream()).take(h.sequence, self.counts):
            return
        src = "simulation" if h.source == "simulation" else "experiment"
        cfg = h.configuration
        if base in ("SEATFE_PRESSURE", "SEATFE_FORCES", "SEATFE_METRICS"):
            if src == "simulation" or self.focus is None:
                self.focus = cfg
        if base == "SEATFE_PRESSURE":
            if msg.n != msg.rows * msg.cols or msg.rows <= 0 or msg.n != len(msg.kpa) or \
                    not all(math.isfinite(v) for v in msg.kpa) or \
                    not (math.isfinite(msg.pitch_mm) and msg.pitch_mm > 0):
                self.counts["malformed"] += 1  # inconsistent sizes, NaN or inf: not drawn
                return
            self.maps[(src, cfg, msg.support)] = msg
        elif base == "SEATFE_FORCES":
            self.forces[(src, cfg)] = msg
        elif base == "SEATFE_METRICS":
            self.metrics[(src, cfg)] = dict(zip(msg.name, msg.value))
        elif base == "SEATFE_STATUS":
            self.status.append((msg.iteration, msg.residual, msg.kinetic_energy, msg.progress))
        else:
            self.comparison = msg


def load_types(path):
    sys.path.insert(0, path)
    try:
        import seatfe_lcm  # noqa: F401
        from seatfe_lcm.comparison_result import comparison_result
        from seatfe_lcm.force_frame import force_frame
        from seatfe_lcm.metrics_frame import metrics_frame
        from seatfe_lcm.pressure_frame import pressure_frame
        from seatfe_lcm.solver_status import solver_status
    except ImportError as e:
        sys.exit("seatfe dashboard: the LCM Python types are not in %s (%s); build first or give "
                 "--types" % (path, e))

    class T:
        pass

    for c in (comparison_result, force_frame, metrics_frame, pressure_frame, solver_status):
        setattr(T, c.__name__, c)
    return T


def draw(fig, st):
    """Redraws the whole figure from the state."""
    import numpy as np
    fig.clf()
    gs = fig.add_gridspec(2, 3)
    cfg = st.focus
    shown = {k[2]: {} for k in st.maps}
    for (src, c, support), m in st.maps.items():
        if c == cfg:
            shown[support][src] = m
    vmax = max([max(m.kpa) for d in shown.values() for m in d.values() if m.kpa] + [1.0])
    ends = {"SP": ("rear", "front"), "SB": ("bottom", "top")}
    for row, support in enumerate(("SP", "SB")):
        for col, src in enumerate(("simulation", "experiment")):
            ax = fig.add_subplot(gs[row, col])
            m = shown.get(support, {}).get(src)
            if m is None:
                ax.text(0.5, 0.5, "no %s %s map of %s yet" % (src, support, cfg or "any"),
                        ha="center", va="center", transform=ax.transAxes)
                ax.set_axis_off()
                continue
            a = np.asarray(m.kpa, dtype=float).reshape(m.rows, m.cols)
            w, h = m.cols * m.pitch_mm, m.rows * m.pitch_mm
            im = ax.imshow(a, cmap="jet", vmin=0.0, vmax=vmax, origin="lower",
                           extent=(0.0, w, 0.0, h))
            ax.set_title("%s %s, %s (peak %.1f kPa)" % (support, src, m.header.configuration,
                                                        a.max()), fontsize=9)
            lo, hi = ends.get(support, ("row 0", "last row"))
            ax.set_xlabel("across the seat, mm", fontsize=8)
            ax.set_ylabel("%s (0) to %s, mm" % (lo, hi), fontsize=8)
            ax.tick_params(labelsize=7)
            ax.text(0.5, 0.02, lo, transform=ax.transAxes, ha="center", va="bottom",
                    fontsize=8, color="w")
            ax.text(0.5, 0.98, hi, transform=ax.transAxes, ha="center", va="top", fontsize=8,
                    color="w")
            fig.colorbar(im, ax=ax, fraction=0.046, label="kPa")
    ax = fig.add_subplot(gs[0, 2])
    x = np.arange(len(SUPPORTS))
    drawn = False
    for k, src in enumerate(("simulation", "experiment")):
        f = st.forces.get((src, cfg))
        if f is None:
            continue
        drawn = True
        fz = [dict(zip(f.support, f.fz_global_n)).get(s, 0.0) for s in SUPPORTS]
        fx = [dict(zip(f.support, f.fx_global_n)).get(s, 0.0) for s in SUPPORTS]
        # four bars side by side per support: Fz sim, Fz exp, Fx sim, Fx exp
        ax.bar(x - 0.3 + 0.2 * k, fz, 0.2, label="%s Fz" % src[:3])
        ax.bar(x + 0.1 + 0.2 * k, fx, 0.2, label="%s Fx" % src[:3], hatch="//")
    ax.set_xticks(x)
    ax.set_xticklabels(SUPPORTS)
    ax.set_ylabel("force on the support, N (global)")
    ax.axhline(0.0, color="k", lw=0.5)
    if drawn:
        ax.legend(fontsize=7)
    ax.set_title("forces per support, %s" % (cfg or "no frame yet"), fontsize=9)
    ax = fig.add_subplot(gs[1, 2])
    if st.status:
        hist = sorted(st.status)  # by iteration: late messages in their place
        it = [s[0] for s in hist]
        res = [max(abs(s[1]), 1e-16) for s in hist]
        ke = [max(abs(s[2]), 1e-16) for s in hist]
        ax.semilogy(it, res, ".-", label="residual (quasi-static) / DR ratio")
        ax.semilogy(it, ke, ".-", label="kinetic energy, mJ")
        ax.set_xlabel("explicit: cycle; quasi-static: Newton iteration")
        ax.set_ylabel("residual over the reference force; mJ")
        ax.legend(fontsize=7)
        ax.set_title("convergence (progress %.0f %%)" % (100.0 * hist[-1][3]), fontsize=9)
    else:
        ax.text(0.5, 0.5, "no solver status yet", ha="center", va="center",
                transform=ax.transAxes)
        ax.set_axis_off()
    c = st.counts
    fig.suptitle("seatfe dashboard: %d messages, %d malformed, %d duplicated, %d out of order, "
                 "%d missing" % (c["received"], c["malformed"], c["duplicated"],
                                 c["out_of_order"], c["missing"]), fontsize=10)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--lcm", help="live: a loopback LCM URL")
    src.add_argument("--log", help="an LCM log file (seatfe ... --lcm file://LOG?mode=w)")
    ap.add_argument("--png", help="headless: write the figure to this PNG")
    ap.add_argument("--duration", type=float, default=0.0,
                    help="live: stop after this many seconds (0: until interrupted)")
    ap.add_argument("--types", default=DEFAULT_TYPES, help="lcm-gen's Python output folder")
    ap.add_argument("--ready-ping", action="store_true",
                    help="live: before listening, a round trip on the channel "
                         "seatfe_dashboard_ready, so that a hub has the subscription (tests; "
                         "an lcm-logger on the same URL records it)")
    a = ap.parse_args()
    if a.lcm and loopback_problem(a.lcm):
        sys.exit("seatfe dashboard: " + loopback_problem(a.lcm))
    if a.lcm and unreachable(a.lcm):
        print("seatfe dashboard: " + unreachable(a.lcm), file=sys.stderr)
        return 4
    T = load_types(a.types)
    import matplotlib
    if a.png or not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    st = State(T)
    fig = plt.figure(figsize=(14, 8), dpi=80, layout="constrained")
    if a.log:
        import lcm
        try:
            log = lcm.EventLog(a.log, "r")
        except (IOError, OSError) as e:
            sys.exit("seatfe dashboard: cannot read %s: %s" % (a.log, e))
        for ev in log:
            st.on_message(ev.channel, ev.data)
    else:
        import lcm
        lc = lcm.LCM(a.lcm)
        lc.subscribe("SEATFE_.*", lambda ch, data: st.on_message(ch, data))
        if a.ready_ping:
            # a round trip on our own channel: once back, the hub (tcpq) has our subscription
            back = []
            ready = lc.subscribe("seatfe_dashboard_ready", lambda ch, data: back.append(1))
            lc.publish("seatfe_dashboard_ready", b"?")
            t_ready = time.time()
            while not back and time.time() - t_ready < 5.0:
                lc.handle_timeout(50)
            lc.unsubscribe(ready)
        print("seatfe dashboard: listening on %s" % a.lcm, flush=True)
        interactive = not a.png and os.environ.get("DISPLAY")
        if interactive:
            plt.ion()
            plt.show()
        t0 = last = time.time()
        interval = 0.5  # between redraws, at least ten times a redraw's cost
        lost = False
        try:
            while a.duration <= 0 or time.time() - t0 < a.duration:
                lc.handle_timeout(100)
                while lc.handle_timeout(0) > 0:  # everything waiting, before any drawing
                    pass
                if time.time() - last > interval:
                    t_draw = time.time()
                    draw(fig, st)
                    if interactive:
                        plt.pause(0.01)
                    elif a.png:
                        fig.savefig(a.png)
                    st.redraws += 1
                    last = time.time()
                    interval = max(0.5, 10.0 * (last - t_draw))
        except KeyboardInterrupt:
            pass
        except OSError:  # tcpq's read failed: the hub closed the connection or is gone
            lost = True
            print("seatfe dashboard: lost the connection to %s" % a.lcm, file=sys.stderr)
        try:
            while not lost and lc.handle_timeout(0) > 0:  # the backlog, before the summary
                pass
        except OSError:
            lost = True
    draw(fig, st)
    if a.png:
        fig.savefig(a.png)
    print(json.dumps(dict(st.counts, maps=sorted({"%s %s" % (k[0], k[2]) for k in st.maps}),
                          forces=sorted({k[0] for k in st.forces}), status=len(st.status),
                          configuration=st.focus or "", redraws=st.redraws,
                          png=a.png or "")))
    return 4 if a.lcm and lost else 0


if __name__ == "__main__":
    sys.exit(main())
