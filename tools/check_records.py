#!/usr/bin/python3
"""Checks PEER AT2 acceleration records (units of g) and prints their
intensity measures, so that a copied record can be compared with what is
known of it.

Usage: tools/check_records.py [FILE.AT2 ...]
(default: every *.AT2 / *.at2 in prm/records/ next to this script's parent)

For each file: the 4-line header is parsed the way fdem's AT2 reader does
(source/scene/record_reader.cc): line 4 either holds 'NPTS= n' and 'DT= dt'
(old PEER 'NPTS=  1800, DT= .02000 SEC', NGA-West2 'NPTS=   5372, DT=
.0100 SEC', also 'dt=' in lower case) or starts with the two numbers
('5372 0.0100 NPTS, DT'). The values after the header must be NPTS finite
numbers (fields split at white space, commas and semicolons; Fortran 'D'
exponents allowed). Printed: NPTS, DT, duration (NPTS-1)*DT, PGA [g] and its
time, PGV [m/s] from the trapezoidal integral of the acceleration (raw, and
after removing the least-squares straight line from the velocity), Arias
intensity pi/(2g) int a^2 dt [m/s] and the 5-95 % Arias (significant)
duration. Line ends (LF, CR LF, CR CR LF) do not matter. Exit status 1 if a file
fails.
"""
import glob
import math
import os
import re
import sys

G = 9.80665  # m/s^2 per g


def keyed_number(line, key):
    """The number after KEY and an optional '=' (fdem's keyed_number)."""
    m = re.search(re.escape(key) + r"[ \t]*=\s*([-+0-9.eEdD]+)", line, re.IGNORECASE)
    if not m:
        return None
    try:
        return float(m.group(1).replace("D", "E").replace("d", "e").rstrip(",;"))
    except ValueError:
        return None


def fields(line):
    return [f for f in re.split(r"[\s,;]+", line) if f]


def number(token):
    value = float(token.replace("D", "E").replace("d", "e"))
    if not math.isfinite(value):
        raise ValueError(token)
    return value


def header(line4):
    """(npts, dt, style) from header line 4, or raise ValueError."""
    npts, dt = keyed_number(line4, "NPTS"), keyed_number(line4, "DT")
    style = "keyed NPTS=/DT="
    if npts is None or dt is None:
        f = fields(line4)
        if len(f) < 2:
            raise ValueError("header line 4 has neither NPTS=/DT= nor two numbers: %r" % line4)
        npts, dt = number(f[0]), number(f[1])
        style = "positional 'n dt NPTS, DT'"
    if not (npts >= 1 and npts == math.floor(npts) and dt > 0):
        raise ValueError("header line 4 gives NPTS=%s DT=%s" % (npts, dt))
    return int(npts), dt, style


def check(path):
    with open(path, newline="") as f:
        text = f.read()
    # Split at LF only, as std::getline does: a CR left at a line end is
    # white space to the field splitter (some stored files end lines CR CR LF).
    lines = text.split("\n")
    if len(lines) < 4:
        raise ValueError("fewer than 4 header lines")
    npts, dt, style = header(lines[3])
    a_g = [number(t) for line in lines[4:] for t in fields(line)]
    if len(a_g) != npts:
        raise ValueError("header says NPTS=%d but %d values were read" % (npts, len(a_g)))
    eol = "CR CR LF" if "\r\r\n" in text else "CR LF" if "\r\n" in text else "LF"

    a = [G * x for x in a_g]  # m/s^2
    i_pga = max(range(npts), key=lambda i: abs(a_g[i]))
    # Velocity by the trapezoidal rule, then the least-squares line removed.
    v = [0.0] * npts
    for i in range(1, npts):
        v[i] = v[i - 1] + 0.5 * dt * (a[i - 1] + a[i])
    t = [i * dt for i in range(npts)]
    tm, vm = sum(t) / npts, sum(v) / npts
    stt = sum((ti - tm) ** 2 for ti in t)
    slope = sum((ti - tm) * (vi - vm) for ti, vi in zip(t, v)) / stt if stt > 0 else 0.0
    v_lin = [vi - (vm + slope * (ti - tm)) for ti, vi in zip(t, v)]
    # Arias intensity and its 5-95 % duration.
    cum = [0.0] * npts
    for i in range(1, npts):
        cum[i] = cum[i - 1] + 0.5 * dt * (a[i - 1] ** 2 + a[i] ** 2)
    arias = math.pi / (2 * G) * cum[-1]
    t05 = next(t[i] for i in range(npts) if cum[i] >= 0.05 * cum[-1])
    t95 = next(t[i] for i in range(npts) if cum[i] >= 0.95 * cum[-1])
    return {
        "header": lines[1].strip(),
        "style": style,
        "eol": eol,
        "npts": npts,
        "dt": dt,
        "duration": (npts - 1) * dt,
        "pga": abs(a_g[i_pga]),
        "pga_sign": "+" if a_g[i_pga] > 0 else "-",
        "t_pga": t[i_pga],
        "pgv_raw": max(abs(x) for x in v),
        "pgv_lin": max(abs(x) for x in v_lin),
        "arias": arias,
        "d595": t95 - t05,
    }


def main(paths):
    if not paths:
        here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "prm", "records")
        paths = sorted(glob.glob(os.path.join(here, "*.AT2")) + glob.glob(os.path.join(here, "*.at2")))
    failed = 0
    for path in paths:
        name = os.path.basename(path)
        try:
            r = check(path)
        except (OSError, ValueError) as e:
            print("%s: FAILED: %s" % (name, e))
            failed += 1
            continue
        print("%s: %s" % (name, r["header"]))
        print("  header %s, line ends %s; NPTS %d, DT %g s, duration %.2f s"
              % (r["style"], r["eol"], r["npts"], r["dt"], r["duration"]))
        print("  PGA %.4f g (%s, t = %.2f s); PGV %.3f m/s raw, %.3f m/s line removed;"
              " Arias %.3f m/s; D5-95 %.1f s"
              % (r["pga"], r["pga_sign"], r["t_pga"], r["pgv_raw"], r["pgv_lin"],
                 r["arias"], r["d595"]))
    print("%d file(s), %d failed" % (len(paths), failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
