#!/usr/bin/env python3
"""Writes the seed inputs of the fuzz targets from the real test data (tests/data/). Deterministic: run it
again after changing it and commit the result. Usage: fuzz/make_seeds.py (from anywhere).

  robosense_msop_fuzzer           single MSOP packets of the real Helios-16P capture (first, last before the
                                  azimuth-0 crossing, the crossing, mid-rotation); byte 0 of a real packet
                                  (0x55) already selects the Helios-16P and no patching
  robosense_difop_fuzzer          the capture's one DIFOP packet
  robosense_msop_sequence_fuzzer  flags byte 0x01 (Helios-16P) + runs of consecutive MSOP packets across
                                  frame boundaries
  pcap_file_fuzzer                flags byte 0x01 + small pcaps cut from the capture (MSOP across a
                                  boundary + the DIFOP)
  carmen_log_fuzzer               odometry-mode byte + the first lines of mit-csail.clf, plain and gzip
  angle_file_fuzzer               helios16p-reference-angles.csv
  front_end_config_fuzzer         config/wsdf.yaml
"""
import gzip
import pathlib
import struct

root = pathlib.Path(__file__).resolve().parent.parent
data = root / "tests" / "data"


def write(target, name, payload):
    directory = root / "fuzz" / target_dir(target) / "corpus" / target
    directory.mkdir(parents=True, exist_ok=True)
    (directory / name).write_bytes(payload)


def target_dir(target):
    if target in ("carmen_log_fuzzer",):
        return "carmen"
    if target in ("front_end_config_fuzzer",):
        return "daemon"
    return "robosense"


def pcap_records(path):
    blob = path.read_bytes()
    header, offset, records = blob[:24], 24, []
    while offset + 16 <= len(blob):
        incl = struct.unpack("<I", blob[offset + 8:offset + 12])[0]
        records.append(blob[offset:offset + 16 + incl])
        offset += 16 + incl
    return header, records


header, records = pcap_records(data / "robosense" / "helios16p.pcap")
port = lambda record: struct.unpack(">H", record[16 + 36:16 + 38])[0]
payload = lambda record: record[16 + 42:]
msop = [r for r in records if port(r) == 6699]
difop = [r for r in records if port(r) == 7788]
azimuth = [struct.unpack(">H", payload(r)[44:46])[0] for r in msop]
crossings = [k for k in range(1, len(msop)) if azimuth[k] < azimuth[k - 1]]

for k in (0, crossings[0] - 1, crossings[0], 400):
    write("robosense_msop_fuzzer", f"helios16p_msop_{k:03d}", payload(msop[k]))
write("robosense_difop_fuzzer", "helios16p_difop", payload(difop[0]))
for k in crossings[:2]:
    run = b"".join(payload(r) for r in msop[k - 4:k + 4])
    write("robosense_msop_sequence_fuzzer", f"helios16p_msop_{k - 4:03d}_to_{k + 3:03d}", b"\x01" + run)
write("pcap_file_fuzzer", "helios16p_cut",
      b"\x01" + header + b"".join(msop[crossings[0] - 3:crossings[0] + 3]) + difop[0])
write("pcap_file_fuzzer", "helios16p_first",
      b"\x01" + header + b"".join(msop[:2]))

clf = (data / "carmen" / "mit-csail.clf").read_bytes().split(b"\n")
head = b"\n".join(clf[:7]) + b"\n"
write("carmen_log_fuzzer", "mit_csail_head_auto", b"\x00" + head)
write("carmen_log_fuzzer", "mit_csail_head_laser", b"\x01" + head)
write("carmen_log_fuzzer", "mit_csail_head_gzip", b"\x00" + gzip.compress(head, mtime=0))
write("angle_file_fuzzer", "helios16p_reference_angles",
      (data / "robosense" / "helios16p-reference-angles.csv").read_bytes())
write("front_end_config_fuzzer", "wsdf.yaml", (root / "config" / "wsdf.yaml").read_bytes())
