#!/usr/bin/env python3
"""`seatfe compare` and the dashboard against a hub that breaks off in the middle of a message
(hub_that_drops.py: a payload cut short, a payload length of 2^31 - 1, a channel length of
2^31 - 1) and then goes away: each consumer must say it lost the connection, print its summary
and exit 4 (before the fix, compare aborted in lcm's select on a closed descriptor, exit 134,
and the dashboard died with a traceback).
usage: consumers_survive_dropped_hub.py SEATFE_CLI DASHBOARD_PYTHON DASHBOARD_SCRIPT WORK_DIR"""
import os
import subprocess
import sys
import time

cli, py, dash, work = sys.argv[1:5]
here = os.path.dirname(os.path.abspath(__file__))
os.makedirs(work, exist_ok=True)
fail = []
for who in ("compare", "dashboard"):
    for mode in ("half", "huge", "channel"):
        port_file = os.path.join(work, "%s_%s.port" % (who, mode))
        if os.path.exists(port_file):
            os.remove(port_file)
        hub = subprocess.Popen([sys.executable, os.path.join(here, "hub_that_drops.py"), mode,
                                port_file])
        for _ in range(100):
            if os.path.exists(port_file):
                break
            time.sleep(0.05)
        url = "tcpq://127.0.0.1:" + open(port_file).read().strip()
        if who == "compare":
            cmd = [cli, "compare", "--lcm", url, "--for", "20"]
            summary = "seatfe compare: 0 messages"
        else:
            cmd = [py, dash, "--lcm", url, "--duration", "20",
                   "--png", os.path.join(work, "dash_%s.png" % mode)]
            summary = '"received": 0'
        t0 = time.time()
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
        took = time.time() - t0
        hub_rc = hub.wait(timeout=30)
        out = p.stdout + p.stderr
        what = "%s / %s" % (who, mode)
        if hub_rc != 0:
            fail.append("%s: the hub never saw a subscription" % what)
        if p.returncode != 4:
            fail.append("%s: exit %d, expected 4\n%s" % (what, p.returncode, out[-800:]))
        if "lost the connection" not in out:
            fail.append("%s: no 'lost the connection'\n%s" % (what, out[-800:]))
        if summary not in out:
            fail.append("%s: no summary\n%s" % (what, out[-800:]))
        if "Traceback" in out:
            fail.append("%s: a traceback\n%s" % (what, out[-800:]))
        if took > 15:
            fail.append("%s: took %.0f s to notice" % (what, took))
if fail:
    print("\n".join(fail))
    sys.exit(1)
print("compare and the dashboard survived every broken-off hub")
