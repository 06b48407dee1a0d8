#!/usr/bin/env python3
"""A short pose-socket client using only the Python standard library, as a user would write one.

Usage: pose_client_test.py UNIX_SOCKET_PATH TCP_PORT. Exits 0 when every check passes, else prints the
first failed check and exits 1. Run by tests/tools/ctl/wsdf_ctl_test.cc against pose_server_fixture.
"""
import json
import socket
import sys


class PoseSocket:
    def __init__(self, sock):
        sock.settimeout(10)
        self.file = sock.makefile("rwb")

    def read(self):
        line = self.file.readline()
        if not line:
            raise EOFError("the server closed the connection")
        return json.loads(line)

    def send_raw(self, data):
        self.file.write(data)
        self.file.flush()

    def request(self, obj):
        self.send_raw((json.dumps(obj) + "\n").encode())
        while True:
            reply = self.read()
            if reply.get("id") == obj.get("id"):
                return reply


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)


def run(client):
    banner = client.read()
    check(banner["class"] == "VERSION" and banner["proto_major"] == 1, "banner %r" % banner)
    pose = client.request({"request": "get_pose", "id": 1})
    check(pose["class"] == "POSE" and pose["frame_id"] == "map", "get_pose %r" % pose)
    check(len(pose["covariance"]) == 9, "covariance has 9 numbers")
    status = client.request({"request": "status", "id": 2})
    check(status["class"] == "STATUS" and "pose_server" in status, "status %r" % status)
    client.send_raw(b"this is not json\n")
    error = client.read()
    check(error["class"] == "ERROR" and error["code"] == "malformed_json", "garbage %r" % error)
    bad = client.request({"request": "save_map", "name": "../etc/passwd", "id": 3})
    check(bad["class"] == "ERROR" and bad["code"] == "invalid_argument", "save_map path %r" % bad)
    subscribed = client.request({"request": "subscribe", "id": 4})
    check(subscribed["class"] == "SUBSCRIBED", "subscribe %r" % subscribed)
    seqs = []
    while len(seqs) < 10:
        message = client.read()
        if message["class"] == "POSE":
            seqs.append(message["seq"])
    check(seqs == list(range(seqs[0], seqs[0] + 10)), "consecutive seq %r" % seqs)


def main():
    path, port = sys.argv[1], int(sys.argv[2])
    unix = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    unix.connect(path)
    run(PoseSocket(unix))
    tcp = socket.create_connection(("127.0.0.1", port), timeout=10)
    run(PoseSocket(tcp))
    print("OK")


if __name__ == "__main__":
    main()
