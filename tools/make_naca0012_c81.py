#!/usr/bin/python3
"""Generates data/airfoils/naca0012.c81 (run: /usr/bin/python3 tools/make_naca0012_c81.py).

Every number comes from a cited source or a named model (data/airfoils/naca0012.README.md):

1. Measured section data, 0..19.08 deg: Ladson, C. L., "Effects of Independent Variation of
   Mach and Reynolds Numbers on the Low-Speed Aerodynamic Characteristics of the NACA 0012
   Airfoil Section", NASA TM-4074, 1988: M = 0.15, Re = 6e6, transition fixed with 80-grit
   strips, as tabulated in the NASA Langley Turbulence Modeling Resource file
   CLCD_Ladson_expdata.dat (NACA 0012 validation case). The point at -0.05 deg is used as
   0 deg with cl = 0 (symmetry); the other negative-angle points are replaced by symmetry.
2. 19.08..90 deg: Viterna & Corrigan (1982), "Fixed pitch rotor performance of large
   horizontal axis wind turbines", NASA CP-2230, anchored at the last measured point, with
   the 2-D flat-plate normal-force coefficient Cd_max = 1.98 (Hoerner, Fluid-Dynamic Drag,
   1965, infinite flat plate normal to the flow).
3. 90..180 deg: reflection about 90 deg (the section seen trailing edge first):
   cl(a) = -cl(180 - a), cd(a) = cd(180 - a).
4. cm about c/4: 0 up to 19.08 deg (symmetric section, aerodynamic centre at c/4, thin-airfoil
   theory); beyond it cm = -cn (x_cp - 0.25), cn = cl cos a + cd sin a, with the centre of
   pressure x_cp moving linearly from 0.25 at 19.08 deg to 0.5 at 90 deg (flat plate normal
   to the flow) and to 0.75 at 160.92 deg (3/4 chord: aerodynamic centre of the reversed
   section), 0.75 beyond.
5. Negative angles: cl and cm odd, cd even (symmetric section).
6. Mach: one column, M = 0.15 (the measurement). The table has no compressibility: readers
   clamp Mach, so the same values apply at every Mach number.
"""
import math
import os
import sys

# Ladson (1988) NASA TM-4074, 80-grit, M = 0.15, Re = 6e6: alpha_deg, cl, cd.
LADSON = [
    (0.0, 0.0, 0.00809),  # measured at -0.05 deg, cl = -0.0126; taken as 0 deg, cl = 0
    (2.05, 0.2125, 0.00816),
    (4.04, 0.4316, 0.00823),
    (6.09, 0.6546, 0.00885),
    (8.3, 0.8873, 0.0105),
    (10.12, 1.0707, 0.01201),
    (11.13, 1.1685, 0.01239),
    (12.12, 1.2605, 0.01332),
    (13.08, 1.3455, 0.01503),
    (14.22, 1.4365, 0.01625),
    (15.26, 1.5129, 0.019),
    (16.3, 1.5739, 0.02218),
    (17.13, 1.6116, 0.0256),
    (18.02, 0.9967, 0.18785),
    (19.08, 1.1358, 0.27292),
]
CD_MAX = 1.98  # Hoerner (1965), 2-D flat plate
MACH = 0.15
VITERNA_DEG = [25, 30, 35, 40, 45, 50, 60, 70, 80, 90]


def viterna(a_deg, a_s_deg, cl_s, cd_s):
    """Viterna & Corrigan (1982) post-stall lift and drag."""
    a, s = math.radians(a_deg), math.radians(a_s_deg)
    a1, b1 = CD_MAX / 2.0, CD_MAX
    a2 = (cl_s - CD_MAX * math.sin(s) * math.cos(s)) * math.sin(s) / math.cos(s) ** 2
    b2 = (cd_s - CD_MAX * math.sin(s) ** 2) / math.cos(s)
    cl = a1 * math.sin(2 * a) + a2 * math.cos(a) ** 2 / math.sin(a)
    cd = b1 * math.sin(a) ** 2 + b2 * math.cos(a)
    return cl, cd


def x_cp(a_deg):
    a_s = LADSON[-1][0]
    if a_deg <= 90.0:
        return 0.25 + 0.25 * (a_deg - a_s) / (90.0 - a_s)
    a_r = 180.0 - a_s
    if a_deg >= a_r:
        return 0.75
    return 0.5 + 0.25 * (a_deg - 90.0) / (a_r - 90.0)


def positive_side():
    """Rows for 0 <= alpha <= 180 deg: (alpha_deg, cl, cd, cm)."""
    a_s, cl_s, cd_s = LADSON[-1]
    fwd = [(a, cl, cd) for a, cl, cd in LADSON]
    for a in VITERNA_DEG:
        cl, cd = viterna(a, a_s, cl_s, cd_s)
        fwd.append((float(a), cl, cd))
    rows = list(fwd)
    for a, cl, cd in reversed(fwd[:-1]):  # 90 deg itself is already there
        rows.append((round(180.0 - a, 2), -cl, cd))
    out = []
    for a, cl, cd in rows:
        if a <= a_s:
            cm = 0.0
        else:
            r = math.radians(a)
            cn = cl * math.cos(r) + cd * math.sin(r)
            cm = -cn * (x_cp(a) - 0.25)
        out.append((a, cl, cd, cm))
    return out


def field(v, digits):
    v = round(v, digits)
    if v == 0.0:
        return "0."
    s = repr(v)
    if "e" in s or "E" in s:
        raise ValueError(f"value {v} needs an exponent")
    if s.endswith(".0"):
        s = s[:-1]
    s = s.replace("0.", ".", 1) if s.startswith(("0.", "-0.")) else s
    if len(s) > 7:
        raise ValueError(f"value {v} does not fit 7 columns: {s}")
    return s


def main():
    pos = positive_side()
    rows = [(-a, -cl, cd, -cm) for a, cl, cd, cm in reversed(pos[1:])] + pos
    n = len(rows)
    assert n <= 99, n
    name = "NACA 0012 LADSON+VITERNA"
    lines = [f"{name:<30}{1:2d}{n:2d}{1:2d}{n:2d}{1:2d}{n:2d}"]
    for k, digits in ((1, 4), (2, 5), (3, 4)):
        lines.append(" " * 7 + field(MACH, 4))
        for r in rows:
            lines.append(f"{field(r[0], 2):<7}{field(r[k], digits)}")
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "data", "airfoils", "naca0012.c81"))
    path = sys.argv[1] if len(sys.argv) > 1 else default
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {path}: {n} angles, Mach {MACH}")


if __name__ == "__main__":
    main()
