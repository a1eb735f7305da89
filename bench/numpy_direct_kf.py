#!/usr/bin/env python3
"""The anchor for the filter benchmarks: a plain numpy per-sample loop of the time-varying
direct Kalman filter (the paper's model 1, docs/model.md), in its textbook form:

    X = [b_1 .. b_N, omega], F = I, H = [I | 1], R = sigma_n^2 fs I (uncorrelated ARW),
    Q = diag(sigma_b^2 / fs, sigma_omega^2 / fs), sigma_omega = q_omega / 3600,
    predict P += Q; K = P H^T (H P H^T + R)^-1; x += K (y - H x);
    Joseph update P = (I - K H) P (I - K H)^T + K R K^T,

with vgyro's defaults: P0 = diag(1 (deg/s)^2 per bias, 100 (deg/s)^2 rate), x0 = 0 but the rate
= the mean of the first sample. It reads a CSV written by `vgyro-cli simulate` (the noise from
its header), prints samples/s of the loop (wall and CPU time) and, given the CSV that
`vgyro-cli fuse FILE --q Q -o FUSED` wrote, the largest difference of its fused rate from the
column direct_q<Q>_dps (direct_dps when fuse ran that one q_omega).

    python3 bench/numpy_direct_kf.py RECORDING.csv [--q 1e4] [--samples N] [--fused FUSED.csv]

Needs python3-numpy (Debian). A development tool: CI does not run it.
"""

import argparse
import sys
import time

import numpy as np


def read_vgyro_csv(path):
    """The header parameters (# key=value lines), the column names and the rows."""
    header = {}
    rows = []
    names = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#"):
                key, sep, value = line[1:].strip().partition("=")
                if sep and " " not in key:
                    header[key] = value
            elif names is None:
                names = line.strip().split(",")
            else:
                rows.append(line)
    if names is None:
        sys.exit(f"{path}: no header line with the column names")
    return header, names, np.loadtxt(rows, delimiter=",", ndmin=2)


def per_gyro(header, key, count, path):
    if key not in header:
        sys.exit(f"{path}: no '# {key}=' header line (write the file with vgyro-cli simulate)")
    values = [float(v) for v in header[key].split(",")]
    if len(values) == 1:
        values *= count
    if len(values) != count:
        sys.exit(f"{path}: '{key}' has {len(values)} values for {count} gyros")
    return np.array(values)


def direct_filter(rates_dps, fs_hz, arw_deg_per_sqrt_h, rrw_deg_per_h_per_sqrt_h, q_omega_deg_h):
    """The fused rate [deg/s] per sample (rows of rates_dps: samples, columns: gyros)."""
    n = rates_dps.shape[1]
    sigma_n = arw_deg_per_sqrt_h / 60.0  # (deg/s)/sqrt(Hz)
    sigma_b = rrw_deg_per_h_per_sqrt_h / 216000.0  # (deg/s)/sqrt(s)
    sigma_omega = q_omega_deg_h / 3600.0  # (deg/s)/sqrt(s)
    h = np.hstack([np.eye(n), np.ones((n, 1))])
    r = np.diag(sigma_n**2 * fs_hz)
    q = np.diag(np.append(sigma_b**2, sigma_omega**2) / fs_hz)
    p = np.diag(np.append(np.full(n, 1.0), 100.0))
    x = np.zeros(n + 1)
    x[n] = rates_dps[0].mean()
    identity = np.eye(n + 1)
    out = np.empty(rates_dps.shape[0])
    for k, y in enumerate(rates_dps):
        p = p + q
        s = h @ p @ h.T + r
        gain = np.linalg.solve(s, h @ p).T  # P H^T S^-1, P and S symmetric
        x = x + gain @ (y - h @ x)
        a = identity - gain @ h
        p = a @ p @ a.T + gain @ r @ gain.T
        out[k] = x[n]
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("recording", help="CSV written by vgyro-cli simulate")
    parser.add_argument("--q", type=float, default=1e4, help="q_omega [deg/h] (default 1e4)")
    parser.add_argument("--samples", type=int, default=0, help="only the first N samples")
    parser.add_argument("--fused", help="CSV of vgyro-cli fuse RECORDING --q Q -o FUSED")
    args = parser.parse_args()

    header, names, data = read_vgyro_csv(args.recording)
    gyro_columns = [i for i, name in enumerate(names) if name.startswith("gyro")]
    if "fs_hz" not in header:
        sys.exit(f"{args.recording}: no '# fs_hz=' header line")
    fs_hz = float(header["fs_hz"])
    rates = data[:, gyro_columns]
    if args.samples > 0:
        rates = rates[: args.samples]
    arw = per_gyro(header, "arw_deg_per_sqrt_h", len(gyro_columns), args.recording)
    rrw = per_gyro(header, "rrw_deg_per_h_per_sqrt_h", len(gyro_columns), args.recording)

    wall_start, cpu_start = time.perf_counter(), time.process_time()
    fused = direct_filter(rates, fs_hz, arw, rrw, args.q)
    wall, cpu = time.perf_counter() - wall_start, time.process_time() - cpu_start
    count = rates.shape[0]
    print(f"numpy direct KF, time-varying: {len(gyro_columns)} gyros, {count} samples at "
          f"{fs_hz:g} Hz, q_omega {args.q:g} deg/h")
    print(f"  {count / cpu:.4g} samples/s (CPU {cpu:.3f} s), {count / wall:.4g} samples/s "
          f"(wall {wall:.3f} s), numpy {np.__version__}")

    if args.fused:
        fused_header, fused_names, fused_data = read_vgyro_csv(args.fused)
        # direct_q<Q>_dps, or direct_dps when fuse ran this one q_omega alone.
        column = f"direct_q{args.q:g}_dps"
        alone = fused_header.get("q_omega_deg_per_h", "").split(",")
        if column not in fused_names and len(alone) == 1 and float(alone[0]) == args.q:
            column = "direct_dps"
        if column not in fused_names:
            sys.exit(f"{args.fused}: no fused rate for q_omega {args.q:g} (run fuse with --q)")
        theirs = fused_data[:count, fused_names.index(column)]
        difference = np.abs(fused - theirs)
        scale = max(1.0, np.abs(theirs).max())
        print(f"  against {args.fused} ({column}): max |difference| {difference.max():.3g} deg/s "
              f"= {difference.max() / scale:.3g} of max(1, max |rate|); at the last sample "
              f"{difference[-1]:.3g} deg/s")


if __name__ == "__main__":
    main()
