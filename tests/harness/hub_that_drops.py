#!/usr/bin/env python3
"""A hub that breaks off: it speaks LCM's tcpq protocol to every client (greeting, then
messages of type 1 publish / 2 subscribe / 3 unsubscribe), and once a client subscribes it
sends that client the start of a message (MODE: `half`, a payload cut short; `huge`, a payload
length of 2^31 - 1; `channel`, a channel length of 2^31 - 1), then closes every connection and
stops listening. A consumer must report the lost connection, keep what it had and exit with an
error, never crash.  usage: hub_that_drops.py MODE PORT_FILE"""
import select
import socket
import struct
import sys
import time

mode, port_file = sys.argv[1], sys.argv[2]
srv = socket.socket()
srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
srv.bind(("127.0.0.1", 0))
srv.listen(8)
with open(port_file + ".tmp", "w") as f:
    f.write(str(srv.getsockname()[1]))
import os  # noqa: E402

os.replace(port_file + ".tmp", port_file)
clients, buf = [], {}
deadline = time.time() + 30
ch = b"SEATFE_FORCES_SIM"
cut = {"half": struct.pack(">II", 1, len(ch)) + ch + struct.pack(">I", 1000) + b"\0" * 10,
       "huge": struct.pack(">II", 1, len(ch)) + ch + struct.pack(">I", 0x7FFFFFFF) + b"\0" * 10,
       "channel": struct.pack(">II", 1, 0x7FFFFFFF) + b"SEAT"}[mode]
done = False
while not done and time.time() < deadline:
    r, _, _ = select.select([srv] + clients, [], [], 0.2)
    for s in r:
        if s is srv:
            c, _ = srv.accept()
            clients.append(c)
            buf[c] = b""
            continue
        data = s.recv(65536)
        if not data:
            clients.remove(s)
            continue
        b = buf[s] + data
        if len(b) >= 8 and b[:4] == struct.pack(">I", 0x287617FB):  # the greeting
            s.sendall(struct.pack(">II", 0x287617FA, 0x0100))
            b = b[8:]
        while len(b) >= 8:
            kind, n = struct.unpack(">II", b[:8])
            if kind == 2:  # a subscription: break off in the middle of a message to it
                if len(b) < 8 + n:
                    break
                time.sleep(0.2)
                s.sendall(cut)
                done = True
                break
            if kind == 1:
                if len(b) < 8 + n + 4:
                    break
                m = struct.unpack(">I", b[8 + n: 12 + n])[0]
                if len(b) < 12 + n + m:
                    break
                b = b[12 + n + m:]
            else:
                if len(b) < 8 + n:
                    break
                b = b[8 + n:]
        buf[s] = b
time.sleep(0.3)
for c in clients:
    c.close()
srv.close()
sys.exit(0 if done else 1)
