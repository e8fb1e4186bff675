#!/usr/bin/env python3
"""Writes the fuzzers' seed inputs: a few small valid inputs per target (plus one with a
malformed row for the CSV parsers). Run from anywhere; rewrites corpus/<target>/ next to it."""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    folder = os.path.join(HERE, target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as out:
        out.write(data if isinstance(data, bytes) else data.encode())


def contact(i, rate_hz):
    """Penetration (m), its rate (m/s) and the Hunt-Crossley force (n = 1) of sample i."""
    t = i / rate_hz
    x = 1.0e-3 + 2.0e-5 * math.sin(2 * math.pi * 50 * t)
    xdot = 2.0e-5 * 2 * math.pi * 50 * math.cos(2 * math.pi * 50 * t)
    return t, x, xdot, 1.64e4 * x + 222.2 * x * xdot


def csv_seeds():
    seeds = {}
    # Mapping 0: the simulator's columns.
    rows = ["t,x_m,xdot,F_N,P_W,contact,h_true,b_true,n_true"]
    for i in range(24):
        t, x, xdot, f = contact(i, 512.0)
        rows.append(f"{t:.6f},{x:.6e},{xdot:.6e},{f:.5f},500,{int(i >= 4)},16400,222.2,1")
    seeds["simulator"] = b"\x00" + ("\n".join(rows) + "\n").encode()
    # The same with a comment, a blank line, CRLF and a malformed row (skipped).
    lines = rows[:6] + ["# operator note", "", rows[6] + "\r", "0.5,abc,0,0,0,1,0,0,0"] + rows[7:12]
    seeds["simulator-malformed"] = b"\x00" + ("\n".join(lines) + "\n").encode()
    # Mapping 1: time in ms, penetration in mm, force; velocity differentiated.
    rows = ["t,x_mm,F"]
    for i in range(32):
        t, x, _, f = contact(i, 1000.0)
        rows.append(f"{t * 1e3:.3f},{x * 1e3:.6f},{f + (0 if i > 3 else -f):.4f}")
    seeds["penetration"] = b"\x01" + ("\n".join(rows) + "\n").encode()
    # Mapping 2: depth gauge (um) + accelerometer (g), force vector, power.
    rows = ["t,d_um,a_g,Fx,Fy,Fz,P"]
    for i in range(40):
        t, x, _, f = contact(i, 1000.0)
        a = -x * (2 * math.pi * 50) ** 2 / 9.80665
        rows.append(f"{t:.4f},{x * 1e6:.3f},{a:.5f},0.1,{0.6 * f:.4f},{0.8 * f:.4f},1500")
    seeds["fusion"] = b"\x02" + ("\n".join(rows) + "\n").encode()
    # Mapping 3: acceleration around a nominal depth, in_contact column, decimated 500 -> 250 Hz.
    rows = ["t,a,F,c"]
    for i in range(40):
        t, x, _, f = contact(i, 500.0)
        rows.append(f"{t:.4f},{-(x - 1e-3) * (2 * math.pi * 50) ** 2:.5f},{f:.4f},{int(i >= 8)}")
    seeds["nominal-depth"] = b"\x03" + ("\n".join(rows) + "\n").encode()
    return seeds


def rdt_record(rdt_sequence, ft_sequence, status, counts):
    return struct.pack(">III6i", rdt_sequence, ft_sequence, status, *counts)


def datagrams(*payloads):
    return b"".join(bytes([len(p)]) + p for p in payloads)


def netft_seeds():
    def record(seq, fz=-12_500_000):
        return rdt_record(seq, (4 * seq) & 0xFFFFFFFF, 0, [1000, -2000, fz, 10, -20, 30])

    return {
        "in-order": datagrams(*(record(s) for s in range(1, 9))),
        "gap-duplicate-late": datagrams(record(1), record(2), record(5), record(5), record(3),
                                        record(6)),
        "wrap-around": datagrams(record(0xFFFFFFFE), record(0xFFFFFFFF), record(0), record(1)),
        "status-and-truncated": datagrams(rdt_record(1, 1, 0x80000000, [0] * 6), record(2)[:20],
                                          record(3) + b"\x00"),
        "requests": datagrams(struct.pack(">HHI", 0x1234, 2, 0), struct.pack(">HHI", 0x1234, 0, 0),
                              struct.pack(">HHI", 0x4321, 2, 10)),
    }


YAML_SEEDS = {
    "offline": """input:
  columns:
    time: {name: t}
    penetration: {name: x_m}
    velocity: {name: xdot}
    force: {name: F_N}
    power: {name: P_W}
    in_contact: {name: contact}
  on_malformed: skip
estimators:
  - {id: ukf, algorithm: ukf, force_noise_sd: 0.02}
  - {id: ukf-n, algorithm: ukf-n, initial_exponent_sd: 0.2}
  - {algorithm: rls, forgetting_factor: 0.999}
  - {algorithm: rls-log}
output: {decimation: 4}
analysis: {settled_fraction: 0.2}
run: {progress_interval_s: 2, skip_no_contact: true}
""",
    "offline-fusion": """input:
  columns:
    time: {name: t, scale: 1.0e-3}
    acceleration: {name: az_g, scale: 9.80665}
    displacement: {name: gauge_um, scale: 1.0e-6, delay_s: 0.0318}
    force_x: {name: Fx}
    force_y: {name: Fy}
    force_z: {name: Fz}
  normal: [0, 0, 1]
  force_offset: auto
  tare_memory_s: 4.0
  crossover_hz: 2.0
  output_rate_hz: 512
estimators:
  - {id: ukf-offset, algorithm: ukf, estimate_force_offset: true}
""",
    "estimator": """estimator:
  id: ukf-1
  algorithm: ukf
  exponent: 1.5
  force_noise_sd: 0.05
""",
    "simulation": """simulation:
  exponent: 1.5
  contact_s: 2
  seed: 7
  levels:
    - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
    - {power_w: 3000, stiffness: 2.19e4, damping: 373.2, target_force_n: 30}
input:
  columns:
    time: {name: t}
    penetration: {name: x_m}
    force: {name: F_N}
""",
}


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def checkpoint(entries, estimator_id="ukf-1", last_seq=299):
    """A checkpoint file as common/checkpoint/include/grindid/checkpoint/checkpoint.hpp says."""
    body = (
        "grindid-estimator-checkpoint 2\n"
        f"estimator_id {estimator_id}\nsource_id sim-7\nepoch 1766250000123456\nfirst_seq 0\n"
        f"last_seq {last_seq}\n"
        f"last_utc_s {float(1.8e9).hex()[2:]}\nreceived {last_seq + 1}\nmissed 0\n"
        "algorithm ukf\nconfig_fingerprint 0123456789abcdef\nlayout_version 1\n"
        f"entries {len(entries)}\n"
    )
    for name, value in entries:
        text = value if isinstance(value, str) else float(value).hex().replace("0x", "")
        body += f"{name} {text}\n"
    return body + f"checksum {fnv1a64(body.encode()):016x}\n"


CHECKPOINT_SEEDS = {
    "empty-state": checkpoint([]),
    "state": checkpoint([("counters.updates", 288.0), ("seen_contact", 1.0),
                         ("ukf.x[0]", 1.02), ("ukf.P[0,1]", -3.5e-7), ("ukf.P[1,1]", 2.5e-4),
                         ("change_detector.shift", "nan"), ("nis_monitor.mean", "inf")]),
    "encoded-id": checkpoint([("x", 0.5)], estimator_id="ukf%201%2F%25"),
}


def main():
    for name, data in csv_seeds().items():
        write("contact_csv", name + ".bin", data)
        write("stream_line", name + ".bin", data)
    for name, data in netft_seeds().items():
        write("netft_rdt", name + ".bin", data)
    for name, text in YAML_SEEDS.items():
        write("yaml_config", name + ".yaml", text)
    for name, text in CHECKPOINT_SEEDS.items():
        write("checkpoint_file", name + ".checkpoint", text)


if __name__ == "__main__":
    main()
