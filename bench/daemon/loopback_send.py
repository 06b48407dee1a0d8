#!/usr/bin/env python3
"""Measurement sender for bench/daemon/measure_daemon.sh (loopback only).

usage: loopback_send.py PCAP CANDUMP MSOP_PORT DIFOP_PORT CAN_SOCKET SPEED [DAEMON_PID]

Sends the pcap's UDP payloads (port 7788 -> DIFOP_PORT, the rest -> MSOP_PORT) to 127.0.0.1 and each
candump frame as a 16-byte struct can_frame image to the daemon's test-only unix: CAN socket, merged in time
order, at SPEED x real time (0 = as fast as Python can). With DAEMON_PID, prints the daemon's user+sys CPU
(/proc/PID/stat) over the replay's wall time. Python tops out near 20x for a 10 Hz RS-16 + CAN recording;
wsdf-replay (tools/replay) is the product's replay tool.
"""
import socket, struct, sys, time
pcap, candump, msop, difop, cansock, speed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5], float(sys.argv[6])
items = []
with open(pcap, 'rb') as f:
    gh = f.read(24)
    magic = struct.unpack('<I', gh[:4])[0]
    nano = magic == 0xa1b23c4d
    while True:
        h = f.read(16)
        if len(h) < 16: break
        ts, tf, incl, orig = struct.unpack('<IIII', h)
        data = f.read(incl)
        t = ts + tf * (1e-9 if nano else 1e-6)
        # Ethernet(14) + IPv4 (IHL) + UDP(8)
        ihl = (data[14] & 0x0f) * 4
        udp = 14 + ihl
        dport = struct.unpack('>H', data[udp+2:udp+4])[0]
        items.append((t, 0, dport, data[udp+8:]))
for line in open(candump):
    parts = line.split()
    if len(parts) < 3: continue
    t = float(parts[0].strip('()'))
    cid, payload = parts[2].split('#')
    can_id = int(cid, 16)
    if len(cid) > 3: can_id |= 0x80000000
    data = bytes.fromhex(payload)
    frame = struct.pack('<IBBBB', can_id, len(data), 0, 0, 0) + data.ljust(8, b'\0')
    items.append((t, 1, 0, frame))
items.sort(key=lambda i: (i[0], i[1]))
import os
pid = int(sys.argv[7]) if len(sys.argv) > 7 else 0
def cpu_ticks():
    f = open('/proc/%d/stat' % pid).read().rsplit(')', 1)[1].split()
    return int(f[11]) + int(f[12])
c0 = cpu_ticks() if pid else 0
u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
c = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
t0 = items[0][0]; w0 = time.monotonic()
for t, kind, port, data in items:
    if speed > 0:
        d = w0 + (t - t0) / speed - time.monotonic()
        if d > 0: time.sleep(d)
    if kind == 0:
        u.sendto(data, ('127.0.0.1', difop if port == 7788 else msop))
    else:
        c.sendto(data, cansock)
time.sleep(0.5)
wall = time.monotonic() - w0
print('sent', len(items), 'in', round(wall - 0.5, 2), 's')
if pid:
    ticks = cpu_ticks() - c0
    print('daemon cpu user+sys %.2f s over %.2f s wall = %.2f %% of one core' % (ticks / os.sysconf('SC_CLK_TCK'), wall, 100.0 * ticks / os.sysconf('SC_CLK_TCK') / wall))
